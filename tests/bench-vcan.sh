#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# bench-vcan.sh - `make bench`: sustained SocketCAN frame rate on vcan0 with
# zero receiver drops (SO_RXQ_OVFL), measured by $BUILD/hil/vm/vcan_bench
# where vcan works: in the test VM on a kernel without CAN (then the figures
# are those of one emulated CPU under TCG, not of the host), natively on a
# kernel with vcan. Prints figures, asserts nothing about them; fails only
# when the measurement could not run. 15-30 s (more on a busy host).
# Options for vcan_bench through PS_VCAN_BENCH_ARGS (default "-d 1").
set -u
cd "$(dirname "$0")/.." || exit 1
BUILD=${BUILD:-build}
export BUILD
prog="$BUILD/hil/vm/vcan_bench"
if [ ! -x "$prog" ]; then
    echo "bench-vcan: $prog not built (make bench builds it)" >&2
    exit 1
fi
# The emulated CPU competes with everything else on the host: say how busy it was.
echo "bench-vcan: host load average before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) CPUs"
# shellcheck disable=SC2086
bash hil/vm/run-in-vm.sh --timeout 300 --timing -- "$prog" ${PS_VCAN_BENCH_ARGS:--d 1}
rc=$?
echo "bench-vcan: host load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
if [ $rc -ne 0 ]; then
    echo "bench-vcan: FAILED: run-in-vm / vcan_bench exit $rc (124: timeout, 125: the VM harness" \
        "failed, see its run-in-vm: lines on stderr): no figure above is a result"
fi
exit $rc
