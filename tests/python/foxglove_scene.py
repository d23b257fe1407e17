#!/usr/bin/env python3
"""The 3D scene of a recording as Foxglove's 3D panel assembles it, from the derived channels.

Usage: foxglove_scene.py [--robot R] [--at-ns T] FILE...

Reads every `derived/<robot>/scene` and `derived/<robot>/paths` message (`foxglove.SceneUpdate`:
entities added or replaced by id, deletions applied) and every `derived/<robot>/frames` message
(`foxglove.FrameTransforms`: the latest transform of each child frame), up to log time T
(default: the end), with the Python `mcap` library and `mcap-protobuf-support` (decoded from
the file's own schemas, not by our code). With --robot, only that robot's channels.

Prints one JSON document: {"at_ns", "entities": [SceneEntity as protobuf JSON, bytes in
base64], "frames": {child frame: FrameTransform as protobuf JSON}, "messages": n}.
"""
import argparse
import json

from google.protobuf.json_format import MessageToDict
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory


def main():
    p = argparse.ArgumentParser()
    p.add_argument("files", nargs="+")
    p.add_argument("--robot")
    p.add_argument("--at-ns", type=int)
    a = p.parse_args()
    prefix = f"derived/{a.robot}/" if a.robot else "derived/"
    entities, frames, messages, at = {}, {}, 0, 0
    decoders = DecoderFactory()
    for path in a.files:
        with open(path, "rb") as f:
            for schema, channel, message in make_reader(f).iter_messages(log_time_order=True):
                topic = channel.topic
                if not topic.startswith(prefix) or channel.message_encoding != "protobuf":
                    continue
                if a.at_ns is not None and message.log_time > a.at_ns:
                    continue
                kind = topic.rsplit("/", 1)[-1]
                if kind not in ("scene", "paths", "frames"):
                    continue
                doc = MessageToDict(decoders.decoder_for("protobuf", schema)(message.data),
                                    preserving_proto_field_name=True)
                messages += 1
                at = max(at, message.log_time)
                if kind == "frames":
                    for t in doc.get("transforms", []):
                        frames[t["child_frame_id"]] = t
                    continue
                for d in doc.get("deletions", []):
                    if d.get("type") == "ALL":
                        entities.clear()
                    else:
                        entities.pop(d.get("id", ""), None)
                for e in doc.get("entities", []):
                    entities[e.get("id", "")] = e
    print(json.dumps({"at_ns": at, "entities": list(entities.values()), "frames": frames,
                      "messages": messages}))


if __name__ == "__main__":
    main()
