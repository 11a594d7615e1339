#!/bin/bash
# bench-model-stack.sh - `make bench`: worst-case stack depth of one
# simulator step (ps_sim_step) and of ps_sim_init on the host, from GCC's
# -fstack-usage frame sizes along the call graph (-fcallgraph-info=su).
# The core is compiled once more into a temporary folder with the core's own
# flags plus -fcallgraph-info=su (the build's .su files next to
# build/obj/src/*.o carry the same frame sizes but no call graph); the
# deepest chain is summed by targets/cortex-m7/stack-report.py. The RK
# stepper's one indirect call (the right-hand side) is resolved to sim.c's
# rhs(). Prints the chains; never fails the bench.
set -u
CC=${CC:-gcc}
here=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
trap 'exit 143' TERM # Ctrl-C on make bench (run-bench.sh): exit through the EXIT trap
cd "$here" || exit 0
flags="-std=c99 -O2 -g -ffp-contract=off -fno-math-errno -fno-trapping-math -ffreestanding
       -fno-stack-protector -fno-common -Iinclude -fstack-usage -fcallgraph-info=su"
for f in src/*.c src/*/*.c; do
    [ -f "$f" ] || continue
    # shellcheck disable=SC2086
    $CC $flags -c "$f" -o "$tmp/$(echo "$f" | tr / _).o" 2>/dev/null ||
        echo "bench-model-stack: cannot compile $f (skipped)"
done
/usr/bin/python3 targets/cortex-m7/stack-report.py --call "ps_rk_step=src/sim.c:rhs" \
    ps_sim_step ps_sim_init -- "$tmp"/*.ci
echo "(host x86-64, $($CC -dumpfullversion 2>/dev/null || $CC -dumpversion), -O2; a"
echo " 'dynamic,bounded' frame has a known upper bound, which is what is summed)"
exit 0
