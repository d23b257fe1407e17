"""The subscribing side of `twinctl bench ros2`: in one process, an rclpy node (Fast DDS)
subscribed to every bench robot's /<ns>/joint_states from the twin's ROS 2 gateway, and an
eclipse-zenoh subscriber on the same robots' telemetry (fleet/*/telemetry/joints, what the
twin mirrors). For each message: latency = receive time - the telemetry's emission stamp
(ROS: header.stamp, which the gateway sets to it; Zenoh: header.stamp_ns), on this machine's
clock. Prints one JSON document: per side the count, rate and latency quantiles.

    ros2_probe.py --prefix bench_arm --robots 100 --endpoint tcp/127.0.0.1:7447 --seconds 20
"""

import argparse
import json
import threading
import time

import rclpy
import zenoh
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState


def quantiles(v):
    if not v:
        return {"count": 0}
    v = sorted(v)
    q = lambda p: v[min(len(v) - 1, round((len(v) - 1) * p))]
    return {"count": len(v), "p50_ms": q(0.5) / 1e6, "p99_ms": q(0.99) / 1e6,
            "max_ms": v[-1] / 1e6, "mean_ms": sum(v) / len(v) / 1e6}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--prefix", required=True)
    p.add_argument("--robots", type=int, required=True)
    p.add_argument("--endpoint", required=True)
    p.add_argument("--warmup", type=float, default=3.0)
    p.add_argument("--seconds", type=float, default=20.0)
    a = p.parse_args()

    lock = threading.Lock()
    ros, zen = [], []
    measuring = threading.Event()

    conf = zenoh.Config()
    conf.insert_json5("connect/endpoints", json.dumps([a.endpoint]))
    conf.insert_json5("scouting/multicast/enabled", "false")
    session = zenoh.open(conf)

    def on_zenoh(sample):
        now = time.time_ns()
        if not measuring.is_set():
            return
        doc = json.loads(bytes(sample.payload))
        with lock:
            zen.append(now - doc["header"]["stamp_ns"])

    robot_key = a.prefix.replace("_", "-")
    sub = session.declare_subscriber(f"fleet/{robot_key}-$*/telemetry/joints", on_zenoh)

    rclpy.init()
    node = Node("twinmesh_bench_probe")
    qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)

    def on_ros(m):
        now = time.time_ns()
        if measuring.is_set():
            ros.append(now - (m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec))

    for k in range(1, a.robots + 1):
        node.create_subscription(JointState, f"/{a.prefix}_{k}/joint_states", on_ros, qos)

    def spin_until(t):
        while time.monotonic() < t:
            rclpy.spin_once(node, timeout_sec=0.05)

    spin_until(time.monotonic() + a.warmup)
    measuring.set()
    t0 = time.monotonic()
    spin_until(t0 + a.seconds)
    measuring.clear()
    elapsed = time.monotonic() - t0
    with lock:
        z = list(zen)
    out = {"seconds": elapsed,
           "ros2": dict(quantiles(ros), rate_per_s=len(ros) / elapsed),
           "zenoh": dict(quantiles(z), rate_per_s=len(z) / elapsed)}
    print(json.dumps(out), flush=True)
    sub.undeclare()
    session.close()
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
