#!/usr/bin/env bash
# Makes an OPC UA application instance certificate (openssl): an RSA 2048 key and a
# self-signed certificate whose first subject alternative name is the application URI, as
# OPC UA requires, then DNS:localhost, IP:127.0.0.1 and the listed addresses.
#
#   deploy/opcua-certs.sh <dir> <name> [application-uri] [ip,...]
#
# The URI defaults to urn:twinmesh:edge-agent, the edge agent's OPC UA bridge's. Writes
# <dir>/<name>.der (the certificate, DER: give it to the other side to trust) and
# <dir>/<name>.pem (the private key, readable by the owner only). Valid for 825 days.
# Security policies Basic256Sha256, Aes128_Sha256_RsaOaep and Aes256_Sha256_RsaPss take it.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 <dir> <name> [application-uri] [ip,...]" >&2; exit 2; }
DIR="$1"; NAME="$2"; URI="${3:-urn:twinmesh:edge-agent}"; IPS="${4:-}"
case "$NAME" in
    ''|*[!A-Za-z0-9_-]*) echo "error: name \`$NAME\`: use letters, digits, - and _" >&2; exit 2 ;;
esac
command -v openssl >/dev/null || { echo "error: openssl not found (apt-get install openssl)" >&2; exit 1; }
mkdir -p "$DIR"
umask 077
san="URI:$URI,DNS:localhost,IP:127.0.0.1"
if [ -n "$IPS" ]; then
    IFS=',' read -ra ips <<<"$IPS"
    for ip in "${ips[@]}"; do san="$san,IP:$ip"; done
fi
openssl req -x509 -newkey rsa:2048 -nodes -sha256 -days 825 -subj "/CN=$NAME" \
    -keyout "$DIR/$NAME.pem" -out "$DIR/$NAME.crt" \
    -addext "subjectAltName=$san" \
    -addext "basicConstraints=critical,CA:FALSE" \
    -addext "keyUsage=critical,digitalSignature,nonRepudiation,keyEncipherment,dataEncipherment" \
    -addext "extendedKeyUsage=serverAuth,clientAuth" 2>/dev/null
openssl x509 -in "$DIR/$NAME.crt" -outform DER -out "$DIR/$NAME.der"
rm -f "$DIR/$NAME.crt"
chmod 644 "$DIR/$NAME.der"
echo "$NAME: $DIR/$NAME.der ($URI), key $DIR/$NAME.pem"
