#!/bin/sh
# Builds the user-mode-linux guest used to run SocketCAN tests on a kernel without AF_CAN
# (and the fault suite's netem path on a kernel without sch_netem).
#   prepare_guest.sh OUT_DIR
# Needs only Debian 12's archive (apt-get download, no install into the host) and runs as
# root or any user apt-get download works for. Idempotent: a finished OUT_DIR/.ready is
# reused. Produces OUT_DIR/{linux, initramfs.cpio, ip, env}.
set -eu
OUT=$(realpath -m "$1")
SRC=$(cd "$(dirname "$0")" && pwd)
# CAN for the socketcan tests; veth and netem for the fault suite's netem path.
MODULES="can-dev vcan can can-raw can-bcm overlay veth sch_netem"
# A guest prepared with another module list (or another init) is rebuilt.
STAMP="modules: $MODULES; init: $(cksum <"$SRC/guest_init.sh")"
[ -f "$OUT/.ready" ] && [ "$(cat "$OUT/.ready")" = "$STAMP" ] && exit 0
rm -rf "$OUT"
mkdir -p "$OUT/debs" "$OUT/root" "$OUT/tools"
cd "$OUT/debs"
apt-get download user-mode-linux busybox-static kmod iproute2 >"$OUT/download.log" 2>&1 || {
  cat "$OUT/download.log" >&2
  echo "prepare_guest: apt-get download failed (is Debian's archive reachable? try apt-get update)" >&2
  exit 1
}
for deb in *.deb; do dpkg-deb -x "$deb" "$OUT/root"; done
KVER=$(ls "$OUT/root/usr/lib/uml/modules")
[ -n "$KVER" ] || { echo "prepare_guest: no modules in user-mode-linux package" >&2; exit 1; }

# modprobe --show-depends wants ROOT/lib/modules/KVER, and kmod picks its personality
# from argv[0] (the packaged modprobe is an absolute symlink to /bin/kmod).
mkdir -p "$OUT/modroot/lib/modules"
ln -sfn "$OUT/root/usr/lib/uml/modules/$KVER" "$OUT/modroot/lib/modules/$KVER"
ln -sfn "$OUT/root/bin/kmod" "$OUT/tools/modprobe"

IRD="$OUT/initramfs"
mkdir -p "$IRD/bin" "$IRD/modules" "$IRD/proc" "$IRD/sys" "$IRD/dev" "$IRD/host" "$IRD/newroot" "$IRD/ovl"
cp "$OUT/root/bin/busybox" "$IRD/bin/busybox"
: >"$IRD/modules/order"
for m in $MODULES; do
  "$OUT/tools/modprobe" -d "$OUT/modroot" -S "$KVER" --show-depends "$m" | while read -r kind path _; do
    [ "$kind" = insmod ] || continue
    name=$(basename "$path")
    grep -qx "$name" "$IRD/modules/order" && continue
    cp "$path" "$IRD/modules/$name"
    echo "$name" >>"$IRD/modules/order"
  done
done
cp "$SRC/guest_init.sh" "$IRD/init"
chmod +x "$IRD/init"
(cd "$IRD" && find . | "$OUT/root/bin/busybox" cpio -o -H newc >"$OUT/initramfs.cpio" 2>/dev/null)
ln -sfn "$OUT/root/usr/bin/linux.uml" "$OUT/linux"
ln -sfn "$OUT/root/bin/ip" "$OUT/ip"
echo "KVER=$KVER" >"$OUT/env"
echo "$STAMP" >"$OUT/.ready"
echo "prepare_guest: UML $KVER guest ready in $OUT (modules: $(tr '\n' ' ' <"$IRD/modules/order"))"
