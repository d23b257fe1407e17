"""Gets twin/*/state with the Python eclipse-zenoh client (not Twinmesh code) and prints a
JSON summary: one entry per reply with its key, encoding and decoded document fields.

Usage: python3 get_states.py tcp/127.0.0.1:<port>
"""
import json
import sys

import zenoh


def main() -> int:
    endpoint = sys.argv[1]
    conf = zenoh.Config()
    conf.insert_json5("mode", '"client"')
    conf.insert_json5("connect/endpoints", json.dumps([endpoint]))
    conf.insert_json5("scouting/multicast/enabled", "false")
    out = []
    with zenoh.open(conf) as session:
        for reply in session.get("twin/*/state", timeout=5.0):
            if reply.ok is None:
                out.append({"error": reply.err.payload.to_string()})
                continue
            sample = reply.ok
            doc = json.loads(sample.payload.to_string())
            out.append(
                {
                    "key": str(sample.key_expr),
                    "encoding": str(sample.encoding),
                    "schema": doc["schema"],
                    "version": doc["version"],
                    "robot": doc["robot"],
                    "kind": doc["kind"],
                    "online": doc["online"],
                    "joint_names": doc["joints"]["names"],
                    "positions": doc["joints"]["position"],
                    "pose": doc.get("pose"),
                }
            )
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
