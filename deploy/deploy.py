#!/usr/bin/env python3
"""Runs Twinmesh's roles on the hosts of a topology file, over ssh, as systemd units.

    deploy/deploy.py <topology.json> plan       print every command, run nothing
    deploy/deploy.py <topology.json> install    copy binaries, configs and units; enable and start
    deploy/deploy.py <topology.json> start|stop|restart|status

Binaries come from target/release (cargo build --release --workspace --bins) and zenohd from
`cargo install zenohd --version <zenohd_version> --locked` on this machine (its path: ZENOHD,
else `which zenohd`). Each host gets /usr/local/bin/{zenohd,edge-agent,twin-core,
cloud-analytics,twinctl}, /etc/twinmesh/{router.json5,client.json5,*.env} and the units of
deploy/systemd, run as the user `twinmesh`.
"""
import json
import os
import shlex
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BINARIES = ["edge-agent", "twin-core", "cloud-analytics", "twinctl"]
ROLES = {"twin-core", "registry", "edge-agent"}


class TopologyError(Exception):
    pass


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            topo = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise TopologyError(f"{path}: {e}") from e
    hosts = topo.get("hosts")
    if not isinstance(hosts, list) or not hosts:
        raise TopologyError(f"{path}: `hosts` must be a non-empty list")
    names = set()
    for i, h in enumerate(hosts):
        where = f"{path}: hosts[{i}]"
        for field in ("name", "ssh", "router", "roles"):
            if field not in h:
                raise TopologyError(f"{where}: missing `{field}`")
        if h["name"] in names:
            raise TopologyError(f"{where}: host name `{h['name']}` is used twice")
        names.add(h["name"])
        cfg = h["router"].get("config")
        if not cfg or not os.path.isfile(os.path.join(HERE, "zenoh", cfg)):
            raise TopologyError(f"{where}.router.config: `{cfg}` is not a file in deploy/zenoh")
        for j, r in enumerate(h["roles"]):
            if r.get("role") not in ROLES:
                raise TopologyError(f"{where}.roles[{j}].role: `{r.get('role')}` is not one of {sorted(ROLES)}")
            if r["role"] == "edge-agent" and not r.get("name"):
                raise TopologyError(f"{where}.roles[{j}]: an edge-agent role needs a `name`")
    return topo


def units(host):
    out = ["twinmesh-router"]
    for r in host["roles"]:
        if r["role"] == "edge-agent":
            out.append(f"twinmesh-edge-agent@{r['name']}")
        elif r["role"] == "twin-core":
            out.append("twinmesh-twin-core")
        else:
            out.append("twinmesh-registry")
    return out


def plan_install(topo, zenohd):
    cmds = []
    for h in topo["hosts"]:
        ssh, dest = ["ssh", h["ssh"]], h["ssh"]
        env = [f"ROUTER_CONFIG=/etc/twinmesh/router.json5", "ROUTER_ARGS=" + " ".join(shlex.quote(a) for a in h["router"].get("args", []))]
        files = {"router.env": "\n".join(env) + "\n"}
        for r in h["roles"]:
            if r["role"] == "edge-agent":
                files[f"edge-agent-{r['name']}.env"] = f"AGENT_ARGS={r.get('args', '')}\n"
            elif r["role"] == "twin-core":
                files["twin-core.env"] = f"TWIN_ARGS={r.get('args', '')}\n"
        cmds.append(ssh + ["id twinmesh >/dev/null 2>&1 || useradd --system --no-create-home twinmesh; mkdir -p /etc/twinmesh /var/lib/twinmesh && chown twinmesh /var/lib/twinmesh"])
        cmds.append(["scp", zenohd] + [os.path.join(ROOT, "target/release", b) for b in BINARIES] + [f"{dest}:/usr/local/bin/"])
        cmds.append(["scp", os.path.join(HERE, "zenoh", h["router"]["config"]), f"{dest}:/etc/twinmesh/router.json5"])
        cmds.append(["scp", os.path.join(HERE, "zenoh", "client.json5"), f"{dest}:/etc/twinmesh/client.json5"])
        cmds.append(["scp"] + [os.path.join(HERE, "systemd", u) for u in sorted(os.listdir(os.path.join(HERE, "systemd")))] + [f"{dest}:/etc/systemd/system/"])
        for name, text in files.items():
            cmds.append(ssh + [f"cat > /etc/twinmesh/{name} <<'EOF'\n{text}EOF"])
        if any(r["role"] == "registry" for r in h["roles"]):
            cmds.append(["scp", "-r", os.path.join(ROOT, "data/models"), f"{dest}:/var/lib/twinmesh/"])
        cmds.append(ssh + ["systemctl daemon-reload && systemctl enable --now " + " ".join(units(h))])
    return cmds


def plan_unit(topo, action):
    verb = {"start": "start", "stop": "stop", "restart": "restart", "status": "status --no-pager"}[action]
    return [["ssh", h["ssh"], f"systemctl {verb} " + " ".join(units(h))] for h in topo["hosts"]]


def main():
    if len(sys.argv) != 3 or sys.argv[2] not in ("plan", "install", "start", "stop", "restart", "status"):
        print(__doc__, file=sys.stderr)
        return 2
    try:
        topo = load(sys.argv[1])
    except TopologyError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    action = sys.argv[2]
    zenohd = os.environ.get("ZENOHD") or shutil.which("zenohd") or "zenohd"
    cmds = plan_install(topo, zenohd) if action in ("plan", "install") else plan_unit(topo, action)
    if action == "plan":
        for c in cmds:
            print(" ".join(shlex.quote(x) for x in c))
        return 0
    missing = [b for b in BINARIES if not os.path.isfile(os.path.join(ROOT, "target/release", b))]
    if action == "install" and missing:
        print(f"error: target/release lacks {', '.join(missing)}: cargo build --release --workspace --bins", file=sys.stderr)
        return 1
    if action == "install" and not os.path.isfile(zenohd):
        print(f"error: zenohd not found: cargo install zenohd --version {topo.get('zenohd_version', '1.10.2')} --locked (or set ZENOHD)", file=sys.stderr)
        return 1
    for c in cmds:
        print("+", " ".join(shlex.quote(x) for x in c), flush=True)
        if subprocess.run(c, check=False).returncode != 0 and action != "status":
            print(f"error: `{c[0]} {c[1]}` failed; stopping", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
