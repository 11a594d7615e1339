#!/bin/bash
# `make bench`: benchmarks that print figures (medians, ratios), never pass/fail
# timing assertions. Runs the program $BUILD/tests/bench_X of every
# tests/bench_X.c (one that is not built fails; a stale one whose source is
# gone is not run) and every tests/bench-*.sh script; each prints its own table.
# SIGINT / SIGTERM (Ctrl-C) stop the running benchmark and end the run (130).
set -u
BUILD=${BUILD:-build}
export BUILD
rc=0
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

# one_bench CMD [ARG...]: runs CMD in its own process group; its exit status.
one_bench() {
    timeout 0 "$@" </dev/null &
    cur=$!
    wait "$cur"
    local r=$?
    cur=""
    return $r
}

for src in tests/bench_*.c; do
    [ -f "$src" ] || continue
    b=$BUILD/tests/$(basename "$src" .c)
    echo "== $(basename "$b")"
    if [ -x "$b" ] && [ -f "$b" ]; then
        one_bench "$b" || rc=1
    else
        echo "run-bench: $b not built (make bench builds it)"
        rc=1
    fi
done
for s in tests/bench-*.sh; do
    [ -f "$s" ] || continue
    echo "== $(basename "$s")"
    one_bench bash "$s" || rc=1
done
exit $rc
