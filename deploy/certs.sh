#!/usr/bin/env bash
# Makes the certificates of a Twinmesh mesh with mutual TLS (openssl): a CA, and per identity a
# key and a certificate signed by it whose common name (CN) is the identity. The routers'
# access control (deploy/secure.py) grants rights by that CN.
#
#   deploy/certs.sh <dir> [identity[=ip,ip...] ...]
#
# Without identities: router-cloud router-edge-a router-edge-b twin-core operator analytics
# edge-a edge-b guest. Every certificate carries the DNS names <identity> and localhost and the
# address 127.0.0.1, plus the listed addresses (a router's, that clients verify when they
# connect). Writes <dir>/ca.pem, <dir>/ca.key and <dir>/<identity>.{pem,key}; an existing CA in
# <dir> is reused, so identities can be added later. Keys are EC P-256, readable by the owner
# only; certificates are valid for 825 days.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 <dir> [identity[=ip,...] ...]" >&2; exit 2; }
DIR="$1"; shift
[ $# -gt 0 ] || set -- router-cloud router-edge-a router-edge-b twin-core operator analytics edge-a edge-b guest
command -v openssl >/dev/null || { echo "error: openssl not found (apt-get install openssl)" >&2; exit 1; }
mkdir -p "$DIR"
umask 077
if [ ! -f "$DIR/ca.pem" ]; then
    openssl ecparam -name prime256v1 -genkey -noout -out "$DIR/ca.key"
    openssl req -x509 -new -key "$DIR/ca.key" -sha256 -days 825 -subj "/CN=twinmesh-ca" \
        -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign" \
        -out "$DIR/ca.pem" 2>/dev/null
    echo "CA: $DIR/ca.pem"
fi
for spec in "$@"; do
    name="${spec%%=*}"
    case "$name" in
        ''|*[!A-Za-z0-9_-]*) echo "error: identity \`$name\`: use letters, digits, - and _" >&2; exit 2 ;;
    esac
    san="DNS:$name,DNS:localhost,IP:127.0.0.1"
    if [ "$spec" != "$name" ]; then
        IFS=',' read -ra ips <<<"${spec#*=}"
        for ip in "${ips[@]}"; do san="$san,IP:$ip"; done
    fi
    openssl ecparam -name prime256v1 -genkey -noout -out "$DIR/$name.key"
    openssl req -new -key "$DIR/$name.key" -subj "/CN=$name" -out "$DIR/$name.csr" 2>/dev/null
    printf 'subjectAltName=%s\nbasicConstraints=CA:FALSE\nkeyUsage=digitalSignature\nextendedKeyUsage=serverAuth,clientAuth\n' "$san" >"$DIR/$name.ext"
    openssl x509 -req -in "$DIR/$name.csr" -CA "$DIR/ca.pem" -CAkey "$DIR/ca.key" -CAcreateserial \
        -days 825 -sha256 -extfile "$DIR/$name.ext" -out "$DIR/$name.pem" 2>/dev/null
    rm -f "$DIR/$name.csr" "$DIR/$name.ext"
    echo "$name: $DIR/$name.pem ($san)"
done
