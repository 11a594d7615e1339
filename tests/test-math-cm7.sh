#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# The math library gives bit-identical results on the host (x86-64) and on
# the Cortex-M7 target: the same digest program (tests/cm7_math/) is linked
# against the host objects $BUILD/obj/src/math/*.o and against the
# cross-compiled objects $BUILD/cm7/obj/src/math/*.o (built by `make cross`
# with the project's flags), the target image runs on QEMU's mps2-an500
# (Cortex-M7, FPv5 double-precision FPU) with semihosting output, and the
# (semihosting output comes on QEMU's stdout/stderr; both are captured) two sets of per-function digests (FNV-1a over every result's 64 bits)
# must be equal. Also proves the comparison can fail (a one-bit change in
# one digest line is detected).
set -u
BUILD=${BUILD:-build}
CROSS_CC=${CROSS_CC:-arm-none-eabi-gcc}
N=${PS_MATH_DIGEST_N:-50000}
[ "${PS_SANITIZE:-0}" = 1 ] && N=2000
pass=0
fail=0
ok()  { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }
finish() { echo "math-cm7: $pass passed, $fail failed"; [ "$fail" -eq 0 ]; exit $?; }

dir=tests/cm7_math
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# objs DIR: the objects of the current src/math/*.c under DIR, or nothing
# when one is missing (not every *.o there: an object of a removed source
# would still be linked and could hide a function the library lost)
objs() {
    local f list=""
    for f in src/math/*.c; do
        [ -f "$1/${f%.c}.o" ] || return 1
        list="$list $1/${f%.c}.o"
    done
    echo "$list"
}
host_objs=$(objs "$BUILD/obj")
cm7_objs=$(objs "$BUILD/cm7/obj")
if [ -z "$host_objs" ]; then
    bad "host math objects of src/math/*.c missing under $BUILD/obj/src/math (build first)"
    finish
fi
if ! command -v "$CROSS_CC" >/dev/null 2>&1 || ! command -v qemu-system-arm >/dev/null 2>&1; then
    bad "$CROSS_CC or qemu-system-arm missing (tests/install-deps.sh installs both)"
    finish
fi
if [ -z "$cm7_objs" ]; then
    bad "Cortex-M7 math objects of src/math/*.c missing under $BUILD/cm7/obj/src/math (make cross)"
    finish
fi

# ps_sqrt must be the FPU instruction on both targets, not a call
if objdump -d "$BUILD/obj/src/math/sqrt.o" | grep -q 'sqrtsd' &&
    ! objdump -dr "$BUILD/obj/src/math/sqrt.o" | grep -Eq 'R_X86_64_(PLT|PC)32[[:space:]]+sqrt'; then
    ok "host ps_sqrt uses sqrtsd"
else
    bad "host ps_sqrt does not use sqrtsd"
fi
if arm-none-eabi-objdump -d "$BUILD/cm7/obj/src/math/sqrt.o" | grep -q 'vsqrt.f64'; then
    ok "Cortex-M7 ps_sqrt uses vsqrt.f64"
else
    bad "Cortex-M7 ps_sqrt does not use vsqrt.f64"
fi

# host side: the digest source compiled as hosted test code
# shellcheck disable=SC2086
if ${CC:-gcc} -std=c99 -O2 -ffp-contract=off -Iinclude -I"$dir" "$dir/math_digest.c" "$dir/host_main.c" \
    $host_objs -o "$tmp/host" && "$tmp/host" "$N" >"$tmp/host.txt"; then
    ok "host digest ($N inputs per function, $(wc -l <"$tmp/host.txt") functions)"
else
    bad "host digest build/run"
    finish
fi

# target side: same digest source, bare metal, linked with the cross objects
# shellcheck disable=SC2086
if "$CROSS_CC" -std=c99 -O2 -ffp-contract=off -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb \
    -ffreestanding -nostdlib -Iinclude -I"$dir" -DPS_DIGEST_N="${N}u" -T "$dir/cm7.ld" \
    -Wl,--gc-sections "$dir/cm7_main.c" "$dir/math_digest.c" $cm7_objs -lgcc -o "$tmp/cm7.elf"; then
    ok "Cortex-M7 image linked without a C library (-nostdlib)"
else
    bad "Cortex-M7 image build"
    finish
fi
timeout 300 qemu-system-arm -M mps2-an500 -cpu cortex-m7 -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel "$tmp/cm7.elf" >"$tmp/cm7.raw" 2>&1
rc=$?
tr -d '\r' <"$tmp/cm7.raw" >"$tmp/cm7.all"
if [ $rc -eq 0 ] && head -n 1 "$tmp/cm7.all" | grep -q '^target cortex-m7$'; then
    ok "Cortex-M7 digest ran under QEMU mps2-an500"
else
    sed 's/^/       /' "$tmp/cm7.raw" | head -n 5
    bad "QEMU run (exit $rc)"
    finish
fi
tail -n +2 "$tmp/cm7.all" >"$tmp/cm7.txt"

if diff -u "$tmp/host.txt" "$tmp/cm7.txt" >"$tmp/diff.txt"; then
    ok "host and Cortex-M7 results bit-identical for all $(wc -l <"$tmp/host.txt") functions"
else
    sed 's/^/       /' "$tmp/diff.txt"
    bad "host and Cortex-M7 results differ"
fi
# the comparison itself must be able to fail
sed '1s/.$/x/' "$tmp/cm7.txt" >"$tmp/cm7.bad"
if ! diff -q "$tmp/host.txt" "$tmp/cm7.bad" >/dev/null; then
    ok "a changed digest line is detected"
else
    bad "the comparison missed a changed digest line"
fi
finish
