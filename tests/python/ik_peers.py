#!/usr/bin/env python3
"""The numeric IK's peers, run by `cargo bench -p kinematics --bench ik_any_chain` on the same
URDFs, chains, poses and seed configuration as Twinmesh's solver.

Reads the poses file the benchmark writes (per robot: the URDF path, base and tip links, the
movable joints with their limits as Twinmesh reads them, the seed configuration, the poses as
position and quaternion x, y, z, w) and prints, as JSON on stdout, every solver's answer (joint
values or null) and wall-clock time per pose (everything else the libraries print goes to
stderr):

* TRAC-IK (`pytracik`, the KDL and SQP solvers racing in two threads, "Speed": the first
  answer): the limits are set explicitly from the poses file (pytracik 0.0.3 reads them as 0
  when a joint has a `<safety_controller>`); the time is of the `pytracik.ik` call alone (the
  `TracIK.ik` wrapper's eigen-decomposition quaternion conversion is done before the clock).
* ikpy (`Chain.inverse_kinematics`, SciPy's bounded least squares, position and full
  orientation): the chain built from the exact element list base to tip with the active-links
  mask of the movable joints, the same bounds; ikpy's default tolerances.

Twinmesh checks every answer with its own FK: this script only solves.

usage: ik_peers.py <poses.json>
"""

import json
import os
import sys
import time
import warnings
import xml.etree.ElementTree as ET
from importlib import metadata

import numpy as np
import pytracik
from ikpy.chain import Chain
from trac_ik import TracIK


def chain_elements(urdf_path, base, tip):
    """The links and joints from `base` to `tip`, alternating, as ikpy's base_elements."""
    root = ET.parse(urdf_path).getroot()
    by_child = {j.find("child").get("link"): j for j in root.findall("joint")}
    out = [tip]
    link = tip
    while link != base:
        j = by_child[link]
        out = [j.find("parent").get("link"), j.get("name")] + out
        link = j.find("parent").get("link")
    return out


def ikpy_chain(robot):
    elements = chain_elements(robot["urdf"], robot["base"], robot["tip"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        full = Chain.from_urdf_file(robot["urdf"], base_elements=elements, last_link_vector=None)
    # ikpy's links: its origin link, then one per URDF joint; it follows the tree past the
    # last element (the Panda's flange to its hand's TCP), so cut after the tip's joint.
    names = [link.name for link in full.links]
    links = full.links[: names.index(elements[-2]) + 1]
    mask = [link.name in robot["joints"] for link in links]
    assert sum(mask) == len(robot["joints"]), (names, robot["joints"])
    chain = Chain(links, active_links_mask=mask, name=robot["name"])
    for link, active in zip(chain.links, mask):
        if active:
            k = robot["joints"].index(link.name)
            link.bounds = (robot["lower"][k], robot["upper"][k])
    return chain, mask


def run_trac_ik(robot, options):
    tk = TracIK(
        base_link_name=robot["base"],
        tip_link_name=robot["tip"],
        urdf_path=robot["urdf"],
        timeout=options["timeout_s"],
        epsilon=options["epsilon"],
        solver_type=options["solver_type"],
    )
    assert tk.dof == len(robot["joints"]), (tk.dof, robot["joints"])
    read = [list(map(float, b)) for b in tk.joint_limits]
    tk.joint_limits = (np.array(robot["lower"]), np.array(robot["upper"]))
    seed = np.array(robot["seed"], dtype=float)
    qs, times = [], []
    for x, y, z, qx, qy, qz, qw in robot["poses"]:
        t = time.perf_counter()
        r = pytracik.ik(tk._ik_solver, seed, x, y, z, qx, qy, qz, qw)
        times.append((time.perf_counter() - t) * 1e6)
        qs.append([float(v) for v in r[1:]] if r[0] >= 0 else None)
    return {"q": qs, "time_us": times, "limits_read": read}


def quat_matrix(qx, qy, qz, qw):
    return np.array(
        [
            [1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
            [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
            [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)],
        ]
    )


def run_ikpy(robot, max_poses):
    chain, mask = ikpy_chain(robot)
    seed = np.zeros(len(mask))
    seed[np.array(mask)] = robot["seed"]
    qs, times = [], []
    poses = robot["poses"] if max_poses is None else robot["poses"][:max_poses]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for x, y, z, qx, qy, qz, qw in poses:
            rot = quat_matrix(qx, qy, qz, qw)
            t = time.perf_counter()
            full = chain.inverse_kinematics(
                target_position=[x, y, z],
                target_orientation=rot,
                orientation_mode="all",
                initial_position=seed,
            )
            times.append((time.perf_counter() - t) * 1e6)
            qs.append([float(v) for v in np.asarray(full)[np.array(mask)]])
    return {"q": qs, "time_us": times}


def main():
    # KDL prints its warnings on the C stdout: send everything but the answer to stderr.
    answer = os.fdopen(os.dup(1), "w")
    sys.stdout.flush()
    os.dup2(2, 1)
    with open(sys.argv[1]) as f:
        doc = json.load(f)
    out = {
        "versions": {
            "python": sys.version.split()[0],
            "pytracik": metadata.version("pytracik"),
            "ikpy": metadata.version("ikpy"),
            "numpy": metadata.version("numpy"),
            "scipy": metadata.version("scipy"),
        },
        "robots": {},
    }
    for robot in doc["robots"]:
        print(f"{robot['name']}: TRAC-IK on {len(robot['poses'])} poses", file=sys.stderr)
        answers = {"trac_ik": run_trac_ik(robot, doc["trac_ik"])}
        n = robot.get("ikpy_poses")
        print(f"{robot['name']}: ikpy on {len(robot['poses']) if n is None else n} poses", file=sys.stderr)
        answers["ikpy"] = run_ikpy(robot, n) if n != 0 else {"q": [], "time_us": []}
        out["robots"][robot["name"]] = answers
    json.dump(out, answer)
    answer.close()


if __name__ == "__main__":
    main()
