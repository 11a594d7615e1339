#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# Benchmark of `pedalsim optimize` (make bench; prints figures, asserts
# nothing about time):
#  1. the 6-s track-bike problem on 2 threads, then the finer-parametrisation
#     check (--check): time to solution and the check's gain (the 0.5 %
#     near-optimality criterion);
#  2. the same problem on 1 thread: single-core time to solution, and the
#     table must be byte-identical to the 2-thread one (determinism);
#  3. the 6-s ergometer problem on 2 threads with --check;
#  4. recomputing from the committed track table for an 80-kg rider
#     (--start results/track.csv, rider_mass_kg = 80) on 2 threads with
#     --check: its time to solution, the gain over the start.
# The machine's load average is printed with each run: the reference
# machine has 2 cores shared with other work, and the times scale with it.
# Each time is one run (a run takes minutes; the optimiser prints its own
# wall and CPU time and the load average at the end): judge a difference
# between two such runs against a repeat. A run that fails is named, its
# output shown, and the benchmark exits 1; the determinism check runs only
# when both tables were written.
# BENCH_OPT_QUICK=1 runs with --budget 0.1 (a smoke run of the script).
set -u
BUILD=${BUILD:-build}
PS=$BUILD/pedalsim
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
trap 'exit 143' TERM # Ctrl-C on make bench (run-bench.sh): exit through the EXIT trap
budget=1
failed=""
[ "${BENCH_OPT_QUICK:-0}" = 1 ] && budget=0.1

figure() { # file key; says so when the optimiser did not print the key
    grep -q "^$2 = " "$1" || { echo "(missing:$2)"; return; }
    grep "^$2 = " "$1" | head -n 1 | sed "s/^$2 = //"
}

run() { # name model threads check-flag [more optimize arguments]
    local name=$1 model=$2 threads=$3 check=$4
    shift 4
    echo "== $name: load average $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
    "$PS" optimize --model "$model" --threads "$threads" --budget "$budget" --quiet $check \
        --out "$tmp/$name.csv" "$@" >"$tmp/$name.out" 2>&1
    local rc=$?
    if [ $rc -ne 0 ]; then
        echo "   FAILED (exit $rc)"
        cat "$tmp/$name.out"
        failed="$failed $name"
        return 1
    fi
    echo "   distance:            $(figure "$tmp/$name.out" distance_m)"
    echo "   peak power:          $(figure "$tmp/$name.out" peak_power_W) W"
    echo "   cadence at the end:  $(figure "$tmp/$name.out" cadence_end_rpm) rpm"
    if grep -q '^start_solution_m = ' "$tmp/$name.out"; then
        echo "   start policy:        $(figure "$tmp/$name.out" start_solution_m | cut -d' ' -f1) m under these parameters"
        echo "   refinement gain:     $(figure "$tmp/$name.out" refinement_gain_pct | cut -d" " -f1) % over the start"
    else
        echo "   refinement gain:     $(figure "$tmp/$name.out" refinement_gain_pct | cut -d" " -f1) % over the phased solution"
    fi
    echo "   time to solution:    $(figure "$tmp/$name.out" time_to_solution_s)"
    if [ -n "$check" ]; then
        echo "   finer parametrisation: $(figure "$tmp/$name.out" finer_parametrisation_m) m, gain $(figure "$tmp/$name.out" finer_parametrisation_gain_pct | cut -d' ' -f1) % (criterion < 0.5 %)"
    fi
    grep '^stage_' "$tmp/$name.out" | sed 's/^/   /'
}

ok2=0
run track-2threads track 2 --check && ok2=1
if run track-1thread track 1 "" && [ $ok2 -eq 1 ]; then
    if cmp -s "$tmp/track-2threads.csv" "$tmp/track-1thread.csv"; then
        echo "   1-thread table byte-identical to the 2-thread one: yes"
    else
        echo "   1-thread table byte-identical to the 2-thread one: NO"
        failed="$failed determinism"
    fi
fi
run ergometer-2threads ergometer 2 --check
printf 'rider_mass_kg = 80\n' >"$tmp/m80.cfg"
run track-start-80kg track 2 --check --config "$tmp/m80.cfg" --start results/track.csv
if [ -n "$failed" ]; then
    echo "bench-optimize: FAILED:$failed"
    exit 1
fi
exit 0
