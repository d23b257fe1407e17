#!/usr/bin/env python3
"""The secured mesh: mutual TLS and access control for Twinmesh's zenohd routers and clients.

Identities are the common names (CN) of certificates made by deploy/certs.sh. Rights go by
what a key does, not by the verb: every queryable is one of protocol::space's read-only,
acting or publishing keys (READ_QUERIES, ACT_QUERIES, PUBLISH_QUERIES below; a test checks
these lists against protocol::space), and the roles are

  twin-core             the twin: commands robots (the only client that puts on fleet/*/cmd/**
                        besides maintenance), serves twin/**, writes the learned-state storage
  operator              reads everything, queries the read-only and the acting keys: commands
                        robots only through the twin (execute, drive, estop, twist, ...), so plan,
                        rehearsal and interlocks always apply; puts nothing
  maintenance           the operator's rights, and direct puts on fleet/*/cmd/** (twinctl
                        --direct, logged by twinctl): an e-stop when the twin is down
  analytics             the model registry and trainer: analytics/** (publishing models
                        included); reads the rest, queries the read-only keys
  guest                 read-only (dashboards): subscribes, queries the read-only keys, puts nothing
  edge-<site>           the agents of one edge site: publish only fleet/<site>-*/ telemetry,
                        liveliness and caches, receive only their robots' commands
  router-cloud          the cloud router, as the edge routers' uplink
  router-edge-<site>    an edge router, as seen by the cloud router (same rights as its agents)

Robots of site <s> have ids starting with `<s>-` (a-1, a-wiring, b-jetcobot). Every router
runs with default_permission deny: what is not granted is refused (a refused put or query is
dropped by the router). Every router also drops any data message larger than 4 MiB (Zenoh's
low-pass filter), as the codec does. The twin's services are reached on the cloud router: an
edge router forwards only its site's telemetry to the cloud, never a query to the twin.

  secure.py tls    --certs DIR --identity NAME        the transport/link/tls section (mTLS)
  secure.py acl    cloud --sites a,b                  the cloud router's access_control
  secure.py acl    edge --site a                      an edge router's access_control
  secure.py filter                                    the low_pass_filter (size limit)
  secure.py keys                                      the queryables by what they do, and the
                                                      put rights (what the test checks)
  secure.py router cloud|edge ... --certs DIR         the three above as zenohd --cfg options,
                                                      one per line
  secure.py client --certs DIR --identity NAME --connect tls/HOST:PORT [--out FILE]
                                                      a complete client config for a binary
                                                      (--zenoh-config FILE)
  secure.py compose [--out deploy/compose.secure]     what deploy/compose.yaml mounts: the
                                                      certificates (deploy/certs.sh), and per
                                                      service a directory with its own keys and
                                                      its router.args or client.json5

Each prints JSON (valid JSON5) on stdout. A router is started as
    mapfile -t opts < <(deploy/secure.py router edge --site a --certs /etc/twinmesh/certs)
    zenohd -c deploy/zenoh/router-edge.json5 "${opts[@]}" -e tls/<cloud>:7447
"""

import argparse
import json
import os
import re
import sys

ALL = ["put", "delete", "declare_subscriber", "query", "declare_queryable", "reply",
       "liveliness_token", "declare_liveliness_subscriber", "liveliness_query"]
READ = ["declare_subscriber", "query", "declare_liveliness_subscriber", "liveliness_query"]
# Reading what is published: subscriptions and liveliness, no query (queries go by key below).
SUBSCRIBE = ["declare_subscriber", "declare_liveliness_subscriber", "liveliness_query"]
# What a reading client receives: samples, replies, the queryables and tokens it may find.
ANSWERS = ["put", "delete", "reply", "declare_queryable", "liveliness_token"]
MAX_DOCUMENT_BYTES = 4 << 20
# `**` never matches a verbatim chunk (`@...`): the advanced publishers' `<key>/@adv/...`,
# the twin's `twin/@core/...` and its learned state `twin/@learned/...` (kept by the cloud
# router's storage) are named explicitly.
EVERY_KEY = ["**", "**/@adv/**", "twin/@core/**", "twin/@learned/**"]

# The queryables by what they do, as protocol::space says (Access::Read, Act, Publish).
# tests/tests/security.rs checks these lists against protocol::space and tries every role on
# every acting key through real routers.
READ_QUERIES = [
    "twin/*/state",
    "twin/*/fk",
    "twin/*/ik",
    "twin/*/history/*",
    "twin/*/diagnosis",             # the latest diagnosis (also published)
    "twin/@core/*/stats",
    "analytics/models/*/latest",
    "analytics/models/*/v$*",       # a model by version
    "twin/@learned/*/*",            # the twin's learned state, from the cloud router's storage
    "fleet/*/telemetry/*/@adv/**",  # the edge agents' telemetry caches (recovery)
    "robots/*/index",               # the robot models the nodes serve (index, then files)
    "robots/*/files/**",
]
ACT_QUERIES = [
    "twin/*/plan",                  # published on twin/<robot>/plans and recorded
    "twin/*/rehearse",
    "twin/*/execute",
    "twin/*/drive",
    "twin/*/wire",
    "twin/*/clamp",
    "twin/*/estop",
    "twin/*/twist",
    "twin/*/gripper",
    "twin/*/mode",
    "twin/*/fault",
    "twin/@core/*/reset",           # the stats' counters reset
]
PUBLISH_QUERIES = ["analytics/models/*/publish"]
# Robot commands: twin-core and maintenance put them, nobody else.
COMMANDS = ["fleet/*/cmd/**"]
# What twin-core puts, declares and answers besides the commands: its outputs
# (twin/<robot>/plans, task, alarms, diagnosis), its services and their advanced publishers'
# caches, its stats and membership, the learned-state storage, the robot models it serves.
TWIN_OWN = ["twin/**", "twin/**/@adv/**", "twin/@core/**", "twin/@learned/**", "robots/**"]
TWIN_CORE = ["twin-core"]
OPERATORS = ["operator"]
MAINTENANCE = ["maintenance"]


class Error(Exception):
    pass


def site_name(s):
    if not re.fullmatch(r"[a-z0-9][a-z0-9_]*", s or ""):
        raise Error(f"site `{s}`: use lower-case letters, digits and _ (robot ids then start with `{s}-`)")
    return s


def tls(certs, identity):
    """The mTLS section: this identity's key and certificate for connecting (and, for a
    router, listening), the CA for verifying the other side, and a certificate required of
    every peer (enable_mtls). Only routers listen: a client identity's certificate has no
    serverAuth (deploy/certs.sh), so it could not serve TLS anyway."""
    def path(name):
        p = os.path.abspath(os.path.join(certs, name))
        if not os.path.isfile(p):
            raise Error(f"{p} missing: make it with deploy/certs.sh {certs} {identity}")
        return p
    key, pem = path(f"{identity}.key"), path(f"{identity}.pem")
    out = {
        "root_ca_certificate": path("ca.pem"),
        "connect_private_key": key,
        "connect_certificate": pem,
        "enable_mtls": True,
        "verify_name_on_connect": True,
    }
    if identity.startswith("router-"):
        out["listen_private_key"] = key
        out["listen_certificate"] = pem
    return out


def rule(rid, messages, flows, key_exprs):
    return {"id": rid, "permission": "allow", "flows": flows, "messages": messages,
            "key_exprs": key_exprs}


def site_rules(s):
    """What an edge site's agents (or its router) may do, and what may reach them. Zenoh's
    wildcards never match verbatim chunks such as `@adv` (the advanced publishers' caches,
    heartbeats and tokens live under `<key>/@adv/...`): those keys are listed explicitly."""
    own = f"fleet/{s}-$*"
    adv = f"{own}/telemetry/*/@adv/**"
    return [
        # Telemetry of the site's own robots (and the caches' heartbeats), their liveliness
        # tokens, the advanced publishers' caches (queryables and their replies), and the
        # command subscribers.
        rule(f"site-{s}-publish", ["put", "delete"], ["ingress"], [f"{own}/telemetry/**", adv]),
        rule(f"site-{s}-tokens", ["liveliness_token"], ["ingress"], [f"{own}/**", adv]),
        rule(f"site-{s}-caches", ["declare_queryable", "reply"], ["ingress"], [f"{own}/**", adv]),
        rule(f"site-{s}-commands-in", ["declare_subscriber"], ["ingress"], [f"{own}/cmd/**"]),
        # The robot models the site's agents run, served to a twin that lacks one (the twin
        # checks the folder's hash and refuses another model under a name it knows).
        rule(f"site-{s}-models", ["declare_queryable", "reply"], ["ingress"], ["robots/**"]),
        # Their commands go down; the twin's subscriptions, recovery queries and liveliness
        # interest are announced to the site (agents wait for the twin's telemetry subscriber
        # before they publish).
        rule(f"site-{s}-commands-out", ["put"], ["egress"], [f"{own}/cmd/**"]),
        rule(f"site-{s}-interest", READ, ["egress"], ["fleet/**", "fleet/**/@adv/**", "robots/**"]),
    ]


def base_acl():
    """The clients' roles, the same at every router: twin-core, operator, maintenance,
    analytics, guest (the edges' rules are per site: site_rules)."""
    rules = [
        rule("everything", ALL, ["ingress", "egress"], EVERY_KEY),
        # twin-core: commands, its own keys, reads everything; receives everything.
        rule("twin-commands", ["put", "delete"], ["ingress"], COMMANDS),
        rule("twin-own", ["put", "delete", "declare_queryable", "reply", "liveliness_token"],
             ["ingress"], TWIN_OWN),
        rule("read-everything", READ, ["ingress"], EVERY_KEY),
        rule("receive-everything", ALL, ["egress"], EVERY_KEY),
        # Every reading role: subscriptions and liveliness anywhere, queries of the read-only
        # keys, and what answers them.
        rule("subscribe", SUBSCRIBE, ["ingress"], EVERY_KEY),
        rule("query-read", ["query"], ["ingress"], READ_QUERIES),
        rule("read-answers", ANSWERS, ["egress"], EVERY_KEY),
        # The commanding roles query the acting keys; analytics publishes models.
        rule("query-act", ["query"], ["ingress"], ACT_QUERIES),
        rule("analytics-own", ALL, ["ingress", "egress"], ["analytics/**"]),
        # maintenance: direct commands (and the command subscribers' declarations, so that
        # its publishers find the robots).
        rule("direct-commands", ["put", "delete"], ["ingress"], COMMANDS),
        rule("direct-commands-matching", ["declare_subscriber"], ["egress"], COMMANDS),
    ]
    subjects = [
        {"id": "twin", "cert_common_names": TWIN_CORE},
        {"id": "operators", "cert_common_names": OPERATORS},
        {"id": "maintenance", "cert_common_names": MAINTENANCE},
        {"id": "analytics", "cert_common_names": ["analytics"]},
        {"id": "guests", "cert_common_names": ["guest"]},
    ]
    reading = ["subscribe", "query-read", "read-answers"]
    policies = [
        {"rules": ["twin-commands", "twin-own", "read-everything", "receive-everything"],
         "subjects": ["twin"]},
        {"rules": reading + ["query-act"], "subjects": ["operators"]},
        {"rules": reading + ["query-act", "direct-commands", "direct-commands-matching"],
         "subjects": ["maintenance"]},
        {"rules": reading + ["analytics-own"], "subjects": ["analytics"]},
        {"rules": reading, "subjects": ["guests"]},
    ]
    return rules, subjects, policies


def rights():
    """What every role may do, by kind of key (what `secure.py keys` prints)."""
    return {
        "read_queries": READ_QUERIES,
        "act_queries": ACT_QUERIES,
        "publish_queries": PUBLISH_QUERIES,
        "commands": COMMANDS,
        "twin_own": TWIN_OWN,
        "edge_telemetry": site_rules("<site>")[0]["key_exprs"],
        "roles": {
            "twin-core": {"query": ["**"], "put": COMMANDS + TWIN_OWN},
            "operator": {"query": READ_QUERIES + ACT_QUERIES, "put": []},
            "maintenance": {"query": READ_QUERIES + ACT_QUERIES, "put": COMMANDS},
            "analytics": {"query": READ_QUERIES + ["analytics/**"], "put": ["analytics/**"]},
            "guest": {"query": READ_QUERIES, "put": []},
            "edge-<site>": {"query": [], "put": site_rules("<site>")[0]["key_exprs"]},
        },
    }


def acl(role, sites=None, site=None):
    rules, subjects, policies = base_acl()
    if role == "cloud":
        if not sites:
            raise Error("acl cloud needs --sites (e.g. a,b)")
        for s in sites:
            rules += site_rules(s)
            subjects.append({"id": f"site-{s}", "cert_common_names": [f"router-edge-{s}", f"edge-{s}"]})
            policies.append({"rules": [r["id"] for r in site_rules(s)], "subjects": [f"site-{s}"]})
    elif role == "edge":
        if not site:
            raise Error("acl edge needs --site (e.g. a)")
        rules += site_rules(site)
        # The uplink: the cloud router forwards only what its own rules let through.
        subjects.append({"id": "uplink", "cert_common_names": ["router-cloud"]})
        policies.append({"rules": ["everything"], "subjects": ["uplink"]})
        subjects.append({"id": f"site-{site}", "cert_common_names": [f"edge-{site}"]})
        policies.append({"rules": [r["id"] for r in site_rules(site)], "subjects": [f"site-{site}"]})
    else:
        raise Error(f"acl role `{role}`: cloud or edge")
    return {"enabled": True, "default_permission": "deny", "rules": rules,
            "subjects": subjects, "policies": policies}


def size_filter():
    return [{"id": "max-document", "flows": ["ingress"], "messages": ["put", "delete", "query", "reply"],
             "key_exprs": ["**"], "size_limit": MAX_DOCUMENT_BYTES}]


def router_options(role, certs, sites=None, site=None):
    identity = "router-cloud" if role == "cloud" else f"router-edge-{site}"
    opts = {
        "transport/link/tls": tls(certs, identity),
        "access_control": acl(role, sites=sites, site=site),
        "low_pass_filter": size_filter(),
    }
    return [f"--cfg={k}:{json.dumps(v, separators=(',', ':'))}" for k, v in opts.items()]


def client(certs, identity, connect):
    if not connect.startswith("tls/"):
        raise Error(f"--connect {connect}: a secured mesh is reached over tls/<host>:<port>")
    return {
        "mode": "client",
        "connect": {"endpoints": [connect]},
        "scouting": {"multicast": {"enabled": False}},
        "timestamping": {"enabled": {"router": True, "peer": True, "client": True}},
        "transport": {"link": {"tls": tls(certs, identity)}},
    }


# deploy/compose.yaml's services: (service, identity, what it is). Routers: (role, site,
# arguments); clients: the router service they connect to. Service names are the routers'
# DNS names on the compose networks, which their certificates carry (deploy/certs.sh makes
# DNS name = identity).
COMPOSE_UID = 10001  # the image's `twinmesh` user (deploy/Dockerfile)
COMPOSE_SITE = "a"
COMPOSE_ROUTERS = [
    ("router-cloud", "router-cloud", "cloud", None, ["-l", "tls/0.0.0.0:7447"]),
    ("router-edge-a", "router-edge-a", "edge", "a", ["-l", "tls/0.0.0.0:7447", "-e", "tls/router-cloud:7447"]),
]
COMPOSE_CLIENTS = [
    ("twin-core", "twin-core", "router-cloud"),
    ("registry", "analytics", "router-cloud"),
    ("twinctl", "operator", "router-cloud"),
    ("twinctl-maintenance", "maintenance", "router-cloud"),
    ("agents", "edge-a", "router-edge-a"),
]
IN_CONTAINER = "/etc/twinmesh/certs"


def compose(out):
    """Writes deploy/compose.yaml's mounts into `out`: `out/ca/` (the CA and every identity,
    from deploy/certs.sh; reused when present) and `out/<service>/` with the CA, the service's
    own key and certificate, and its router.args (one zenohd argument per line, for
    twinmesh-router) or client.json5, naming the paths the container sees
    (/etc/twinmesh/certs). Keys are 0600 in 0700 directories; as root they are given to the
    image's user (uid 10001), otherwise the command that does it is printed."""
    import shutil
    import subprocess
    here = os.path.dirname(os.path.abspath(__file__))
    ca = os.path.join(out, "ca")
    idents = [r[1] for r in COMPOSE_ROUTERS] + [c[1] for c in COMPOSE_CLIENTS]
    missing = [i for i in idents if not os.path.isfile(os.path.join(ca, f"{i}.pem"))]
    if missing:
        subprocess.run([os.path.join(here, "certs.sh"), ca] + missing, check=True, stdout=subprocess.DEVNULL)
    sites = [COMPOSE_SITE]

    def service_dir(name, ident):
        d = os.path.join(out, name)
        os.makedirs(d, exist_ok=True)
        os.chmod(d, 0o700)
        for f in ("ca.pem", f"{ident}.pem", f"{ident}.key"):
            shutil.copy(os.path.join(ca, f), os.path.join(d, f))
        os.chmod(os.path.join(d, f"{ident}.key"), 0o600)
        return d, os.path.abspath(d)

    for name, ident, role, site, args in COMPOSE_ROUTERS:
        d, local = service_dir(name, ident)
        opts = router_options(role, d, sites=sites if role == "cloud" else None, site=site)
        with open(os.path.join(d, "router.args"), "w") as f:
            f.write("\n".join(args + [o.replace(local, IN_CONTAINER) for o in opts]) + "\n")
    for name, ident, router in COMPOSE_CLIENTS:
        d, local = service_dir(name, ident)
        conf = client(d, ident, f"tls/{router}:7447")
        with open(os.path.join(d, "client.json5"), "w") as f:
            f.write(json.dumps(conf, indent=2).replace(local, IN_CONTAINER) + "\n")
    names = [r[0] for r in COMPOSE_ROUTERS] + [c[0] for c in COMPOSE_CLIENTS]
    if os.geteuid() == 0:
        for name in names:
            for root, dirs, files in os.walk(os.path.join(out, name)):
                for x in [root] + [os.path.join(root, f) for f in files]:
                    os.chown(x, COMPOSE_UID, COMPOSE_UID)
        print(f"{out}: {len(names)} services' keys, owned by uid {COMPOSE_UID} (the image's twinmesh)")
    else:
        print(f"{out}: {len(names)} services' keys; the containers run as uid {COMPOSE_UID}: "
              f"sudo chown -R {COMPOSE_UID}:{COMPOSE_UID} " + " ".join(os.path.join(out, n) for n in names))


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("tls")
    t.add_argument("--certs", required=True)
    t.add_argument("--identity", required=True)
    a = sub.add_parser("acl")
    a.add_argument("role", choices=["cloud", "edge"])
    a.add_argument("--sites", default="")
    a.add_argument("--site", default="")
    sub.add_parser("filter")
    sub.add_parser("keys")
    r = sub.add_parser("router")
    r.add_argument("role", choices=["cloud", "edge"])
    r.add_argument("--certs", required=True)
    r.add_argument("--sites", default="")
    r.add_argument("--site", default="")
    c = sub.add_parser("client")
    c.add_argument("--certs", required=True)
    c.add_argument("--identity", required=True)
    c.add_argument("--connect", required=True)
    c.add_argument("--out")
    m = sub.add_parser("compose")
    m.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "compose.secure"))
    args = p.parse_args(argv)
    if args.cmd == "compose":
        compose(args.out)
        return 0
    sites = [site_name(s) for s in args.sites.split(",") if s] if hasattr(args, "sites") else None
    site = site_name(args.site) if getattr(args, "site", "") else None
    if args.cmd == "tls":
        out = tls(args.certs, args.identity)
    elif args.cmd == "acl":
        out = acl(args.role, sites=sites, site=site)
    elif args.cmd == "filter":
        out = size_filter()
    elif args.cmd == "keys":
        out = rights()
    elif args.cmd == "router":
        if args.role == "edge" and not site:
            raise Error("router edge needs --site")
        print("\n".join(router_options(args.role, args.certs, sites, site)))
        return 0
    else:
        out = client(args.certs, args.identity, args.connect)
        if args.out:
            with open(args.out, "w") as f:
                json.dump(out, f, indent=2)
            return 0
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except Error as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(1)
