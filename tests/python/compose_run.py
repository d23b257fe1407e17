#!/usr/bin/env python3
"""Runs deploy/compose.yaml's services without a container engine, as close to `docker compose
up` as one machine allows, to show that the secured compose mesh works: the commands, the
environment and the mounted files of the compose file, the keys and configs of
`deploy/secure.py compose`, the service names as the hosts the routers' certificates are
verified against.

Run it in a fresh network and mount namespace (`unshare --net --mount`): it brings up `lo`,
gives each service an address 127.0.1.<n>, and binds a hosts file naming the services over
/etc/hosts (visible to this namespace only). What a container would see at a path, each
process is given by rewriting the path: /etc/twinmesh/certs is the service's own directory of
the compose output, /etc/twinmesh/<file>.json5 the image's copy of deploy/zenoh, volumes are
directories under the state directory, and a listener on 0.0.0.0 is the service's own
address (the containers' networks give each its own). Then every service of the default
profile starts in compose's dependency order; the `twinctl` service (profile tools) is run
as `docker compose run --rm twinctl ...` would: the robots online, an e-stop and its release.

    compose_run.py --compose deploy/compose.yaml --secure DIR --bin target/debug \
        --zenohd PATH --plugins DIR --state DIR
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def order(services):
    """Compose's start order: every service after what it depends on."""
    done, out = set(), []

    def visit(name):
        if name in done:
            return
        for dep in services[name].get("depends_on", []):
            visit(dep)
        done.add(name)
        out.append(name)

    for name in services:
        visit(name)
    return out


class Service:
    def __init__(self, name, spec, addr, args, state):
        self.name, self.spec, self.addr, self.args, self.state = name, spec, addr, args, state
        self.mounts = {}
        for v in spec.get("volumes", []):
            src, dst = v.split(":")[:2]
            if src.startswith("./"):
                # A bind mount, relative to the compose file: ./compose.secure/<service>.
                if not src.startswith("./compose.secure/"):
                    raise SystemExit(f"{name}: bind mount {src} is not under ./compose.secure")
                self.mounts[dst] = os.path.join(args.secure, src[len("./compose.secure/"):])
            else:
                self.mounts[dst] = os.path.join(state, "volumes", src)
                os.makedirs(self.mounts[dst], exist_ok=True)
                # A new named volume starts with the image's files at its path: the models
                # (the Dockerfile's COPY data/models/).
                if dst == "/var/lib/twinmesh/models" and not os.listdir(self.mounts[dst]):
                    shutil.copytree(os.path.join(ROOT, "data/models"), self.mounts[dst], dirs_exist_ok=True)
        for dst, src in self.mounts.items():
            if not os.path.isdir(src):
                raise SystemExit(f"{name}: {src} (mounted at {dst}) missing: run deploy/secure.py compose")

    def path(self, p):
        """The host path of a container path."""
        for dst, src in sorted(self.mounts.items(), key=lambda kv: -len(kv[0])):
            if p == dst or p.startswith(dst + "/"):
                return src + p[len(dst):]
        m = re.fullmatch(r"/etc/twinmesh/([\w.-]+\.json5)", p)
        if m:  # the image's COPY deploy/zenoh/ /etc/twinmesh/
            return os.path.join(ROOT, "deploy/zenoh", m.group(1))
        return p

    def rewrite(self, text):
        """Container paths and wildcard listeners in a file's or argument's text."""
        text = re.sub(r"/etc/twinmesh/certs/[\w.-]+", lambda m: self.path(m.group(0)), text)
        return text.replace("0.0.0.0:", f"{self.addr}:")

    def command(self):
        words = list(self.spec.get("entrypoint", [])) + list(self.spec.get("command", []))
        env = dict(os.environ)
        for e in self.spec.get("environment", []):
            k, _, v = e.partition("=")
            if v:
                env[k] = self.rewrite(self.path(v))
        run = os.path.join(self.state, "run", self.name)
        os.makedirs(run, exist_ok=True)
        # The files the process reads, with the paths it would see rewritten.
        if "ROUTER_ARGS" in env:
            with open(env["ROUTER_ARGS"]) as f:
                text = self.rewrite(f.read())
            env["ROUTER_ARGS"] = os.path.join(run, "router.args")
            with open(env["ROUTER_ARGS"], "w") as f:
                f.write(text)
        if "ROUTER_CONFIG" in env:
            env["ROUTER_CONFIG"] = self.path(env["ROUTER_CONFIG"])
        out = []
        for w in words:
            p = self.path(w)
            if p.endswith("client.json5") and os.path.isfile(p):
                with open(p) as f:
                    text = self.rewrite(f.read())
                p = os.path.join(run, "client.json5")
                with open(p, "w") as f:
                    f.write(text)
            out.append(self.rewrite(p))
        if out[0] == "twinmesh-router":
            out[0] = os.path.join(ROOT, "deploy/systemd/twinmesh-router")
            env["ZENOHD"] = self.args.zenohd
            # The image's zenohd finds the storage plugins in /usr/local/lib.
            with open(env["ROUTER_ARGS"], "a") as f:
                f.write(f'--cfg=plugins_loading/search_dirs:["{self.args.plugins}"]\n')
        else:
            out[0] = os.path.join(self.args.bin, out[0])
        env["RUST_LOG"] = "info,zenoh=warn"
        return out, env


def main():
    p = argparse.ArgumentParser()
    for a in ("compose", "secure", "bin", "zenohd", "plugins", "state"):
        p.add_argument(f"--{a}", required=True)
    args = p.parse_args()
    with open(args.compose) as f:
        compose = yaml.safe_load(f)
    services = compose["services"]
    names = order(services)
    addrs = {n: f"127.0.1.{i + 1}" for i, n in enumerate(names)}
    os.makedirs(os.path.join(args.state, "logs"), exist_ok=True)

    subprocess.run(["ip", "link", "set", "lo", "up"], check=True)
    hosts = os.path.join(args.state, "hosts")
    with open(hosts, "w") as f:
        f.write("127.0.0.1 localhost\n" + "".join(f"{a} {n}\n" for n, a in addrs.items()))
    subprocess.run(["mount", "--make-rprivate", "/"], check=True)
    subprocess.run(["mount", "--bind", hosts, "/etc/hosts"], check=True)

    procs = []
    failed = False
    try:
        for name in names:
            spec = services[name]
            if spec.get("profiles"):
                continue
            cmd, env = Service(name, spec, addrs[name], args, args.state).command()
            log = open(os.path.join(args.state, "logs", f"{name}.log"), "w")
            print(f"start {name} ({addrs[name]}): {' '.join(os.path.basename(c) if i == 0 else c for i, c in enumerate(cmd[:6]))} ...", flush=True)
            procs.append((name, subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT)))
            time.sleep(1.0 if "router" in name else 0.2)

        def twinctl(*words):
            spec = dict(services["twinctl"])
            spec["command"] = list(words)
            cmd, env = Service("twinctl", spec, addrs["twinctl"], args, args.state).command()
            return subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=60)

        online, deadline = 0, time.time() + 60
        while time.time() < deadline:
            r = twinctl("--json", "robots")
            if r.returncode == 0:
                rows = [json.loads(line) for line in r.stdout.splitlines() if line.strip()]
                rows = rows[0] if len(rows) == 1 and isinstance(rows[0], list) else rows
                online = sum(1 for row in rows if row.get("online"))
                if online >= 5:
                    break
            time.sleep(0.5)
        print(f"robots online through the compose mesh: {online}")
        failed |= online < 5
        r = twinctl("--json", "estop", "a-1", "--timeout-ms", "20000")
        print(f"twinctl estop a-1: exit {r.returncode} {r.stdout.strip()[:160]}{r.stderr.strip()[:300]}")
        failed |= r.returncode != 0
        r = twinctl("estop", "a-1", "--release", "--timeout-ms", "20000")
        print(f"twinctl estop a-1 --release: exit {r.returncode}")
        failed |= r.returncode != 0
        for name, proc in procs:
            if proc.poll() is not None:
                print(f"{name} exited ({proc.returncode}): {args.state}/logs/{name}.log")
                failed = True
    finally:
        for _, proc in procs:
            proc.terminate()
        for _, proc in procs:
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
    print("compose mesh: " + ("FAILED" if failed else "ok"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
