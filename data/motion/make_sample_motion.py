#!/usr/bin/env python3
"""Writes the sample motion files: synthetic, made here, not captured.

  walk_cmu.bvh     a walk cycle on a skeleton with the joint names, channel order (Z Y X) and
                   T-pose rest of the CMU motion capture database's BVH conversions, in its
                   units (about 0.056 m a unit), 120 frames at 30 frames a second
  wave_mixamo.bvh  a wave of the right arm on a skeleton with Mixamo's names ("mixamorig:"
                   prefix), channel order (Z X Y) and units (centimetres), 60 frames

The offsets are round numbers of the right proportions, chosen for this project. Run:
python3 make_sample_motion.py (writes beside itself).
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def hierarchy(joints, root_channels, channels):
    """joints: list of (depth, name, offset, end_offset or None)."""
    out = ["HIERARCHY"]
    stack = []
    for depth, name, off, end in joints:
        while len(stack) > depth:
            stack.pop()
            out.append("\t" * len(stack) + "}")
        ind = "\t" * depth
        out.append(ind + ("ROOT " if depth == 0 else "JOINT ") + name)
        out.append(ind + "{")
        out.append(ind + "\tOFFSET %.5f %.5f %.5f" % tuple(off))
        ch = root_channels if depth == 0 else channels
        out.append(ind + "\tCHANNELS %d %s" % (len(ch), " ".join(ch)))
        if end is not None:
            out.append(ind + "\tEnd Site")
            out.append(ind + "\t{")
            out.append(ind + "\t\tOFFSET %.5f %.5f %.5f" % tuple(end))
            out.append(ind + "\t}")
        stack.append(name)
    while stack:
        stack.pop()
        out.append("\t" * len(stack) + "}")
    return out


CMU = [
    (0, "Hips", (0, 0, 0), None),
    (1, "LHipJoint", (0, 0, 0), None),
    (2, "LeftUpLeg", (1.7, -1.7, 0.8), None),
    (3, "LeftLeg", (2.4, -6.6, 0), None),
    (4, "LeftFoot", (2.4, -6.7, 0), None),
    (5, "LeftToeBase", (0.2, -0.5, 2.0), (0, 0, 1.0)),
    (1, "RHipJoint", (0, 0, 0), None),
    (2, "RightUpLeg", (-1.7, -1.7, 0.8), None),
    (3, "RightLeg", (-2.4, -6.6, 0), None),
    (4, "RightFoot", (-2.4, -6.7, 0), None),
    (5, "RightToeBase", (-0.2, -0.5, 2.0), (0, 0, 1.0)),
    (1, "LowerBack", (0, 0, 0), None),
    (2, "Spine", (0, 2.2, -0.1), None),
    (3, "Spine1", (0, 2.2, -0.1), None),
    (4, "Neck", (0, 0, 0), None),
    (5, "Neck1", (0, 1.5, 0.2), None),
    (6, "Head", (0, 1.5, -0.2), (0, 1.5, 0)),
    (4, "LeftShoulder", (0, 0, 0), None),
    (5, "LeftArm", (3.3, 0.9, 0), None),
    (6, "LeftForeArm", (5.0, 0, 0), None),
    (7, "LeftHand", (3.4, 0, 0), None),
    (8, "LeftFingerBase", (0, 0, 0), None),
    (9, "LeftHandIndex1", (0.8, 0, 0), (0.6, 0, 0)),
    (8, "LThumb", (0, 0, 0), (0.6, 0, 0.6)),
    (4, "RightShoulder", (0, 0, 0), None),
    (5, "RightArm", (-3.3, 0.9, 0), None),
    (6, "RightForeArm", (-5.0, 0, 0), None),
    (7, "RightHand", (-3.4, 0, 0), None),
    (8, "RightFingerBase", (0, 0, 0), None),
    (9, "RightHandIndex1", (-0.8, 0, 0), (-0.6, 0, 0)),
    (8, "RThumb", (0, 0, 0), (-0.6, 0, 0.6)),
]

MIXAMO = [
    (0, "Hips", (0, 0, 0), None),
    (1, "Spine", (0, 10, 0), None),
    (2, "Spine1", (0, 12, 0), None),
    (3, "Spine2", (0, 13, 0), None),
    (4, "Neck", (0, 15, 0), None),
    (5, "Head", (0, 9, 2), None),
    (6, "HeadTop_End", (0, 18, 2), (0, 0, 0)),
    (4, "LeftShoulder", (6, 11, 0), None),
    (5, "LeftArm", (12, 0, 0), None),
    (6, "LeftForeArm", (28, 0, 0), None),
    (7, "LeftHand", (25, 0, 0), None),
    (8, "LeftHandMiddle1", (10, 0, 0), (4, 0, 0)),
    (4, "RightShoulder", (-6, 11, 0), None),
    (5, "RightArm", (-12, 0, 0), None),
    (6, "RightForeArm", (-28, 0, 0), None),
    (7, "RightHand", (-25, 0, 0), None),
    (8, "RightHandMiddle1", (-10, 0, 0), (-4, 0, 0)),
    (1, "LeftUpLeg", (9, -6, 0), None),
    (2, "LeftLeg", (0, -43, 0), None),
    (3, "LeftFoot", (0, -42, 0), None),
    (4, "LeftToeBase", (0, -7, 13), (0, 0, 8)),
    (1, "RightUpLeg", (-9, -6, 0), None),
    (2, "RightLeg", (0, -43, 0), None),
    (3, "RightFoot", (0, -42, 0), None),
    (4, "RightToeBase", (0, -7, 13), (0, 0, 8)),
]


def fmt(v):
    return "%.4f" % (0.0 if abs(v) < 5e-5 else v)


def walk(frames=120, fps=30):
    """CMU channels: Hips X Y Z position, then Z Y X rotation for every joint."""
    names = [j[1] for j in CMU]
    lines = []
    for f in range(frames):
        ph = 2 * math.pi * f / 40.0  # a stride every 40 frames
        rot = {n: [0.0, 0.0, 0.0] for n in names}  # Z, Y, X in degrees
        # The skeleton's rest legs slant outwards by 20 degrees, as CMU's do; turn them upright.
        rot["LeftUpLeg"][0] = -20
        rot["RightUpLeg"][0] = 20
        # Legs swing about X: a negative X rotation moves a hanging leg forward (+Z).
        rot["LeftUpLeg"][2] = -25 * math.sin(ph)
        rot["RightUpLeg"][2] = 25 * math.sin(ph)
        rot["LeftLeg"][2] = 30 * max(0.0, math.sin(ph + 1.2)) + 5
        rot["RightLeg"][2] = 30 * max(0.0, math.sin(ph + 1.2 + math.pi)) + 5
        rot["LeftFoot"][2] = -10 * math.sin(ph + 0.5)
        rot["RightFoot"][2] = 10 * math.sin(ph + 0.5)
        # Arms hang from the T-pose (about Z) and swing against the legs.
        rot["LeftArm"][0] = -75
        rot["RightArm"][0] = 75
        rot["LeftArm"][1] = 20 * math.sin(ph)
        rot["RightArm"][1] = 20 * math.sin(ph)
        rot["LeftForeArm"][1] = -15 - 10 * max(0.0, math.sin(ph))
        rot["RightForeArm"][1] = 15 + 10 * max(0.0, -math.sin(ph))
        rot["LowerBack"][1] = 6 * math.sin(ph)
        rot["Spine1"][1] = -8 * math.sin(ph)
        rot["Neck1"][2] = 4
        rot["Head"][1] = 3 * math.sin(ph)
        hips = [0.0, 17.6 + 0.3 * math.cos(2 * ph), 1.2 * 40 / (2 * math.pi) * ph / 2]
        values = list(hips) + [0.0, 4 * math.sin(ph), 2.0]
        for n in names[1:]:
            values += rot[n]
        lines.append(" ".join(fmt(v) for v in values))
    head = hierarchy(CMU, ["Xposition", "Yposition", "Zposition", "Zrotation", "Yrotation",
                           "Xrotation"], ["Zrotation", "Yrotation", "Xrotation"])
    return head + ["MOTION", "Frames: %d" % frames, "Frame Time: %.6f" % (1.0 / fps)] + lines


def wave(frames=60, fps=30):
    """Mixamo channels: Hips X Y Z position, then Z X Y rotation for every joint."""
    joints = [(d, "mixamorig:" + n, o, e) for d, n, o, e in MIXAMO]
    names = [j[1] for j in joints]
    lines = []
    for f in range(frames):
        ph = 2 * math.pi * f / 30.0
        rot = {n: [0.0, 0.0, 0.0] for n in names}  # Z, X, Y
        rot["mixamorig:LeftArm"][0] = -70
        rot["mixamorig:RightArm"][0] = -20 - 10 * math.sin(ph)  # raised to the side
        rot["mixamorig:RightForeArm"][0] = -70 - 25 * math.sin(ph)  # up, waving
        rot["mixamorig:RightForeArm"][2] = -20
        rot["mixamorig:RightHand"][0] = 10 * math.sin(2 * ph)
        rot["mixamorig:Spine"][0] = 4 * math.sin(ph)
        rot["mixamorig:Spine2"][1] = 5
        rot["mixamorig:Neck"][2] = 10 * math.sin(ph)
        rot["mixamorig:LeftUpLeg"][1] = -10
        rot["mixamorig:LeftLeg"][1] = 20
        values = [0.0, 98.0, 0.0, 0.0, 0.0, 15 * math.sin(ph / 2)]
        for n in names[1:]:
            values += rot[n]
        lines.append(" ".join(fmt(v) for v in values))
    head = hierarchy(joints, ["Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation",
                              "Yrotation"], ["Zrotation", "Xrotation", "Yrotation"])
    return head + ["MOTION", "Frames: %d" % frames, "Frame Time: %.6f" % (1.0 / fps)] + lines


for name, text in (("walk_cmu.bvh", walk()), ("wave_mixamo.bvh", wave())):
    with open(os.path.join(HERE, name), "w") as f:
        f.write("\n".join(text) + "\n")
