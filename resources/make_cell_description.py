#!/usr/bin/env python3
"""Writes the cell's URDF files (UR5 and UR5e) and the simple meshes they reference.

The robot's joint origins come straight from the standard DH parameters of the design notes:
the origin of joint i+1 in link i is Tz(d_i) Tx(a_i) Rx(alpha_i), i.e. xyz="a_i 0 d_i"
rpy="alpha_i 0 0", and every arm joint turns about its z axis. busboy reads the parameters back
from these origins, so the URDF and the kinematics cannot drift apart.

Run from this folder: python3 make_cell_description.py. The outputs are committed; the build
does not run this script.
"""
import math
import os

PI = math.pi
# base_y: where the base stands. Top-down, the wrist cannot come within d4 of the base axis, so
# the base must stand more than d4 from the table's near edge (y = -0.305): 0.115 m for the UR5
# (d4 0.109), 0.135 m for the UR5e (d4 0.133); from there every point of the table is reachable.
ARMS = {
    "ur5": dict(d=[0.089159, 0, 0, 0.10915, 0.09465, 0.0823], a=[0, -0.42500, -0.39225, 0, 0, 0],
                base_y=-0.42),
    "ur5e": dict(d=[0.1625, 0, 0, 0.1333, 0.0997, 0.0996], a=[0, -0.425, -0.3922, 0, 0, 0],
                 base_y=-0.44),
}
ALPHA = [PI / 2, 0, 0, PI / 2, -PI / 2, 0]
JOINTS = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
          "wrist_2_joint", "wrist_3_joint"]
LINKS = ["base_link", "shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link",
         "wrist_2_link", "wrist_3_link"]
TCP_OFFSET = 0.16
BIN = dict(x=0.60, y=-0.20, size=0.30, rim=0.15)
TABLE = (0.78, 0.61)
CAMERA_HEIGHT = 0.83


# --- meshes -------------------------------------------------------------------------------

def cylinder(p0, p1, radius, segments=24):
    """Triangles of a closed cylinder between points p0 and p1."""
    axis = [p1[i] - p0[i] for i in range(3)]
    length = math.sqrt(sum(c * c for c in axis))
    w = [c / length for c in axis]
    helper = [1, 0, 0] if abs(w[0]) < 0.9 else [0, 1, 0]
    u = cross(w, helper)
    n = math.sqrt(sum(c * c for c in u))
    u = [c / n for c in u]
    v = cross(w, u)
    verts, faces = [], []
    for end in (p0, p1):
        for k in range(segments):
            t = 2 * PI * k / segments
            verts.append([end[i] + radius * (math.cos(t) * u[i] + math.sin(t) * v[i]) for i in range(3)])
    verts.append(list(p0))
    verts.append(list(p1))
    c0, c1 = 2 * segments, 2 * segments + 1
    for k in range(segments):
        a, b = k, (k + 1) % segments
        faces += [(a, b, segments + b), (a, segments + b, segments + a)]
        faces += [(c0, b, a), (c1, segments + a, segments + b)]
    return verts, faces


def box(centre, size):
    hx, hy, hz = (s / 2 for s in size)
    cx, cy, cz = centre
    verts = [[cx + sx * hx, cy + sy * hy, cz + sz * hz]
             for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    faces = []
    for a, b, c, d in quads:
        faces += [(a, b, c), (a, c, d)]
    return verts, faces


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def merge(*parts):
    verts, faces = [], []
    for pv, pf in parts:
        base = len(verts)
        verts += pv
        faces += [tuple(base + i for i in f) for f in pf]
    return verts, faces


def write_obj(path, mesh, comment):
    verts, faces = mesh
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as out:
        out.write(f"# {comment}\n# written by resources/make_cell_description.py\n")
        for v in verts:
            out.write("v %.6f %.6f %.6f\n" % tuple(v))
        for f in faces:
            out.write("f %d %d %d\n" % tuple(i + 1 for i in f))


def arm_meshes(name, d, a):
    """One mesh per link, in that link's frame (the frame joint i turns)."""
    r = 0.06 if name == "ur5" else 0.065
    # Coaxial housings of neighbouring links differ in radius, so their surfaces never coincide.
    meshes = {
        "base_link": merge(cylinder((0, 0, 0), (0, 0, 0.02), 0.09), cylinder((0, 0, 0.02), (0, 0, 0.08), 0.075)),
        # Link i spans to the next joint's origin, Tz(d_i) Tx(a_i) Rx(alpha_i).
        "shoulder_link": merge(cylinder((0, 0, 0.06), (0, 0, d[0] + r), r), cylinder((0, 0, d[0]), (0, -0.06, d[0]), r * 0.97)),
        "upper_arm_link": merge(cylinder((0, 0, 0.136), (a[1], 0, 0.136), 0.052), cylinder((0, 0, 0.065), (0, 0, 0.2), r * 1.04),
                                cylinder((a[1], 0, 0.07), (a[1], 0, 0.2), r)),
        "forearm_link": merge(cylinder((0, 0, 0.016), (a[2], 0, 0.016), 0.038), cylinder((0, 0, -0.03), (0, 0, 0.07), r * 0.92),
                              cylinder((a[2], 0, -0.03), (a[2], 0, 0.06), 0.046)),
        "wrist_1_link": merge(cylinder((0, 0, -0.03), (0, 0, d[3] - 0.045), 0.042), cylinder((0, 0, d[3] - 0.045), (0, 0, d[3] + 0.045), 0.045)),
        "wrist_2_link": merge(cylinder((0, 0, -0.04), (0, 0, d[4] - 0.045), 0.041), cylinder((0, 0, d[4] - 0.045), (0, 0, d[4] + 0.03), 0.0445)),
        "wrist_3_link": cylinder((0, 0, d[5] - 0.035), (0, 0, d[5]), 0.040),
    }
    for link, mesh in meshes.items():
        write_obj(f"meshes/{name}/{link}.obj", mesh, f"{name} {link}, metres, link frame")


def cell_meshes():
    tx, ty = TABLE
    write_obj("meshes/cell/table.obj", merge(box((0, 0, -0.02), (tx, ty, 0.04)),
              *[box((sx * (tx / 2 - 0.03), sy * (ty / 2 - 0.03), -0.40), (0.04, 0.04, 0.72))
                for sx in (-1, 1) for sy in (-1, 1)]), "table top at z = 0 with legs")
    s, rim, wall = BIN["size"], BIN["rim"], 0.005
    write_obj("meshes/cell/bin.obj", merge(box((0, 0, wall / 2), (s, s, wall)),
              box((s / 2 - wall / 2, 0, rim / 2), (wall, s, rim)), box((-s / 2 + wall / 2, 0, rim / 2), (wall, s, rim)),
              box((0, s / 2 - wall / 2, rim / 2), (s, wall, rim)), box((0, -s / 2 + wall / 2, rim / 2), (s, wall, rim))),
              "open bin, rim at z = 0.15")
    write_obj("meshes/cell/floor.obj", box((0, 0, -0.765), (4.0, 4.0, 0.01)), "floor under the table")
    write_obj("meshes/cell/d455.obj", box((0, 0, 0), (0.124, 0.029, 0.026)), "RealSense D455 body")
    write_obj("meshes/robotiq_2f85/base.obj", cylinder((0, 0, 0), (0, 0, 0.11), 0.04), "2F-85 body along flange z")
    write_obj("meshes/robotiq_2f85/finger.obj", box((0, 0, 0.135), (0.01, 0.02, 0.05)), "2F-85 finger pad")


# --- tableware -------------------------------------------------------------------------

def arch(x, half_length=0.085, rise=0.012):
    """Height of a utensil's underside: it lies on its ends and arches to its highest point in the middle."""
    return rise * (1 - (x / half_length) ** 2)


def flat(x):
    """A utensil that lies flat: its underside on the table all along (3 mm high)."""
    return 0.0


def neck_rise(x, half_length=0.085, neck=0.035, rise=0.012):
    """A utensil whose handle lies on the table and rises at the neck, its head resting on its tip."""
    if x <= neck:
        t = (x + half_length) / (neck + half_length)
        return rise * t ** 3
    return rise * (half_length - x) / (half_length - neck)


# The underside profiles of real cutlery (highest point 0.015, 0.003 and about 0.015 at the neck).
PROFILES = {"": arch, "_flat": flat, "_neck": neck_rise}
profile = arch


def extrude(polygon, thickness=0.003):
    """A convex outline [(x, y), ...] (counter-clockwise) as a slab following the current profile."""
    n = len(polygon)
    verts = [[x, y, profile(x)] for x, y in polygon] + [[x, y, profile(x) + thickness] for x, y in polygon]
    faces = [(0, k + 1, k) for k in range(1, n - 1)] + [(n, n + k, n + k + 1) for k in range(1, n - 1)]
    for k in range(n):
        k2 = (k + 1) % n
        faces += [(k, k2, n + k2), (k, n + k2, n + k)]
    return verts, faces


def strip(x0, x1, w0, w1, pieces=6, y=0.0):
    parts = []
    for i in range(pieces):
        a = x0 + (x1 - x0) * i / pieces
        b = x0 + (x1 - x0) * (i + 1) / pieces
        wa = w0 + (w1 - w0) * i / pieces
        wb = w0 + (w1 - w0) * (i + 1) / pieces
        parts.append(extrude([(a, y - wa / 2), (b, y - wb / 2), (b, y + wb / 2), (a, y + wa / 2)]))
    return parts


def tableware_meshes():
    # Cups and bowls are made by the twin from the cell's tableware catalogue (twin/dish_mesh.cpp).
    # Each utensil in three underside profiles: fork.obj arches to 0.015 at its middle, fork_flat.obj
    # lies flat (0.003 high), fork_neck.obj rises at the neck; the twin stretches them along x to
    # lengths of 0.15 to 0.21 m.
    global profile
    for suffix, shape in PROFILES.items():
        profile = shape
        fork = strip(-0.085, 0.01, 0.010, 0.012, 8) + strip(0.01, 0.03, 0.012, 0.018, 2) + strip(0.03, 0.045, 0.018, 0.018, 1)
        for y in (-0.00675, -0.00225, 0.00225, 0.00675):
            fork += strip(0.045, 0.085, 0.003, 0.0025, 3, y)
        write_obj(f"meshes/tableware/fork{suffix}.obj", merge(*fork), f"fork along x, 0.17 x 0.018, profile {shape.__name__}")
        bowl = [(0.06 + 0.025 * math.cos(2 * PI * k / 20), 0.009 * math.sin(2 * PI * k / 20)) for k in range(20)]
        spoon = strip(-0.085, 0.02, 0.009, 0.010, 8) + strip(0.02, 0.035, 0.010, 0.014, 2) + [extrude(bowl)]
        write_obj(f"meshes/tableware/spoon{suffix}.obj", merge(*spoon), f"spoon along x, 0.17 x 0.018, profile {shape.__name__}")
    profile = arch


# --- URDF ---------------------------------------------------------------------------------

def fmt(x):
    # Shortest text that reads back as the same double, so pi/2 stays pi/2 to the last bit.
    return repr(float(x)).removesuffix(".0") if abs(x) > 1e-12 else "0"


def link(name, mesh=None, colour=None):
    if not mesh:
        return f'  <link name="{name}"/>\n'
    material = f'<material name="{colour[0]}"><color rgba="{colour[1]}"/></material>' if colour else ""
    return (f'  <link name="{name}">\n    <visual><geometry><mesh filename="{mesh}"/></geometry>'
            f'{material}</visual>\n  </link>\n')


def joint(name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None, limit=None):
    text = f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/><child link="{child}"/>\n'
    text += f'    <origin xyz="{" ".join(fmt(v) for v in xyz)}" rpy="{" ".join(fmt(v) for v in rpy)}"/>\n'
    if axis:
        text += f'    <axis xyz="{" ".join(fmt(v) for v in axis)}"/>\n'
    if limit:
        text += '    <limit lower="%s" upper="%s" velocity="%s" effort="%s"/>\n' % tuple(fmt(v) for v in limit)
    return text + "  </joint>\n"


def write_urdf(name, d, a, base_y):
    grey = ("ur_grey", "0.75 0.77 0.80 1")
    blue = ("ur_blue", "0.30 0.52 0.78 1")
    black = ("robotiq_black", "0.12 0.12 0.12 1")
    out = [f'<?xml version="1.0"?>\n<!-- The busboy cell with a {name.upper()}: written by '
           'resources/make_cell_description.py. Table frame at the centre of the table top, z up. -->\n'
           f'<robot name="busboy_cell_{name}">\n']
    out.append(link("table", "package://busboy/meshes/cell/table.obj", ("table_white", "0.96 0.96 0.96 1")))
    out.append(link("floor", "package://busboy/meshes/cell/floor.obj", ("floor_grey", "0.55 0.55 0.52 1")))
    out.append(joint("table_to_floor", "fixed", "table", "floor"))
    out.append(link("bin", "package://busboy/meshes/cell/bin.obj", ("bin_grey", "0.35 0.35 0.38 1")))
    out.append(joint("table_to_bin", "fixed", "table", "bin", (BIN["x"], BIN["y"], 0)))
    out.append(link("camera_link", "package://busboy/meshes/cell/d455.obj", ("camera_grey", "0.2 0.2 0.22 1")))
    # Optical frame convention: z along the view (down), x to the right of the image.
    out.append(joint("table_to_camera", "fixed", "table", "camera_link", (0, 0, CAMERA_HEIGHT), (PI, 0, 0)))
    colours = [grey, blue, grey, grey, blue, grey, grey]
    for i, lk in enumerate(LINKS):
        out.append(link(lk, f"package://busboy/meshes/{name}/{lk}.obj", colours[i]))
    out.append(joint("table_to_base", "fixed", "table", "base_link", (0.0, base_y, 0.0)))
    for i, jn in enumerate(JOINTS):
        prev = i - 1
        xyz = (a[prev], 0, d[prev]) if i > 0 else (0, 0, 0)
        rpy = (ALPHA[prev], 0, 0) if i > 0 else (0, 0, 0)
        out.append(joint(jn, "revolute", LINKS[i], LINKS[i + 1], xyz, rpy, (0, 0, 1),
                         (-2 * PI, 2 * PI, PI, 150 if i < 3 else 28)))
    out.append(link("flange"))
    out.append(joint("wrist_3_to_flange", "fixed", "wrist_3_link", "flange", (a[5], 0, d[5]), (ALPHA[5], 0, 0)))
    out.append(link("gripper_base", "package://busboy/meshes/robotiq_2f85/base.obj", black))
    out.append(joint("flange_to_gripper", "fixed", "flange", "gripper_base"))
    for side, sign in (("left", 1), ("right", -1)):
        out.append(link(f"{side}_finger", "package://busboy/meshes/robotiq_2f85/finger.obj", black))
        # Each finger moves half the stroke along the closing direction (tool x).
        out.append(joint(f"{side}_finger_joint", "prismatic", "gripper_base", f"{side}_finger",
                         axis=(sign, 0, 0), limit=(0, 0.0425, 0.075, 235)))
    out.append(link("tcp"))
    out.append(joint("flange_to_tcp", "fixed", "flange", "tcp", (0, 0, TCP_OFFSET)))
    out.append("</robot>\n")
    with open(f"urdf/{name}_cell.urdf", "w") as f:
        f.write("".join(out))


if __name__ == "__main__":
    os.chdir(os.path.dirname(os.path.abspath(__file__)))
    cell_meshes()
    tableware_meshes()
    for arm, p in ARMS.items():
        arm_meshes(arm, p["d"], p["a"])
        write_urdf(arm, p["d"], p["a"], p["base_y"])
