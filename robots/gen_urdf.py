#!/usr/bin/env python3
"""Writes the URDF of each built-in robot model from its model.toml (the one place the seed
robots' numbers live): `python3 robots/gen_urdf.py` regenerates robots/<kind>/<kind>.urdf for
wiring7, jetcobot, ur5 and jackal (and the wiring robot's meshes in robots/wiring7/meshes/);
`--check` only tells whether they are current (the test suite runs it).

Arms: the D-H chain becomes a chain of revolute joints about their local z axes.
  * Standard D-H (wiring7, ur5): frame_i = frame_{i-1} Rz(theta_i + off_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
    URDF joint i sits at D-H frame i-1 (its origin carries Rz(off_i)); the fixed part
    Tz(d_i) Tx(a_i) Rx(alpha_i) goes into the origin of joint i+1 (or of the flange joint).
  * Modified D-H (jetcobot): frame_i = frame_{i-1} Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i + off_i) Tz(d_i);
    Tz commutes with Rz, so joint i's origin is Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i) Rz(off_i).
  The rail of wiring7 is a prismatic joint along the world y axis (see kinematics::chain).
  The last link frame `flange` is the last D-H frame; `tool0` is an alias of it.
Collision geometry is simplified where collisions are unlikely: a cylinder along each link
segment, boxes for the rail, the carriage and the bases, a box for the JetCobot's gripper. As
seed 000 asks, the wiring robot's last three links and its gripper are detailed meshes instead:
each mesh (`meshes/wiring7/*.stl`, ASCII STL written here too) is one convex part, the way a
convex decomposition (V-HACD) splits a CAD body, so a link is the union of its parts: joint
housings, motor bodies, the tool flange, the gripper's palm and its two tapered fingers. The
gripper points out along the last joint axis (the flange's -y, see kinematics::ik::wiring7).
The jackal: a base box and four wheel cylinders.
Every collision element has a visual twin (same origin and geometry, a colour per link).
"""
import json
import tomllib
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def rx(t):
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def rz(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def rpy(r):
    """URDF rpy of a rotation matrix: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    pitch = math.atan2(-r[2][0], math.hypot(r[0][0], r[1][0]))
    if abs(math.cos(pitch)) < 1e-12:
        # Gimbal lock: only roll -+ yaw is defined; take yaw = 0.
        sign = 1.0 if pitch > 0 else -1.0
        roll, yaw = math.atan2(sign * r[0][1], r[1][1]), 0.0
    else:
        roll = math.atan2(r[2][1], r[2][2])
        yaw = math.atan2(r[1][0], r[0][0])
    return roll, pitch, yaw


def fmt(v):
    return " ".join(f"{x:.17g}" if abs(x) > 1e-15 else "0" for x in v)


def cylinder_between(v, radius, start=None):
    """A collision cylinder from the link origin (or from point `start`) to point v (link
    frame)."""
    if start is not None:
        v0 = start
        v = [v[i] - v0[i] for i in range(3)]
    else:
        v0 = [0.0, 0.0, 0.0]
    length = math.sqrt(sum(x * x for x in v))
    if length < 1e-9:
        return None
    z = [x / length for x in v]
    # Rotation taking +z to z: about axis (0,0,1) x z.
    ax = [-z[1], z[0], 0.0]
    s = math.hypot(ax[0], ax[1])
    c = z[2]
    if s < 1e-12:
        r = [[1, 0, 0], [0, 1, 0], [0, 0, 1]] if c > 0 else rx(math.pi)
    else:
        k = [ax[0] / s, ax[1] / s, 0.0]
        ang = math.atan2(s, c)
        cc, ss, vv = math.cos(ang), math.sin(ang), 1 - math.cos(ang)
        r = [
            [cc + k[0] * k[0] * vv, k[0] * k[1] * vv, k[1] * ss],
            [k[0] * k[1] * vv, cc + k[1] * k[1] * vv, -k[0] * ss],
            [-k[1] * ss, k[0] * ss, cc],
        ]
    mid = [v0[i] + v[i] / 2 for i in range(3)]
    return (
        f'    <collision><origin xyz="{fmt(mid)}" rpy="{fmt(rpy(r))}"/>'
        f'<geometry><cylinder radius="{radius}" length="{length:.17g}"/></geometry></collision>'
    )


# ---- convex mesh parts (ASCII STL) ----

def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def prism(radius, a0, a1, axis, centre, sides=16):
    """An n-gon prism (a faceted cylinder) along `axis` ("x", "y" or "z") from a0 to a1,
    its axis through `centre` (the other two coordinates). Returns (vertices, faces)."""
    idx = {"x": 0, "y": 1, "z": 2}[axis]
    u, v = [i for i in range(3) if i != idx]
    ring = []
    for k in range(sides):
        t = 2 * math.pi * (k + 0.5) / sides
        ring.append((radius * math.cos(t), radius * math.sin(t)))
    verts = []
    for a in (a0, a1):
        for (cu, cv) in ring:
            p = [0.0, 0.0, 0.0]
            p[idx] = a
            p[u] = centre[u] + cu
            p[v] = centre[v] + cv
            verts.append(p)
    faces = []
    for k in range(sides):
        n = (k + 1) % sides
        faces.append([k, n, sides + n, sides + k])
    faces.append(list(range(sides - 1, -1, -1)))
    faces.append(list(range(sides, 2 * sides)))
    return verts, faces


def hexahedron(lo, hi, taper=None):
    """A box from corner lo to corner hi; with taper = (axis, scale_u, scale_v) the face at
    hi[axis] is scaled about its centre (a frustum: a tapered finger)."""
    verts = []
    for z in (lo[2], hi[2]):
        for y in (lo[1], hi[1]):
            for x in (lo[0], hi[0]):
                verts.append([x, y, z])
    # (lo and hi may be swapped on an axis: the tapered face is the one at hi.)
    if taper:
        axis, su, sv = taper
        idx = {"x": 0, "y": 1, "z": 2}[axis]
        u, v = [i for i in range(3) if i != idx]
        cu, cv = (lo[u] + hi[u]) / 2, (lo[v] + hi[v]) / 2
        for p in verts:
            if p[idx] == hi[idx]:
                p[u] = cu + (p[u] - cu) * su
                p[v] = cv + (p[v] - cv) * sv
    # vertex index = x + 2y + 4z (bits)
    faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    return verts, faces


def stl(name, part):
    verts, faces = part
    centroid = [sum(p[i] for p in verts) / len(verts) for i in range(3)]
    out = [f"solid {name}"]
    for f in faces:
        for k in range(1, len(f) - 1):
            tri = [verts[f[0]], verts[f[k]], verts[f[k + 1]]]
            n = cross(sub(tri[1], tri[0]), sub(tri[2], tri[0]))
            mid = [sum(p[i] for p in tri) / 3 for i in range(3)]
            if sum(n[i] * (mid[i] - centroid[i]) for i in range(3)) < 0:
                tri = [tri[0], tri[2], tri[1]]
                n = [-x for x in n]
            ln = math.sqrt(sum(x * x for x in n)) or 1.0
            out.append("  facet normal " + " ".join(f"{x / ln:.9g}" for x in n))
            out.append("    outer loop")
            for p in tri:
                out.append("      vertex " + " ".join(f"{x:.9g}" for x in p))
            out.append("    endloop")
            out.append("  endfacet")
    out.append(f"endsolid {name}")
    return "\n".join(out) + "\n"


def wiring7_meshes(desc):
    """The detailed parts of the wiring robot (link frames as in the URDF: link4 and link6
    run along their z axes; joint 5's axis is link4's y; link6 leaves link5 along -y)."""
    stroke = desc["gripper"]["stroke_mm"] / 1000
    gap = stroke / 2
    return {
        "link4": {
            "link4_body": prism(0.045, 0.0, 0.11, "z", [0, 0, 0]),
            "link4_housing": prism(0.038, -0.05, 0.05, "y", [0, 0, 0.15]),
        },
        "link5": {
            "link5_housing": prism(0.042, -0.05, 0.045, "y", [0, 0, 0], sides=12),
            "link5_motor": hexahedron([-0.03, 0.045, -0.03], [0.03, 0.075, 0.03]),
        },
        "link6": {
            "link6_body": prism(0.04, 0.05, 0.088, "z", [0, 0, 0]),
            "link6_flange": prism(0.05, 0.088, 0.1, "z", [0, 0, 0], sides=24),
        },
        "flange": {
            "gripper_palm": hexahedron([-0.035, -0.032, -0.025], [0.035, 0.0, 0.025]),
            "gripper_finger_left": hexahedron(
                [gap, -0.032, -0.01], [gap + 0.012, -0.07, 0.01], ("y", 0.5, 0.7)
            ),
            "gripper_finger_right": hexahedron(
                [-gap - 0.012, -0.032, -0.01], [-gap, -0.07, 0.01], ("y", 0.5, 0.7)
            ),
        },
    }


def mesh_collisions(parts):
    return [
        f'    <collision name="{name}"><origin xyz="0 0 0" rpy="0 0 0"/>'
        f'<geometry><mesh filename="package://wiring7/meshes/{name}.stl"/></geometry></collision>'
        for name in parts
    ]


MESH_DIR = "wiring7"


def limits(j):
    scale = math.pi / 180 if j["unit"] == "deg" else 1.0
    return (
        f'<limit lower="{j["lower"] * scale:.17g}" upper="{j["upper"] * scale:.17g}" '
        f'velocity="{j["max_velocity"] * scale:.17g}" effort="100"/>'
    )


def arm(desc, radius, base_box, gripper_box, meshes=None, column_on_base=False):
    """With `column_on_base` the first link's column (a standard chain's link 1 runs up from
    the base frame) starts so that its rounded end (the planner makes cylinders capsules)
    sits at mid-height of the base box instead of reaching below the base into the table."""
    meshes = meshes or {}
    dh = desc["dh"]
    rows = dh["rows"]
    deg = math.pi / 180
    joints = {j["name"]: j for j in desc["joints"]}
    out = [f'<robot name="{desc["kind"]}">', f"  <!-- generated by robots/gen_urdf.py from robots/{desc['kind']}/model.toml: {desc['source']} -->"]
    links = []
    parent = "world"
    out.append('  <link name="world"/>')
    if "rail" in desc:
        rail = joints[desc["rail"]["joint"]]
        out.append('  <link name="rail_base">')
        out.append(
            '    <collision><origin xyz="0 2.2 -0.05" rpy="0 0 0"/>'
            '<geometry><box size="0.3 4.8 0.1"/></geometry></collision>'
        )
        out.append("  </link>")
        out.append(
            '  <joint name="rail_mount" type="fixed"><parent link="world"/><child link="rail_base"/>'
            '<origin xyz="0 0 0" rpy="0 0 0"/></joint>'
        )
        ax = desc["rail"]["axis"]
        out.append('  <link name="carriage">')
        out.append(
            '    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/>'
            f'<geometry><box size="{fmt(base_box)}"/></geometry></collision>'
        )
        out.append("  </link>")
        out.append(
            f'  <joint name="{rail["name"]}" type="prismatic"><parent link="rail_base"/><child link="carriage"/>'
            f'<origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="{fmt(ax)}"/>{limits(rail)}</joint>'
        )
        parent = "carriage"
    else:
        out.append('  <link name="base_link">')
        out.append(
            f'    <collision><origin xyz="0 0 {base_box[2] / 2}" rpy="0 0 0"/>'
            f'<geometry><box size="{fmt(base_box)}"/></geometry></collision>'
        )
        out.append("  </link>")
        out.append(
            '  <joint name="base_mount" type="fixed"><parent link="world"/><child link="base_link"/>'
            '<origin xyz="0 0 0" rpy="0 0 0"/></joint>'
        )
        parent = "base_link"
    n = len(rows)
    pending = ([0.0, 0.0, 0.0], [[1, 0, 0], [0, 1, 0], [0, 0, 1]])  # fixed part before the next joint
    for i, row in enumerate(rows):
        alpha, a, d, off = row["alpha_deg"] * deg, row["a_mm"] / 1000, row["d_mm"] / 1000, row["offset_deg"] * deg
        name = row["joint"]
        link = f"link{i + 1}"
        if dh["convention"] == "standard":
            xyz, rot = pending
            rot = matmul(rot, rz(off))
            nxt = ([a, 0.0, d], rx(alpha))  # Tz(d) Tx(a) Rx(alpha), in the rotated frame
        else:
            xyz = [a, -math.sin(alpha) * d, math.cos(alpha) * d]
            rot = matmul(rx(alpha), rz(off))
            nxt = None
        out.append(
            f'  <joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{link}"/>'
            f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy(rot))}"/><axis xyz="0 0 1"/>{limits(joints[name])}</joint>'
        )
        # Collision: from this joint to the next one.
        if dh["convention"] == "standard":
            seg = nxt[0]
            pending = nxt
        else:
            if i + 1 < n:
                r2 = rows[i + 1]
                al2, a2, d2 = r2["alpha_deg"] * deg, r2["a_mm"] / 1000, r2["d_mm"] / 1000
                seg = [a2, -math.sin(al2) * d2, math.cos(al2) * d2]
            else:
                seg = [0.0, 0.0, 0.0]
        out.append(f'  <link name="{link}">')
        if link in meshes:
            out.extend(mesh_collisions(meshes[link]))
        else:
            lift = base_box[2] / 2 + radius
            start = [0.0, 0.0, lift] if (column_on_base and i == 0 and seg[2] > lift) else None
            cyl = cylinder_between(seg, radius, start)
            if cyl:
                out.append(cyl)
        out.append("  </link>")
        parent = link
    # The flange: the last D-H frame.
    if dh["convention"] == "standard":
        xyz, rot = pending
    else:
        xyz, rot = [0.0, 0.0, 0.0], [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    out.append('  <link name="flange">')
    if "flange" in meshes:
        out.extend(mesh_collisions(meshes["flange"]))
    elif gripper_box:
        out.append(
            f'    <collision><origin xyz="0 0 {gripper_box[2] / 2}" rpy="0 0 0"/>'
            f'<geometry><box size="{fmt(gripper_box)}"/></geometry></collision>'
        )
    out.append("  </link>")
    out.append(
        f'  <joint name="flange_mount" type="fixed"><parent link="{parent}"/><child link="flange"/>'
        f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy(rot))}"/></joint>'
    )
    out.append('  <link name="tool0"/>')
    out.append(
        '  <joint name="tool0_mount" type="fixed"><parent link="flange"/><child link="tool0"/>'
        '<origin xyz="0 0 0" rpy="0 0 0"/></joint>'
    )
    out.append("</robot>")
    return "\n".join(out) + "\n"


def jackal(desc):
    b = desc["mobile_base"]
    size = [b["length_mm"] / 1000, b["width_mm"] / 1000, b["height_mm"] / 1000]
    r = b["wheel_radius_m"]
    out = [f'<robot name="jackal">', f"  <!-- generated by robots/gen_urdf.py from robots/jackal/model.toml: {desc['source']} -->"]
    out.append('  <link name="base_link">')
    out.append(
        f'    <collision><origin xyz="0 0 {size[2] / 2 + 0.02:.6g}" rpy="0 0 0"/>'
        f'<geometry><box size="{fmt(size)}"/></geometry></collision>'
    )
    out.append("  </link>")
    half_track = b["track_m"] / 2
    wheelbase = 0.262
    pos = {
        "front_left_wheel": [wheelbase / 2, half_track, r],
        "rear_left_wheel": [-wheelbase / 2, half_track, r],
        "front_right_wheel": [wheelbase / 2, -half_track, r],
        "rear_right_wheel": [-wheelbase / 2, -half_track, r],
    }
    for j in desc["joints"]:
        link = j["name"] + "_link"
        out.append(f'  <link name="{link}">')
        out.append(
            f'    <collision><origin xyz="0 0 0" rpy="{math.pi / 2:.17g} 0 0"/>'
            f'<geometry><cylinder radius="{r}" length="0.04"/></geometry></collision>'
        )
        out.append("  </link>")
        out.append(
            f'  <joint name="{j["name"]}" type="continuous"><parent link="base_link"/><child link="{link}"/>'
            f'<origin xyz="{fmt(pos[j["name"]])}" rpy="0 0 0"/><axis xyz="0 1 0"/>'
            f'<limit velocity="{j["max_velocity"]}" effort="100"/></joint>'
        )
    out.append("</robot>")
    return "\n".join(out) + "\n"


# Colours of the visual elements, by link (the first matching prefix).
COLOURS = [
    ("rail_base", "0.3 0.32 0.35 1"),
    ("carriage", "0.25 0.27 0.3 1"),
    ("base_link", "0.25 0.27 0.3 1"),
    ("flange", "0.2 0.2 0.22 1"),
    ("link", None),  # the arm's colour
    ("", "0.1 0.1 0.1 1"),  # wheels
]
ARM_COLOURS = {
    "wiring7": "0.95 0.55 0.15 1",
    "jetcobot": "0.9 0.9 0.92 1",
    "ur5": "0.62 0.72 0.82 1",
    "jackal": "0.95 0.8 0.1 1",
}


def with_visuals(kind, text):
    """Every collision element gets a visual twin with the same origin and geometry, coloured
    by link, so that viewers (RViz, Foxglove, the web page) draw the bodies the planner checks."""
    out, link = [], ""
    for line in text.splitlines():
        out.append(line)
        stripped = line.strip()
        if stripped.startswith("<link name="):
            link = stripped.split('"')[1]
        if stripped.startswith("<collision"):
            colour = next(c for prefix, c in COLOURS if link.startswith(prefix))
            if colour is None or (kind == "jackal" and link == "base_link"):
                colour = ARM_COLOURS[kind]
            material = f'<material name="{kind}_{link}"><color rgba="{colour}"/></material>'
            out.append(
                line.replace("<collision", "<visual", 1).replace("</collision>", material + "</visual>")
            )
    return "\n".join(out) + "\n"


def description(kind):
    """robots/<kind>/model.toml in the layout the generators read: the joints as a list in the
    file's order, each with its name."""
    with open(os.path.join(HERE, kind, "model.toml"), "rb") as f:
        m = tomllib.load(f)
    desc = {k: v for k, v in m.items() if k != "joints"}
    desc["kind"] = kind
    desc["joints"] = [dict(name=name, **j) for name, j in m["joints"].items()]
    return desc


def main():
    check = "--check" in sys.argv[1:]
    stale = []
    for kind, make in [
        ("wiring7", lambda d: arm(d, 0.045, [0.3, 0.3, 0.1], None, wiring7_meshes(d))),
        ("jetcobot", lambda d: arm(d, 0.025, [0.1, 0.1, 0.08], [0.03, 0.06, 0.05])),
        ("ur5", lambda d: arm(d, 0.045, [0.15, 0.15, 0.08], None, column_on_base=True)),
        ("jackal", jackal),
    ]:
        desc = description(kind)
        files = {os.path.join(HERE, kind, f"{kind}.urdf"): with_visuals(kind, make(desc))}
        if kind == "wiring7":
            for parts in wiring7_meshes(desc).values():
                for name, part in parts.items():
                    files[os.path.join(HERE, MESH_DIR, "meshes", f"{name}.stl")] = stl(name, part)
        for path, text in files.items():
            if check:
                try:
                    with open(path) as f:
                        current = f.read()
                except FileNotFoundError:
                    current = None
                if current != text:
                    stale.append(path)
            else:
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w") as f:
                    f.write(text)
    if stale:
        print("stale (run python3 robots/gen_urdf.py):", ", ".join(stale))
        sys.exit(1)


if __name__ == "__main__":
    main()
