#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# bench-model-stack.sh - `make bench`: worst-case stack depth of one
# simulator step (ps_sim_step) and of ps_sim_init on the host, from GCC's
# -fstack-usage frame sizes along the call graph (-fcallgraph-info=su).
# The core is compiled once more into a temporary folder with the core's own
# flags (CORE_CFLAGS, read from the Makefile) plus -fcallgraph-info=su,
# without LTO, as the core is linked into the tests and the Cortex-M7 image
# (pedalsim's LTO link inlines across files, so its frames differ); the
# deepest chain is summed by targets/cortex-m7/stack-report.py. The RK
# stepper's one indirect call (the right-hand side) is resolved to sim.c's
# rhs(). Prints the chains. A core file that does not compile, or a report
# that fails, fails the benchmark (exit 1): a call graph with a file missing
# would sum a chain that is too short.
set -u
CC=${CC:-gcc}
here=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
trap 'exit 143' TERM # Ctrl-C on make bench (run-bench.sh): exit through the EXIT trap
cd "$here" || exit 1
# the core's flags as the Makefile has them (CORE_CFLAGS: no LTO there)
core=$(make -s --no-print-directory print-core-cflags 2>/dev/null)
case " $core " in
*" -ffreestanding "*) ;;
*)
    echo "bench-model-stack: FAILED: CORE_CFLAGS from the Makefile: '$core'"
    exit 1
    ;;
esac
flags="$core -Iinclude -fstack-usage -fcallgraph-info=su"
bad=0
for f in src/*.c src/*/*.c; do
    [ -f "$f" ] || continue
    # shellcheck disable=SC2086
    if ! $CC $flags -c "$f" -o "$tmp/$(echo "$f" | tr / _).o" 2>"$tmp/cc.err"; then
        echo "bench-model-stack: FAILED: cannot compile $f:"
        head -n 5 "$tmp/cc.err"
        bad=1
    fi
done
[ $bad -eq 0 ] || exit 1
if ! /usr/bin/python3 targets/cortex-m7/stack-report.py --call "ps_rk_step=src/sim.c:rhs" \
    ps_sim_step ps_sim_init -- "$tmp"/*.ci; then
    echo "bench-model-stack: FAILED: stack-report.py"
    exit 1
fi
echo "(host x86-64, $($CC -dumpfullversion 2>/dev/null || $CC -dumpversion), the core's flags:"
echo " $(echo " $core " | grep -oE ' -(O[0-9sg]?|f[a-z-]+=?[a-z]*)' | tr -d '\n'); a"
echo " 'dynamic,bounded' frame has a known upper bound, which is what is summed)"
exit 0
