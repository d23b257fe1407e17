#!/usr/bin/env python3
"""An independent self-collision check of a robot model, run by `tests/tests/collision_model.rs`.

Pinocchio reads the model's own URDF (its mesh filenames rewritten to the folder's files) and
builds coal's collision geometry from it: the vendor's meshes as coal BVH models (the
triangles as they are, not convex hulls), boxes, spheres and cylinders as coal primitives.
Every pair of geometries on different links is checked, except the link pairs the problem
allows (Twinmesh's allowed-collision matrix). For each configuration the answer lists the
colliding link pairs.

usage: collision_check.py <problem.json> <answer.json>

problem: {"urdf": path, "joints": [name, ...], "allowed": [[link, link], ...],
          "configurations": [[value per joint, ...], ...]}
answer:  {"geometries": [{"name", "link", "type", "vertices"}], "pairs": n,
          "colliding": [[[link, link], ...] per configuration], "seconds": s}
"""

import json
import os
import sys
import time

import numpy as np
import pinocchio as pin


def main(problem_path, answer_path):
    with open(problem_path) as f:
        p = json.load(f)
    urdf = p["urdf"]
    model = pin.buildModelFromUrdf(urdf)
    data = model.createData()
    geom = pin.buildGeomFromUrdf(model, urdf, pin.GeometryType.COLLISION, None, [os.path.dirname(urdf)])
    link_of = [model.frames[g.parentFrame].name for g in geom.geometryObjects]
    allowed = {tuple(sorted(a)) for a in p["allowed"]}
    n = len(geom.geometryObjects)
    for i in range(n):
        for j in range(i + 1, n):
            a, b = link_of[i], link_of[j]
            if a != b and tuple(sorted((a, b))) not in allowed:
                geom.addCollisionPair(pin.CollisionPair(i, j))
    gdata = pin.GeometryData(geom)

    # Each named joint's place in q; a continuous joint is (cos, sin) in Pinocchio.
    slots = []
    for name in p["joints"]:
        jid = model.getJointId(name)
        if jid >= model.njoints:
            raise SystemExit(f"joint {name} is not in Pinocchio's model")
        slots.append((model.idx_qs[jid], model.nqs[jid]))

    colliding = []
    t = time.perf_counter()
    for values in p["configurations"]:
        q = pin.neutral(model)
        for (at, nq), v in zip(slots, values):
            if nq == 2:
                q[at], q[at + 1] = np.cos(v), np.sin(v)
            else:
                q[at] = v
        pin.computeCollisions(model, data, geom, gdata, q, False)
        hits = set()
        for k, cp in enumerate(geom.collisionPairs):
            if gdata.collisionResults[k].isCollision():
                hits.add(tuple(sorted((link_of[cp.first], link_of[cp.second]))))
        colliding.append(sorted(list(h) for h in hits))
    seconds = time.perf_counter() - t

    geometries = []
    for g, link in zip(geom.geometryObjects, link_of):
        shape = g.geometry
        geometries.append(
            {
                "name": g.name,
                "link": link,
                "type": type(shape).__name__,
                "vertices": int(getattr(shape, "num_vertices", 0) or 0),
            }
        )
    with open(answer_path, "w") as f:
        json.dump(
            {
                "geometries": geometries,
                "pairs": len(geom.collisionPairs),
                "colliding": colliding,
                "seconds": seconds,
            },
            f,
        )


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2])
