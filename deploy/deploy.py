#!/usr/bin/env python3
"""Runs Twinmesh's roles on the hosts of a topology file, over ssh, as systemd units.

    deploy/deploy.py <topology.json> plan       print every command, run nothing
    deploy/deploy.py <topology.json> install    copy binaries, configs and units; enable and start
    deploy/deploy.py <topology.json> start|stop|restart|status

With `"secure": true` in the topology (the example has it) every link is mutual TLS and the
routers run the default-deny access control of deploy/secure.py: `plan` and `install` first
make the certificates on this machine (deploy/certs.sh into `<topology>.certs/`, reused when
present): one per router (`router-cloud`, `router-edge-<site>`, with the addresses of its
`-l` endpoints and ssh host), `twin-core`, `operator`, `maintenance`, `analytics`, `edge-<site>` per edge
site. Each host gets only its own keys, the CA, its router's TLS/ACL/size-limit options
(/etc/twinmesh/router.args, one argument per line) and a client config per identity it runs
(/etc/twinmesh/client-<identity>.json5). An edge host names its `site` (robot ids `<site>-*`).

Binaries come from target/release (cargo build --release --workspace --bins; TWINMESH_BIN
overrides the directory) and zenohd from
`cargo install zenohd --version <zenohd_version> --locked` on this machine (its path: ZENOHD,
else `which zenohd`). Each host gets /usr/local/bin/{zenohd,edge-agent,twin-core,
cloud-analytics,twinctl,twinmesh-router}, /etc/twinmesh/{router.json5,router.args,client*.json5,
*.env} and the units of deploy/systemd, run as the user `twinmesh`. The host of the cloud
router also gets zenohd's storage manager and filesystem backend in /usr/local/lib (from
deploy/zenoh-plugins.sh, which puts them in ~/.zenoh/lib; ZENOH_PLUGINS_DIR overrides): the
storage of the twin's learned state, on disk in /var/lib/twinmesh/storage.

ssh and scp run with the user's own ssh configuration; TWINMESH_SSH_CONFIG names another
(`-F <file>`: keys, users, host-key policy). deploy/local-hosts.sh deploy runs this script
against three systemd hosts in network namespaces with such a file.
"""
import json
import re
import os
import shlex
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BINARIES = ["edge-agent", "twin-core", "cloud-analytics", "twinctl"]
BIN = os.environ.get("TWINMESH_BIN") or os.path.join(ROOT, "target/release")
# zenohd's storage manager and filesystem backend for the cloud router (deploy/zenoh-plugins.sh).
PLUGIN_LIBS = ["libzenoh_plugin_storage_manager.so", "libzenoh_backend_fs.so"]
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
        if topo.get("secure") and h["router"].get("config") == "router-edge.json5":
            site = h.get("site")
            if not isinstance(site, str) or not site.isidentifier() or site != site.lower():
                raise TopologyError(f"{where}.site: an edge host of a secure topology names its site (e.g. \"a\": robots a-*)")
            for j, r in enumerate(h["roles"]):
                ids = r.get("args", "")
                if r.get("role") == "edge-agent" and f"--robot {site}-" not in ids and f"--robot {site} " not in ids + " ":
                    raise TopologyError(f"{where}.roles[{j}].args: robots of site `{site}` must be named `{site}-...` (--robot {site} or --robot {site}-<name>)")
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


def is_edge(h):
    return h["router"]["config"] == "router-edge.json5"


def identities(h):
    """The certificate identities a host runs: its router's, then its roles'."""
    router = f"router-edge-{h['site']}" if is_edge(h) else "router-cloud"
    roles = []
    for r in h["roles"]:
        ident = {"twin-core": "twin-core", "registry": "analytics"}.get(r["role"]) or f"edge-{h['site']}"
        if ident not in roles:
            roles.append(ident)
    if not is_edge(h):
        # twinctl on the cloud host: the operator's (through the twin), and maintenance's
        # (direct commands: an e-stop with the twin down).
        roles += ["operator", "maintenance"]
    return router, roles


def addresses(h):
    """The router's own addresses, for its certificate: its -l endpoints' hosts and the ssh host."""
    out = []
    args = h["router"].get("args", [])
    for flag, value in zip(args, args[1:]):
        if flag == "-l":
            host = value.split("/", 1)[-1].rsplit(":", 1)[0]
            out.append(host)
    ssh_host = h["ssh"].split("@")[-1]
    out.append(ssh_host)
    return [a for a in dict.fromkeys(out) if re.fullmatch(r"[0-9.]+|[0-9a-fA-F:]+", a)]


def make_certs(topo, certs):
    """deploy/certs.sh for every identity of the topology (the CA is reused when present)."""
    specs = []
    for h in topo["hosts"]:
        router, roles = identities(h)
        ips = addresses(h)
        specs.append(router + ("=" + ",".join(ips) if ips else ""))
        specs.extend(r for r in roles if r not in specs)
    specs = list(dict.fromkeys(specs))
    missing = [s for s in specs if not os.path.isfile(os.path.join(certs, s.split("=")[0] + ".pem"))]
    if missing:
        subprocess.run([os.path.join(HERE, "certs.sh"), certs] + missing, check=True, stdout=subprocess.DEVNULL)


def secure_files(topo, h, certs):
    """Router args and client configs of one host, with the paths the host will see."""
    sys.path.insert(0, HERE)
    import secure  # noqa: E402 - deploy/secure.py, next to this file
    remote = "/etc/twinmesh/certs"
    router, roles = identities(h)
    # The options name the certificate paths on the host: build them against a local copy
    # laid out like /etc/twinmesh/certs, then rewrite the directory.
    sites = sorted(x["site"] for x in topo["hosts"] if is_edge(x))
    if is_edge(h):
        opts = secure.router_options("edge", certs, site=h["site"])
    else:
        opts = secure.router_options("cloud", certs, sites=sites)
    local = os.path.abspath(certs)
    # `-l` replaces the config's listeners: the host's own clients reach the router on loopback.
    args = h["router"].get("args", []) + ["-l", "tls/127.0.0.1:7447"]
    files = {"router.args": "\n".join(args + [o.replace(local, remote) for o in opts]) + "\n"}
    for ident in roles:
        conf = secure.client(certs, ident, "tls/127.0.0.1:7447")
        files[f"client-{ident}.json5"] = json.dumps(conf, indent=2).replace(local, remote) + "\n"
    keys = [os.path.join(certs, "ca.pem")] + [os.path.join(certs, f"{i}.{ext}") for i in [router] + roles for ext in ("pem", "key")]
    return files, keys


def plugins_dir():
    return os.environ.get("ZENOH_PLUGINS_DIR") or os.path.expanduser("~/.zenoh/lib")


def ssh_opts():
    """`-F <file>` when TWINMESH_SSH_CONFIG names an ssh configuration."""
    cfg = os.environ.get("TWINMESH_SSH_CONFIG")
    return ["-F", cfg] if cfg else []


def plan_install(topo, zenohd, certs=None, plugins=None):
    plugins = plugins or plugins_dir()
    cmds = []
    for h in topo["hosts"]:
        ssh, scp, dest = ["ssh"] + ssh_opts() + [h["ssh"]], ["scp"] + ssh_opts(), h["ssh"]
        files = {"router.env": "ROUTER_CONFIG=/etc/twinmesh/router.json5\n"}
        keys = []
        if topo.get("secure"):
            extra, keys = secure_files(topo, h, certs)
            files.update(extra)
        else:
            files["router.args"] = "\n".join(h["router"].get("args", [])) + "\n"
        def client_flag(ident):
            return f"/etc/twinmesh/client-{ident}.json5" if topo.get("secure") else "/etc/twinmesh/client.json5"
        for r in h["roles"]:
            if r["role"] == "edge-agent":
                files[f"edge-agent-{r['name']}.env"] = f"CLIENT_CONFIG={client_flag('edge-' + str(h.get('site')))}\nAGENT_ARGS={r.get('args', '')}\n"
            elif r["role"] == "twin-core":
                files["twin-core.env"] = f"CLIENT_CONFIG={client_flag('twin-core')}\nTWIN_ARGS={r.get('args', '')}\n"
            else:
                files["registry.env"] = f"CLIENT_CONFIG={client_flag('analytics')}\n"
        cmds.append(ssh + ["id twinmesh >/dev/null 2>&1 || useradd --system --no-create-home twinmesh; mkdir -p /etc/twinmesh /var/lib/twinmesh && chown twinmesh /var/lib/twinmesh"])
        cmds.append(scp + [zenohd, os.path.join(HERE, "systemd", "twinmesh-router")] + [os.path.join(BIN, b) for b in BINARIES] + [f"{dest}:/usr/local/bin/"])
        if h["router"]["config"] == "router-cloud.json5":
            # The cloud router's storage of the twin's learned state: zenohd's storage manager
            # and filesystem backend (in /usr/local/lib, one of zenohd's plugin directories),
            # its files in /var/lib/twinmesh/storage.
            cmds.append(scp + [os.path.join(plugins, lib) for lib in PLUGIN_LIBS] + [f"{dest}:/usr/local/lib/"])
            files["router.env"] += "ZENOH_BACKEND_FS_ROOT=/var/lib/twinmesh/storage\n"
        if keys:
            cmds.append(ssh + ["mkdir -p /etc/twinmesh/certs && chown twinmesh /etc/twinmesh/certs && chmod 700 /etc/twinmesh/certs"])
            cmds.append(scp + keys + [f"{dest}:/etc/twinmesh/certs/"])
            # The services run as `twinmesh`: their keys are its own and nobody else's (the
            # directory is 0700), the certificates readable.
            cmds.append(ssh + ["chown twinmesh /etc/twinmesh/certs/* && chmod 600 /etc/twinmesh/certs/*.key && chmod 644 /etc/twinmesh/certs/*.pem"])
        cmds.append(scp + [os.path.join(HERE, "zenoh", h["router"]["config"]), f"{dest}:/etc/twinmesh/router.json5"])
        cmds.append(scp + [os.path.join(HERE, "zenoh", "client.json5"), f"{dest}:/etc/twinmesh/client.json5"])
        cmds.append(scp + [os.path.join(HERE, "systemd", u) for u in sorted(os.listdir(os.path.join(HERE, "systemd"))) if u.endswith(".service")] + [f"{dest}:/etc/systemd/system/"])
        for name, text in files.items():
            cmds.append(ssh + [f"cat > /etc/twinmesh/{name} <<'EOF'\n{text}EOF"])
        if any(r["role"] == "registry" for r in h["roles"]):
            cmds.append(scp + ["-r", os.path.join(ROOT, "data/models"), f"{dest}:/var/lib/twinmesh/"])
            # The registry deploys new models into it: the service's own.
            cmds.append(ssh + ["chown -R twinmesh /var/lib/twinmesh/models"])
        cmds.append(ssh + ["systemctl daemon-reload && systemctl enable --now " + " ".join(units(h))])
    return cmds


def plan_unit(topo, action):
    verb = {"start": "start", "stop": "stop", "restart": "restart", "status": "status --no-pager"}[action]
    return [["ssh"] + ssh_opts() + [h["ssh"], f"systemctl {verb} " + " ".join(units(h))] for h in topo["hosts"]]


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
    certs = os.path.splitext(os.path.abspath(sys.argv[1]))[0] + ".certs"
    if action in ("plan", "install") and topo.get("secure"):
        make_certs(topo, certs)
        print(f"# certificates in {certs}", file=sys.stderr)
    cmds = plan_install(topo, zenohd, certs) if action in ("plan", "install") else plan_unit(topo, action)
    if action == "plan":
        for c in cmds:
            print(" ".join(shlex.quote(x) for x in c))
        return 0
    missing = [b for b in BINARIES if not os.path.isfile(os.path.join(BIN, b))]
    if action == "install" and missing:
        print(f"error: {BIN} lacks {', '.join(missing)}: cargo build --release --workspace --bins", file=sys.stderr)
        return 1
    if action == "install" and not os.path.isfile(zenohd):
        print(f"error: zenohd not found: cargo install zenohd --version {topo.get('zenohd_version', '1.10.2')} --locked (or set ZENOHD)", file=sys.stderr)
        return 1
    missing = [lib for lib in PLUGIN_LIBS if not os.path.isfile(os.path.join(plugins_dir(), lib))]
    if action == "install" and missing:
        print(f"error: {plugins_dir()} lacks {', '.join(missing)}: deploy/zenoh-plugins.sh (or set ZENOH_PLUGINS_DIR)", file=sys.stderr)
        return 1
    for c in cmds:
        print("+", " ".join(shlex.quote(x) for x in c), flush=True)
        if subprocess.run(c, check=False).returncode != 0 and action != "status":
            print(f"error: `{c[0]} {c[1]}` failed; stopping", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
