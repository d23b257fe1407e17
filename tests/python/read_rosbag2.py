"""Reads a rosbag2 bag written by `twin-core --record-profile ros2` with two third-party
readers, rosbags (its AnyReader over the bag directory and metadata.yaml) and
mcap-ros2-support (each MCAP file by its ros2msg schemas), and prints what each decoded as
one JSON document: per reader, per topic the message count and the last message's fields
the test checks.

    read_rosbag2.py <bag directory>
"""

import json
import sys
from pathlib import Path

from mcap_ros2.reader import read_ros2_messages
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore


def fields(topic, msg):
    if topic.endswith("/joint_states"):
        return {"name": list(msg.name), "position": [float(x) for x in msg.position],
                "stamp_ns": msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec}
    if topic.endswith("/robot_description"):
        return {"data": msg.data}
    if topic.endswith("/odom"):
        return {"frame_id": msg.header.frame_id, "child_frame_id": msg.child_frame_id,
                "x": msg.pose.pose.position.x, "y": msg.pose.pose.position.y}
    if topic in ("/tf", "/tf_static"):
        return {"transforms": [[t.header.frame_id, t.child_frame_id] for t in msg.transforms]}
    if topic == "/diagnostics":
        return {"status": [{"name": s.name, "message": s.message,
                            "values": {kv.key: kv.value for kv in s.values}} for s in msg.status]}
    return {}


def summarise(pairs):
    out = {}
    for topic, msg in pairs:
        t = out.setdefault(topic, {"count": 0, "codes": []})
        t["count"] += 1
        t["last"] = fields(topic, msg)
        if topic == "/diagnostics":
            t["codes"] += [{kv.key: kv.value for kv in s.values}.get("code") for s in msg.status]
    return out


def with_rosbags(bag):
    store = get_typestore(Stores.ROS2_KILTED)
    with AnyReader([bag], default_typestore=store) as reader:
        types = {c.topic: c.msgtype for c in reader.connections}
        pairs = [(c.topic, reader.deserialize(raw, c.msgtype)) for c, _, raw in reader.messages()]
    return types, summarise(pairs)


def with_mcap_ros2(bag):
    pairs = []
    for f in sorted(bag.glob("*.mcap")):
        for m in read_ros2_messages(str(f)):
            pairs.append((m.channel.topic, m.ros_msg))
    return summarise(pairs)


def main():
    bag = Path(sys.argv[1])
    types, rosbags = with_rosbags(bag)
    print(json.dumps({"types": types, "rosbags": rosbags, "mcap_ros2": with_mcap_ros2(bag),
                      "files": len(list(bag.glob("*.mcap")))}))


if __name__ == "__main__":
    main()
