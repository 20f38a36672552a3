#!/usr/bin/env python3
"""Writes the range-of-motion posture set beside this script (human-posture v1 files) for the
default figure, data/default.json: the postures a lab looks at when it inspects a body surface.
Angles are the model's pose_deg, R = R_y(ry) R_x(rx) R_z(rz), within each joint's limits_deg;
the README beside it says which way each angle turns. Where the feet carry the body (squat,
sitting) the root is lowered so that the ankles stay at their rest height.
Run: python3 make_rom_postures.py
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
MODEL = os.path.join(HERE, "..", "..", "default.json")


def rot(axis, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    if axis == 0:
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == 1:
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def mat(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def joint_rotation(d):
    """R_y(ry) R_x(rx) R_z(rz), as the model's jointRotation."""
    return mat(rot(1, d[1]), mat(rot(0, d[0]), rot(2, d[2])))


def proximal_heights(model, pose, root_z):
    """World height of every segment's proximal joint, by the model's transform chain."""
    segs = {s["name"]: s for s in model["segments"]}
    world = {}

    def frame(name):
        if name in world:
            return world[name]
        s = segs[name]
        if s.get("parent"):
            pr, pt = frame(s["parent"])
            t = [pt[i] + apply(pr, [0, 0, segs[s["parent"]]["length"]])[i] for i in range(3)]
        else:
            pr = joint_rotation(model["root"]["rotation_deg"])
            t = [model["root"]["position"][0], model["root"]["position"][1], root_z]
        t = [t[i] + apply(pr, s["rest_offset"])[i] for i in range(3)]
        r = mat(pr, mat(joint_rotation(s["rest_rotation_deg"]), joint_rotation(pose.get(name, [0, 0, 0]))))
        world[name] = (r, t)
        return world[name]

    return {name: frame(name)[1][2] for name in segs}


def check_limits(model, name, joints):
    segs = {s["name"]: s for s in model["segments"]}
    for seg, angles in joints.items():
        limits = segs[seg].get("limits_deg") or {}
        for axis, value in zip(("rx", "ry", "rz"), angles):
            lo, hi = limits.get(axis, (-360, 360))
            if not lo - 1e-9 <= value <= hi + 1e-9:
                raise SystemExit(f"{name}: {axis} {value} of {seg} is beyond its limits [{lo}, {hi}]")


def feet_down_root(model, joints):
    """The root height that keeps the lower ankle at its rest height."""
    z0 = model["root"]["position"][2]
    rest = proximal_heights(model, {}, z0)
    posed = proximal_heights(model, joints, z0)
    drop = min(posed[f] - rest[f] for f in ("right_foot", "left_foot"))
    return z0 - drop


def write(model, name, notes, joints, lower_root=False):
    check_limits(model, name, joints)
    posture = {"format": "human-posture", "version": 1, "model": model["name"], "notes": notes}
    if lower_root:
        root = model["root"]
        posture["root"] = {"position": [root["position"][0], root["position"][1],
                                        round(feet_down_root(model, joints), 5)],
                           "rotation_deg": root["rotation_deg"]}
    posture["joints"] = joints
    with open(os.path.join(HERE, name + ".json"), "w") as f:
        json.dump(posture, f, indent=2)
        f.write("\n")


def main():
    with open(MODEL) as f:
        model = json.load(f)
    for deg in range(0, 171, 10):
        write(model, f"shoulder_flexion_{deg:03d}",
              [f"Right shoulder flexion {deg} degrees: the upper arm raised forward (rx = -{deg})."],
              {"right_upper_arm": [-deg, 0, 0]})
        write(model, f"shoulder_abduction_{deg:03d}",
              [f"Right shoulder abduction {deg} degrees: the upper arm raised sideways (ry = -{deg})."],
              {"right_upper_arm": [0, -deg, 0]})
    for deg in range(0, 121, 10):
        write(model, f"hip_flexion_{deg:03d}",
              [f"Right hip flexion {deg} degrees: the thigh raised forward (rx = -{deg}), knee straight."],
              {"right_thigh": [-deg, 0, 0]})
    for deg in range(0, 46, 5):
        write(model, f"hip_abduction_{deg:03d}",
              [f"Right hip abduction {deg} degrees: the leg out to the side (ry = -{deg})."],
              {"right_thigh": [0, -deg, 0]})
    squat = {"lower_torso": [-30, 0, 0], "upper_torso": [-20, 0, 0], "head": [-20, 0, 0],
             "right_upper_arm": [-80, 0, 0], "left_upper_arm": [-80, 0, 0],
             "right_thigh": [-120, 0, 0], "left_thigh": [-120, 0, 0],
             "right_shank": [150, 0, 0], "left_shank": [150, 0, 0],
             "right_foot": [-30, 0, 0], "left_foot": [-30, 0, 0]}
    write(model, "deep_squat",
          ["Deep squat: hips at their flexion limit (120), knees 150, ankles at their",
           "dorsiflexion limit (30), the trunk leaning forward, the arms forward for balance.",
           "The root is lowered so that the ankles stay at their rest height."], squat, True)
    sitting = {"right_thigh": [-90, 0, 0], "left_thigh": [-90, 0, 0],
               "right_shank": [90, 0, 0], "left_shank": [90, 0, 0],
               "right_upper_arm": [-20, 0, 0], "left_upper_arm": [-20, 0, 0],
               "right_forearm": [-70, 0, 0], "left_forearm": [-70, 0, 0]}
    write(model, "sitting",
          ["Sitting on a chair: hips and knees at 90 degrees, elbows bent 70; the root",
           "is lowered so that the feet stay on the floor, the forearms rest forward."], sitting, True)
    for deg, lower, upper in ((35, 20, 15), (70, 40, 30)):
        write(model, f"trunk_flexion_{deg:03d}",
              [f"Trunk flexion {deg} degrees: lower torso {lower}, upper torso {upper} forward."],
              {"lower_torso": [-lower, 0, 0], "upper_torso": [-upper, 0, 0]})
    for deg, lower, upper in ((35, 20, 15), (70, 40, 30)):
        write(model, f"trunk_twist_{deg:03d}",
              [f"Trunk twist {deg} degrees to the left: lower torso {lower}, upper torso {upper}."],
              {"lower_torso": [0, 0, lower], "upper_torso": [0, 0, upper]})
    for deg, neck, head in ((45, 35, 10), (90, 70, 20)):
        write(model, f"neck_turn_{deg:03d}",
              [f"Head turned {deg} degrees to the left: neck {neck}, head {head}."],
              {"neck": [0, 0, neck], "head": [0, 0, head]})


if __name__ == "__main__":
    main()
