#!/usr/bin/env python3
"""Writes a1.urdf, a primitive-shape model of the Unitree A1, from Unitree's published figures.

Every number below is copied from a published description (README.md next to this file
lists each one and where it comes from). The URDF is committed; this script documents the
figures and regenerates the file after a change: python3 assets/a1/generate_urdf.py
"""
import math
import os

# Inertial figures, each: mass [kg], CoM in the link frame [m], inertia about the CoM
# (ixx, ixy, ixz, iyy, iyz, izz) [kg m^2]. Source: Unitree's unitree_mujoco
# data/a1/urdf/a1.urdf (the same figures as legged_gym's resources/robots/a1/urdf/a1.urdf).
TRUNK = dict(mass=4.713, com=(0.012731, 0.002186, 0.000515),
             inertia=(0.01683993, 8.3902e-05, 0.000597679, 0.056579028, 2.5134e-05, 0.064713601))
# Leg links as published for the FRONT LEFT leg (FL_*); the other legs are its mirror
# images (see mirrored()), exactly as Unitree's file lists them.
HIP = dict(mass=0.696, com=(-0.003311, 0.000635, 3.1e-05),
           inertia=(0.000469246, -9.409e-06, -3.42e-07, 0.00080749, -4.66e-07, 0.000552929))
THIGH = dict(mass=1.013, com=(-0.003237, -0.022327, -0.027326),
             inertia=(0.005529065, 4.825e-06, 0.000343869, 0.005139339, 2.2448e-05, 0.001367788))
CALF = dict(mass=0.166, com=(0.006435, 0.0, -0.107388),
            inertia=(0.002997972, 0.0, -0.000141163, 0.003014022, 0.0, 3.2426e-05))
# Unitree's foot link is a 60 g point-like sphere at the calf's end; pronk needs a massless
# foot, so its mass and inertia are folded into the calf (merged()).
FOOT = dict(mass=0.06, com=(0.0, 0.0, -0.2), inertia=(9.6e-06, 0.0, 0.0, 9.6e-06, 0.0, 9.6e-06))

# Kinematics [m]. HIP_X/HIP_Y and THIGH_Y: unitree_mujoco/legged_gym a1.urdf; lengths and
# foot radius: unitree_ros a1_description const.xacro (thigh_length, calf_length, foot_radius).
HIP_X, HIP_Y = 0.183, 0.047
THIGH_Y = 0.08505
THIGH_LENGTH, CALF_LENGTH = 0.2, 0.2
FOOT_RADIUS = 0.02

# Limits [rad], the same for all four legs in Unitree's file (46, -60..240 and -154.5..-52.5
# degrees in const.xacro). Effort [Nm] and velocity [rad/s]: const.xacro *_torque_max and
# *_velocity_max (unitree_mujoco and legged_gym raise them to 20/55 Nm and 52.4/28.6 rad/s).
HIP_LIMITS = (-0.802851455917, 0.802851455917)
THIGH_LIMITS = (-1.0471975512, 4.18879020479)
CALF_LIMITS = (-2.69653369433, -0.916297857297)
EFFORT, VELOCITY = 33.5, 21.0

# Shapes [m]. Trunk box and the thigh/calf cross-sections: const.xacro's simplified
# collision sizes (trunk_length/width/height, thigh_height x thigh_width, calf_width x
# calf_height). The hip drum uses hip_radius/hip_length, the thigh motor
# thigh_shoulder_radius/thigh_shoulder_length.
TRUNK_BOX = (0.267, 0.194, 0.114)
HIP_DRUM = (0.046, 0.04)            # radius, length; drawn about x, the hip joint's axis
THIGH_MOTOR = (0.041, 0.032)        # radius, length; drawn about y, the thigh joint's axis
THIGH_SECTION = (0.034, 0.0245)     # x, y
CALF_SECTION = (0.016, 0.016)       # x, y
# The segment boxes stop this far short of both joints so thigh and calf stay apart at the
# knee for bends down to about -2.2 rad (checked by knee_clearance() below).
SEGMENT_GAP = 0.03

# Unitree's names and sides: (prefix, x sign, y sign).
LEGS = [("FR", +1, -1), ("FL", +1, +1), ("RR", -1, -1), ("RL", -1, +1)]


def num(x):
    """Shortest text that reads back as x: published figures come out as published."""
    x = float(x)
    return "0" if x == 0 else repr(x).removesuffix(".0")


def rounded(x):
    """Computed figures to 10 significant digits, so the file does not show float noise."""
    return float(f"{x:.10g}")


def mirrored(body, sx, sy):
    """The published link reflected in x (sx=-1) and/or y (sy=-1): CoM and products flip."""
    (x, y, z), (ixx, ixy, ixz, iyy, iyz, izz) = body["com"], body["inertia"]
    return dict(mass=body["mass"], com=(sx * x, sy * y, z),
                inertia=(ixx, sx * sy * ixy, sx * ixz, iyy, sy * iyz, izz))


def merged(a, b):
    """One rigid body of a and b: mass, CoM, inertia about the joint CoM (parallel axes)."""
    m = a["mass"] + b["mass"]
    c = [(a["mass"] * pa + b["mass"] * pb) / m for pa, pb in zip(a["com"], b["com"])]
    total = [0.0] * 6
    for body in (a, b):
        d = [p - q for p, q in zip(body["com"], c)]
        dd = sum(v * v for v in d)
        shift = (dd - d[0] * d[0], -d[0] * d[1], -d[0] * d[2], dd - d[1] * d[1], -d[1] * d[2], dd - d[2] * d[2])
        total = [t + i + body["mass"] * s for t, i, s in zip(total, body["inertia"], shift)]
    return dict(mass=rounded(m), com=tuple(rounded(v) for v in c), inertia=tuple(rounded(v) for v in total))


def knee_clearance(knee):
    """Smallest gap [m] between the thigh and calf boxes (in the x-z plane) at this knee angle."""
    def box(cx, cz, half_len, half_w, angle):
        # Corners of a segment box whose long axis points along (sin a, -cos a) from the knee.
        ux, uz = math.sin(angle), -math.cos(angle)
        vx, vz = -uz, ux
        return [(cx + s * half_len * ux + t * half_w * vx, cz + s * half_len * uz + t * half_w * vz)
                for s in (-1, 1) for t in (-1, 1)]

    half = (THIGH_LENGTH - 2 * SEGMENT_GAP) / 2
    thigh = box(0, THIGH_LENGTH / 2, half, THIGH_SECTION[0] / 2, 0.0)        # above the knee
    half_c = (CALF_LENGTH - 2 * SEGMENT_GAP) / 2
    ux, uz = math.sin(-knee), -math.cos(-knee)  # calf direction; a negative knee swings it forward
    calf = box(ux * CALF_LENGTH / 2, uz * CALF_LENGTH / 2, half_c, CALF_SECTION[0] / 2, -knee)
    # Separating-axis test over the edge normals of both boxes: the best axis's separation
    # is a lower bound on the gap when they are apart and minus the overlap when they touch.
    best = -float("inf")
    for p in (thigh, calf):
        for i, j in ((0, 1), (0, 2)):
            ex, ez = p[j][0] - p[i][0], p[j][1] - p[i][1]
            n = math.hypot(ex, ez)
            ax, az = -ez / n, ex / n
            a = [x * ax + z * az for x, z in thigh]
            b = [x * ax + z * az for x, z in calf]
            best = max(best, min(b) - max(a), min(a) - max(b))
    return best


def inertial(body):
    # pronk's Bullet multibody takes each link's inertia diagonal in the link frame, so the
    # published products of inertia (at most a share of a link's largest moment
    # that main() prints) are dropped and the moments about the link axes kept.
    (x, y, z), I = body["com"], body["inertia"]
    return (f'    <inertial>\n      <origin xyz="{num(x)} {num(y)} {num(z)}" rpy="0 0 0"/>\n'
            f'      <mass value="{num(body["mass"])}"/>\n'
            f'      <inertia ixx="{num(I[0])}" ixy="0" ixz="0" '
            f'iyy="{num(I[3])}" iyz="0" izz="{num(I[5])}"/>\n'
            f'    </inertial>\n')


def product_share(body):
    I = body["inertia"]
    return max(abs(I[1]), abs(I[2]), abs(I[4])) / max(I[0], I[3], I[5])


def visual(geometry, xyz="0 0 0", rpy="0 0 0", material="grey"):
    return (f'    <visual>\n      <origin xyz="{xyz}" rpy="{rpy}"/>\n'
            f'      <geometry>{geometry}</geometry>\n'
            f'      <material name="{material}"/>\n    </visual>\n')


def collision(geometry, xyz="0 0 0"):
    return (f'    <collision>\n      <origin xyz="{xyz}" rpy="0 0 0"/>\n'
            f'      <geometry>{geometry}</geometry>\n    </collision>\n')


def joint(name, parent, child, xyz, axis, limits):
    lo, hi = limits
    return (f'  <joint name="{name}" type="revolute">\n'
            f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
            f'    <origin xyz="{xyz}" rpy="0 0 0"/>\n    <axis xyz="{axis}"/>\n'
            f'    <limit lower="{num(lo)}" upper="{num(hi)}" effort="{num(EFFORT)}" velocity="{num(VELOCITY)}"/>\n'
            f'  </joint>\n')


def box(size):
    return f'<box size="{" ".join(num(s) for s in size)}"/>'


def main():
    out = ['<?xml version="1.0"?>\n',
           '<!-- Generated by generate_urdf.py from Unitree\'s published A1 figures (see README.md); '
           'edit the script, not this file. -->\n',
           '<robot name="a1">\n',
           '  <material name="body"><color rgba="0.16 0.17 0.19 1"/></material>\n',
           '  <material name="grey"><color rgba="0.35 0.36 0.38 1"/></material>\n',
           '  <material name="silver"><color rgba="0.70 0.72 0.75 1"/></material>\n',
           '  <material name="dark"><color rgba="0.08 0.08 0.09 1"/></material>\n',
           '  <material name="accent"><color rgba="0.93 0.45 0.10 1"/></material>\n']
    sx, sy, sz = TRUNK_BOX
    out.append('  <link name="trunk">\n')
    out.append(inertial(TRUNK))
    out.append(visual(box(TRUNK_BOX), material="body"))
    # A thin plate 5 mm proud of the front face makes the heading readable in videos.
    out.append(visual('<box size="0.01 0.12 0.06"/>', xyz=f"{num(sx / 2 + 0.005)} 0 0", material="accent"))
    out.append(collision(box(TRUNK_BOX)))
    out.append('  </link>\n')

    calf_with_foot = merged(CALF, FOOT)
    total, per_leg = TRUNK["mass"], 0.0
    for leg, fx, side in LEGS:
        hip, thigh, calf = mirrored(HIP, fx, side), mirrored(THIGH, 1, side), mirrored(calf_with_foot, 1, side)
        per_leg = hip["mass"] + thigh["mass"] + calf["mass"]
        total += per_leg
        out.append(f'  <link name="{leg}_hip">\n')
        out.append(inertial(hip))
        out.append(visual(f'<cylinder radius="{num(HIP_DRUM[0])}" length="{num(HIP_DRUM[1])}"/>',
                          rpy="0 1.5708 0", material="grey"))
        out.append('  </link>\n')
        out.append(f'  <link name="{leg}_thigh">\n')
        out.append(inertial(thigh))
        out.append(visual(f'<cylinder radius="{num(THIGH_MOTOR[0])}" length="{num(THIGH_MOTOR[1])}"/>',
                          rpy="1.5708 0 0", material="grey"))
        thigh_box = box((THIGH_SECTION[0], THIGH_SECTION[1], THIGH_LENGTH - 2 * SEGMENT_GAP))
        out.append(visual(thigh_box, xyz=f"0 0 {num(-THIGH_LENGTH / 2)}", material="silver"))
        out.append(collision(thigh_box, xyz=f"0 0 {num(-THIGH_LENGTH / 2)}"))
        out.append('  </link>\n')
        out.append(f'  <link name="{leg}_calf">\n')
        out.append(inertial(calf))
        calf_box = box((CALF_SECTION[0], CALF_SECTION[1], CALF_LENGTH - 2 * SEGMENT_GAP))
        out.append(visual(calf_box, xyz=f"0 0 {num(-CALF_LENGTH / 2)}", material="dark"))
        out.append(collision(calf_box, xyz=f"0 0 {num(-CALF_LENGTH / 2)}"))
        out.append('  </link>\n')
        out.append(f'  <link name="{leg}_foot">\n')
        out.append(visual(f'<sphere radius="{num(FOOT_RADIUS)}"/>', material="dark"))
        out.append(collision(f'<sphere radius="{num(FOOT_RADIUS)}"/>'))
        out.append('  </link>\n')

        out.append(joint(f"{leg}_hip_joint", "trunk", f"{leg}_hip",
                         f"{num(fx * HIP_X)} {num(side * HIP_Y)} 0", "1 0 0", HIP_LIMITS))
        out.append(joint(f"{leg}_thigh_joint", f"{leg}_hip", f"{leg}_thigh",
                         f"0 {num(side * THIGH_Y)} 0", "0 1 0", THIGH_LIMITS))
        out.append(joint(f"{leg}_calf_joint", f"{leg}_thigh", f"{leg}_calf",
                         f"0 0 {num(-THIGH_LENGTH)}", "0 1 0", CALF_LIMITS))
        out.append(f'  <joint name="{leg}_foot_fixed" type="fixed">\n'
                   f'    <parent link="{leg}_calf"/>\n    <child link="{leg}_foot"/>\n'
                   f'    <origin xyz="0 0 {num(-CALF_LENGTH)}" rpy="0 0 0"/>\n  </joint>\n')
    out.append('</robot>\n')
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "a1.urdf")
    with open(path, "w") as f:
        f.write("".join(out))
    c = calf_with_foot
    print(f"wrote {path}")
    print(f"total mass {total:.4f} kg (trunk {num(TRUNK['mass'])} + 4 legs x {rounded(per_leg):g})")
    share = max(product_share(b) for b in (TRUNK, HIP, THIGH, c))
    print(f"products of inertia dropped: at most {100 * share:.1f} % of a link's largest moment")
    print(f"calf with foot: mass {num(c['mass'])} kg, CoM {tuple(num(v) for v in c['com'])}")
    for knee in (CALF_LIMITS[1], -1.8, -2.2, CALF_LIMITS[0]):
        print(f"thigh-calf box gap at knee {knee:+.3f} rad: {knee_clearance(knee) * 1000:+.1f} mm")


if __name__ == "__main__":
    main()
