#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# bench-rt.sh - wake-up latency of the 1 kHz loop of `pedalsim run` on this
# host (--can log:/dev/null, so no bus is needed) next to cyclictest (Debian
# rt-tests) with the same 1000 us period, both run here, first under
# SCHED_OTHER, then (where permitted) under SCHED_FIFO 80 with mlockall
# (pedalsim run --rt; cyclictest -m -p 80). A benchmark, not a test: it
# prints figures and asserts no bound (a shared machine sees what it sees).
#
# The two programs are interleaved in the order pedalsim, cyclictest,
# cyclictest, pedalsim (runs #1 and #2 of each), so that a change of the
# machine's load during the benchmark falls on both; each row has the load
# average at its start, and the ratios pedalsim / cyclictest of the mean and
# of the p99 are computed per pair of adjacent runs (#1 with #1, #2 with #2).
#
# Wake-up latency = time of wake-up - absolute deadline, per period, the same
# quantity for both programs. pedalsim's p99 is the upper edge of its
# histogram bin (at most 3.1 % above the true value, rt_stats.h); cyclictest's
# p99 comes from its 1 us histogram (-h), min/mean/max from its summary.
#
# PS_BENCH_RT_S sets the length of each run in seconds (default 5; 8 runs:
# about 40 s). Exit status 1 when a run fails or its report cannot be read
# (the row says why); SCHED_FIFO not permitted here skips the --rt rows with
# that reason (exit 0).
set -u
BUILD=${BUILD:-build}
PS=$BUILD/pedalsim
dur=${PS_BENCH_RT_S:-5}
case $dur in '' | *[!0-9]* | 0)
    echo "bench-rt: PS_BENCH_RT_S '$dur' is not a whole number of seconds >= 1" >&2
    exit 2
    ;;
esac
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

status=0
rows=()
row() { rows+=("$(printf '%-38s %7s %8s %8s %8s %9s  %s' "$@")"); }
# figures of the last run: n min mean p99 max
fig=""

# runner LABEL [ARG...]: one paced pedalsim run, its exit report parsed.
# Returns 0, 1 (failed) or 2 (--rt not permitted here).
runner() {
    local label=$1
    shift
    local load
    load=$(cut -d' ' -f1 /proc/loadavg)
    fig=""
    if ! "$PS" run --can log:/dev/null --rate 1000 --duration "$dur" "$@" 2>"$tmp/r.err"; then
        if grep -q -e "--rt: cannot switch to SCHED_FIFO" -e "--rt: mlockall" "$tmp/r.err"; then
            row "$label" - - - - - "skipped: $(grep -m 1 -- "--rt: " "$tmp/r.err" | cut -c1-90)"
            return 2
        fi
        row "$label" - - - - - "FAILED: $(head -n 1 "$tmp/r.err")"
        return 1
    fi
    local l c o
    l=$(sed -n 's/^  wake-up latency: min \([0-9.]*\) mean \([0-9.]*\) p99 \([0-9.]*\) max \([0-9.]*\) us (\([0-9]*\) periods)/\5 \1 \2 \3 \4/p' "$tmp/r.err")
    c=$(sed -n 's/^  step compute: min \([0-9.]*\) mean \([0-9.]*\) p99 \([0-9.]*\) max \([0-9.]*\) us.*/mean \2 p99 \3 max \4/p' "$tmp/r.err")
    o=$(sed -n 's/^  overruns: \([0-9]*\),.*/\1/p' "$tmp/r.err")
    # shellcheck disable=SC2086
    set -- $l
    if [ $# -ne 5 ] || [ -z "$c" ] || [ -z "$o" ]; then
        row "$label" - - - - - "FAILED: the runner's report has no latency / compute / overruns line"
        return 1
    fi
    fig=$l
    row "$label" "$@" "load $load; overruns $o; step compute us: $c"
}

# cyclic LABEL [ARG...]: one cyclictest run; min/avg/max from its summary,
# p99 from its histogram. Returns 0 or 1.
cyclic() {
    local label=$1
    shift
    local load
    load=$(cut -d' ' -f1 /proc/loadavg)
    fig=""
    if ! cyclictest -m -i 1000 -l "$loops" -q -h 100000 "$@" >"$tmp/c.out" 2>"$tmp/c.err"; then
        row "$label" - - - - - "FAILED: $(head -n 1 "$tmp/c.err")"
        return 1
    fi
    local s
    s=$(awk '
        /^# Total:/ {n = $3 + 0; got++}
        /^# Min Latencies:/ {mn = $4 + 0; got++}
        /^# Avg Latencies:/ {av = $4 + 0; got++}
        /^# Max Latencies:/ {mx = $4 + 0; got++}
        /^# Histogram Overflows:/ {ov = $4 + 0}
        /^[0-9]+ [0-9]+$/ {h[$1 + 0] = $2 + 0; if ($1 + 0 > top) top = $1 + 0}
        END {
            if (got < 4 || n + ov == 0) exit 1
            tot = n + ov; need = int(0.99 * tot); if (need < 0.99 * tot) need++
            acc = 0; p = ">100000"
            for (i = 0; i <= top; i++) { acc += h[i]; if (acc >= need) { p = i; break } }
            printf "%d %d %d %s %d", tot, mn, av, p, mx
        }' "$tmp/c.out")
    if [ -z "$s" ]; then
        row "$label" - - - - - "FAILED: cyclictest's summary or histogram not found"
        return 1
    fi
    fig=$s
    # shellcheck disable=SC2086
    row "$label" $s "load $load; cyclictest -m -i 1000${*:+ $*} (its mean is whole us)"
}

ratios=()
# pair CLASS N PEDALSIM_FIG CYCLIC_FIG: the ratio line of one pair
pair() {
    local cls=$1 n=$2 a=$3 b=$4
    [ -n "$a" ] && [ -n "$b" ] || return 0
    # shellcheck disable=SC2086
    ratios+=("$(echo $a $b | awk -v c="$cls" -v n="$n" '{
        m = ($8 + 0 > 0) ? sprintf("%.2f", $3 / $8) : "-"
        p = ($9 + 0 > 0) ? sprintf("%.2f", $4 / $9) : "-"
        printf "%-22s pair #%d: mean %s, p99 %s", c, n, m, p }')")
}

# one_class CLASS PS_LABEL CT_LABEL [--rt ARGS -- CYCLICTEST ARGS]
# runs pedalsim, cyclictest, cyclictest, pedalsim
one_class() {
    local cls=$1 pl=$2 cl=$3
    shift 3
    local pargs=() cargs=()
    while [ $# -gt 0 ] && [ "$1" != -- ]; do
        pargs+=("$1")
        shift
    done
    [ $# -gt 0 ] && shift
    cargs=("$@")
    local r p1 p2 c1 c2
    runner "$pl #1" "${pargs[@]}"
    r=$?
    if [ $r -eq 2 ]; then
        row "$cl" - - - - - "skipped: SCHED_FIFO not permitted here (the pedalsim row says why)"
        return 0
    fi
    [ $r -eq 0 ] || status=1
    p1=$fig
    cyclic "$cl #1" "${cargs[@]}" || status=1
    c1=$fig
    cyclic "$cl #2" "${cargs[@]}" || status=1
    c2=$fig
    runner "$pl #2" "${pargs[@]}" || status=1
    p2=$fig
    pair "$cls" 1 "$p1" "$c1"
    pair "$cls" 2 "$p2" "$c2"
}

t0=$(date +%s)
echo "bench-rt: 1 kHz wake-up latency, ${dur} s per run, $(nproc) CPUs, kernel $(uname -r)," \
    "load average $(cut -d' ' -f1-3 /proc/loadavg) at the start"
one_class "SCHED_OTHER" "pedalsim run (SCHED_OTHER)" "cyclictest (SCHED_OTHER)"
one_class "SCHED_FIFO 80" "pedalsim run --rt (SCHED_FIFO 80)" "cyclictest -p 80 (SCHED_FIFO 80)" \
    --rt --rt-priority 80 -- -p 80

printf '%-38s %7s %8s %8s %8s %9s\n' "wake-up latency, us" n min mean p99 max
for r in "${rows[@]}"; do
    echo "$r"
done
if [ ${#ratios[@]} -gt 0 ]; then
    echo "ratio pedalsim / cyclictest (same pair of adjacent runs):"
    for r in "${ratios[@]}"; do
        echo "  $r"
    done
fi
echo "bench-rt: $(($(date +%s) - t0)) s wall, load average $(cut -d' ' -f1-3 /proc/loadavg) at the end"
[ $status -eq 0 ] || echo "bench-rt: FAILED (a run above)"
exit $status
