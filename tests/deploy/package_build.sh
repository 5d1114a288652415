#!/bin/bash
# Fixture: builds the Debian package with CPack and unpacks it into a scratch root.
#   package_build.sh CPACK_CONFIG OUT_DIR   -> OUT_DIR/satyrr_*.deb, OUT_DIR/root/
source "$(dirname "$0")/lib.sh"
config="$1"; out="$2"
rm -rf "$out"; mkdir -p "$out"
cpack --config "$config" -B "$out" >"$out/cpack.log" 2>&1 || { cat "$out/cpack.log"; fail "cpack failed"; }
debs=("$out"/satyrr_*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || fail "expected one satyrr_*.deb in $out, found: ${debs[*]}"
dpkg-deb --info "${debs[0]}" >/dev/null || fail "dpkg-deb cannot read ${debs[0]}"
dpkg -x "${debs[0]}" "$out/root"
ln -sf "$(basename "${debs[0]}")" "$out/satyrr.deb"
note "built ${debs[0]}, unpacked into $out/root"
