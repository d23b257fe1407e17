"""What an unauthorised or misbehaving session tries against the secured mesh (the security
test runs it with the real Python eclipse-zenoh client).

    python3 intruder.py <zenoh client config> <action> [robot]

actions:
  estop <robot>        put e-stops on fleet/<robot>/cmd/estop for 1 s
  spoof <robot>        put 50 JointState documents for <robot> (jetcobot joints, seq from 10**9)
  garbage <robot>      put malformed payloads on fleet/<robot>/telemetry/joints
  oversized <robot>    put one 6 MiB payload on fleet/<robot>/telemetry/joints
  poison <robot>       put a servo model with a 10 s lag on twin/@learned/<robot>/servo-model
                       (what the robot's next twin owner would rehearse with)
  twist <robot>        put 0.5 m/s twists on fleet/<robot>/cmd/twist for 1 s (a direct command)
  drive <robot>        ask the twin to drive <robot> to (1, 1) (a get on twin/<robot>/drive)
  publish <name>       publish a model (a get on analytics/models/<name>/publish)
Prints `opened` once the session is open and `done` at the end; a session the router refuses
prints `open failed: ...` and exits 3. A get prints `reply` when anything answered (a
document or an error) and `no reply` when nothing did (the router dropped it).
"""

import json
import sys
import time

import zenoh


def joint_state(robot, seq):
    return {"schema": "twinmesh.joint_state", "version": 1,
            "header": {"robot": robot, "kind": "jetcobot", "seq": seq, "tick": seq,
                       "stamp_ns": time.time_ns()},
            "names": ["joint1", "joint2", "joint3", "joint4", "joint5", "joint6"],
            "position": [1.0] * 6, "velocity": [0.0] * 6, "effort": [0.0] * 6}


def main():
    config, action = sys.argv[1], sys.argv[2]
    robot = sys.argv[3] if len(sys.argv) > 3 else "a-1"
    conf = zenoh.Config.from_file(config)
    try:
        session = zenoh.open(conf)
    except Exception as e:  # noqa: BLE001 - any refusal is the answer
        print(f"open failed: {e}", flush=True)
        sys.exit(3)
    print("opened", flush=True)
    json_enc = zenoh.Encoding.APPLICATION_JSON
    with session as s:
        if action == "estop":
            stop = {"schema": "twinmesh.estop", "version": 1,
                    "header": {"issuer": "intruder", "stamp_ns": time.time_ns()},
                    "engage": True, "reason": "intruder"}
            for _ in range(20):
                s.put(f"fleet/{robot}/cmd/estop", json.dumps(stop), encoding=json_enc)
                time.sleep(0.05)
        elif action == "spoof":
            for i in range(50):
                s.put(f"fleet/{robot}/telemetry/joints", json.dumps(joint_state(robot, 10**9 + i)),
                      encoding=json_enc)
                time.sleep(0.02)
        elif action == "garbage":
            for payload in [b"{{{ not json", b"\xff\xfe\x00", b"[1,2,3]",
                            json.dumps({"schema": "twinmesh.joint_state", "version": 99}).encode()]:
                s.put(f"fleet/{robot}/telemetry/joints", payload, encoding=json_enc)
                time.sleep(0.05)
        elif action == "oversized":
            doc = joint_state(robot, 2 * 10**9)
            doc["names"] = ["x" * (6 << 20)]
            s.put(f"fleet/{robot}/telemetry/joints", json.dumps(doc), encoding=json_enc)
            time.sleep(0.5)
        elif action == "poison":
            doc = {"schema": "twinmesh.learned_servo_model", "version": 1, "robot": robot,
                   "model": {"lag_s": 10.0, "feedforward": 0.0, "dead_time_s": 0.9},
                   "trajectory_id": "intruder", "estimated_ns": time.time_ns(),
                   "instance": "intruder"}
            s.put(f"twin/@learned/{robot}/servo-model", json.dumps(doc), encoding=json_enc)
        elif action == "twist":
            for _ in range(20):
                twist = {"schema": "twinmesh.twist", "version": 1,
                         "header": {"issuer": "intruder", "stamp_ns": time.time_ns()},
                         "linear": 0.5, "angular": 0.0, "timeout_s": 0.2}
                s.put(f"fleet/{robot}/cmd/twist", json.dumps(twist), encoding=json_enc)
                time.sleep(0.05)
        elif action in ("drive", "publish"):
            if action == "drive":
                key = f"twin/{robot}/drive"
                req = {"schema": "twinmesh.drive_request", "version": 1, "goal_m": [1.0, 1.0]}
            else:
                key = f"analytics/models/{robot}/publish"
                req = {"schema": "twinmesh.model", "version": 1}
            answered = False
            for reply in s.get(key, payload=json.dumps(req), encoding=json_enc, timeout=5.0):
                answered = True
                print(f"reply: {reply.ok.payload.to_string() if reply.ok else reply.err.payload.to_string()}"[:300],
                      flush=True)
            if not answered:
                print("no reply", flush=True)
        else:
            print(f"unknown action {action}", flush=True)
            sys.exit(2)
        time.sleep(0.3)
    print("done", flush=True)


if __name__ == "__main__":
    main()
