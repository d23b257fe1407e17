#!/usr/bin/env bash
# The Twinmesh demo: builds everything, then starts on this machine, in Zenoh peer mode with
# no router, a twin-core (recording the mesh to demo-logs/recording and serving the web HMI on
# http://127.0.0.1:8080/), one emulated robot of each kind (wiring7-1, jackal-1, jetcobot-1,
# ur5-1)
# and the model registry serving the committed GA-BP and PSO-BP models (data/models, copied to
# demo-logs/models so that publishing in the demo leaves the repository alone). Ctrl-C stops
# everything. Logs go to demo-logs/.
set -euo pipefail
cd "$(dirname "$0")"

PORT="${TWINMESH_PORT:-7447}"
EP="tcp/127.0.0.1:${PORT}"
HTTP_PORT="${TWINMESH_HTTP_PORT:-8080}"
BIN=target/release
LOGS=demo-logs

echo "==> building (cargo build --release --workspace; the first build takes several minutes)"
cargo build --release --workspace --bins

if (exec 3<>"/dev/tcp/127.0.0.1/${PORT}") 2>/dev/null; then
    echo "error: something already listens on 127.0.0.1:${PORT}; stop it or run TWINMESH_PORT=<port> ./demo.sh" >&2
    exit 1
fi
if (exec 3<>"/dev/tcp/127.0.0.1/${HTTP_PORT}") 2>/dev/null; then
    echo "error: something already listens on 127.0.0.1:${HTTP_PORT}; stop it or run TWINMESH_HTTP_PORT=<port> ./demo.sh" >&2
    exit 1
fi

mkdir -p "$LOGS"
pids=()
cleanup() {
    trap - EXIT INT TERM
    echo
    echo "==> stopping the demo"
    kill "${pids[@]}" 2>/dev/null || true
    wait 2>/dev/null || true
}
trap cleanup EXIT INT TERM

"$BIN/twin-core" --listen "$EP" --http "127.0.0.1:${HTTP_PORT}" --record "$LOGS/recording" >"$LOGS/twin-core.log" 2>&1 &
pids+=($!)
for kind in wiring7 jackal jetcobot ur5; do
    "$BIN/edge-agent" --kind "$kind" --robot "${kind}-1" --connect "$EP" >"$LOGS/${kind}-1.log" 2>&1 &
    pids+=($!)
done

rm -rf "$LOGS/models" && cp -r data/models "$LOGS/models"
"$BIN/cloud-analytics" --connect "$EP" registry --dir "$LOGS/models" >"$LOGS/registry.log" 2>&1 &
pids+=($!)

CTL=("$BIN/twinctl" --connect "$EP")
for _ in $(seq 1 100); do
    n=$("${CTL[@]}" --json robots 2>/dev/null | grep -c '"online":true,.*"status":{"mode"' || true)
    [ "$n" -ge 4 ] && break
    sleep 0.1
done

echo
echo "==> Twinmesh is running: twin-core on ${EP}, four emulated robots, the model registry, peer mode, no router"
echo "==> Web HMI: http://127.0.0.1:${HTTP_PORT}/   (3D twin, charts, alarms, controls; recording to ${LOGS}/recording)"
"${CTL[@]}" robots
cat <<TXT

Try, in another terminal (twinctl connects to ${EP}; pass --connect to change that):

  $BIN/twinctl robots                          # every mirrored robot
  $BIN/twinctl state wiring7-1                 # the full mirrored state of one robot
  $BIN/twinctl watch jetcobot-1                # follow it live (Ctrl-C to stop)
  $BIN/twinctl execute jetcobot-1 --goal-joints 0.5,-0.3,0.4,0.2,0.1,0.3   # plan, rehearse, run
  $BIN/twinctl execute ur5-1 --goal-joints 0.6,-1.3,1.0,-1.3,-1.5,0.2   # the UR5 in its cell
  $BIN/twinctl rehearse wiring7-1 --goal-joints 2.0,0.2,0.8,-1.2,0,0.6,0  # simulation mode only
  $BIN/twinctl experiment jetcobot-12 --execute   # seed 002's 12 trials on the robot
  $BIN/twinctl experiment jackal-a-b              # seed 001: the twin drives A(1,1) -> B(8,8)
  $BIN/twinctl teleop jackal-1                    # drive it from the keyboard (q quits)
  $BIN/twinctl move jetcobot-1 --degrees --joints 30,-20,45,0,30,0 --wait   # direct, no plan
  $BIN/twinctl move wiring7-1 --degrees --joints 2.0,10,30,-60,0,30,0 --wait   # rail in m
  $BIN/twinctl twist jackal-1 --linear 0.5 --angular 0.3 --duration-s 3
  $BIN/twinctl estop wiring7-1                 # and: twinctl estop wiring7-1 --release
  $BIN/twinctl twist jackal-1 --linear 0.5 --duration-s 20 &   # drive, then:
  $BIN/twinctl fault jackal-1 F3 --severity 0.5  # inject a fault (F0 clears it)
  $BIN/twinctl diagnosis jackal-1              # the twin's online GA-BP diagnosis
  $BIN/twinctl clamp wiring7-1 --cable-mm 2.0  # adaptive clamping from the PSO-BP model
  $BIN/cloud-analytics --connect ${EP} model get drive-faults   # the registry
  $BIN/twinctl --json state jackal-1           # JSON for scripts

Or query the twin from Python (pip install eclipse-zenoh~=1.10.0):

  python3 - <<'PY'
  import json, zenoh
  conf = zenoh.Config()
  conf.insert_json5("mode", '"client"')
  conf.insert_json5("connect/endpoints", '["${EP}"]')
  with zenoh.open(conf) as s:
      for r in s.get("twin/*/state"):
          d = json.loads(r.ok.payload.to_string())
          print(d["robot"], d["kind"], d["online"], d["joints"]["position"])
  PY

Logs: ${LOGS}/. Press Ctrl-C to stop the demo.
TXT
wait
