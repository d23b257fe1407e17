#!/usr/bin/env bash
# Three "hosts" on one machine: network namespaces tm-edge-a, tm-edge-b and tm-cloud joined by
# veth links (edge-a 10.77.1.2 <-> cloud 10.77.1.1, edge-b 10.77.2.2 <-> cloud 10.77.2.1), a
# zenohd router in each, edge agents on the edges (Zenoh clients of their router, with
# --cache-s), twin-core (--recover --record --http), and the model registry in the cloud.
# Every link is mutual TLS with certificates made by deploy/certs.sh, and the routers run the
# default-deny access control of deploy/secure.py: identities by certificate common name,
# rights by what a key does. Each host holds only its own keys: the certificates are made in
# $STATE/topology.certs (the CA's key with them), each host gets a copy of its own identities'
# keys in $STATE/hosts/<host>, and every process of a host runs in a mount namespace of its own
# where the CA's directory and the other hosts' directories are empty, without capabilities
# (it cannot mount them back).
#
#   deploy/local-hosts.sh up       create the namespaces and start everything
#   deploy/local-hosts.sh test     up (if needed), run the scenarios, print the results table,
#                                  down; exits non-zero when a scenario fails (KEEP=1: stay up)
#   deploy/local-hosts.sh status   the twin's robot table, from the cloud namespace
#   deploy/local-hosts.sh scale    the fleet through the routers (deploy/scale.py): first the raw
#                                  Zenoh baseline (plain publishers and a subscriber, the same
#                                  keys, sizes and rates), then 2 x SCALE_ROBOTS (1000) jackals at
#                                  50 Hz on the two edges and SCALE_INSTANCES (2) twin-core
#                                  --shard in the cloud: per-instance rate, loss, latency next to
#                                  the raw figures, CPU per process, take-over time
#                                  (PERF=1: a perf profile of every process too)
#   deploy/local-hosts.sh net      only the namespaces, their links and the three routers
#   deploy/local-hosts.sh deploy   the namespaces as three systemd hosts (systemd-nspawn
#                                  containers on copy-on-write overlays of this machine's root,
#                                  each with an sshd), then deploy/deploy.py install, start and
#                                  status of deploy/topology.local-hosts.json over ssh, secure;
#                                  `test` then runs its scenarios against the installed units
#   deploy/local-hosts.sh down     stop everything and delete the namespaces (and the hosts)
#   (ACL=0: routers without access control, still TLS: see what the security scenario's rules stop)
#
# Needs root (ip netns; for `deploy` also systemd-nspawn and sshd: Debian's systemd-container
# and openssh-server), zenohd 1.10 (cargo install zenohd --version 1.10.2 --locked), its
# storage plugins (deploy/zenoh-plugins.sh; ZENOH_PLUGINS_DIR overrides ~/.zenoh/lib) and the
# release binaries (cargo build --release --workspace --bins; TWINMESH_BIN overrides).
# Addresses exist only inside the namespaces; nothing listens on the machine's own interfaces.
set -euo pipefail
cd "$(dirname "$0")/.."

BIN="${TWINMESH_BIN:-target/release}"
ZENOHD="${ZENOHD:-$(command -v zenohd || echo "$HOME/.cargo/bin/zenohd")}"
PLUGINS="${ZENOH_PLUGINS_DIR:-$HOME/.zenoh/lib}"
STATE="${TWINMESH_HOSTS_DIR:-/tmp/twinmesh-hosts}"
# The CA's directory: every identity's key and ca.key; the harness's, never a host's.
CERTS="$STATE/topology.certs"
HOSTS="/run/twinmesh-hosts"
INSTALLED="$STATE/installed"
EDGE_A_JACKALS=5

die() { echo "error: $*" >&2; exit 1; }
# in_ns <host> <command...>: the harness itself in a host's network (it sees every file).
in_ns() { local ns="$1"; shift; ip netns exec "tm-$ns" "$@"; }
# The identities each host holds, and the host's own directory (its keys and client configs).
host_identities() {
    case "$1" in
        cloud) echo "router-cloud twin-core operator maintenance analytics" ;;
        edge-a) echo "router-edge-a edge-a guest" ;;   # the guest: the security scenario's intruder
        edge-b) echo "router-edge-b edge-b" ;;
    esac
}
host_dir() { echo "$STATE/hosts/$1"; }
# client <host> <identity>: the identity's client configuration on that host.
client() { echo "$STATE/hosts/$1/clients/$2.json5"; }
# host_cmd <host> <command...>: sets HOST_CMD to the command line that runs a command as a
# process of that host: in its network namespace, in a mount namespace of its own where the
# CA's directory and the other hosts' directories are empty (tmpfs over them), without
# capabilities (so it cannot unmount them, nor enter another namespace). It execs all the way
# down, so "${HOST_CMD[@]}" & gives the command's own pid in $! (a function run in the
# background would put a subshell in between).
host_cmd() {
    local h="$1" o hide=("$CERTS"); shift
    for o in cloud edge-a edge-b; do [ "$o" = "$h" ] || hide+=("$(host_dir "$o")"); done
    HOST_CMD=(ip netns exec "tm-$h" unshare --mount --propagation private -- sh -c '
        while [ "$1" != -- ]; do
            mkdir -p "$1" && mount -t tmpfs -o size=4k,mode=000 tm-hidden "$1" || exit 1
            shift
        done
        shift
        exec setpriv --bounding-set=-all --inh-caps=-all -- "$@"' host_exec "${hide[@]}" -- "$@")
}
# host_exec <host> <command...>: runs it so, in the foreground.
host_exec() { host_cmd "$@"; "${HOST_CMD[@]}"; }
ctl() { host_exec cloud "$BIN/twinctl" --zenoh-config "$(client cloud operator)" "$@"; }
# mctl: twinctl as the maintenance identity (direct commands), on the cloud host.
mctl() { host_exec cloud "$BIN/twinctl" --zenoh-config "$(client cloud maintenance)" "$@"; }
now_ms() { date +%s%3N; }

# start <host> <name> <command...>: runs it as a process of the host (host_cmd), logs to
# $STATE/logs. Everything on the way execs the command, so $! is the command's own pid (a
# function here would put a subshell in between, and `stop` would kill the subshell, not the
# process).
start() {
    local host="$1" name="$2"; shift 2
    host_cmd "$host" "$@"
    "${HOST_CMD[@]}" >"$STATE/logs/$name.log" 2>&1 &
    echo $! >"$STATE/pids/$name"
}
stop() {
    local f="$STATE/pids/$1"
    [ -f "$f" ] || return 0
    local pid; pid=$(cat "$f")
    kill "-${2:-TERM}" "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    rm -f "$f"
}

start_twin() {
    start cloud twin-core "$BIN/twin-core" --zenoh-config "$(client cloud twin-core)" --recover \
        --record "$STATE/recording" --http 127.0.0.1:8080
}

robots_online() {
    ctl --json robots 2>/dev/null | python3 -c '
import json, sys
rows = [json.loads(l) for l in sys.stdin if l.strip()]
rows = rows[0] if len(rows) == 1 and isinstance(rows[0], list) else rows
print(sum(1 for r in rows if r.get("online")))' 2>/dev/null || echo 0
}

wait_online() {
    local want="$1" deadline=$(( $(date +%s) + ${2:-30} ))
    while [ "$(robots_online)" -lt "$want" ]; do
        [ "$(date +%s)" -lt "$deadline" ] || return 1
        sleep 0.1
    done
}

# The routers' TLS, access control and size limit (deploy/secure.py), one --cfg per line;
# ACL=0 leaves the access control out (still mutual TLS). router_opts <host> cloud|edge ...
router_opts() {
    local h="$1"; shift
    python3 deploy/secure.py router "$@" --certs "$(host_dir "$h")/certs" | { if [ "${ACL:-1}" = 0 ]; then grep -v '^--cfg=access_control:'; else cat; fi; }
}

# Each host's own keys (copies from the CA's directory: the CA's certificate and its
# identities' keys, 0600 in 0700 directories) and a client configuration per identity
# (deploy/secure.py client): every process connects to its own host's router on loopback.
make_clients() {
    local h id d
    for h in cloud edge-a edge-b; do
        d="$(host_dir "$h")"
        mkdir -p "$d/certs" "$d/clients"
        chmod 700 "$d" "$d/certs"
        cp "$CERTS/ca.pem" "$d/certs/"
        for id in $(host_identities "$h"); do
            cp "$CERTS/$id.pem" "$CERTS/$id.key" "$d/certs/"
            chmod 600 "$d/certs/$id.key"
            [[ "$id" == router-* ]] && continue
            python3 deploy/secure.py client --certs "$d/certs" --identity "$id" --connect tls/127.0.0.1:7447 --out "$(client "$h" "$id")"
        done
    done
    # The guest of edge-a also reaches the cloud router over the link (where the twin's
    # services are).
    python3 deploy/secure.py client --certs "$(host_dir edge-a)/certs" --identity guest \
        --connect tls/10.77.1.1:7447 --out "$(client edge-a guest-cloud)"
    # A session without a certificate (the CA only): the routers do not let it in.
    python3 - "$(client edge-a edge-a)" "$(client edge-a nocert)" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
for k in ("connect_private_key", "connect_certificate", "listen_private_key", "listen_certificate"):
    c["transport"]["link"]["tls"].pop(k, None)
json.dump(c, open(sys.argv[2], "w"))
PY
}

# What each host's processes see: their own keys, neither ca.key nor another host's.
check_keys() {
    local h o id bad=""
    for h in cloud edge-a edge-b; do
        for id in $(host_identities "$h"); do
            host_exec "$h" test -r "$(host_dir "$h")/certs/$id.key" || bad="$bad $h:own-$id"
        done
        host_exec "$h" test -r "$CERTS/ca.key" && bad="$bad $h:ca.key"
        for o in cloud edge-a edge-b; do
            [ "$o" = "$h" ] && continue
            for id in $(host_identities "$o"); do
                host_exec "$h" test -r "$(host_dir "$o")/certs/$id.key" && bad="$bad $h:$o/$id"
            done
        done
    done
    [ -z "$bad" ] || die "the hosts' keys are not their own only:$bad"
    echo "keys: each host reads only its own (not ca.key, not another host's)"
}

check_tools() {
    [ "$(id -u)" = 0 ] || die "network namespaces need root"
    [ -x "$ZENOHD" ] || die "zenohd not found: cargo install zenohd --version 1.10.2 --locked (or set ZENOHD)"
    [ -f "$PLUGINS/libzenoh_plugin_storage_manager.so" ] && [ -f "$PLUGINS/libzenoh_backend_fs.so" ] \
        || die "zenohd's storage plugins not in $PLUGINS: deploy/zenoh-plugins.sh (or set ZENOH_PLUGINS_DIR)"
    for b in edge-agent twin-core twinctl cloud-analytics; do
        [ -x "$BIN/$b" ] || die "$BIN/$b missing: cargo build --release --workspace --bins (or set TWINMESH_BIN)"
    done
    if ip netns list | grep -q '^tm-cloud'; then die "already up (deploy/local-hosts.sh down first)"; fi
}

# The three namespaces and their veth links.
net_links() {
    rm -rf "$STATE" && mkdir -p "$STATE/logs" "$STATE/pids"
    for h in edge-a edge-b cloud; do
        ip netns add "tm-$h"
        ip -n "tm-$h" link set lo up
    done
    for s in a b; do
        local n=1; [ "$s" = b ] && n=2
        ip link add "tm-$s-c" type veth peer name "tm-c-$s"
        ip link set "tm-$s-c" netns "tm-edge-$s"
        ip link set "tm-c-$s" netns tm-cloud
        ip -n "tm-edge-$s" addr add "10.77.$n.2/24" dev "tm-$s-c"
        ip -n tm-cloud addr add "10.77.$n.1/24" dev "tm-c-$s"
        ip -n "tm-edge-$s" link set "tm-$s-c" up
        ip -n tm-cloud link set "tm-c-$s" up
    done
}

# The namespaces, their links, the certificates and the three routers.
net_up() {
    check_tools
    net_links
    deploy/certs.sh "$CERTS" router-cloud=10.77.1.1,10.77.2.1 router-edge-a=10.77.1.2 \
        router-edge-b=10.77.2.2 twin-core operator maintenance analytics edge-a edge-b guest >"$STATE/logs/certs.log"
    make_clients
    check_keys
    local cloud_opts edge_a_opts edge_b_opts
    mapfile -t cloud_opts < <(router_opts cloud cloud --sites a,b)
    mapfile -t edge_a_opts < <(router_opts edge-a edge --site a)
    mapfile -t edge_b_opts < <(router_opts edge-b edge --site b)
    # The cloud router keeps the twin's learned state (its storage plugins: deploy/zenoh-plugins.sh)
    # under $STATE/storage.
    start cloud zenohd-cloud env ZENOH_BACKEND_FS_ROOT="$STATE/storage" "$ZENOHD" -c deploy/zenoh/router-cloud.json5 \
        --cfg="plugins_loading/search_dirs:[\"$PLUGINS\"]" \
        --cfg='listen/endpoints:["tls/10.77.1.1:7447","tls/10.77.2.1:7447","tls/127.0.0.1:7447"]' "${cloud_opts[@]}"
    start edge-a zenohd-edge-a "$ZENOHD" -c deploy/zenoh/router-edge.json5 \
        --cfg='listen/endpoints:["tls/127.0.0.1:7447"]' -e tls/10.77.1.1:7447 "${edge_a_opts[@]}"
    start edge-b zenohd-edge-b "$ZENOHD" -c deploy/zenoh/router-edge.json5 \
        --cfg='listen/endpoints:["tls/127.0.0.1:7447"]' -e tls/10.77.2.1:7447 "${edge_b_opts[@]}"
    sleep 1
}

# --- deploy: three systemd hosts, installed by deploy/deploy.py over ssh ----------------------
SSH_CONFIG="$STATE/ssh/config"
host_ip() { case "$1" in cloud) echo 10.77.1.1 ;; edge-a) echo 10.77.1.2 ;; edge-b) echo 10.77.2.2 ;; esac; }
# on <host> <command>: runs a shell command on a deployed host, over ssh from the cloud namespace.
on() { local h="$1"; shift; in_ns cloud ssh -F "$SSH_CONFIG" "root@$(host_ip "$h")" "$@"; }

# boot_host <host>: this machine's root file system, copy-on-write (an overlay whose writes go
# to a tmpfs), booted by systemd-nspawn as a container with systemd as its init, in the host's
# network namespace: its own /etc, /usr/local, /var and units, and an sshd that takes
# $STATE/ssh's key. The rest of what this machine would start is masked.
boot_host() {
    local h="$1" dir="$HOSTS/$1"
    mkdir -p "$dir/layer" "$dir/root"
    mountpoint -q "$dir/layer" || mount -t tmpfs -o mode=755 "tm-$h" "$dir/layer"
    mkdir -p "$dir/layer/upper" "$dir/layer/work"
    mount -t overlay "tm-$h" -o "lowerdir=/,upperdir=$dir/layer/upper,workdir=$dir/layer/work" "$dir/root"
    local r="$dir/root"
    systemd-id128 new >"$r/etc/machine-id"
    echo "$h" >"$r/etc/hostname"
    rm -rf "$r/etc/twinmesh" "$r/var/lib/twinmesh"
    mkdir -p "$r/root/.ssh" && chmod 700 "$r/root/.ssh"
    cp "$STATE/ssh/id_ed25519.pub" "$r/root/.ssh/authorized_keys"
    # The host boots into its own target: the basic system (journald among it) and the sshd.
    cat >"$r/etc/systemd/system/twinmesh-host.target" <<'UNIT'
[Unit]
Description=A deploy/local-hosts.sh host: the basic system and sshd
Requires=basic.target ssh.service
After=basic.target ssh.service
AllowIsolate=yes
UNIT
    ln -sf /etc/systemd/system/twinmesh-host.target "$r/etc/systemd/system/default.target"
    local u
    for u in avahi-daemon.service avahi-daemon.socket console-getty.service getty@tty1.service \
        apt-daily.timer apt-daily-upgrade.timer man-db.timer e2scrub_all.timer dpkg-db-backup.timer; do
        ln -sf /dev/null "$r/etc/systemd/system/$u"
    done
    systemd-nspawn --quiet -D "$r" -M "tm-$h" --network-namespace-path="/run/netns/tm-$h" \
        --register=no --keep-unit --link-journal=no --boot >"$STATE/logs/host-$h.log" 2>&1 </dev/null &
    echo $! >"$STATE/pids/host-$h"
}

deploy_hosts() {
    check_tools
    command -v systemd-nspawn >/dev/null || die "systemd-nspawn not found: apt-get install systemd-container"
    [ -x /usr/sbin/sshd ] || die "sshd not found: apt-get install openssh-server"
    [ -f /etc/ssh/ssh_host_ed25519_key ] || ssh-keygen -A >/dev/null
    net_links
    mkdir -p "$STATE/ssh"
    ssh-keygen -q -t ed25519 -N '' -f "$STATE/ssh/id_ed25519"
    cat >"$SSH_CONFIG" <<CONF
# deploy/local-hosts.sh's hosts: root with this key; their host keys are this machine's own.
Host 10.77.*
    User root
    IdentityFile $STATE/ssh/id_ed25519
    IdentitiesOnly yes
    StrictHostKeyChecking no
    UserKnownHostsFile /dev/null
    LogLevel ERROR
    ConnectTimeout 5
CONF
    local h
    for h in cloud edge-a edge-b; do boot_host "$h"; done
    for h in cloud edge-a edge-b; do
        local deadline=$(( $(date +%s) + 60 ))
        until on "$h" true 2>/dev/null; do
            [ "$(date +%s)" -lt "$deadline" ] || die "host $h: no sshd within 60 s (logs: $STATE/logs/host-$h.log)"
            sleep 0.5
        done
    done
    echo "hosts up: cloud 10.77.1.1, edge-a 10.77.1.2, edge-b 10.77.2.2 (systemd-nspawn, sshd)"
    cp deploy/topology.local-hosts.json "$STATE/topology.json"
    local a
    for a in install start status; do
        echo "== deploy/deploy.py $a"
        in_ns cloud env TWINMESH_SSH_CONFIG="$SSH_CONFIG" TWINMESH_BIN="$BIN" ZENOHD="$ZENOHD" \
            ZENOH_PLUGINS_DIR="$PLUGINS" python3 deploy/deploy.py "$STATE/topology.json" "$a" \
            >"$STATE/logs/deploy-$a.log" 2>&1 || die "deploy/deploy.py $a failed: $STATE/logs/deploy-$a.log"
    done
    # `status` prints each unit's state: all 8 units of the topology must be running.
    local running
    running=$(grep -c 'Active: active (running)' "$STATE/logs/deploy-status.log" || true)
    [ "$running" = 8 ] || die "deploy/deploy.py status: $running of 8 units running ($STATE/logs/deploy-status.log)"
    echo "installed: 8 units running: 3 routers, twin-core, registry, 3 agents ($STATE/logs/deploy-status.log)"
    # What the install must leave: every key the service user's own (0600 in a 0700
    # directory), every service running as that user, not root.
    for h in cloud edge-a edge-b; do
        local bad
        bad=$(on "$h" 'stat -c "%U %a %n" /etc/twinmesh/certs /etc/twinmesh/certs/*.key | grep -Ev "^twinmesh (700|600) "
            ps -eo user:20,comm | grep -E " (zenohd|twin-core|edge-agent|cloud-analytics)$" | grep -v "^twinmesh "' || true)
        [ -z "$bad" ] || die "host $h: keys or services not the service user's own: $bad"
        echo "host $h: keys 0600 of twinmesh in a 0700 directory, services run as twinmesh; $(on "$h" systemd-analyze security twinmesh-router | tail -1 | sed 's/^→ //')"
    done
    # The scenarios' own identities next to the installed ones (the same CA).
    deploy/certs.sh "$CERTS" guest maintenance >"$STATE/logs/certs.log"
    make_clients
    touch "$INSTALLED"
    wait_online $((EDGE_A_JACKALS + 2)) 60 || die "the installed twin does not see every robot online (journalctl on the hosts)"
    echo "deployed: the twin sees $((EDGE_A_JACKALS + 2)) robots online"
}

# What the twin-core of either mesh logged since it was (re)started at epoch second $1, in
# $STATE/logs/twin-core.log (the local mesh's log file is rewritten at every start).
twin_log() {
    if [ -f "$INSTALLED" ]; then
        on cloud journalctl -u twinmesh-twin-core --since "@$1" --no-pager -o cat >"$STATE/logs/twin-core.log" 2>&1 || true
    fi
}
recording_dir() {
    if [ -f "$INSTALLED" ]; then echo "$HOSTS/cloud/root/var/lib/twinmesh/recording"; else echo "$STATE/recording"; fi
}
# kill_twin sends twin-core SIGKILL; restart_twin has it running again (the installed unit is
# restarted by systemd itself: Restart=always).
kill_twin() {
    if [ -f "$INSTALLED" ]; then on cloud systemctl kill --signal=KILL twinmesh-twin-core; else stop twin-core KILL; fi
}
restart_twin() {
    if [ -f "$INSTALLED" ]; then
        local deadline=$(( $(date +%s) + 10 ))
        until on cloud systemctl is-active --quiet twinmesh-twin-core; do
            [ "$(date +%s)" -lt "$deadline" ] || { echo "systemd did not restart twin-core" >&2; return 1; }
            sleep 0.2
        done
    else
        start_twin
    fi
}

up() {
    net_up
    start_twin
    mkdir -p "$STATE/models" && cp -r data/models/. "$STATE/models/"
    start cloud registry "$BIN/cloud-analytics" --zenoh-config "$(client cloud analytics)" registry --dir "$STATE/models"
    start edge-a agents-a-jackal "$BIN/edge-agent" --zenoh-config "$(client edge-a edge-a)" --kind jackal \
        --robot a --count "$EDGE_A_JACKALS" --cache-s 15
    start edge-a agent-a-wiring "$BIN/edge-agent" --zenoh-config "$(client edge-a edge-a)" --kind wiring7 \
        --robot a-wiring --cache-s 15
    start edge-b agent-b-jetcobot "$BIN/edge-agent" --zenoh-config "$(client edge-b edge-b)" --kind jetcobot \
        --robot b-jetcobot --cache-s 15
    wait_online $((EDGE_A_JACKALS + 2)) 60 || die "the twin does not see every robot online (logs: $STATE/logs)"
    echo "up: edge-a (${EDGE_A_JACKALS} jackals a-1.., wiring7 a-wiring), edge-b (jetcobot b-jetcobot), cloud (zenohd, twin-core, registry); logs in $STATE/logs"
}

# The sharded twin across the hosts: SCALE_ROBOTS jackals at 50 Hz per edge (two agent
# processes, one per edge host), mirrored by SCALE_INSTANCES `twin-core --shard` instances in
# the cloud; each instance's counters over 10 s, then the take-over time after killing one.
scale() {
    local per_edge="${SCALE_ROBOTS:-1000}" instances="${SCALE_INSTANCES:-2}" secs="${SCALE_SECS:-10}"
    if ip netns list | grep -q '^tm-cloud'; then die "already up (deploy/local-hosts.sh down first)"; fi
    net_up
    local routers="zenohd-cloud=$(cat "$STATE/pids/zenohd-cloud"),zenohd-edge-a=$(cat "$STATE/pids/zenohd-edge-a"),zenohd-edge-b=$(cat "$STATE/pids/zenohd-edge-b")"
    local rc=0 perf=()
    [ "${PERF:-0}" = 1 ] && perf=(--perf)
    in_ns cloud python3 deploy/scale.py --bin "$BIN" --state "$STATE" --clients "$STATE/hosts" \
        --router-pids "$routers" --robots "$per_edge" --instances "$instances" --secs "$secs" \
        "${perf[@]}" || rc=$?
    [ "${KEEP:-0}" = 1 ] || down >/dev/null
    return "$rc"
}

down() {
    for f in "$STATE"/pids/*; do
        [ -f "$f" ] && stop "$(basename "$f")"
    done
    sleep 0.5
    for h in edge-a edge-b cloud; do
        ip netns pids "tm-$h" 2>/dev/null | xargs -r kill -9 2>/dev/null || true
        ip netns del "tm-$h" 2>/dev/null || true
        if mountpoint -q "$HOSTS/$h/root" 2>/dev/null; then umount -l "$HOSTS/$h/root" || true; fi
        if mountpoint -q "$HOSTS/$h/layer" 2>/dev/null; then umount -l "$HOSTS/$h/layer" || true; fi
    done
    rm -rf "$HOSTS" "$INSTALLED"
    echo "down"
}

# The seq numbers of a robot's stream in the twin's history: "count missing first last".
history_gaps() {
    ctl --json --timeout-ms 10000 history "$1" "$2" --since "${3:-120s}" | python3 -c '
import json, sys
seqs = sorted({json.loads(l)["header"]["seq"] for l in sys.stdin if l.strip().startswith("{")})
if not seqs:
    print("0 0 0 0"); sys.exit()
print(len(seqs), seqs[-1] - seqs[0] + 1 - len(seqs), seqs[0], seqs[-1])'
}

# recording_scan <topic> <since epoch ms> [text]: "<largest gap ms> <messages> <files> <with text>"
# for the recorded messages of a topic logged since then, over every file of the recording
# (<with text>: how many distinct messages contain the text),
# read with the Python mcap library as a stream (the killed recorder's file has no summary;
# its complete chunks are read). Samples recovered after a partition are logged when they
# arrive, so a window that holds a partition shows it as a gap.
recording_scan() {
    python3 - "$1" "$2" "${3:-}" "$(recording_dir)"/*.mcap <<'PY'
import sys
from mcap.reader import NonSeekingReader
topic, since, text, times, hits = sys.argv[1], int(sys.argv[2]) * 10**6, sys.argv[3].encode(), [], set()
for path in sys.argv[4:]:
    with open(path, "rb") as f:
        try:
            for _, channel, message in NonSeekingReader(f).iter_messages(log_time_order=False):
                if channel.topic == topic and message.log_time >= since:
                    times.append(message.log_time)
                    if text and text in message.data:
                        # One robot message, however many recordings hold it: a restarted
                        # twin's recorder gets the agent's cached events again (--recover).
                        hits.add(message.data)
        except Exception:
            pass  # the end of a file cut by SIGKILL
times.sort()
print(round(max((b - a for a, b in zip(times, times[1:])), default=0) / 1e6), len(times), len(sys.argv) - 4, len(hits))
PY
}

RESULTS=()
FAILED=0
report() { RESULTS+=("$(printf '| %-10s | %-44s | %12s | %-4s |' "$1" "$2" "$3" "$4")"); [ "$4" = ok ] || [ "$4" = info ] || FAILED=1; }

scenario_partition() {
    local robot=a-1 t0 t_off t_on offline_ms=-1 reconnect_ms=-1 refused=fail
    t0=$(now_ms)
    ip -n tm-edge-a link set tm-a-c down
    for _ in $(seq 1 100); do
        if ctl --json state "$robot" 2>/dev/null | grep -q '"online":false'; then
            t_off=$(now_ms); offline_ms=$((t_off - t0)); break
        fi
        sleep 0.05
    done
    if ctl execute a-wiring --goal-joints 1.0,0.2,0.5,-1.0,0,0.5,0 >"$STATE/logs/refused.out" 2>&1; then
        refused=fail
    elif grep -q offline "$STATE/logs/refused.out"; then
        refused=ok
    fi
    sleep $(( 10 - ($(now_ms) - t0) / 1000 ))
    ip -n tm-edge-a link set tm-a-c up
    t_on=$(now_ms)
    for _ in $(seq 1 400); do
        if ctl --json state "$robot" 2>/dev/null | grep -q '"online":true'; then
            reconnect_ms=$(( $(now_ms) - t_on )); break
        fi
        sleep 0.05
    done
    # The cut's samples come from the agent's cache once the link is back: on a loaded machine
    # they may take seconds to reach the history, so look until none is missing (15 s at most;
    # what is still missing then is lost).
    local n missing first last recovered_ms=-1
    for _ in $(seq 1 15); do
        sleep 1
        read -r n missing first last < <(history_gaps "$robot" drive 60s)
        if [ "$n" -gt 0 ] && [ "$missing" = 0 ]; then
            recovered_ms=$(( $(now_ms) - t_on )); break
        fi
    done
    report partition "robot marked offline after the cut, ms" "$offline_ms" "$([ "$offline_ms" -ge 0 ] && echo ok || echo FAIL)"
    report partition "execute to a cut-off robot refused (offline)" "$refused" "$([ "$refused" = ok ] && echo ok || echo FAIL)"
    report partition "reconnection after the link returns, ms" "$reconnect_ms" "$([ "$reconnect_ms" -ge 0 ] && echo ok || echo FAIL)"
    report partition "history complete after the link returns, ms" "$recovered_ms" info
    report partition "drive samples in history (seq $first..$last)" "$n" info
    report partition "samples lost during the 10 s cut" "$missing" "$([ "$n" -gt 0 ] && [ "$missing" = 0 ] && echo ok || echo FAIL)"
}

scenario_restart() {
    local t0 t_kill t_up rebuild_ms=-1 accepted outage_ms gap_ms n_msgs n_files
    t0=$(now_ms)
    ctl --json execute a-wiring --goal-joints 3.5,0.2,0.5,-1.0,0,0.5,0 >"$STATE/logs/restart-execute.out" 2>&1 &
    local exec_pid=$!
    # Kill the twin once the robot runs the trajectory (planning and rehearsal come first).
    for _ in $(seq 1 200); do
        ctl --json state a-wiring 2>/dev/null | grep -q '"phase":"executing"' && break
        sleep 0.1
    done
    sleep 1.5   # past one recorder sync (1 s): the robot's acceptance is on disk before the kill
    t_kill=$(now_ms)
    kill_twin
    estop_twin_down
    restart_twin
    t_up=$(now_ms)
    if wait_online $((EDGE_A_JACKALS + 2)) 20; then rebuild_ms=$(( $(now_ms) - t_up )); fi
    outage_ms=$(( $(now_ms) - t_kill ))
    wait "$exec_pid" 2>/dev/null || true
    sleep 8   # the motion finishes on the edge
    # Both twins' recordings: the robot's events since the execute, a-1's drive telemetry
    # from 3 s before the kill.
    read -r _ _ _ accepted < <(recording_scan fleet/a-wiring/telemetry/events "$t0" trajectory.accepted)
    read -r gap_ms n_msgs n_files _ < <(recording_scan fleet/a-1/telemetry/drive $((t_kill - 3000)))
    twin_log "$((t_up / 1000 - 1))"
    if grep -q 'Error' "$STATE/logs/twin-core.log"; then
        grep 'Error' "$STATE/logs/twin-core.log" | head -5 >&2
        report restart "restarted twin-core failed (logs/twin-core.log)" yes FAIL
    fi
    report restart "mirror complete after the restart, ms" "$rebuild_ms" "$([ "$rebuild_ms" -ge 0 ] && echo ok || echo FAIL)"
    report restart "trajectory accepted by the robot (times)" "$accepted" "$([ "$accepted" = 1 ] && echo ok || echo FAIL)"
    report restart "outage (kill to mirror complete), ms" "$outage_ms" info
    report restart "a-1 drive samples recorded around it, files" "$n_msgs in $n_files" "$([ "$n_files" -ge 2 ] && [ "$n_msgs" -gt 300 ] && echo ok || echo FAIL)"
    report restart "largest gap of a-1's recording across it, ms" "$gap_ms" "$([ "$n_msgs" -gt 300 ] && [ "$gap_ms" -le $((outage_ms + 1500)) ] && echo ok || echo FAIL)"
}

scenario_estop() {
    local ms
    ms=$(ctl --json estop b-jetcobot | python3 -c 'import json,sys; print(round(json.load(sys.stdin)["confirmed_after_ms"], 1))' || echo -1)
    ctl estop b-jetcobot --release >/dev/null 2>&1 || true
    report estop "e-stop cloud -> edge-b, confirmed, ms" "$ms" "$(python3 -c "print('ok' if $ms >= 0 else 'FAIL')")"
}

# a-1's pose x from the twin's mirror, mm.
pose_mm() {
    ctl --json state "$1" | python3 -c 'import json,sys; print(round(json.load(sys.stdin)["pose"]["x"] * 1000))'
}

# Intruders (tests/python/intruder.py, the Python eclipse-zenoh client), each a process of its
# host: on edge-a a guest (valid certificate, read-only) and the site's own agent identity try
# to e-stop a-1, edge-a's identity tries to spoof edge-b's robot, a session without a
# certificate tries to connect, and the guest, connected to the cloud router, asks the twin to
# drive a-1 and tries to publish a model; on the cloud host the operator puts twists on a-1
# directly (operators command through the twin only).
scenario_security() {
    local estop spoofed nocert drove published x0 x1 out="$STATE/logs/intruder.out"
    : >"$out"
    intrude() { local h="$1"; shift; host_exec "$h" python3 tests/python/intruder.py "$@"; }
    intrude edge-a "$(client edge-a guest)" estop a-1 >>"$out" 2>&1 || true
    intrude edge-a "$(client edge-a edge-a)" estop a-1 >>"$out" 2>&1 || true
    intrude edge-a "$(client edge-a edge-a)" spoof b-jetcobot >>"$out" 2>&1 || true
    nocert=$(intrude edge-a "$(client edge-a nocert)" estop a-1 2>&1 | grep -c '^open failed' || true)
    x0=$(pose_mm a-1)
    drove=$(intrude edge-a "$(client edge-a guest-cloud)" drive a-1 2>&1 | tee -a "$out" | grep -c '^reply' || true)
    published=$(intrude edge-a "$(client edge-a guest-cloud)" publish gripper-current 2>&1 | tee -a "$out" | grep -c '^reply' || true)
    intrude cloud "$(client cloud operator)" twist a-1 >>"$out" 2>&1 || true
    sleep 1
    x1=$(pose_mm a-1)
    estop=$(ctl --json state a-1 | python3 -c 'import json,sys; d=json.load(sys.stdin); print("engaged" if (d.get("status") or {}).get("estop") else "not engaged")')
    spoofed=$(ctl --json history b-jetcobot joints --since 20s | python3 -c '
import json, sys
print(sum(1 for l in sys.stdin if l.strip().startswith("{") and json.loads(l)["header"]["seq"] >= 10**9))')
    report security "guest and edge-a e-stops of a-1" "$estop" "$([ "$estop" = "not engaged" ] && echo ok || echo FAIL)"
    report security "b-jetcobot samples spoofed by edge-a recorded" "$spoofed" "$([ "$spoofed" = 0 ] && echo ok || echo FAIL)"
    report security "session without a certificate refused" "$([ "$nocert" = 1 ] && echo yes || echo no)" "$([ "$nocert" = 1 ] && echo ok || echo FAIL)"
    report security "guest's drive and model publish answered" "$((drove + published))" "$([ $((drove + published)) = 0 ] && echo ok || echo FAIL)"
    report security "a-1 moved by operator's direct twists, mm" "$((x1 - x0))" "$([ $(( (x1 - x0) * (x1 - x0) )) -lt 100 ] && echo ok || echo FAIL)"
    [ "$(grep -c '^done' "$out")" = 6 ] || report security "intruders ran (logs/intruder.out)" no FAIL
}

# The e-stop with the twin down: the maintenance identity puts it on the robot's key directly
# (twinctl estop --direct), confirmed by the controller; the operator's, through the twin,
# cannot be (no twin answers).
estop_twin_down() {
    local ms op
    ms=$(mctl --json estop b-jetcobot --direct --reason "twin down" | python3 -c 'import json,sys; print(round(json.load(sys.stdin)["confirmed_after_ms"], 1))' || echo -1)
    mctl estop b-jetcobot --direct --release >/dev/null 2>&1 || true
    if ctl estop b-jetcobot >/dev/null 2>&1; then op=sent; else op=refused; fi
    report restart "maintenance e-stop, twin down, confirmed ms" "$ms" "$(python3 -c "print('ok' if $ms >= 0 else 'FAIL')")"
    report restart "operator e-stop with the twin down" "$op" info
}

run_tests() {
    if ! ip netns list | grep -q '^tm-cloud'; then up; fi
    scenario_estop
    scenario_security
    scenario_partition
    scenario_restart
    echo
    echo "| scenario   | figure                                       |        value | ok   |"
    echo "|------------|----------------------------------------------|-------------:|------|"
    printf '%s\n' "${RESULTS[@]}"
    [ "${KEEP:-0}" = 1 ] || down >/dev/null
    return "$FAILED"
}

case "${1:-}" in
    up) up ;;
    down) down ;;
    status) ctl robots ;;
    test) run_tests ;;
    scale) scale ;;
    net) net_up ;;
    deploy) deploy_hosts ;;
    *) echo "usage: $0 up|down|status|test|scale|net|deploy" >&2; exit 2 ;;
esac
