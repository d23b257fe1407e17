#!/usr/bin/env python3
"""A client of the Foxglove WebSocket protocol (v1, subprotocol `foxglove.sdk.v1`), written
against the published protocol with the `websockets` package (not our code): it connects,
subscribes to every advertised channel whose topic starts with a prefix, and decodes each
message with the schema the server advertised (mcap-protobuf-support's decoder).

Usage: foxglove_ws_client.py URL [--prefix derived/] [--seconds S]
Prints one JSON document: {"server": serverInfo name, "schemas": {topic: [schema name,
schema encoding, message encoding]}, "sdk_schemas": {topic: the advertised schema is the
Python foxglove-sdk's}, "counts": {topic: n}, "first"/"last": {topic: message},
"entities": {scene topic: every entity id}, "logs": {log topic: every message's text}}.
"""
import asyncio
import base64
import json
import struct
import sys

import foxglove.messages
from google.protobuf.json_format import MessageToDict
from mcap.records import Schema
from mcap_protobuf.decoder import DecoderFactory
from websockets.asyncio.client import connect

MESSAGE_DATA = 0x01


def sdk_schema(name):
    cls = getattr(foxglove.messages, name.removeprefix("foxglove."), None)
    return bytes(cls.get_schema().data) if cls else None


async def run(url, prefix, seconds):
    out = {"server": None, "schemas": {}, "sdk_schemas": {}, "counts": {}, "first": {}, "last": {},
           "entities": {}, "logs": {}}
    decoders, by_sub, next_sub = DecoderFactory(), {}, 1
    async with connect(url, subprotocols=["foxglove.sdk.v1"], max_size=None) as ws:
        loop = asyncio.get_running_loop()
        deadline = loop.time() + seconds
        while (left := deadline - loop.time()) > 0:
            try:
                frame = await asyncio.wait_for(ws.recv(), left)
            except asyncio.TimeoutError:
                break
            if isinstance(frame, str):
                msg = json.loads(frame)
                if msg["op"] == "serverInfo":
                    out["server"] = msg.get("name")
                elif msg["op"] == "advertise":
                    subs = []
                    for ch in msg["channels"]:
                        if not ch["topic"].startswith(prefix):
                            continue
                        data = base64.b64decode(ch["schema"])
                        schema = Schema(id=ch["id"], name=ch["schemaName"],
                                        encoding=ch.get("schemaEncoding", ""), data=data)
                        out["schemas"][ch["topic"]] = [ch["schemaName"], schema.encoding, ch["encoding"]]
                        out["sdk_schemas"][ch["topic"]] = data == sdk_schema(ch["schemaName"])
                        decode = decoders.decoder_for(ch["encoding"], schema)
                        by_sub[next_sub] = (ch["topic"], ch["schemaName"], decode)
                        subs.append({"id": next_sub, "channelId": ch["id"]})
                        next_sub += 1
                    if subs:
                        await ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
                continue
            if frame[0] != MESSAGE_DATA:
                continue
            sub, _log_time = struct.unpack_from("<IQ", frame, 1)
            topic, name, decode = by_sub[sub]
            doc = MessageToDict(decode(frame[13:]), preserving_proto_field_name=True)
            out["counts"][topic] = out["counts"].get(topic, 0) + 1
            out["first"].setdefault(topic, doc)
            out["last"][topic] = doc
            if name == "foxglove.SceneUpdate":
                ids = set(out["entities"].get(topic, []))
                ids.update(e.get("id", "") for e in doc.get("entities", []))
                out["entities"][topic] = sorted(ids)
            if name == "foxglove.Log":
                out["logs"].setdefault(topic, []).append(doc.get("message", ""))
    print(json.dumps(out))


def main():
    args = sys.argv[1:]
    url = args[0]
    prefix = args[args.index("--prefix") + 1] if "--prefix" in args else "derived/"
    seconds = float(args[args.index("--seconds") + 1]) if "--seconds" in args else 10.0
    asyncio.run(run(url, prefix, seconds))


if __name__ == "__main__":
    main()
