"""A real ROS 2 node (rclpy on Fast DDS, from PyPI's ROS 2 wheels) for the gateway tests
(tests/tests/ros2.rs). Prints one JSON document per line for what it receives or did.

    ros2_node.py watch --arm jetcobot_1 --mobile jackal_1   # subscribe, print what arrives
    ros2_node.py drive --ns jackal_1 --linear 0.3 --seconds 2 [--bad-first]
    ros2_node.py trajectory --ns jetcobot_1 --to 0,2.3,0,0,0,0 --seconds 3
    ros2_node.py estop --ns jetcobot_1                      # std_srvs/Trigger
    ros2_node.py robot --ns rosbot_1 --seconds 60           # a ROS 2 mobile robot
    ros2_node.py arm --ns rosarm_1 --seconds 60             # a ROS 2 arm (JetCobot joints)
"""

import argparse
import json
import math
import sys
import time

import rclpy
import rclpy.executors
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

LATCHED = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                     reliability=ReliabilityPolicy.RELIABLE)


def say(doc):
    print(json.dumps(doc), flush=True)


def stamp_ns(header):
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


def yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def spin_for(node, seconds, done=lambda: False):
    end = time.monotonic() + seconds
    while time.monotonic() < end and not done():
        rclpy.spin_once(node, timeout_sec=0.05)


def wait_matched(node, publisher, what, timeout=30.0):
    """Until the publisher has a subscriber, and a second more: discovery matches the two
    ends one at a time, and a volatile sample sent before the reader matched the writer is
    not delivered."""
    end = time.monotonic() + timeout
    while publisher.get_subscription_count() == 0:
        if time.monotonic() > end:
            say({"topic": "error", "message": f"no subscriber on {what} within {timeout} s"})
            sys.exit(1)
        rclpy.spin_once(node, timeout_sec=0.05)
    spin_for(node, 1.0)


def watch(node, args):
    for ns in args.arm + args.mobile:
        topic = f"/{ns}/joint_states"
        node.create_subscription(JointState, topic, lambda m, t=topic: say({
            "topic": t, "stamp_ns": stamp_ns(m.header), "name": list(m.name),
            "position": list(m.position), "velocity": list(m.velocity)}), 50)
        topic = f"/{ns}/robot_description"
        node.create_subscription(String, topic, lambda m, t=topic: say({
            "topic": t, "data": m.data}), LATCHED)
    for ns in args.mobile:
        topic = f"/{ns}/odom"
        node.create_subscription(Odometry, topic, lambda m, t=topic: say({
            "topic": t, "stamp_ns": stamp_ns(m.header), "frame_id": m.header.frame_id,
            "child_frame_id": m.child_frame_id, "x": m.pose.pose.position.x,
            "y": m.pose.pose.position.y, "yaw": yaw(m.pose.pose.orientation),
            "linear": m.twist.twist.linear.x, "angular": m.twist.twist.angular.z}), 50)
    node.create_subscription(DiagnosticArray, "/diagnostics", lambda m: say({
        "topic": "/diagnostics", "status": [{
            "level": int.from_bytes(s.level, "little") if isinstance(s.level, bytes) else int(s.level),
            "name": s.name, "message": s.message, "hardware_id": s.hardware_id,
            "values": {kv.key: kv.value for kv in s.values}} for s in m.status]}), 50)
    say({"topic": "ready"})
    spin_for(node, args.seconds)


def drive(node, args):
    pub = node.create_publisher(Twist, f"/{args.ns}/cmd_vel", 10)
    wait_matched(node, pub, f"/{args.ns}/cmd_vel")
    if args.bad_first:
        bad = Twist()
        bad.linear.x = 0.1
        bad.linear.y = 0.5
        pub.publish(bad)
        say({"topic": "sent", "what": "bad cmd_vel (linear.y)"})
    end = time.monotonic() + args.seconds
    n = 0
    while time.monotonic() < end:
        t = Twist()
        t.linear.x = args.linear
        t.angular.z = args.angular
        pub.publish(t)
        n += 1
        spin_for(node, 1.0 / args.rate)
    say({"topic": "sent", "what": "cmd_vel", "count": n})
    spin_for(node, 0.5)


def trajectory(node, args):
    pub = node.create_publisher(JointTrajectory, f"/{args.ns}/joint_trajectory", 10)
    wait_matched(node, pub, f"/{args.ns}/joint_trajectory")
    msg = JointTrajectory()
    msg.joint_names = [f"joint{i + 1}" for i in range(6)]
    goal = [float(v) for v in args.to.split(",")]
    for k in range(1, args.points + 1):
        p = JointTrajectoryPoint()
        p.positions = [g * k / args.points for g in goal]
        t = args.seconds * k / args.points
        p.time_from_start.sec = int(t)
        p.time_from_start.nanosec = int((t - int(t)) * 1e9)
        msg.points.append(p)
    pub.publish(msg)
    say({"topic": "sent", "what": "joint_trajectory", "points": len(msg.points)})
    spin_for(node, 1.0)


def estop(node, args):
    client = node.create_client(Trigger, f"/{args.ns}/estop")
    if not client.wait_for_service(timeout_sec=30.0):
        say({"topic": "error", "message": f"no service /{args.ns}/estop within 30 s"})
        sys.exit(1)
    future = client.call_async(Trigger.Request())
    rclpy.spin_until_future_complete(node, future, timeout_sec=30.0)
    r = future.result()
    say({"topic": "estop", "success": bool(r.success) if r else None,
         "message": r.message if r else "no response"})


def robot(node, args):
    """A ROS 2 mobile robot: four wheel joints and a unicycle base, obeying cmd_vel (a
    command holds 0.5 s, then the base stops)."""
    wheels = ["front_left_wheel", "rear_left_wheel", "front_right_wheel", "rear_right_wheel"]
    radius, track = 0.098, 0.37559
    state = {"x": 0.0, "y": 0.0, "th": 0.0, "v": 0.0, "w": 0.0, "until": 0.0,
             "q": [0.0] * 4}
    js = node.create_publisher(JointState, f"/{args.ns}/joint_states", 10)
    odom = node.create_publisher(Odometry, f"/{args.ns}/odom", 10)

    def on_cmd(m):
        state["v"], state["w"] = m.linear.x, m.angular.z
        state["until"] = time.monotonic() + 0.5
        say({"topic": f"/{args.ns}/cmd_vel", "linear": m.linear.x, "angular": m.angular.z})

    node.create_subscription(Twist, f"/{args.ns}/cmd_vel", on_cmd, 10)
    period = 1.0 / args.rate
    end = time.monotonic() + args.seconds
    say({"topic": "ready"})
    last = time.monotonic()
    while time.monotonic() < end:
        now = time.monotonic()
        dt, last = now - last, now
        v, w = (state["v"], state["w"]) if now < state["until"] else (0.0, 0.0)
        state["th"] += w * dt
        state["x"] += v * math.cos(state["th"]) * dt
        state["y"] += v * math.sin(state["th"]) * dt
        left, right = (v - w * track / 2) / radius, (v + w * track / 2) / radius
        speeds = [left, left, right, right]
        state["q"] = [q + s * dt for q, s in zip(state["q"], speeds)]
        stamp = node.get_clock().now().to_msg()
        j = JointState()
        j.header.stamp = stamp
        j.name = wheels
        j.position = state["q"]
        j.velocity = speeds
        j.effort = [0.0] * 4
        js.publish(j)
        o = Odometry()
        o.header.stamp = stamp
        o.header.frame_id = "odom"
        o.child_frame_id = "base_link"
        o.pose.pose.position.x = state["x"]
        o.pose.pose.position.y = state["y"]
        o.pose.pose.orientation.z = math.sin(state["th"] / 2)
        o.pose.pose.orientation.w = math.cos(state["th"] / 2)
        o.twist.twist.linear.x = v
        o.twist.twist.angular.z = w
        odom.publish(o)
        spin_for(node, max(0.0, period - (time.monotonic() - now)))


def arm(node, args):
    """A ROS 2 arm with the JetCobot's six joints: publishes joint_states at --rate and
    follows each joint_trajectory it gets, linearly between its points."""
    names = [f"joint{i + 1}" for i in range(6)]
    q = [0.0] * 6
    plan = {"t0": 0.0, "points": []}
    js = node.create_publisher(JointState, f"/{args.ns}/joint_states", 10)

    def on_trajectory(m):
        order = [list(m.joint_names).index(n) for n in names]
        pts = [(p.time_from_start.sec + p.time_from_start.nanosec * 1e-9,
                [p.positions[k] for k in order]) for p in m.points]
        plan["t0"], plan["start"], plan["points"] = time.monotonic(), list(q), pts
        say({"topic": f"/{args.ns}/joint_trajectory", "points": len(pts),
             "goal": pts[-1][1] if pts else None})

    node.create_subscription(JointTrajectory, f"/{args.ns}/joint_trajectory", on_trajectory, 10)
    period = 1.0 / args.rate
    end = time.monotonic() + args.seconds
    say({"topic": "ready"})
    while time.monotonic() < end:
        now = time.monotonic()
        if plan["points"]:
            t = now - plan["t0"]
            prev_t, prev_q = 0.0, plan["start"]
            for pt, pq in plan["points"]:
                if t <= pt:
                    f = (t - prev_t) / (pt - prev_t) if pt > prev_t else 1.0
                    q = [a + (b - a) * f for a, b in zip(prev_q, pq)]
                    break
                prev_t, prev_q = pt, pq
            else:
                q = list(plan["points"][-1][1])
                plan["points"] = []
        j = JointState()
        j.header.stamp = node.get_clock().now().to_msg()
        j.name = names
        j.position = q
        j.velocity = [0.0] * 6
        j.effort = [0.0] * 6
        js.publish(j)
        spin_for(node, max(0.0, period - (time.monotonic() - now)))


def main():
    p = argparse.ArgumentParser()
    sub = p.add_subparsers(dest="mode", required=True)
    w = sub.add_parser("watch")
    w.add_argument("--arm", action="append", default=[])
    w.add_argument("--mobile", action="append", default=[])
    w.add_argument("--seconds", type=float, default=120.0)
    d = sub.add_parser("drive")
    d.add_argument("--ns", required=True)
    d.add_argument("--linear", type=float, default=0.3)
    d.add_argument("--angular", type=float, default=0.0)
    d.add_argument("--seconds", type=float, default=2.0)
    d.add_argument("--rate", type=float, default=10.0)
    d.add_argument("--bad-first", action="store_true")
    t = sub.add_parser("trajectory")
    t.add_argument("--ns", required=True)
    t.add_argument("--to", required=True)
    t.add_argument("--seconds", type=float, default=3.0)
    t.add_argument("--points", type=int, default=10)
    e = sub.add_parser("estop")
    e.add_argument("--ns", required=True)
    r = sub.add_parser("robot")
    r.add_argument("--ns", required=True)
    r.add_argument("--seconds", type=float, default=120.0)
    r.add_argument("--rate", type=float, default=50.0)
    a = sub.add_parser("arm")
    a.add_argument("--ns", required=True)
    a.add_argument("--seconds", type=float, default=120.0)
    a.add_argument("--rate", type=float, default=50.0)
    args = p.parse_args()
    rclpy.init()
    node = Node(f"twinmesh_test_{args.mode}")
    try:
        {"watch": watch, "drive": drive, "trajectory": trajectory, "estop": estop,
         "robot": robot, "arm": arm}[args.mode](node, args)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass  # stopped by the test (SIGINT or SIGTERM): rclpy shut itself down
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
