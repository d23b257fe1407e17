#!/usr/bin/env bash
# Makes the certificates of a Twinmesh mesh with mutual TLS (openssl): a CA, and per identity a
# key and a certificate signed by it whose common name (CN) is the identity. The routers'
# access control (deploy/secure.py) grants rights by that CN.
#
#   deploy/certs.sh <dir> [identity[=address,...] ...] [web:<name>=address,... ...]
#
# Without identities: router-cloud router-edge-a router-edge-b twin-core operator maintenance
# analytics edge-a edge-b guest. Two kinds of certificate, never both in one:
#
# - a router (an identity named router-*): extended key usage serverAuth and clientAuth (it
#   listens, and an edge router connects to the cloud's), subject alternative names DNS:<name>,
#   DNS:localhost and IP:127.0.0.1 (the host's own clients connect on loopback) plus the listed
#   addresses (IP addresses or DNS names), which clients verify when they connect;
# - a client (every other identity): clientAuth only and no subject alternative name, so it can
#   never pose as a router (clients verify a router's certificate for serverAuth and its name).
#   Listing addresses for a client is an error.
#
# web:<name>=address,... makes a TLS server certificate for a web listener (twin-core's
# --http-tls-cert): serverAuth only, DNS:<name> and the addresses, in web-<name>.{pem,key},
# signed by a CA of its own (web-ca.pem), which no Zenoh router or client trusts: a web
# server's key can pose neither as a router nor as a client of the mesh.
#
# Writes <dir>/ca.pem, <dir>/ca.key and <dir>/<identity>.{pem,key}; an existing CA in <dir> is
# reused, so identities can be added later. ca.key signs every identity: keep <dir> on the
# machine that makes the certificates and give each host only its own key (deploy.py install,
# local-hosts.sh and secure.py compose do). Keys are EC P-256, readable by the owner only;
# certificates are valid for 825 days.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 <dir> [identity[=address,...] ...] [web:<name>=address,...]" >&2; exit 2; }
DIR="$1"; shift
[ $# -gt 0 ] || set -- router-cloud router-edge-a router-edge-b twin-core operator maintenance analytics edge-a edge-b guest
command -v openssl >/dev/null || { echo "error: openssl not found (apt-get install openssl)" >&2; exit 1; }
mkdir -p "$DIR"
chmod 700 "$DIR"
umask 077

# make_ca <name>: <dir>/<name>.pem and .key, unless they exist.
make_ca() {
    [ -f "$DIR/$1.pem" ] && return 0
    openssl ecparam -name prime256v1 -genkey -noout -out "$DIR/$1.key"
    openssl req -x509 -new -key "$DIR/$1.key" -sha256 -days 825 -subj "/CN=twinmesh-$1" \
        -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign" \
        -out "$DIR/$1.pem" 2>/dev/null
    echo "CA: $DIR/$1.pem"
}

# sans <name> <address,...>: DNS:<name> and each address as IP: or DNS:.
sans() {
    local out="DNS:$1" a
    [ -n "$2" ] || { echo "$out"; return; }
    IFS=',' read -ra addrs <<<"$2"
    for a in "${addrs[@]}"; do
        if [[ "$a" =~ ^[0-9.]+$ || "$a" == *:* ]]; then out="$out,IP:$a"; else out="$out,DNS:$a"; fi
    done
    echo "$out"
}

# sign <ca> <file> <cn> <extensions>: <dir>/<file>.{key,pem}.
sign() {
    local ca="$1" file="$2" cn="$3" ext="$4"
    openssl ecparam -name prime256v1 -genkey -noout -out "$DIR/$file.key"
    openssl req -new -key "$DIR/$file.key" -subj "/CN=$cn" -out "$DIR/$file.csr" 2>/dev/null
    printf '%b' "$ext" >"$DIR/$file.ext"
    openssl x509 -req -in "$DIR/$file.csr" -CA "$DIR/$ca.pem" -CAkey "$DIR/$ca.key" -CAcreateserial \
        -days 825 -sha256 -extfile "$DIR/$file.ext" -out "$DIR/$file.pem" 2>/dev/null
    rm -f "$DIR/$file.csr" "$DIR/$file.ext"
}

make_ca ca
for spec in "$@"; do
    web=0
    if [[ "$spec" == web:* ]]; then web=1; spec="${spec#web:}"; fi
    name="${spec%%=*}"
    addrs=""
    [ "$spec" = "$name" ] || addrs="${spec#*=}"
    case "$name" in
        ''|*[!A-Za-z0-9_-]*) echo "error: identity \`$name\`: use letters, digits, - and _" >&2; exit 2 ;;
    esac
    if [ "$web" = 1 ]; then
        make_ca web-ca
        san="$(sans "$name" "$addrs")"
        sign web-ca "web-$name" "$name" \
            "subjectAltName=$san\nbasicConstraints=CA:FALSE\nkeyUsage=digitalSignature\nextendedKeyUsage=serverAuth\n"
        echo "web-$name: $DIR/web-$name.pem (web server, CA web-ca.pem: $san)"
    elif [[ "$name" == router-* ]]; then
        san="$(sans "$name" "localhost,127.0.0.1${addrs:+,$addrs}")"
        sign ca "$name" "$name" \
            "subjectAltName=$san\nbasicConstraints=CA:FALSE\nkeyUsage=digitalSignature\nextendedKeyUsage=serverAuth,clientAuth\n"
        echo "$name: $DIR/$name.pem (router: $san)"
    else
        if [ -n "$addrs" ]; then
            echo "error: \`$spec\`: only routers (router-*) and web servers (web:<name>) carry addresses; $name is a client" >&2
            exit 2
        fi
        sign ca "$name" "$name" \
            "basicConstraints=CA:FALSE\nkeyUsage=digitalSignature\nextendedKeyUsage=clientAuth\n"
        echo "$name: $DIR/$name.pem (client)"
    fi
done
