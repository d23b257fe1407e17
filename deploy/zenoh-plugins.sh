#!/usr/bin/env bash
# Builds zenohd's storage manager and its filesystem backend (deploy/zenoh-plugins: the same
# rustc, Zenoh version, features and locked dependencies as `cargo install zenohd --version
# 1.10.2 --locked`) and copies the two libraries to ~/.zenoh/lib (or $ZENOH_PLUGINS_DIR),
# where zenohd finds them. Skips the build when the libraries there were built by this rustc
# from this lock file. Needs a C++ compiler and libclang (Debian: g++ libclang-dev): the
# backend embeds RocksDB. About 10 minutes on 2 idle cores (20 CPU-minutes: unoptimised).
set -euo pipefail
cd "$(dirname "$0")/zenoh-plugins"
DEST="${ZENOH_PLUGINS_DIR:-$HOME/.zenoh/lib}"
LIBS=(libzenoh_plugin_storage_manager.so libzenoh_backend_fs.so)
STAMP="$(rustc --version) $(sha256sum Cargo.lock Cargo.toml | sha256sum | cut -c1-16)"
if [ "$(cat "$DEST/.twinmesh-plugins" 2>/dev/null)" = "$STAMP" ] \
    && [ -f "$DEST/${LIBS[0]}" ] && [ -f "$DEST/${LIBS[1]}" ]; then
    echo "zenoh plugins up to date in $DEST"
    exit 0
fi
TARGET="${CARGO_TARGET_DIR:-$PWD/target}"
cargo build --release --locked -p zenoh-plugin-storage-manager -p zenoh-backend-filesystem
mkdir -p "$DEST"
for lib in "${LIBS[@]}"; do cp "$TARGET/release/$lib" "$DEST/"; done
echo "$STAMP" > "$DEST/.twinmesh-plugins"
echo "zenoh plugins in $DEST: ${LIBS[*]}"
