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
* roboplan 0.7's RRT in RRTConnect mode (C++ with Pinocchio and coal) on a URDF whose
  cylinders are capsules (each URDF cylinder plus a ball at either end: the same union) with
  the same allowed pairs and cell objects.
* Twinmesh's paths checked by the coal model, sample by sample.

usage: planning_peers.py [--check-only] <problem.json> <answer.json>
"""

import json
import sys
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


def capsule_urdf(urdf):
    """The URDF with every cylinder collision replaced by a cylinder and two end balls."""
    root = ET.fromstring(urdf)
    for link in root.iter("link"):
        for col in list(link.findall("collision")):
            cyl = col.find("geometry/cylinder")
            if cyl is None:
                continue
            r, length = float(cyl.get("radius")), float(cyl.get("length"))
            origin = col.find("origin")
            xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
            rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
            pose = pin.SE3(pin.rpy.rpyToMatrix(*rpy), np.array(xyz))
            for sign in (-1.0, 1.0):
                end = pose.act(np.array([0.0, 0.0, sign * length / 2.0]))
                ball = ET.SubElement(link, "collision")
                ET.SubElement(ball, "origin", xyz=" ".join(repr(float(v)) for v in end), rpy="0 0 0")
                geo = ET.SubElement(ball, "geometry")
                ET.SubElement(geo, "sphere", radius=repr(r))
    return ET.tostring(root, encoding="unicode")


def roboplan_plans(p):
    desc = rc.loadUrdfSceneDescriptionFromXml(capsule_urdf(p["urdf"]), [p["package_dir"]])
    scene = rc.Scene("twinmesh", desc)
    scene_names = {o["name"] for o in p["scene"]}
    for o in p["scene"]:
        m = np.array(o["pose"], dtype=float, order="F")
        color = np.array([0.5, 0.5, 0.5, 1.0])
        if o["type"] == "box":
            scene.addBoxGeometry(o["name"], "world", rc.Box(*o["size"]), m, color)
        elif o["type"] == "cylinder":
            scene.addCylinderGeometry(o["name"], "world", rc.Cylinder(o["radius"], o["length"]), m, color)
        elif o["type"] == "sphere":
            scene.addSphereGeometry(o["name"], "world", rc.Sphere(o["radius"]), m, color)
    pairs = [tuple(a) for a in p["allowed"]]
    fixed = [l for l in p["links"] if l not in set(p["moving"])]
    pairs += [(l, o["name"]) for l in fixed for o in p["scene"]]
    # The cell's objects touch each other (posts on the table): never checked, as in Twinmesh.
    names = [o["name"] for o in p["scene"]]
    pairs += [(a, b) for i, a in enumerate(names) for b in names[i + 1 :]]
    # The cell's objects hang on the `world` body: pairs of a body with itself, or of a body
    # with no geometry, are nothing to disable.
    has = lambda b: len(scene.getCollisionGeometryIDs(b)) > 0
    pairs = [(a, b) for a, b in pairs if has(a) and has(b) and not (a == "world" and b in scene_names)]
    scene.setCollisions(pairs, False)
    opts = rr.RRTOptions()
    opts.rrt_connect = True
    opts.max_connection_distance = p["max_step"]
    opts.collision_check_step_size = p["resolution"]
    opts.max_planning_time = p["time_budget_s"]
    names = scene.getJointNames()
    order = [names.index(n) for n in p["joints"]]
    out = []
    for k, (start, goal) in enumerate(p["problems"]):
        scene.setRngSeed(k + 1)
        planner = rr.RRT(scene, opts)
        qs, qg = np.zeros(len(names)), np.zeros(len(names))
        for i, j in enumerate(order):
            qs[j], qg[j] = start[i], goal[i]
        s, g = rc.JointConfiguration(), rc.JointConfiguration()
        s.joint_names, s.positions = names, qs
        g.joint_names, g.positions = names, qg
        t = time.perf_counter()
        try:
            path = planner.plan(s, g)
            ok = path is not None and len(path.positions) > 0
        except RuntimeError:  # roboplan raises when it finds no path
            ok, path = False, None
        ms = (time.perf_counter() - t) * 1e3
        pts = [[float(q[j]) for j in order] for q in path.positions] if ok else []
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
        answer["roboplan"] = roboplan_plans(p)
    with open(args[1], "w") as f:
        json.dump(answer, f)


if __name__ == "__main__":
    main()
