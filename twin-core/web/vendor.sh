#!/usr/bin/env bash
# The page's front-end files (three.js, uPlot), vendored in web/vendor/ at the versions that
# package-lock.json pins, with their licences: the build embeds them and needs neither Node.js
# nor the network. This script refreshes them from the npm registry (`npm ci`, which checks
# each package against the lock file's sha512 integrity) and rewrites vendor/SHA256SUMS;
# `vendor.sh --check` fetches them the same way and fails if the committed copies differ.
# (twin-core's unit tests check the committed files against vendor/SHA256SUMS.)
# To move to another version: edit package.json, `npm install --package-lock-only`, run this.
set -euo pipefail
cd "$(dirname "$0")"
FILES=(
    three/LICENSE
    three/build/three.module.js
    three/build/three.core.js
    three/examples/jsm/controls/OrbitControls.js
    three/examples/jsm/loaders/STLLoader.js
    three/examples/jsm/loaders/OBJLoader.js
    three/examples/jsm/loaders/ColladaLoader.js
    three/examples/jsm/loaders/collada/ColladaParser.js
    three/examples/jsm/loaders/collada/ColladaComposer.js
    three/examples/jsm/loaders/TGALoader.js
    uplot/LICENSE
    uplot/dist/uPlot.esm.js
    uplot/dist/uPlot.min.css
)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cp package.json package-lock.json "$tmp/"
(cd "$tmp" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
if [ "${1:-}" = "--check" ]; then
    for f in "${FILES[@]}"; do
        cmp -s "$tmp/node_modules/$f" "vendor/$f" || { echo "vendor/$f differs from npm's" >&2; exit 1; }
    done
    (cd vendor && sha256sum -c --quiet SHA256SUMS)
    echo "vendor/ matches the npm registry's packages"
    exit 0
fi
rm -rf vendor/three vendor/uplot
for f in "${FILES[@]}"; do
    mkdir -p "vendor/$(dirname "$f")"
    cp "$tmp/node_modules/$f" "vendor/$f"
done
(cd vendor && sha256sum "${FILES[@]}" > SHA256SUMS)
echo "vendored: three $(node -p "require('$tmp/node_modules/three/package.json').version"), uplot $(node -p "require('$tmp/node_modules/uplot/package.json').version")"
