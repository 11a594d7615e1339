#!/bin/bash
# bench-rt.sh - wake-up latency of the 1 kHz loop of `pedalsim run` on this
# host (--can log:/dev/null, so no bus is needed) next to cyclictest (Debian
# rt-tests) with the same 1000 us period, both run here, one after the other,
# first under SCHED_OTHER, then (where permitted) under SCHED_FIFO 80 with
# mlockall (pedalsim run --rt; cyclictest -m -p 80). A benchmark, not a test:
# it prints figures and asserts no bound (a shared machine sees what it sees).
#
# Wake-up latency = time of wake-up - absolute deadline, per period, the same
# quantity for both programs. pedalsim's p99 is the upper edge of its
# histogram bin (at most 3.1 % above the true value, rt_stats.h); cyclictest's
# p99 comes from its 1 us histogram (-h), min/mean/max from its summary.
#
# PS_BENCH_RT_S sets the length of each run in seconds (default 10).
set -u
BUILD=${BUILD:-build}
PS=$BUILD/pedalsim
dur=${PS_BENCH_RT_S:-10}
loops=$((dur * 1000))
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
trap 'exit 143' TERM # Ctrl-C on make bench (run-bench.sh): exit through the EXIT trap

if [ ! -x "$PS" ]; then
    echo "bench-rt: $PS not built" >&2
    exit 1
fi
if ! command -v cyclictest >/dev/null 2>&1; then
    echo "bench-rt: cyclictest not installed (Debian rt-tests; tests/install-deps.sh)" >&2
    exit 1
fi

rows=()
row() { rows+=("$(printf '%-34s %7s %8s %8s %8s %9s  %s' "$@")"); }

# pedalsim run: parse its exit report
runner() {
    local label=$1
    shift
    local load
    load=$(cut -d' ' -f1 /proc/loadavg)
    if ! "$PS" run --can log:/dev/null --rate 1000 --duration "$dur" "$@" 2>"$tmp/r.err"; then
        row "$label" - - - - - "not run: $(head -n 1 "$tmp/r.err")"
        return 1
    fi
    local l c o
    l=$(sed -n 's/^  wake-up latency: min \([0-9.]*\) mean \([0-9.]*\) p99 \([0-9.]*\) max \([0-9.]*\) us (\([0-9]*\) periods)/\5 \1 \2 \3 \4/p' "$tmp/r.err")
    c=$(sed -n 's/^  step compute: min \([0-9.]*\) mean \([0-9.]*\) p99 \([0-9.]*\) max \([0-9.]*\) us.*/mean \2 p99 \3 max \4/p' "$tmp/r.err")
    o=$(sed -n 's/^  overruns: \([0-9]*\),.*/\1/p' "$tmp/r.err")
    # shellcheck disable=SC2086
    row "$label" $l "load $load; overruns $o; step compute us: $c"
}

# cyclictest: min/avg/max from its summary, p99 from its histogram
cyclic() {
    local label=$1
    shift
    local load
    load=$(cut -d' ' -f1 /proc/loadavg)
    if ! cyclictest -m -i 1000 -l "$loops" -q -h 100000 "$@" >"$tmp/c.out" 2>"$tmp/c.err"; then
        row "$label" - - - - - "not run: $(head -n 1 "$tmp/c.err")"
        return 1
    fi
    local s
    s=$(awk '
        /^# Total:/ {n = $3 + 0}
        /^# Min Latencies:/ {mn = $4 + 0}
        /^# Avg Latencies:/ {av = $4 + 0}
        /^# Max Latencies:/ {mx = $4 + 0}
        /^# Histogram Overflows:/ {ov = $4 + 0}
        /^[0-9]+ [0-9]+$/ {h[$1 + 0] = $2 + 0; if ($1 + 0 > top) top = $1 + 0}
        END {
            tot = n + ov; need = int(0.99 * tot); if (need < 0.99 * tot) need++
            acc = 0; p = ">100000"
            for (i = 0; i <= top; i++) { acc += h[i]; if (acc >= need) { p = i; break } }
            printf "%d %d %d %s %d", tot, mn, av, p, mx
        }' "$tmp/c.out")
    # shellcheck disable=SC2086
    row "$label" $s "load $load; cyclictest $* (its mean is whole us)"
}

echo "bench-rt: 1 kHz wake-up latency, ${dur} s per run, $(nproc) CPUs, kernel $(uname -r)"
runner "pedalsim run (SCHED_OTHER)"
cyclic "cyclictest (SCHED_OTHER)"
if runner "pedalsim run --rt (SCHED_FIFO 80)" --rt --rt-priority 80; then
    cyclic "cyclictest -p 80 (SCHED_FIFO 80)" -p 80
else
    row "cyclictest -p 80 (SCHED_FIFO 80)" - - - - - "not run: SCHED_FIFO not permitted here"
fi

printf '%-34s %7s %8s %8s %8s %9s\n' "wake-up latency, us" n min mean p99 max
for r in "${rows[@]}"; do
    echo "$r"
done
exit 0
