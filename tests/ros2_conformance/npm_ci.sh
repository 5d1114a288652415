#!/bin/bash
# Installs the Node packages of ros2_wire_decode_test (foxglove/package-lock.json, exact
# versions and hashes) into the build tree, once per lock file:
#   npm_ci.sh <npm> <source foxglove dir> <build foxglove dir>
# The CTest fixture ros2_conformance_npm_ci runs it; node_modules is never in the sources.
# Without the npm registry (and nothing in npm's cache) it fails and says so.
set -euo pipefail
npm=$1 src=$2 dst=$3
mkdir -p "$dst"
stamp="$dst/npm_ci.stamp"
if [ -f "$stamp" ] && [ -d "$dst/node_modules" ] && cmp -s "$src/package-lock.json" "$stamp"; then
  echo "npm_ci: node_modules of $(basename "$src")/package-lock.json already installed in $dst"
  exit 0
fi
rm -f "$stamp"
cp "$src/package.json" "$src/package-lock.json" "$dst/"
cd "$dst"
# TLS: npm trusts only its own bundled CAs unless told otherwise. With none configured
# (npm config cafile), trust the system's store (Debian's ca-certificates plus any CA the
# machine's admin added, e.g. a lab's TLS-inspecting proxy): on a fresh Debian 12 behind such a
# proxy npm ci otherwise fails with SELF_SIGNED_CERT_IN_CHAIN (found by fresh-debian-check).
ca_args=()
system_ca=/etc/ssl/certs/ca-certificates.crt
if [ -z "$("$npm" config get cafile 2>/dev/null | grep -v '^null$' || true)" ] && [ -f "$system_ca" ]; then
  ca_args=(--cafile "$system_ca")
fi
if ! "$npm" ci --no-audit --no-fund --ignore-scripts --prefer-offline "${ca_args[@]}" >npm_ci.log 2>&1; then
  cat npm_ci.log
  echo "FAIL: npm ci could not install @foxglove/rosmsg and @foxglove/rosmsg2-serialization" \
       "(tests/ros2_conformance/foxglove/package-lock.json) from the npm registry" \
       "$("$npm" config get registry 2>/dev/null || echo '?'): it must be reachable from this machine" \
       "(or the packages in npm's cache, ~/.npm) for ros2_wire_decode_test"
  exit 1
fi
cat npm_ci.log
cp "$src/package-lock.json" "$stamp"
echo "npm_ci: installed in $dst/node_modules"
