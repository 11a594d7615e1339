#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# `make bench`: instructions per simulation step on the Cortex-M7 image,
# counted by QEMU itself, and what they mean for a 480 MHz Cortex-M7.
#
# Method
#   The image runs `bench 6000 scenario` and `bench 6000 sim` (the 6-s
#   start: every step of the replay) under qemu-system-arm -M mps2-an500
#   with -icount shift=0 (deterministic: the virtual clock advances 1 ns per
#   instruction, so SysTick interrupts fall at the same instruction counts
#   in every run) and the TCG plugin $(BUILD)/cm7/qemu_insn_count.so, which
#   counts the guest instructions between the app's bench markers
#   (ps_app_bench_begin/end, around each step) by instruction class.
#   QEMU's DWT cycle counter is not emulated and TCG has no timing model,
#   so instructions are exact and cycles are an estimate (below).
#   Cross-check: with shift=0 the port's SysTick time base must read the
#   same number of microseconds as the plugin counted thousands of
#   instructions over the whole loop.
#
# Cycle estimate (assumptions, stated per class; not measured on silicon):
#   code and data in TCM or resident in the 16 KiB L1 caches (hot code and
#   data sizes are printed), no wait states; then cycles = sum over classes
#   of count x cost, with two cost sets:
#     optimistic    integer ALU/branch/load/store 0.75 (some dual issue),
#                   VADD/VSUB/VMUL.F64 1 (pipelined issue), VMLA-family 2
#                   (two chained operations), VDIV.F64 / VSQRT.F64 29,
#                   VLDR/VSTR 1, VCMP+VMRS 1, other FP 1;
#     conservative  integer 1, branches 2 (taken-branch refill), loads 1,
#                   VADD/VSUB/VMUL.F64 3 (result latency exposed: the code
#                   is mostly dependent chains), VMLA-family 6, VDIV/VSQRT
#                   .F64 33, VLDR/VSTR 2, VCMP+VMRS 3, other FP 2.
#   The highest step rate is 480e6 / cycles-per-step; a 1 kHz real-time
#   loop then has that many times headroom. Pin the real figure down on a
#   board with DWT->CYCCNT around ps_sim_step.
set -u
BUILD=${BUILD:-build}
PYTHON=${PYTHON:-/usr/bin/python3}
ELF=$BUILD/cm7/pedalsim-cm7.elf
PLUGIN=$BUILD/cm7/qemu_insn_count.so
QEMU=${QEMU:-qemu-system-arm}
STEPS=${PS_BENCH_CM7_STEPS:-6000}
if ! command -v arm-none-eabi-gcc >/dev/null 2>&1 || ! command -v "$QEMU" >/dev/null 2>&1; then
    echo "bench-cortex-m7: skipped (arm-none-eabi-gcc or $QEMU missing)"
    exit 0
fi
for f in "$ELF" "$PLUGIN"; do
    if [ ! -f "$f" ]; then
        echo "bench-cortex-m7: $f missing (make bench builds it)"
        exit 1
    fi
done
if ! arm-none-eabi-nm "$ELF" | grep -q ' T ps_scenario_step$'; then
    echo "bench-cortex-m7: the image has no scenario (needs the simulator)"
    exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
trap 'exit 143' TERM # Ctrl-C on make bench (run-bench.sh): exit through the EXIT trap
addr() { arm-none-eabi-nm "$ELF" | awk -v s="$1" '$3 == s { print "0x" $1 }'; }
BEGIN=$(addr ps_app_bench_begin)
END=$(addr ps_app_bench_end)

run() { # MODE -> $tmp/MODE.out (console), $tmp/MODE.cnt (plugin)
    local mode=$1 t0 t1
    t0=$(date +%s.%N)
    timeout --kill-after=5 900 "$QEMU" -M mps2-an500 -cpu cortex-m7 -nographic -monitor none \
        -serial none -icount shift=0,align=off,sleep=off \
        -plugin "$PLUGIN,begin=$BEGIN,end=$END,out=$tmp/$mode.cnt" \
        -semihosting-config "enable=on,target=native,arg=pedalsim-cm7,arg=bench,arg=$STEPS,arg=$mode" \
        -kernel "$ELF" >"$tmp/$mode.out" 2>&1
    local rc=$?
    t1=$(date +%s.%N)
    echo "$rc $(awk "BEGIN{printf \"%.1f\", $t1 - $t0}")" >"$tmp/$mode.rc"
}
run scenario
run sim

"$PYTHON" - "$tmp" "$STEPS" <<'PY'
import sys
tmp, steps = sys.argv[1], int(sys.argv[2])
OPT = dict(fp_div=29, fp_sqrt=29, fp_mul=1, fp_add=1, fp_mac=2, fp_fma=1, fp_cvt=1, fp_cmp=1,
           fp_mov=1, fp_ldst=1, int_ld=0.75, int_st=0.75, int_mul=0.75, int_div=2, branch=0.75,
           other=0.75)
CONS = dict(fp_div=33, fp_sqrt=33, fp_mul=3, fp_add=3, fp_mac=6, fp_fma=3, fp_cvt=2, fp_cmp=3,
            fp_mov=2, fp_ldst=2, int_ld=1, int_st=1, int_mul=2, int_div=12, branch=2, other=1)
MHZ = 480.0
status = 0
for mode, label in (("scenario", "scenario step (excitation + ps_sim_step + CAN frames)"),
                    ("sim", "ps_sim_step alone")):
    rc, wall = open("%s/%s.rc" % (tmp, mode)).read().split()
    out = open("%s/%s.out" % (tmp, mode)).read()
    try:
        kv, cls = {}, {}
        for line in open("%s/%s.cnt" % (tmp, mode)):
            f = line.split()
            if f[0] == "class":
                cls[f[1]] = int(f[2])
            else:
                kv[f[0]] = int(f[1])
    except OSError:
        print("%s: no plugin output (QEMU exit %s)\n%s" % (mode, rc, out))
        status = 1
        continue
    n = kv["windows"]
    if rc != "0" or n != steps:
        print("%s: QEMU exit %s, %d windows for %d steps\n%s" % (mode, rc, n, steps, out))
        status = 1
        continue
    mean = kv["insns_in_windows"] / n
    print("%s, %d steps (QEMU run %s s):" % (label, n, wall))
    print("  instructions per step: mean %.0f, min %d, max %d, first %d, last %d"
          % (mean, kv["window_min"], kv["window_max"], kv["window_first"], kv["window_last"]))
    hot = kv["hot_code_bytes"] / 1024.0
    print("  hot code (translation blocks run inside the windows): %.1f KiB%s"
          % (hot, " - more than a 16 KiB L1 I-cache (STM32H7): run it from ITCM (64 KiB)"
             " for the estimate below to hold" if hot > 16.0 else ""))
    tb = None
    for line in out.splitlines():
        if line.startswith("# bench time_us="):
            tb = int(line.split("=")[1])
    if tb is not None:
        print("  time base cross-check (icount shift=0: 1 insn = 1 ns): SysTick time base %d us,"
              " all instructions of the run %.0f us" % (tb, kv["insns_total"] / 1000.0))
    mix = ", ".join("%s %.1f" % (k, v / n) for k, v in sorted(cls.items(), key=lambda kv: -kv[1])
                    if v)
    print("  per step by class: " + mix)
    if cls.get("fp_fma", 0):
        print("  WARNING: fused multiply-add instructions executed (-ffp-contract=off expected none)")
        status = 1
    for name, cost in (("optimistic", OPT), ("conservative", CONS)):
        cyc = sum(cost[k] * v for k, v in cls.items()) / n
        print("  %-12s %8.0f cycles/step -> %6.2f us at %.0f MHz, highest step rate %5.2f kHz"
              " (%.1fx a 1 kHz loop)" % (name, cyc, cyc / MHZ, MHZ, MHZ * 1e3 / cyc,
                                          MHZ * 1e3 / cyc))
    fpdiv = (cls.get("fp_div", 0) + cls.get("fp_sqrt", 0)) / n
    print("  VDIV/VSQRT.F64 alone: %.0f per step = %.0f..%.0f cycles (%.0f..%.0f %% of the estimate)"
          % (fpdiv, fpdiv * 29, fpdiv * 33,
             100 * fpdiv * 29 / (sum(OPT[k] * v for k, v in cls.items()) / n),
             100 * fpdiv * 33 / (sum(CONS[k] * v for k, v in cls.items()) / n)))
    print()
sys.exit(status)
PY
rc=$?
# Static stack chain of the step (GCC -fstack-usage / -fcallgraph-info).
# the call graphs of the image's own objects (the core and
# targets/cortex-m7/module.mk's CM7_SRC), not every .ci in the folder: one
# left by a removed or renamed source would redefine its functions' frames
cis=()
for f in src/*.c src/*/*.c targets/cortex-m7/*.c targets/replay/*.c; do
    cis+=("$BUILD/cm7/obj/${f%.c}.ci")
done
echo "worst stack chains (static, from the .su/.ci files):"
"$PYTHON" targets/cortex-m7/stack-report.py --elf "$ELF" --call ps_rk_step=src/sim.c:rhs \
    ps_sim_step ps_scenario_step -- "${cis[@]}" | sed 's/^/  /'
if [ "${PIPESTATUS[0]}" -ne 0 ]; then
    echo "bench-cortex-m7: FAILED: stack-report.py (a .ci file missing: make bench builds them)"
    rc=1
fi
exit $rc
