#!/usr/bin/env bash
# Fetch Debian's own amd64 kernel for the SocketCAN system test (make test-can) into OUT:
# OUT/vmlinux (uncompressed ELF with a PVH entry: QEMU boots it directly, skipping the slow xz
# decompression under TCG) and OUT/modules/{can,can-raw,can-dev,vcan}.ko.
# The kernel ABI name (6.1.0-NN-amd64) changes with Debian point releases, so it is resolved
# from the linux-image-amd64 meta-package. The package is downloaded (apt-get download), never
# installed: the host's /boot is untouched.
set -euo pipefail
OUT=${1:?usage: fetch_kernel.sh OUTDIR}
mkdir -p "$OUT"
resolve() { apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/.*Depends: linux-image-\([0-9].*\)/\1/p' | head -1; }
KVER=$(resolve)
if [ -z "$KVER" ]; then
    apt-get update -qq >/dev/null 2>&1 || true
    KVER=$(resolve)
fi
[ -n "$KVER" ] || { echo "fetch_kernel: cannot resolve linux-image-amd64 (apt lists missing?)" >&2; exit 1; }
cd "$OUT"
ls linux-image-"$KVER"_*_amd64.deb >/dev/null 2>&1 || apt-get download -q linux-image-"$KVER" >/dev/null
rm -rf kernel && mkdir kernel && dpkg -x linux-image-"$KVER"_*_amd64.deb kernel
vmlinuz=kernel/boot/vmlinuz-$KVER
off=$(grep -abo $'\xfd7zXZ\x00' "$vmlinuz" | head -1 | cut -d: -f1)
tail -c +$((off + 1)) "$vmlinuz" | xz -dc > vmlinux.tmp 2>/dev/null || true # trailing data after the xz stream
readelf -h vmlinux.tmp >/dev/null
mv vmlinux.tmp vmlinux
mkdir -p modules
M=kernel/lib/modules/$KVER/kernel
cp $M/net/can/can.ko $M/net/can/can-raw.ko $M/drivers/net/can/dev/can-dev.ko $M/drivers/net/can/vcan.ko modules/
rm -rf kernel
echo "$KVER" > kver
echo "fetch_kernel: $KVER ready in $OUT"
