#!/bin/sh
# Install (idempotently, only what is missing) every Debian package that
# `make`, `make test`, `make lint`, `make cross` and `make bench` need.
# Called by `make deps` (and so by `make test`) and by .ci/run.
# Needs root (or sudo) only when something is missing.
set -eu

# procps (ps, pgrep: tests/test-tsan.sh, tests/test-optimize-cli.sh) is only
# "important", so a minimal Debian 12 image does not have it.
PKGS="build-essential gcc make python3 cppcheck clang-tidy clang libclang-rt-14-dev procps
qemu-system-x86 busybox-static can-utils cpio kmod xz-utils zstd iproute2
gcc-arm-none-eabi qemu-system-arm
python3-canmatrix python3-can python3-numpy python3-sympy
rt-tests librsvg2-bin libxml2-utils"

# The vcan test VM's kernel and initramfs (hil/vm/fetch-kernel.sh): downloaded
# once with apt-get, then cached; silent when already provisioned. A failure
# only warns here: the CAN tests then fail and say why.
provision_vm() {
    bash "$(dirname "$0")/../hil/vm/fetch-kernel.sh" ||
        echo "install-deps: WARNING: the vcan test VM is not provisioned (see above)" >&2
}

missing=""
for p in $PKGS; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing="$missing $p"
    fi
done

if [ -z "$missing" ]; then
    provision_vm
    exit 0
fi

echo "install-deps: installing:$missing" >&2
SUDO=""
if [ "$(id -u)" != "0" ]; then
    if command -v sudo >/dev/null 2>&1; then
        SUDO="sudo"
    else
        echo "install-deps: not root and no sudo; please install:$missing" >&2
        exit 1
    fi
fi
export DEBIAN_FRONTEND=noninteractive
# An old or empty package list finds nothing: refresh it once.
$SUDO apt-get update -qq || true
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null
echo "install-deps: done" >&2
provision_vm
