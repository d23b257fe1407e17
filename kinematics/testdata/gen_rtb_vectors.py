#!/usr/bin/env python3
"""Forward-kinematics test vectors from an independent implementation: Peter Corke's Robotics
Toolbox for Python (`pip install roboticstoolbox-python`, version recorded in the output).

wiring7: a standard D-H `DHRobot` of `RevoluteDH` links on a base translated along world y by
the rail value (seed 000, the rail along Y_W); jetcobot: a modified D-H `DHRobot` of
`RevoluteMDH` links (seed 002's table read as Craig's convention). Parameters come from
robots/<kind>/model.toml (the data); the kinematics are the toolbox's.

Run: python3 kinematics/testdata/gen_rtb_vectors.py  (writes rtb_fk_vectors.json next to it)
"""
import json
import math
import os
import tomllib

import numpy as np
import roboticstoolbox as rtb
from spatialmath import SE3

HERE = os.path.dirname(os.path.abspath(__file__))
ROBOTS = os.path.join(HERE, "..", "..", "robots")


def load(kind):
    with open(os.path.join(ROBOTS, kind, "model.toml"), "rb") as f:
        m = tomllib.load(f)
    m["kind"] = kind
    m["joints"] = [dict(name=name, **j) for name, j in m["joints"].items()]
    return m


def arm(desc):
    deg = math.pi / 180
    links = []
    for r in desc["dh"]["rows"]:
        kw = dict(d=r["d_mm"] / 1000, a=r["a_mm"] / 1000, alpha=r["alpha_deg"] * deg, offset=r["offset_deg"] * deg)
        links.append(rtb.RevoluteDH(**kw) if desc["dh"]["convention"] == "standard" else rtb.RevoluteMDH(**kw))
    return rtb.DHRobot(links, name=desc["kind"])


def main():
    rng = np.random.default_rng(2026)
    out = {"generator": f"roboticstoolbox-python {rtb.__version__}", "vectors": []}
    for kind in ["wiring7", "jetcobot"]:
        desc = load(kind)
        robot = arm(desc)
        deg = math.pi / 180
        joints = desc["joints"]
        for _ in range(50):
            q = []
            for j in joints:
                s = deg if j["unit"] == "deg" else 1.0
                q.append(float(rng.uniform(j["lower"] * s, j["upper"] * s)))
            if "rail" in desc:
                robot.base = SE3.Ty(q[0])
                t = robot.fkine(q[1:])
            else:
                t = robot.fkine(q)
            out["vectors"].append({"kind": kind, "joints": q, "flange": np.asarray(t.A).tolist()})
    with open(os.path.join(HERE, "rtb_fk_vectors.json"), "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
