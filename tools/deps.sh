#!/usr/bin/env bash
# Install what Topspin needs on a Debian machine: system packages (apt) and the Python venv
# (build/venv, from the pinned tools/requirements.txt). Idempotent: does nothing when all is there.
# As root it installs; otherwise it prints the exact command and exits non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build

APT_PKGS="build-essential libeigen3-dev libcunit1-dev libccd-dev libinih-dev can-utils
gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm qemu-system-x86 busybox-static cpio
xz-utils cppcheck clang-tidy clang-format python3 python3-venv"
# Extra apt packages a module needs can be listed one per line in mk/*.apt
for f in mk/*.apt; do [ -f "$f" ] && APT_PKGS="$APT_PKGS $(grep -v '^#' "$f" | tr '\n' ' ')"; done

missing=""
for p in $APT_PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
    cmd="apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends$missing"
    if [ "$(id -u)" -eq 0 ]; then
        echo "deps: installing Debian packages:$missing"
        sh -c "$cmd" >build/deps-apt.log 2>&1 || { cat build/deps-apt.log; echo "deps: apt-get failed" >&2; exit 1; }
    else
        echo "deps: missing Debian packages:$missing" >&2
        echo "deps: run as root:  $cmd" >&2
        exit 1
    fi
fi

VENV=build/venv
PY=${PYTHON:-python3}
stamp=$VENV/.requirements.stamp
if [ ! -x "$VENV/bin/python" ] || ! cmp -s tools/requirements.txt "$stamp"; then
    echo "deps: creating Python venv in $VENV from tools/requirements.txt"
    "$PY" -m venv "$VENV"
    "$VENV/bin/pip" install -q --disable-pip-version-check -r tools/requirements.txt
    cp tools/requirements.txt "$stamp"
fi
