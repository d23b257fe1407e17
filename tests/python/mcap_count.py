#!/usr/bin/env python3
"""Counts the messages per topic of MCAP files with the Python `mcap` library (not our code).

Usage: mcap_count.py [--stream] FILE...  Prints one JSON document:
{"topics": {topic: count}, "schemas": {topic: [schema name, schema encoding, message encoding]},
 "seq": {topic: [smallest, largest header.seq]} (telemetry), "first"/"last": {derived topic: its
 first/last message}, "entities": {derived scene topic: every entity id}, "logs": {derived log topic: every message's text}, "sdk_schemas": {derived
 topic: whether the file's schema is byte for byte the Python foxglove-sdk's}, "files": n,
 "summary": bool per file, "json_ok": every JSON payload parsed}.
The derived channels (protobuf) are decoded by mcap-protobuf-support from the file's own
schemas, not by our code.
With --stream the files are read as a stream (NonSeekingReader: no summary needed, as for a
file whose writer was killed) and reading stops cleanly at a truncated record.
"""
import json
import sys

import foxglove.messages
from google.protobuf.json_format import MessageToDict
from mcap.exceptions import McapError
from mcap.reader import NonSeekingReader, make_reader
from mcap_protobuf.decoder import DecoderFactory


def sdk_schema(name):
    """The foxglove-sdk's schema bytes of `foxglove.<Type>`."""
    cls = getattr(foxglove.messages, name.removeprefix("foxglove."), None)
    return bytes(cls.get_schema().data) if cls else None


def main():
    args = sys.argv[1:]
    stream = "--stream" in args
    files = [a for a in args if a != "--stream"]
    topics, schemas, seqs, summaries, json_ok = {}, {}, {}, [], True
    first, last, logs, sdk, entities = {}, {}, {}, {}, {}
    decoders = DecoderFactory()
    for path in files:
        with open(path, "rb") as f:
            reader = NonSeekingReader(f) if stream else make_reader(f)
            if not stream:
                summaries.append(reader.get_summary() is not None)
            try:
                for schema, channel, message in reader.iter_messages(log_time_order=False):
                    topics[channel.topic] = topics.get(channel.topic, 0) + 1
                    schemas[channel.topic] = [schema.name if schema else None,
                                              schema.encoding if schema else None,
                                              channel.message_encoding]
                    if channel.message_encoding == "protobuf":
                        decode = decoders.decoder_for(channel.message_encoding, schema)
                        doc = MessageToDict(decode(message.data), preserving_proto_field_name=True)
                        if channel.topic not in sdk:
                            sdk[channel.topic] = bytes(schema.data) == sdk_schema(schema.name)
                        first.setdefault(channel.topic, doc)
                        last[channel.topic] = doc
                        if schema.name == "foxglove.SceneUpdate":
                            ids = entities.setdefault(channel.topic, set())
                            ids.update(e.get("id", "") for e in doc.get("entities", []))
                        if schema.name == "foxglove.Log":
                            logs.setdefault(channel.topic, []).append(doc.get("message", ""))
                        continue
                    try:
                        doc = json.loads(message.data)
                    except ValueError:
                        json_ok = False
                        continue
                    seq = doc.get("header", {}).get("seq") if isinstance(doc, dict) else None
                    if isinstance(seq, int):
                        lo, hi = seqs.get(channel.topic, [seq, seq])
                        seqs[channel.topic] = [min(lo, seq), max(hi, seq)]
            except (McapError, EOFError, ValueError) as e:
                if not stream:
                    raise
                print(f"stopped at a truncated record: {type(e).__name__}: {e}", file=sys.stderr)
    print(json.dumps({"topics": topics, "schemas": schemas, "seq": seqs, "first": first, "last": last,
                      "logs": logs, "sdk_schemas": sdk,
                      "entities": {t: sorted(ids) for t, ids in entities.items()}, "files": len(files), "summary": summaries,
                      "json_ok": json_ok}))


if __name__ == "__main__":
    main()
