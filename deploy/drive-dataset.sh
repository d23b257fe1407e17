#!/usr/bin/env bash
# Seed 001's drive-fault data set, reproduced in one command: an emulated fleet of 40 jackals
# (edge-agent, seed 1) on this machine, the schedule of 3,000 bench episodes (seed 1) collected
# through Zenoh by cloud-analytics, the fleet stopped again. The episodes restart the emulators'
# physics from their own seeds and the windows are taken by the samples' episode and tick, so
# the files are the same byte for byte on every run; the script compares their SHA-256 with
# the ones recorded in data/drive-faults-full.sha256 (OUT is the output directory).
#
#   deploy/drive-dataset.sh            collect into OUT (default: data), then check the hashes
#   deploy/drive-dataset.sh --record   collect, then record the hashes (after a physics change)
#
# Binaries from BIN (default: target/release). About 7 minutes on a 2-core machine.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-target/release}
OUT=${OUT:-data}
ROBOTS=${ROBOTS:-40}
PORT=${PORT:-7601}
record=0
[[ ${1:-} == --record ]] && record=1
for b in edge-agent cloud-analytics; do
  [[ -x $BIN/$b ]] || { echo "$BIN/$b not found: cargo build --release --workspace" >&2; exit 2; }
done
log=$(mktemp -d)
"$BIN/edge-agent" --kind jackal --robot jb --count "$ROBOTS" --seed 1 \
  --listen "tcp/127.0.0.1:$PORT" >"$log/fleet.log" 2>&1 &
fleet=$!
trap 'kill $fleet 2>/dev/null; wait $fleet 2>/dev/null || true' EXIT
for _ in $(seq 100); do
  grep -q "listening on tcp/127.0.0.1:$PORT" "$log/fleet.log" && break
  kill -0 $fleet 2>/dev/null || { cat "$log/fleet.log" >&2; exit 1; }
  sleep 0.1
done
"$BIN/cloud-analytics" --connect "tcp/127.0.0.1:$PORT" dataset collect drive-faults \
  --robot jb --count "$ROBOTS" --seed 1 --dir "$OUT"
sums=$(cd "$OUT" && sha256sum drive-faults.csv drive-faults.raw)
if ((record)); then
  echo "$sums" >data/drive-faults-full.sha256
  echo "recorded in data/drive-faults-full.sha256:"
  echo "$sums"
elif diff <(echo "$sums") data/drive-faults-full.sha256; then
  echo "byte for byte the recorded data set:"
  echo "$sums"
else
  echo "the files differ from data/drive-faults-full.sha256 (above)" >&2
  exit 1
fi
