#!/usr/bin/env python3
"""The fleet-scale scenario of deploy/local-hosts.sh (`scale`), run in its cloud namespace.

Two phases in one run, through the same three TLS routers with access control:

1. the raw Zenoh baseline: `twinctl bench raw-pub` on each edge host (plain Zenoh publishers on
   the fleet's keys, payload sizes and rates) and `twinctl bench raw-sub` in the cloud (one
   plain subscriber on fleet/*/telemetry/*): rate, loss, latency;
2. the mesh: one edge-agent process per edge host with the same number of jackals, and
   `twin-core --shard` instances in the cloud: each instance's rate, loss, latency, what
   reached it of robots it does not own, next to the raw figures as ratios; then the take-over
   time after SIGKILL of one instance.

For each phase the CPU time of every process over the measurement window (from /proc), and
with --perf a `perf record` of every process over a second window, whose top entries are
printed. Prints markdown.
"""
import argparse
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time

import zenoh

TICK = os.sysconf("SC_CLK_TCK")


class Procs:
    def __init__(self, state):
        self.state = state
        self.procs = {}

    def start(self, ns, name, cmd, stdout=None):
        log = open(f"{self.state}/logs/{name}.log", "w")
        p = subprocess.Popen(["ip", "netns", "exec", f"tm-{ns}", *cmd],
                             stdout=stdout or log, stderr=log, text=True)
        self.procs[name] = p
        return p

    def stop(self, name, sig=signal.SIGTERM):
        p = self.procs.pop(name, None)
        if p and p.poll() is None:
            p.send_signal(sig)
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()

    def pid(self, name):
        return self.procs[name].pid


def cpu_s(pid):
    try:
        f = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
        return (int(f[11]) + int(f[12])) / TICK
    except OSError:
        return 0.0


def cpu_window(pids, secs):
    """CPU seconds of each process over `secs`, as % of one core."""
    before = {n: cpu_s(p) for n, p in pids.items()}
    t0 = time.time()
    time.sleep(secs)
    dt = time.time() - t0
    return {n: 100 * (cpu_s(p) - before[n]) / dt for n, p in pids.items()}


def cpu_table(split):
    rows = ["| process | CPU % of one core |", "|---|---:|"]
    for n, v in sorted(split.items(), key=lambda kv: -kv[1]):
        rows.append(f"| {n} | {v:.0f} |")
    rows.append(f"| all (2 cores = 200 %) | {sum(split.values()):.0f} |")
    return "\n".join(rows)


def profile(pids, secs, state, top):
    """perf record of every process at once over `secs`; the top entries of each."""
    os.makedirs(f"{state}/perf", exist_ok=True)
    recs = {}
    for n, p in pids.items():
        recs[n] = subprocess.Popen(
            ["perf", "record", "-F", "997", "-g", "-p", str(p), "-o", f"{state}/perf/{n}.data",
             "--", "sleep", str(secs)], stdout=subprocess.DEVNULL,
            stderr=open(f"{state}/logs/perf-{n}.log", "w"))
    for r in recs.values():
        r.wait()
    out = []
    for n in pids:
        rep = subprocess.run(
            ["perf", "report", "-i", f"{state}/perf/{n}.data", "--no-children", "--stdio",
             "--sort", "symbol", "-g", "none", "--percent-limit", "1"],
            capture_output=True, text=True).stdout
        lines = [re.sub(r"\s+-\s+-\s*$", "", l.rstrip()) for l in rep.splitlines()
                 if l.strip() and not l.startswith("#")]
        out.append(f"### {n}\n\n```\n" + "\n".join(lines[:top]) + "\n```\n")
    return "\n".join(out)


def session(conf):
    return zenoh.open(zenoh.Config.from_file(conf))


def stats(s, reset=False):
    # Resetting is a key of its own: an acting key, which the operator identity may query.
    sel = "twin/@core/*/reset" if reset else "twin/@core/*/stats"
    out = {}
    for r in s.get(sel, timeout=5):
        if r.ok is not None:
            d = json.loads(r.ok.payload.to_string())
            out[d["instance"]] = d
    return out


def wait_all(s, members, fleet, timeout):
    t0 = time.time()
    st = {}
    while time.time() - t0 < timeout:
        st = stats(s)
        if (len(st) == members and sum(d["robots"] for d in st.values()) == fleet
                and all(len(d["shard"]["members"]) == members for d in st.values())):
            return time.time() - t0
        time.sleep(0.1)
    raise SystemExit(f"after {timeout} s: {len(st)} instances, "
                     f"{sum(d['robots'] for d in st.values())} of {fleet} robots mirrored")


def log_line(path, needle, timeout):
    t0 = time.time()
    while time.time() - t0 < timeout:
        for line in open(path, errors="replace"):
            if needle in line:
                return line.strip()
        time.sleep(0.2)
    return None


def raw_phase(a, procs, sub_args):
    per_edge, fleet = a.robots, 2 * a.robots
    ctl = f"{a.bin}/twinctl"
    for s in ("a", "b"):
        procs.start(f"edge-{s}", f"raw-pub-{s}",
                    [ctl, "--zenoh-config", f"{a.clients}/edge-{s}/clients/edge-{s}.json5", "bench", "raw-pub",
                     "--site", s, "--count", str(per_edge), "--rate-hz", str(a.rate_hz)])
    sub = procs.start("cloud", "raw-sub",
                      [ctl, "--zenoh-config", f"{a.clients}/cloud/clients/twin-core.json5", "bench", "raw-sub",
                       "--keys", str(3 * fleet), "--secs", str(a.secs), "--timeout-s", "90",
                       *sub_args],
                      stdout=subprocess.PIPE)
    pids = {n: procs.pid(n) for n in ("raw-pub-a", "raw-pub-b", "raw-sub")}
    pids.update(a.routers)
    line = sub.stdout.readline()
    while line.startswith("declared"):
        line = sub.stdout.readline()
    if not line.startswith("measuring"):
        err = open(f"{a.state}/logs/raw-sub.log", errors="replace").read().strip().splitlines()
        for n in ("raw-sub", "raw-pub-a", "raw-pub-b"):
            procs.stop(n)
        return ({"failed": (err or ["no output"])[-1], "keys": 0, "msg_per_s": 0.0,
                 "lost_pct": 100.0, "p50_ms": 0.0, "p99_ms": 0.0, "bytes_per_msg": 0.0},
                {}, [None, None], "")
    split = cpu_window(pids, a.secs)
    raw = json.loads(sub.stdout.readline())
    starts = [log_line(f"{a.state}/logs/raw-pub-{s}.log", "declared", 5) for s in ("a", "b")]
    prof = profile(pids, a.perf_secs, a.state, a.top) if a.perf else ""
    for n in ("raw-sub", "raw-pub-a", "raw-pub-b"):
        procs.stop(n)
    return raw, split, starts, prof


def mesh_phase(a, procs, raw):
    per_edge, fleet = a.robots, 2 * a.robots
    out = []
    for i in range(1, a.instances + 1):
        procs.start("cloud", f"twin-shard-{i}",
                    [f"{a.bin}/twin-core", "--zenoh-config", f"{a.clients}/cloud/clients/twin-core.json5",
                     "--shard", "--instance", f"shard-{i}"])
    for s in ("a", "b"):
        procs.start(f"edge-{s}", f"agent-{s}",
                    [f"{a.bin}/edge-agent", "--zenoh-config", f"{a.clients}/edge-{s}/clients/edge-{s}.json5",
                     "--kind", "jackal", "--robot", s, "--count", str(per_edge),
                     "--rate-hz", str(a.rate_hz)])
    with session(f"{a.clients}/cloud/clients/operator.json5") as s:
        t_all = wait_all(s, a.instances, fleet, 300)
        starts = [log_line(f"{a.state}/logs/agent-{e}.log", "declared", 5) for e in ("a", "b")]
        out.append(f"Every robot mirrored {t_all:.1f} s after the agents started. "
                   f"Raw figures (x raw): the raw variant with the higher rate, {raw['label']}.\n")
        out.append(f"Agent start-up ({per_edge} robots declared through the edge router):\n")
        for e, l in zip("ab", starts):
            l = re.sub(r"\x1b\[[0-9;]*m", "", l or "no declaration line")
            out.append(f"- edge-{e}: `{l.split('edge_agent::node: ')[-1]}`")
        out.append("")
        time.sleep(2)
        stats(s, reset=True)
        pids = {n: procs.pid(n) for n in procs.procs if n.startswith(("agent-", "twin-shard-"))}
        pids.update(a.routers)
        t0 = time.time()
        split = cpu_window(pids, a.secs)
        st = stats(s)
        dt = time.time() - t0
        out.append("| instance | robots owned | subscribed | mirrored msg/s | x raw | lost % "
                   "| raw lost % | others' samples received | p50 ms | raw p50 | p99 ms "
                   "| raw p99 |")
        out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        total_rx = total_lost = 0
        for name, d in sorted(st.items()):
            rate = d["received"] / dt
            share = raw["msg_per_s"] * d["robots"] / fleet
            lost = 100 * d["lost"] / max(1, d["received"] + d["lost"])
            total_rx += d["received"]
            total_lost += d["lost"]
            out.append(
                f"| {name} | {d['robots']} | {d['shard'].get('subscribed_robots', 0)} "
                f"| {rate:.0f} | {rate / max(1, share):.2f} of its share | {lost:.2f} "
                f"| {raw['lost_pct']:.2f} | {d['shard']['dropped_not_owned']} "
                f"| {d['latency']['p50_ms']:.1f} | {raw['p50_ms']:.1f} "
                f"| {d['latency']['p99_ms']:.1f} | {raw['p99_ms']:.1f} |")
        rate = total_rx / dt
        lost = 100 * total_lost / max(1, total_rx + total_lost)
        out.append(f"| all | {fleet} | | {rate:.0f} | {rate / max(1, raw['msg_per_s']):.2f} "
                   f"| {lost:.2f} | {raw['lost_pct']:.2f} | | | | | |")
        out.append("\nCPU over the window (mesh):\n")
        out.append(cpu_table(split))
        if a.perf:
            out.append(f"\n#### Profiles (mesh, perf record -F 997 -g, {a.perf_secs} s)\n")
            out.append(profile(pids, a.perf_secs, a.state, a.top))
        if a.instances > 1:
            victim = f"twin-shard-{a.instances}"
            os.kill(procs.pid(victim), signal.SIGKILL)
            t = wait_all(s, a.instances - 1, fleet, 120)
            procs.procs.pop(victim)
            out.append(f"\nshard-{a.instances} killed (SIGKILL): the others mirror all {fleet} "
                       f"robots after {t:.2f} s")
    for n in list(procs.procs):
        if n.startswith(("agent-", "twin-shard-")):
            procs.stop(n)
    return "\n".join(out)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bin", required=True)
    p.add_argument("--state", required=True)
    p.add_argument("--clients", required=True)
    p.add_argument("--router-pids", required=True, help="name=pid,...")
    p.add_argument("--robots", type=int, default=1000, help="jackals per edge host")
    p.add_argument("--instances", type=int, default=2)
    p.add_argument("--rate-hz", type=float, default=50.0)
    p.add_argument("--secs", type=float, default=10.0)
    p.add_argument("--perf", action="store_true")
    p.add_argument("--perf-secs", type=float, default=8.0)
    p.add_argument("--top", type=int, default=14)
    a = p.parse_args()
    a.routers = {kv.split("=")[0]: int(kv.split("=")[1]) for kv in a.router_pids.split(",")}
    procs = Procs(a.state)
    fleet = 2 * a.robots
    variants = [
        ("one subscriber on fleet/*/telemetry/*", []),
        (f"one subscriber per key (fleet/<robot>/telemetry/<stream>, {3 * fleet})",
         ["--per-robot-sites", "a,b", "--per-robot-count", str(a.robots), "--exact-keys"]),
    ]
    try:
        results = []
        for label, sub_args in variants:
            results.append((label, *raw_phase(a, procs, sub_args)))
        best = max(results, key=lambda r: r[1]["msg_per_s"])
        raw = dict(best[1], label=best[0])
        print(f"## Raw Zenoh baseline: {fleet} robots x 3 keys, {a.rate_hz:g} Hz "
              f"(joints, drive) + 10 Hz (status), {raw['bytes_per_msg']:.0f} B per message\n")
        print("| raw-sub | keys | msg/s | lost % | p50 ms | p99 ms |")
        print("|---|---:|---:|---:|---:|---:|")
        for label, r, _, _, _ in results:
            if "failed" in r:
                print(f"| {label} | did not hold: `{r['failed']}` | | | | |")
                continue
            print(f"| {label} | {r['keys']} | {r['msg_per_s']:.0f} "
                  f"| {r['lost_pct']:.2f} | {r['p50_ms']:.1f} | {r['p99_ms']:.1f} |")
        print()
        for e, l in zip("ab", results[0][3]):
            print(f"- raw-pub-{e}: `{(l or 'no declaration line').strip()}`")
        for label, _, split, _, prof in results:
            if not split:
                continue
            print(f"\nCPU over the window (raw, {label}):\n")
            print(cpu_table(split))
            if prof:
                print(f"\n#### Profiles (raw, {label}, perf record -F 997 -g, {a.perf_secs} s)\n")
                print(prof)
        sys.stdout.flush()
        print(f"\n## The mesh: {a.instances} twin-core --shard instance(s)\n")
        print(mesh_phase(a, procs, raw))
    finally:
        for n in list(procs.procs):
            procs.stop(n, signal.SIGKILL)


if __name__ == "__main__":
    main()
