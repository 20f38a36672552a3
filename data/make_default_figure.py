#!/usr/bin/env python3
"""Writes data/default.json, the bundled default figure (thesis figure 3-2).

Joint positions follow the segment proportions of Winter, *Biomechanics and Motor Control of
Human Movement* (4th ed., Wiley 2009), figure 4.1 (after Drillis and Contini), as fractions of
the stature H. Ring girths were chosen by eye to read as an adult in the four views. The right
side is described here; the left side mirrors it (thesis 7.2). Run: python3 make_default_figure.py

default.json is written as libhuman's model writer (formatBody) writes it, numbers and angles
in their shortest exact form, so that loading and saving it gives the same bytes (the unit test
ModelFile.DefaultFigureLoadsAndSavesToTheSameBytes checks that). leg.json and arm.json are
plain JSON.
"""
import json
import re
import math
import os

H = 1.75  # stature, metres

# Winter figure 4.1: heights of landmarks as fractions of H.
HEAD_TOP, CHIN, SHOULDER, CHEST = 1.000, 0.870, 0.818, 0.720
ELBOW, WRIST, KNUCKLE = 0.630, 0.485, 0.377
HIP, KNEE, ANKLE = 0.530, 0.285, 0.039
SHOULDER_WIDTH, HIP_WIDTH, FOOT_LENGTH, FOOT_WIDTH = 0.259, 0.191, 0.152, 0.055
UPPER_ARM, FOREARM, HAND = 0.186, 0.146, 0.108
THIGH, SHANK = 0.245, 0.246

N = 6  # points a ring (thesis 3.3)
HIP_TILT = float(os.environ.get("HIP_TILT", "-20"))


def add(a, b): return [a[i] + b[i] for i in range(3)]
def sub(a, b): return [a[i] - b[i] for i in range(3)]
def mul(a, s): return [a[i] * s for i in range(3)]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def norm(a): return math.sqrt(dot(a, a))
def unit(a): return mul(a, 1 / norm(a))


def frame(z, yhint):
    """Columns x, y, z of a right-handed frame with z along the segment."""
    z = unit(z)
    y = unit(sub(yhint, mul(z, dot(yhint, z))))
    return [cross(y, z), y, z]


def mat(cols):  # row-major matrix from columns
    return [[cols[c][r] for c in range(3)] for r in range(3)]


def matmul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(3)) for c in range(3)] for r in range(3)]


def transpose(a):
    return [[a[c][r] for c in range(3)] for r in range(3)]


def matvec(a, v):
    return [sum(a[r][k] * v[k] for k in range(3)) for r in range(3)]


def angles(r):
    """(rx, ry, rz) in degrees with r = R_y(ry) R_x(rx) R_z(rz), as the model file stores them."""
    rx = math.asin(max(-1.0, min(1.0, -r[1][2])))
    ry = math.atan2(r[0][2], r[2][2])
    rz = math.atan2(r[1][0], r[1][1])
    return [round(math.degrees(a), 6) for a in (rx, ry, rz)]


def ring(tz, a, b, dy=0.0, tilt=0.0, pole=False, squash=None, phase=0.0, dx=0.0):
    """A ring of N points on an ellipse of half-widths a (x) and b (y), centre shifted by dx, dy.
    `squash` optionally scales the points at the +y (front) and -y (back) sides; `phase` (degrees)
    turns where the first point sits on the ellipse."""
    pts = []
    for j in range(N):
        t = 2 * math.pi * j / N + math.radians(phase)
        x, y = a * math.cos(t), b * math.sin(t)
        if squash:
            y *= squash[0] if y > 0 else squash[1]
        pts.append([round((x + dx) * H, 5), round((y + dy) * H, 5)])
    r = {"tz": round(tz * H, 5), "tilt_deg": tilt, "twist_deg": 0, "sx": 0 if pole else 1,
         "sy": 0 if pole else 1, "points": pts}
    return r


# Joints in world coordinates (z up, the figure faces +y, +x is its right), as fractions of H.
ROOT = [0, 0, 0.575]
LUMBAR = [0, 0, 0.640]
THORAX = [0, 0, CHEST]
NECK = [0, -0.005, 0.830]
SKULL = [0, 0.000, 0.875]
R_STERNUM = [0.012, 0.02, 0.815]
R_SHOULDER = [0.118, -0.005, 0.812]
abduct = math.radians(8)
R_ELBOW = add(R_SHOULDER, [UPPER_ARM * math.sin(abduct), 0, -UPPER_ARM * math.cos(abduct)])
R_WRIST = add(R_ELBOW, [FOREARM * math.sin(abduct), 0.01, -FOREARM * math.cos(abduct)])
R_HIP = [0.050, 0.005, HIP]
R_KNEE = [0.055, 0.005, KNEE]
R_ANKLE = [0.058, -0.005, ANKLE]
R_TOE = add(R_ANKLE, [0.005, FOOT_LENGTH * 0.74, -0.030])

UP, DOWN, FWD = [0, 0, 1], [0, 0, -1], [0, 1, 0]


def in_frame(f, v):
    """A world vector in the coordinates of frame f (columns x, y, z)."""
    return [dot(f[0], v), dot(f[1], v), dot(f[2], v)]


def fan_ring(f, origin, axis, u, d_in, d_out, w, inward, phase=0.0):
    """A ring in a bend of a chain, for a segment whose frame is f with its proximal joint at
    `origin` (world). The bend turns about a line through `axis` (world) along the segment's x;
    the ring lies in the half-plane leaving that line in the direction u (world), from d_in to
    d_out away from it, and w to either side along it. Rings in such half-planes could meet only
    on the line, which lies outside them all, so they cannot cut each other however sharp the
    bend. The ring's +y points toward the line when `inward`, away from it otherwise."""
    a = in_frame(f, sub(axis, origin))
    uu = in_frame(f, u)
    v = [0, -uu[1], -uu[2]] if inward else [0, uu[1], uu[2]]
    tilt = math.atan2(v[2], v[1])
    ya = a[1] / math.cos(tilt)  # the line's y in the ring's plane
    tz = a[2] - ya * math.sin(tilt)
    yc = ya + (-1 if inward else 1) * 0.5 * (d_in + d_out)
    return ring(tz, w, 0.5 * (d_out - d_in), dy=yc, tilt=round(math.degrees(tilt), 6),
                phase=phase)


def rounded(theta, theta_end, r0, r1, p=2.6):
    """Distance to a rounded corner's outline at angle theta of a bend turning from 0 to
    theta_end: r0 at the start, r1 at the end, a superellipse of exponent p between."""
    psi = 0.5 * math.pi * theta / theta_end
    return 1 / ((math.cos(psi) / r0) ** p + (math.sin(psi) / r1) ** p) ** (1 / p)


def turn(u0, u1, t):
    """The unit vector a fraction t of the way from u0 to u1 (both unit, in one plane)."""
    ang = math.acos(max(-1.0, min(1.0, dot(u0, u1))))
    if ang < 1e-12:
        return u0
    return add(mul(u0, math.sin((1 - t) * ang) / math.sin(ang)), mul(u1, math.sin(t * ang) / math.sin(ang)))


# The shoulder: the clavicle's tube turns down into the upper arm's about a line through the
# armpit along the clavicle's x (forward), just inside the arm's first ring. The clavicle's last
# three rings fan about it; the upper arm's first ring lies in the fan's last half-plane. The
# clavicle's points start on the side toward the line (phase -90) as the arm's do (its x is
# medial), so that point j runs down one side of the tube from the clavicle into the arm.
CLAV = frame(sub(R_SHOULDER, R_STERNUM), UP)
ARM = frame(sub(R_ELBOW, R_SHOULDER), FWD)
ARM_TOP = (0.010, 0.040, 0.042)  # the upper arm's first ring: tz, half-widths x (medial), y
# The line lies SHOULDER_GAP inside where a round first ring of the arm would reach. The rings of
# the bend keep from it SHOULDER_IN0 where the clavicle enters the bend, growing to SHOULDER_IN
# at the arm's first ring, whose inner side is drawn in to match (the armpit, inside the chest):
# room for the arm to turn before its first ring meets the clavicle's. SHOULDER_TOP: the
# shoulder's height above the clavicle's axis.
SHOULDER_GAP, SHOULDER_IN0, SHOULDER_IN, SHOULDER_TOP, SHOULDER_P = 0.010, 0.010, 0.030, 0.036, 2.6
# The clavicle's rings in the bend (degrees of its ~82): the last at 40, so that the arm can turn
# 40 degrees forward and 90 sideways before its first ring meets them (beyond, the shoulder
# needs standard shapes of its own).
SHOULDER_FAN = (0, 20, 40)
SHOULDER_AXIS = add(add(R_SHOULDER, mul(ARM[2], ARM_TOP[0])), mul(ARM[0], ARM_TOP[1] + SHOULDER_GAP))


def arm_top_ring():
    """The upper arm's first ring, its inner side drawn in to keep SHOULDER_IN from the line."""
    cut = SHOULDER_IN - SHOULDER_GAP
    return ring(ARM_TOP[0], ARM_TOP[1] - 0.5 * cut, ARM_TOP[2], dx=-0.5 * cut)


def shoulder_rings():
    """The clavicle's rings in the bend, from the clavicle's own cross-section to 40 degrees."""
    u0 = CLAV[1]  # up, across the clavicle
    u1 = mul(ARM[0], -1)  # lateral, across the arm's first ring
    u1 = unit(sub(u1, mul(CLAV[0], dot(u1, CLAV[0]))))
    end = math.acos(dot(u0, u1))
    r0 = SHOULDER_TOP - dot(sub(SHOULDER_AXIS, R_STERNUM), CLAV[1])
    r1 = SHOULDER_GAP + 2 * ARM_TOP[1]
    out = []
    for deg, w in zip(SHOULDER_FAN, (0.040, 0.041, 0.042)):
        th = math.radians(deg)
        d_in = SHOULDER_IN0 + (SHOULDER_IN - SHOULDER_IN0) * th / end
        out.append(fan_ring(CLAV, R_STERNUM, SHOULDER_AXIS, turn(u0, u1, th / end), d_in,
                            rounded(th, end, r0, r1, SHOULDER_P), w, False, phase=-90))
    return out


# The ankle: the shank's tube turns forward into the foot's about a line through the front of
# the ankle along the shank's x, where the shin meets the instep; the heel is the bend's outer
# side. The foot's first three rings fan about the line, all of them the foot's, so that the fan
# turns with the foot as a whole and the shank's last ring, above it, stays clear when the ankle
# bends or rolls (the walk rolls the foot by 19 degrees).
SHANK = frame(sub(R_ANKLE, R_KNEE), FWD)
FOOT = frame(sub(R_TOE, R_ANKLE), UP)
ANKLE_IN, ANKLE_FRONT, ANKLE_UP, HEEL_BACK, ANKLE_P = 0.016, 0.020, 0.003, 0.020, 2.8
ANKLE_FAN = (0, 0.5, 1)  # the foot's rings in the bend, as fractions of its angle
ANKLE_AXIS = add(add(R_ANKLE, mul(SHANK[1], ANKLE_FRONT + ANKLE_IN)), mul(SHANK[2], -(ANKLE_UP + ANKLE_IN)))


def ankle_rings():
    """The foot's rings in the bend, from across the shank (heel) to across the foot."""
    u0 = mul(SHANK[1], -1)  # backward, across the shank
    u1 = mul(FOOT[1], -1)  # down, across the foot
    u1 = unit(sub(u1, mul(SHANK[0], dot(u1, SHANK[0]))))
    end = math.acos(dot(u0, u1))
    r0 = ANKLE_IN + ANKLE_FRONT + HEEL_BACK
    r1 = ANKLE_AXIS[2] / -u1[2]  # down to the sole
    out = []
    for t, w in zip(ANKLE_FAN, (0.020, 0.024, 0.026)):
        th = t * end
        out.append(fan_ring(FOOT, R_ANKLE, ANKLE_AXIS, turn(u0, u1, t), ANKLE_IN,
                            rounded(th, end, r0, r1, ANKLE_P), w, True))
    return out


# name, parent, proximal joint, distal joint, local y hint (world), rings
# Ring tz and sizes are fractions of H; tz may lie outside [0, L] (a tube begins inside its
# parent, thesis 4.3.2 and DESIGN: branch joints).
segments = [
    ("pelvis", None, ROOT, LUMBAR, FWD, [
        ring(-0.105, 0.07, 0.05, pole=True),
        ring(-0.090, 0.066, 0.052, dy=-0.006),
        ring(-0.055, 0.092, 0.066, dy=-0.010, squash=(0.85, 1.15)),
        ring(-0.010, 0.096, 0.064, dy=-0.006),
        ring(0.035, 0.085, 0.056, dy=-0.002),
        ring(0.100, 0.07, 0.05, pole=True),
    ]),
    ("lower_torso", "pelvis", LUMBAR, THORAX, FWD, [
        ring(-0.045, 0.07, 0.05, pole=True),
        ring(-0.020, 0.087, 0.057),
        ring(0.005, 0.082, 0.054),
        ring(0.030, 0.081, 0.055, dy=0.002),
        ring(0.055, 0.087, 0.058, dy=0.004),
        ring(0.078, 0.093, 0.061, dy=0.005),
    ]),
    ("upper_torso", "lower_torso", THORAX, NECK, FWD, [
        ring(0.022, 0.098, 0.064, dy=0.006, squash=(1.1, 1.0)),
        ring(0.045, 0.101, 0.063, dy=0.006, squash=(1.1, 1.0)),
        ring(0.065, 0.102, 0.058, dy=0.002),
        ring(0.083, 0.094, 0.050),
        ring(0.099, 0.068, 0.040),
        ring(0.112, 0.05, 0.03, pole=True),
    ]),
    # The neck's last ring stops short of the head's first: in one plane, a turn of the head
    # would twist the band between them through itself.
    ("neck", "upper_torso", NECK, SKULL, FWD, [
        ring(-0.020, 0.03, 0.03, pole=True),
        ring(-0.008, 0.036, 0.034),
        ring(0.010, 0.031, 0.031),
        ring(0.025, 0.030, 0.030),
        ring(0.033, 0.031, 0.032, dy=0.002),
        ring(0.039, 0.034, 0.036, dy=0.004),
    ]),
    ("head", "neck", SKULL, [0, 0.005, HEAD_TOP], FWD, [
        ring(0.000, 0.040, 0.050, dy=0.010),
        ring(0.025, 0.046, 0.058, dy=0.012),
        ring(0.060, 0.048, 0.060, dy=0.006),
        ring(0.095, 0.045, 0.056, dy=0.000),
        ring(0.115, 0.032, 0.042, dy=-0.002),
        ring(0.125, 0.03, 0.03, pole=True),
    ]),
    ("right_clavicle", "upper_torso", R_STERNUM, R_SHOULDER, UP, [
        ring(0.000, 0.03, 0.03, pole=True),
        ring(0.020, 0.030, 0.028, phase=-90),
        ring(0.045, 0.036, 0.025, dy=0.008, phase=-90),
    ] + shoulder_rings()),
    ("right_upper_arm", "right_clavicle", R_SHOULDER, R_ELBOW, FWD, [
        arm_top_ring(),
        ring(0.040, 0.036, 0.036),
        ring(0.080, 0.032, 0.032),
        ring(0.120, 0.030, 0.030),
        ring(0.160, 0.026, 0.027),
        ring(0.186, 0.024, 0.025),
    ]),
    ("right_forearm", "right_upper_arm", R_ELBOW, R_WRIST, FWD, [
        ring(0.020, 0.026, 0.025),
        ring(0.045, 0.028, 0.024),
        ring(0.075, 0.025, 0.021),
        ring(0.105, 0.021, 0.017),
        ring(0.130, 0.019, 0.014),
        ring(0.146, 0.018, 0.012),
    ]),
    ("right_hand", "right_forearm", R_WRIST, None, FWD, [
        ring(0.015, 0.023, 0.012),
        ring(0.040, 0.026, 0.013),
        ring(0.065, 0.025, 0.011),
        ring(0.085, 0.021, 0.009),
        ring(0.100, 0.014, 0.008),
        ring(0.108, 0.01, 0.01, pole=True),
    ]),
    # y forward, as the thigh's, so that the points of the hip's rings line up with the thigh's
    # and the tube does not wring where they meet.
    ("right_hip", "pelvis", ROOT, R_HIP, FWD, [
        ring(0.005, 0.03, 0.03, pole=True),
        ring(0.020, 0.025, 0.025),
        ring(0.035, 0.030, 0.030),
        ring(0.050, 0.036, 0.036, tilt=HIP_TILT * 0.3),
        ring(0.062, 0.043, 0.043, tilt=HIP_TILT * 0.6),
        ring(0.074, 0.050, 0.052, tilt=HIP_TILT),
    ]),
    # The thigh's first ring 9 cm below the hip joint leaves room for the hip's tilted last ring
    # when the thigh swings forward (to 60 degrees without folding).
    ("right_thigh", "right_hip", R_HIP, R_KNEE, FWD, [
        ring(0.050, 0.055, 0.057),
        ring(0.080, 0.050, 0.053),
        ring(0.120, 0.045, 0.047),
        ring(0.170, 0.040, 0.041),
        ring(0.210, 0.035, 0.035),
        ring(0.240, 0.032, 0.033),
    ]),
    ("right_shank", "right_thigh", R_KNEE, R_ANKLE, FWD, [
        ring(0.020, 0.032, 0.033),
        ring(0.060, 0.034, 0.036, dy=-0.005, squash=(0.8, 1.2)),
        ring(0.100, 0.032, 0.034, dy=-0.005, squash=(0.8, 1.2)),
        ring(0.150, 0.025, 0.026, dy=-0.002),
        ring(0.190, 0.020, 0.021),
        ring(0.215, 0.019, 0.020),
    ]),
    ("right_foot", "right_shank", R_ANKLE, R_TOE, UP, ankle_rings() + [
        ring(0.065, 0.0285, 0.0145, dy=-0.006),
        ring(0.100, 0.027, 0.0095, dy=-0.0015),
        ring(0.118, 0.01, 0.01, pole=True),
    ]),
]

# Joint limits in degrees. A positive rx turns a segment's distal end toward its frame's -y: for
# the segments with y forward that is backward, so knee flexion is positive and hip, shoulder,
# elbow and trunk flexion negative.
LIMITS = {
    "lower_torso": {"rx": [-40, 30], "ry": [-30, 30], "rz": [-40, 40]},
    "upper_torso": {"rx": [-30, 20], "ry": [-20, 20], "rz": [-30, 30]},
    "neck": {"rx": [-60, 50], "ry": [-40, 40], "rz": [-70, 70]},
    "head": {"rx": [-30, 30], "ry": [-20, 20], "rz": [-20, 20]},
    "right_clavicle": {"rx": [-20, 20], "ry": [-20, 20], "rz": [-10, 10]},
    "right_upper_arm": {"rx": [-180, 60], "ry": [-180, 30], "rz": [-90, 90]},
    "right_forearm": {"rx": [-160, 0], "ry": [0, 0], "rz": [-90, 90]},
    "right_hand": {"rx": [-70, 80], "ry": [-30, 20], "rz": [0, 0]},
    "right_hip": {"rx": [0, 0], "ry": [0, 0], "rz": [0, 0]},
    "right_thigh": {"rx": [-120, 30], "ry": [-45, 30], "rz": [-45, 45]},
    "right_shank": {"rx": [0, 160], "ry": [0, 0], "rz": [-30, 30]},
    "right_foot": {"rx": [-30, 50], "ry": [-20, 20], "rz": [-30, 30]},
}


def mirror_point(p):
    return [-p[0], p[1], p[2]]


def build():
    """The whole figure, and each segment's world frame and (proximal joint, length)."""
    frames, info = {}, {}
    out = []
    side_specs = []
    for name, parent, prox, dist, yhint, rings in segments:
        side_specs.append((name, parent, prox, dist, yhint, rings, False))
        if name.startswith("right_"):
            lname = "left_" + name[len("right_"):]
            lparent = parent.replace("right_", "left_") if parent else parent
            side_specs.append((lname, lparent, mirror_point(prox),
                               mirror_point(dist) if dist else None, mirror_point(yhint), None, name))
    # Segments without an explicit distal joint continue their parent's direction.
    for name, parent, prox, dist, yhint, rings, mirror in side_specs:
        if dist is None:
            pz = frames[parent][2]
            length = rings[-1]["tz"] / H if rings else 0.1
            if mirror:
                src = next(s for s in segments if s[0] == mirror)
                length = src[5][-1]["tz"] / H
            dist = add(prox, mul(pz, length))
        d = sub(dist, prox)
        length = norm(d)
        f = frame(d, yhint)
        frames[name] = f
        info[name] = (prox, length)
        seg = {"name": name, "parent": parent, "length": round(length * H, 6)}
        if parent is None:
            root = {"position": [round(c * H, 6) for c in prox], "rotation_deg": angles(mat(f))}
            seg["rest_offset"] = [0, 0, 0]
            seg["rest_rotation_deg"] = [0, 0, 0]
        else:
            pf = frames[parent]
            pprox, plen = info[parent]
            pdist = add(pprox, mul(pf[2], plen))
            offset = matvec(transpose(mat(pf)), sub(prox, pdist))
            seg["rest_offset"] = [round(c * H, 6) for c in offset]
            seg["rest_rotation_deg"] = angles(matmul(transpose(mat(pf)), mat(f)))
        seg["pose_deg"] = [0, 0, 0]
        lim_key = name.replace("left_", "right_")
        if lim_key in LIMITS:
            lim = LIMITS[lim_key]
            if mirror:  # a mirrored joint turns the other way about y and z
                lim = {k: ([-v[1], -v[0]] if k in ("ry", "rz") else v) for k, v in lim.items()}
            seg["limits_deg"] = lim
        if mirror:
            seg["mirror_of"] = mirror
        else:
            seg["rings"] = rings
        out.append(seg)
    model = {
        "format": "human-model",
        "version": 1,
        "name": "default figure",
        "units": "m",
        "notes": [
            "The segments of thesis figure 3-2, 6 rings of 6 points each (thesis 3.3).",
            "Joint heights from Winter, Biomechanics and Motor Control of Human Movement, 4th ed., "
            "figure 4.1, for a stature of 1.75 m; girths chosen by eye.",
            "Generated by data/make_default_figure.py.",
        ],
        "tension": 0.5,
        "root": root,
        "joint_shapes": [
            {"file": "right_knee.shapes.json"},
            {"file": "right_knee.shapes.json", "joint": "left_shank", "parent": "left_thigh",
             "mirror": True},
            {"file": "right_elbow.shapes.json"},
            {"file": "right_elbow.shapes.json", "joint": "left_forearm",
             "parent": "left_upper_arm", "mirror": True},
        ],
        "segments": out,
    }
    return model, frames, info


def submodel(model, frames, info, names, title, shapes):
    """The segments `names` of the figure on their own, the first as the root, placed where
    they stand in the figure."""
    segs = [dict(s) for s in model["segments"] if s["name"] in names]
    first = segs[0]
    prox, _ = info[first["name"]]
    first["parent"] = None
    first["rest_offset"] = [0, 0, 0]
    first["rest_rotation_deg"] = [0, 0, 0]
    return {
        "format": "human-model", "version": 1, "name": title, "units": "m",
        "notes": ["The segments " + ", ".join(names) + " of the default figure, where they stand "
                  "in it.", "Generated by data/make_default_figure.py."],
        "tension": 0.5,
        "root": {"position": [round(c * H, 6) for c in prox],
                 "rotation_deg": angles(mat(frames[first["name"]]))},
        "joint_shapes": [{"file": shapes}],
        "segments": segs,
    }


def write(path, model):
    text = json.dumps(model, indent=1)
    # Keep number lists, and lists of number pairs, on one line each.
    text = re.sub(r"\[\s+([-0-9.e,\s]+?)\s+\]", lambda m: "[" + " ".join(m.group(1).split()) + "]", text)
    text = re.sub(r"\[\s+((?:\[[^\[\]]*\],?\s*)+)\]", lambda m: "[" + " ".join(m.group(1).split()) + "]", text)
    with open(path, "w") as f:
        f.write(text + "\n")


RAD = math.pi / 180  # the reader's degrees-to-radians factor (libhuman's human/units.h)


def num(d):
    """The shortest %g form that reads back to d, as the writer's formatNumber."""
    d = float(d)
    if d == 0:
        return "0"
    for prec in range(6, 17):
        t = "%.*g" % (prec, d)
        if float(t) == d:
            return t
    return "%.17g" % d


def deg(d):
    """An angle the reader takes as radians(d), written as the writer's formatDegrees."""
    a = float(d) * RAD
    if a == 0:
        return "0"
    x = a / RAD
    for prec in range(1, 18):
        v = float("%.*g" % (prec, x))
        if v * RAD == a:
            return num(v)
    return num(x)


def vec(v, f=num):
    return "[" + ", ".join(f(x) for x in v) + "]"


def write_exact(path, m):
    """The model as libhuman's formatBody writes it (default.json's root is not rotated)."""
    assert all(float(a) == 0 for a in m["root"]["rotation_deg"])
    q = lambda t: json.dumps(t, ensure_ascii=False)
    o = ['{', '  "format": "human-model",', '  "version": 1,', '  "name": %s,' % q(m["name"]),
         '  "units": "m",', '  "notes": [', ",\n".join("    " + q(n) for n in m["notes"]), '  ],',
         '  "tension": %s,' % num(m["tension"]),
         '  "root": {"position": %s, "rotation_deg": [0, 0, 0]},' % vec(m["root"]["position"]),
         '  "joint_shapes": [']
    refs = []
    for r in m["joint_shapes"]:
        t = '    {"file": %s' % q(r["file"])
        if "joint" in r:
            t += ', "joint": %s, "parent": %s' % (q(r["joint"]), q(r["parent"]))
        refs.append(t + (', "mirror": true}' if r.get("mirror") else "}"))
    o += [",\n".join(refs), '  ],', '  "segments": [']
    segs = []
    for g in m["segments"]:
        t = ['    {', '      "name": %s,' % q(g["name"]),
             '      "parent": %s,' % ("null" if g["parent"] is None else q(g["parent"])),
             '      "length": %s,' % num(g["length"]),
             '      "rest_offset": %s,' % vec(g.get("rest_offset", [0, 0, 0])),
             '      "rest_rotation_deg": %s,' % vec(g.get("rest_rotation_deg", [0, 0, 0]), deg),
             '      "pose_deg": %s' % vec(g.get("pose_deg", [0, 0, 0]), deg)]
        lim = g.get("limits_deg", {})
        if lim:
            t[-1] += ',\n      "limits_deg": {%s}' % ", ".join(
                '"%s": %s' % (k, vec(lim[k], deg)) for k in ("rx", "ry", "rz") if k in lim)
        if "mirror_of" in g:
            t[-1] += ',\n      "mirror_of": %s' % q(g["mirror_of"])
        else:
            t[-1] += ',\n      "rings": ['
            t.append(",\n".join(
                '        {"tz": %s, "tilt_deg": %s, "twist_deg": %s, "sx": %s, "sy": %s,\n'
                '         "points": [%s]}' % (
                    num(r["tz"]), deg(r.get("tilt_deg", 0)), deg(r.get("twist_deg", 0)),
                    num(r.get("sx", 1)), num(r.get("sy", 1)),
                    ", ".join(vec(p) for p in r["points"])) for r in g["rings"]))
            t.append('      ]')
        t.append('    }')
        segs.append("\n".join(t))
    o += [",\n".join(segs), '  ]', '}']
    with open(path, "w") as f:
        f.write("\n".join(o) + "\n")


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    model, frames, info = build()
    write_exact(os.path.join(here, "default.json"), model)
    write(os.path.join(here, "leg.json"),
          submodel(model, frames, info, ["right_hip", "right_thigh", "right_shank", "right_foot"],
                   "right leg", "right_knee.shapes.json"))
    write(os.path.join(here, "arm.json"),
          submodel(model, frames, info,
                   ["right_clavicle", "right_upper_arm", "right_forearm", "right_hand"],
                   "right arm", "right_elbow.shapes.json"))
