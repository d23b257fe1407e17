#!/usr/bin/env python3
"""The secured mesh: mutual TLS and access control for Twinmesh's zenohd routers and clients.

Identities are the common names (CN) of certificates made by deploy/certs.sh:

  twin-core, operator   may command robots (put on fleet/*/cmd/**) and read everything
  analytics             the model registry and trainer: analytics/** only, reads the rest
  edge-<site>           the agents of one edge site: publish only fleet/<site>-*/ telemetry,
                        liveliness and caches, receive only their robots' commands
  router-cloud          the cloud router, as the edge routers' uplink
  router-edge-<site>    an edge router, as seen by the cloud router (same rights as its agents)
  guest                 read-only (dashboards): subscribe and query, never put

Robots of site <s> have ids starting with `<s>-` (a-1, a-wiring, b-jetcobot). Every router
runs with default_permission deny: what is not granted is refused. Every router also drops
any data message larger than 4 MiB (Zenoh's low-pass filter), as the codec does.

  secure.py tls    --certs DIR --identity NAME        the transport/link/tls section (mTLS)
  secure.py acl    cloud --sites a,b                  the cloud router's access_control
  secure.py acl    edge --site a                      an edge router's access_control
  secure.py filter                                    the low_pass_filter (size limit)
  secure.py router cloud|edge ... --certs DIR         the three above as zenohd --cfg options,
                                                      one per line
  secure.py client --certs DIR --identity NAME --connect tls/HOST:PORT [--out FILE]
                                                      a complete client config for a binary
                                                      (--zenoh-config FILE)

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
MAX_DOCUMENT_BYTES = 4 << 20
# `**` never matches a verbatim chunk (`@...`): the advanced publishers' `<key>/@adv/...`,
# the twin's `twin/@core/...` and its learned state `twin/@learned/...` (kept by the cloud
# router's storage) are named explicitly.
EVERY_KEY = ["**", "**/@adv/**", "twin/@core/**", "twin/@learned/**"]
COMMANDERS = ["twin-core", "operator"]


class Error(Exception):
    pass


def site_name(s):
    if not re.fullmatch(r"[a-z0-9][a-z0-9_]*", s or ""):
        raise Error(f"site `{s}`: use lower-case letters, digits and _ (robot ids then start with `{s}-`)")
    return s


def tls(certs, identity):
    """The mTLS section: this identity's key and certificate for both listening and
    connecting, the CA for verifying the other side, and a certificate required of every
    peer (enable_mtls)."""
    def path(name):
        p = os.path.abspath(os.path.join(certs, name))
        if not os.path.isfile(p):
            raise Error(f"{p} missing: make it with deploy/certs.sh {certs} {identity}")
        return p
    key, pem = path(f"{identity}.key"), path(f"{identity}.pem")
    return {
        "root_ca_certificate": path("ca.pem"),
        "listen_private_key": key,
        "listen_certificate": pem,
        "connect_private_key": key,
        "connect_certificate": pem,
        "enable_mtls": True,
        "verify_name_on_connect": True,
    }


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
        # Their commands go down; the twin's subscriptions, recovery queries and liveliness
        # interest are announced to the site (agents wait for the twin's telemetry subscriber
        # before they publish).
        rule(f"site-{s}-commands-out", ["put"], ["egress"], [f"{own}/cmd/**"]),
        rule(f"site-{s}-interest", READ, ["egress"], ["fleet/**", "fleet/**/@adv/**"]),
    ]


def base_acl():
    rules = [
        rule("everything", ALL, ["ingress", "egress"], EVERY_KEY),
        rule("read", READ, ["ingress"], EVERY_KEY),
        rule("read-answers", ["put", "delete", "reply", "declare_queryable", "liveliness_token"], ["egress"], EVERY_KEY),
        rule("analytics-own", ALL, ["ingress", "egress"], ["analytics/**"]),
    ]
    subjects = [
        {"id": "commanders", "cert_common_names": COMMANDERS},
        {"id": "analytics", "cert_common_names": ["analytics"]},
        {"id": "guests", "cert_common_names": ["guest"]},
    ]
    policies = [
        {"rules": ["everything"], "subjects": ["commanders"]},
        {"rules": ["analytics-own", "read", "read-answers"], "subjects": ["analytics"]},
        {"rules": ["read", "read-answers"], "subjects": ["guests"]},
    ]
    return rules, subjects, policies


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
    args = p.parse_args(argv)
    sites = [site_name(s) for s in args.sites.split(",") if s] if hasattr(args, "sites") else None
    site = site_name(args.site) if getattr(args, "site", "") else None
    if args.cmd == "tls":
        out = tls(args.certs, args.identity)
    elif args.cmd == "acl":
        out = acl(args.role, sites=sites, site=site)
    elif args.cmd == "filter":
        out = size_filter()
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
