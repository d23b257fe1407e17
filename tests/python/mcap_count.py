#!/usr/bin/env python3
"""Counts the messages per topic of MCAP files with the Python `mcap` library (not our code).

Usage: mcap_count.py [--stream] FILE...  Prints one JSON document:
{"topics": {topic: count}, "schemas": {topic: [schema name, schema encoding, message encoding]},
 "seq": {topic: [smallest, largest header.seq]} (telemetry), "first": {derived topic: its first
 message}, "files": n, "summary": bool per
 file, "json_ok": every payload parsed as JSON}.
With --stream the files are read as a stream (NonSeekingReader: no summary needed, as for a
file whose writer was killed) and reading stops cleanly at a truncated record.
"""
import json
import sys

from mcap.exceptions import McapError
from mcap.reader import NonSeekingReader, make_reader


def main():
    args = sys.argv[1:]
    stream = "--stream" in args
    files = [a for a in args if a != "--stream"]
    topics, schemas, seqs, summaries, json_ok = {}, {}, {}, [], True
    first = {}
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
                    try:
                        doc = json.loads(message.data)
                    except ValueError:
                        json_ok = False
                        continue
                    if channel.topic.startswith("derived/") and channel.topic not in first:
                        first[channel.topic] = doc
                    seq = doc.get("header", {}).get("seq") if isinstance(doc, dict) else None
                    if isinstance(seq, int):
                        lo, hi = seqs.get(channel.topic, [seq, seq])
                        seqs[channel.topic] = [min(lo, seq), max(hi, seq)]
            except (McapError, EOFError, ValueError) as e:
                if not stream:
                    raise
                print(f"stopped at a truncated record: {type(e).__name__}: {e}", file=sys.stderr)
    print(json.dumps({"topics": topics, "schemas": schemas, "seq": seqs, "first": first, "files": len(files),
                      "summary": summaries, "json_ok": json_ok}))


if __name__ == "__main__":
    main()
