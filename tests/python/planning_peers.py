#!/usr/bin/env python3
"""The planner's peers, run by `cargo bench -p planning` on the same problems (and, with
`--check-only`, by `tests/tests/planning_peers.rs`: coal's verdict on Twinmesh's paths).

Reads a problem file written by the benchmark (robot URDF, its collision shapes as Twinmesh
models them, the cell's objects, the allowed-collision pairs, start/goal pairs, Twinmesh's
paths densely sampled) and writes, for every problem:

* OMPL 2.0's RRTConnect (range 0.5 like ours) with a coal collision check: a Pinocchio model
  from the URDF for the kinematics and a coal geometry model built from the same shapes
  Twinmesh checks (capsules, boxes, balls, convex hulls), the same allowed pairs, the same
  rule that links that never move are not checked against the cell. Validity checking
  resolution set so that no step of an edge exceeds Twinmesh's 0.02 rad in any joint.
* roboplan 0.7's RRT in RRTConnect mode (C++ with Pinocchio and coal) on a copy of the URDF
  whose collision elements are Twinmesh's shapes: each capsule a cylinder and a ball at either
  end (the same union), boxes and balls as they are, each convex hull an OBJ file of its faces
  (which coal reads as a triangle mesh: a surface, so a shape wholly inside a hull is not a
  contact for roboplan; every edge leaves a free start, so it crosses the surface first). The
  vendor's own mesh files are never needed, so a URDF whose meshes are named by a package that
  is not on disk (the Panda's `package://example-robot-data/...`) plans on the same shapes.
  It plans the problem's joints only (a joint group): joints the problem leaves out (a
  gripper's fingers) stay at zero, as Twinmesh holds them. Same allowed pairs and cell objects.
* Twinmesh's paths checked by the coal model, sample by sample.

usage: planning_peers.py [--check-only] <problem.json> <answer.json>
"""

import json
import os
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import coal
from ompl import base as ob
from ompl import geometric as og
import roboplan.core as rc
import roboplan.rrt as rr
from ompl import util as ou

ou.setLogLevel(ou.LogLevel.LOG_WARN)


def iso(m):
    return pin.SE3(np.array(m, dtype=float))


def coal_shape(s):
    t = s["type"]
    if t == "box":
        return coal.Box(*s["size"])
    if t == "capsule":
        return coal.Capsule(s["radius"], s["length"])
    if t == "sphere":
        return coal.Sphere(s["radius"])
    if t == "cylinder":
        return coal.Cylinder(s["radius"], s["length"])
    if t == "convex":
        pts = [np.array(p, dtype=float) for p in s["points"]]
        return coal.Convex.convexHull(pts, False, None)
    raise ValueError(f"shape type {t}")


class CoalWorld:
    """Pinocchio kinematics and a coal geometry model of Twinmesh's shapes."""

    def __init__(self, p):
        self.model = pin.buildModelFromXML(p["urdf"])
        self.data = self.model.createData()
        self.geom = pin.GeometryModel()
        self.joint_idx = [self.model.idx_qs[self.model.getJointId(n)] for n in p["joints"]]
        owner = []
        for k, s in enumerate(p["shapes"]):
            fid = self.model.getFrameId(s["link"])
            frame = self.model.frames[fid]
            placement = frame.placement * iso(s["pose"])
            g = pin.GeometryObject(f"{s['link']}#{k}", frame.parentJoint, fid, placement, coal_shape(s))
            self.geom.addGeometryObject(g)
            owner.append(s["link"])
        scene = []
        for o in p["scene"]:
            g = pin.GeometryObject(o["name"], 0, 0, iso(o["pose"]), coal_shape(o))
            scene.append(self.geom.addGeometryObject(g))
        allowed = {tuple(sorted(a)) for a in p["allowed"]}
        moving = set(p["moving"])
        n = len(p["shapes"])
        for i in range(n):
            for j in range(i + 1, n):
                if owner[i] != owner[j] and tuple(sorted((owner[i], owner[j]))) not in allowed:
                    self.geom.addCollisionPair(pin.CollisionPair(i, j))
            if owner[i] in moving:
                for k in scene:
                    self.geom.addCollisionPair(pin.CollisionPair(i, k))
        self.gdata = pin.GeometryData(self.geom)
        self.calls = 0
        self.seconds = 0.0

    def q_of(self, joints):
        q = pin.neutral(self.model)
        for i, v in zip(self.joint_idx, joints):
            q[i] = v
        return q

    def collides(self, joints):
        t = time.perf_counter()
        self.calls += 1
        hit = pin.computeCollisions(self.model, self.data, self.geom, self.gdata, self.q_of(joints), True)
        self.seconds += time.perf_counter() - t
        return hit


def ompl_plans(p, world):
    n = len(p["joints"])
    space = ob.RealVectorStateSpace(n)
    bounds = ob.RealVectorBounds(n)
    for i, (lo, hi) in enumerate(p["limits"]):
        bounds.setLow(i, lo)
        bounds.setHigh(i, hi)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)

    def valid(state):
        return not world.collides([state[i] for i in range(n)])

    si.setStateValidityChecker(valid)
    # OMPL steps an edge at a fraction of the space's longest extent (L2): at most 0.02 in
    # L2, so at most 0.02 in every joint, as Twinmesh samples its edges.
    si.setStateValidityCheckingResolution(p["resolution"] / space.getMaximumExtent())
    si.setup()
    out = []
    for k, (start, goal) in enumerate(p["problems"]):
        rng_seed = k + 1
        ob.RNG.setSeed(rng_seed) if hasattr(ob, "RNG") else None
        ss = og.SimpleSetup(si)
        planner = og.RRTConnect(si)
        planner.setRange(p["max_step"])
        ss.setPlanner(planner)
        s, g = si.allocState(), si.allocState()
        for i in range(n):
            s[i] = start[i]
            g[i] = goal[i]
        ss.setStartAndGoalStates(s, g)
        calls0, secs0 = world.calls, world.seconds
        t = time.perf_counter()
        status = ss.solve(p["time_budget_s"])
        solve_ms = (time.perf_counter() - t) * 1e3
        ok = bool(ss.haveExactSolutionPath())
        path = []
        simplify_ms = None
        raw = []
        calls1, secs1 = world.calls, world.seconds
        if ok:
            sol = ss.getSolutionPath()
            raw = [[sol.getState(i)[j] for j in range(n)] for i in range(sol.getStateCount())]
        if ok and k < p.get("simplify_first", len(p["problems"])):
            t = time.perf_counter()
            ss.simplifySolution()
            simplify_ms = (time.perf_counter() - t) * 1e3
            sol = ss.getSolutionPath()
            path = [[sol.getState(i)[j] for j in range(n)] for i in range(sol.getStateCount())]
        out.append(
            {
                "ok": ok,
                "status": str(status),
                "time_ms": solve_ms,
                "simplify_ms": simplify_ms,
                "path": path,
                "raw": raw,
                "checks": calls1 - calls0,
                "check_ms": (secs1 - secs0) * 1e3,
            }
        )
    return out


def _floats(v):
    return " ".join(repr(float(x)) for x in v)


def shapes_urdf(p, mesh_dir):
    """The URDF with its collision elements replaced by Twinmesh's shapes (`p["shapes"]`): a
    capsule as a cylinder and two end balls, a box or ball as itself, a convex hull as an OBJ
    file of its faces written into `mesh_dir` (named by its absolute path)."""
    root = ET.fromstring(p["urdf"])
    links = {l.get("name"): l for l in root.iter("link")}
    for link in links.values():
        for col in list(link.findall("collision")):
            link.remove(col)

    def add(link, pose, tag, **attrs):
        col = ET.SubElement(link, "collision")
        rpy = pin.rpy.matrixToRpy(pose.rotation)
        ET.SubElement(col, "origin", xyz=_floats(pose.translation), rpy=_floats(rpy))
        geo = ET.SubElement(col, "geometry")
        ET.SubElement(geo, tag, **attrs)

    for k, s in enumerate(p["shapes"]):
        link = links[s["link"]]
        pose = iso(s["pose"])
        t = s["type"]
        if t == "box":
            add(link, pose, "box", size=_floats(s["size"]))
        elif t == "sphere":
            add(link, pose, "sphere", radius=repr(float(s["radius"])))
        elif t == "capsule":
            r, length = float(s["radius"]), float(s["length"])
            add(link, pose, "cylinder", radius=repr(r), length=repr(length))
            for sign in (-1.0, 1.0):
                end = pose * pin.SE3(np.eye(3), np.array([0.0, 0.0, sign * length / 2.0]))
                add(link, end, "sphere", radius=repr(r))
        elif t == "convex":
            path = os.path.join(mesh_dir, f"hull-{k}.obj")
            with open(path, "w") as f:
                for v in s["points"]:
                    f.write(f"v {_floats(v)}\n")
                for a, b, c in s["triangles"]:
                    f.write(f"f {a + 1} {b + 1} {c + 1}\n")
            add(link, pose, "mesh", filename=path)
        else:
            raise ValueError(f"shape type {t}")
    return ET.tostring(root, encoding="unicode")


def roboplan_plans(p):
    # The hull files are read by the loader; nothing else needs them afterwards.
    with tempfile.TemporaryDirectory(prefix="twinmesh-roboplan-") as mesh_dir:
        desc = rc.loadUrdfSceneDescriptionFromXml(shapes_urdf(p, mesh_dir), [p["package_dir"]])
    scene = rc.Scene("twinmesh", desc)
    # Plan the problem's joints only; the others (a gripper's fingers) stay at the scene's
    # neutral (zero) positions, as Twinmesh's kinematics hold them.
    scene.addGroup("twinmesh", p["joints"])
    scene_names = {o["name"] for o in p["scene"]}
    # The cell's objects hang on the URDF's `world` link, or on Pinocchio's `universe` frame
    # for a URDF without one (the Panda's root is its base link, which has a shape of its own).
    world = "world" if "world" in p["links"] else "universe"
    for o in p["scene"]:
        m = np.array(o["pose"], dtype=float, order="F")
        color = np.array([0.5, 0.5, 0.5, 1.0])
        if o["type"] == "box":
            scene.addBoxGeometry(o["name"], world, rc.Box(*o["size"]), m, color)
        elif o["type"] == "cylinder":
            scene.addCylinderGeometry(o["name"], world, rc.Cylinder(o["radius"], o["length"]), m, color)
        elif o["type"] == "sphere":
            scene.addSphereGeometry(o["name"], world, rc.Sphere(o["radius"]), m, color)
    pairs = [tuple(a) for a in p["allowed"]]
    fixed = [l for l in p["links"] if l not in set(p["moving"])]
    pairs += [(l, o["name"]) for l in fixed for o in p["scene"]]
    # The cell's objects touch each other (posts on the table): never checked, as in Twinmesh.
    names = [o["name"] for o in p["scene"]]
    pairs += [(a, b) for i, a in enumerate(names) for b in names[i + 1 :]]
    # The cell's objects hang on the `world` body: pairs of a body with itself, or of a body
    # with no geometry, are nothing to disable.
    has = lambda b: len(scene.getCollisionGeometryIDs(b)) > 0
    pairs = [(a, b) for a, b in pairs if has(a) and has(b) and not (a == world and b in scene_names)]
    scene.setCollisions(pairs, False)
    opts = rr.RRTOptions()
    opts.group_name = "twinmesh"
    opts.rrt_connect = True
    opts.max_connection_distance = p["max_step"]
    opts.collision_check_step_size = p["resolution"]
    opts.max_planning_time = p["time_budget_s"]
    joints = list(p["joints"])
    # The group's positions are in its own joint order.
    group = list(scene.getJointGroupInfo("twinmesh").joint_names)
    to_group = [joints.index(n) for n in group]
    out = []
    for k, (start, goal) in enumerate(p["problems"]):
        scene.setRngSeed(k + 1)
        planner = rr.RRT(scene, opts)
        s, g = rc.JointConfiguration(), rc.JointConfiguration()
        s.joint_names, s.positions = group, np.array([start[i] for i in to_group], dtype=float)
        g.joint_names, g.positions = group, np.array([goal[i] for i in to_group], dtype=float)
        t = time.perf_counter()
        try:
            path = planner.plan(s, g)
            ok = path is not None and len(path.positions) > 0
        except RuntimeError:  # roboplan raises when it finds no path
            ok, path = False, None
        ms = (time.perf_counter() - t) * 1e3
        pts = []
        if ok:
            # The group's positions, in the order its path names them.
            order = [list(path.joint_names).index(n) for n in joints]
            pts = [[float(q[j]) for j in order] for q in path.positions]
        out.append({"ok": ok, "time_ms": ms, "path": pts})
    return out


def main():
    args = [a for a in sys.argv[1:] if a != "--check-only"]
    check_only = len(args) != len(sys.argv) - 1
    with open(args[0]) as f:
        p = json.load(f)
    world = CoalWorld(p)
    agree = sum(world.collides(q) == hit for q, hit in p["probe"])
    ours = []
    for samples in p["our_paths"]:
        bad = [i for i, q in enumerate(samples) if world.collides(q)]
        ours.append({"samples": len(samples), "colliding": len(bad), "first": bad[:1]})
    answer = {
        "probe_agree": agree,
        "probe": len(p["probe"]),
        "ours_under_coal": ours,
        "versions": {"pinocchio": pin.__version__},
    }
    if not check_only:
        answer["ompl"] = ompl_plans(p, world)
        try:
            answer["roboplan"] = roboplan_plans(p)
        except Exception as e:  # a model roboplan cannot take: said in the results, not fatal
            answer["roboplan_error"] = f"{type(e).__name__}: {e}"
    with open(args[1], "w") as f:
        json.dump(answer, f)


if __name__ == "__main__":
    main()
