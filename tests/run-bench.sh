#!/bin/bash
# `make bench`: benchmarks that print figures (medians, ratios), never pass/fail
# timing assertions. Runs the program $BUILD/tests/bench_X of every
# tests/bench_X.c (one that is not built fails; a stale one whose source is
# gone is not run) and every tests/bench-*.sh script; each prints its own table.
# Each starts with a line "== NAME: load average A B C" and ends with
# "-- NAME: exit S, T s wall"; the run ends with the benchmarks that failed
# (a non-zero exit: a benchmark that could not measure says so and fails)
# and the total wall time. Exit status 0 when every benchmark exited 0, else 1.
# SIGINT / SIGTERM (Ctrl-C) stop the running benchmark and end the run (130).
set -u
BUILD=${BUILD:-build}
export BUILD
rc=0
failed=""
t_all=$(date +%s)
# Each benchmark runs in a process group of its own (timeout(1) makes one;
# no time limit), which a Ctrl-C on the terminal does not reach: on SIGINT /
# SIGTERM the running benchmark's group is stopped here and the run ends.
# Otherwise a benchmark whose program catches SIGINT and exits 0 (pedalsim
# optimize writes its best table, pedalsim run prints its statistics) would
# let its script and this loop go on to the next runs, with make waiting.
cur=""
on_signal() {
    [ -n "$cur" ] && kill -TERM -- "-$cur" 2>/dev/null
    echo "run-bench: interrupted"
    exit 130
}
trap on_signal INT TERM

# one_bench NAME CMD [ARG...]: runs CMD in its own process group; its exit
# status, also noted in $failed when not 0.
one_bench() {
    local name=$1 t0 r
    shift
    t0=$(date +%s)
    timeout 0 "$@" </dev/null &
    cur=$!
    wait "$cur"
    r=$?
    cur=""
    echo "-- $name: exit $r, $(($(date +%s) - t0)) s wall"
    if [ $r -ne 0 ]; then
        failed="$failed $name"
        rc=1
    fi
    return $r
}
head_line() { echo "== $1: load average $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null), $(nproc) CPUs"; }

for src in tests/bench_*.c; do
    [ -f "$src" ] || continue
    b=$BUILD/tests/$(basename "$src" .c)
    head_line "$(basename "$b")"
    if [ -x "$b" ] && [ -f "$b" ]; then
        one_bench "$(basename "$b")" "$b"
    else
        echo "run-bench: $b not built (make bench builds it)"
        failed="$failed $(basename "$b")"
        rc=1
    fi
done
for s in tests/bench-*.sh; do
    [ -f "$s" ] || continue
    head_line "$(basename "$s")"
    one_bench "$(basename "$s")" bash "$s"
done
echo "run-bench: $(($(date +%s) - t_all)) s wall in all, load average $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null) at the end"
if [ -n "$failed" ]; then
    echo "run-bench: FAILED:$failed"
else
    echo "run-bench: every benchmark exited 0"
fi
exit $rc
