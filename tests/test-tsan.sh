#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# test-tsan.sh - the threaded parts of `pedalsim` under ThreadSanitizer
# ($BUILD/tsan/pedalsim, targets/linux/module.mk): every case must end with
# its normal exit status and no ThreadSanitizer report.
#   - run, paced, CSV log into a FIFO whose reader has stalled, SIGINT
#     mid-run: the log writer thread reads the stop flag the loop thread's
#     signal handler sets (logwriter.h stop_request), and abandons the FIFO;
#   - run --fast, candump log into a stalled FIFO, SIGTERM: the producer
#     waiting on a full ring, the writer on the reader, both see the stop;
#   - run --fast to its end into regular files: the rings and the close
#     (logs complete);
#   - optimize on 2 threads, SIGINT sent to the helper thread's id: the
#     handler must still run on the thread that polls the flag
#     (optimize_pool.h "Signals": the helpers block SIGINT and SIGTERM,
#     checked in /proc; a handler run on a helper races the main thread's
#     read of the flag, which ThreadSanitizer sees only when no mutex hand-over
#     happens to order the two); the best so far is written.
# Skips (0 passed, 0 failed) when the compiler has no ThreadSanitizer
# runtime (no $BUILD/tsan/pedalsim is built then).
set -u
BUILD=${BUILD:-build}
TS=$BUILD/tsan/pedalsim
pass=0
fail=0
ok() { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }

tmp=$(mktemp -d)
readers=""
cleanup() {
    local p
    for p in $readers; do kill "$p" 2>/dev/null; done
    rm -rf "$tmp"
}
trap cleanup EXIT

if [ ! -x "$TS" ]; then
    lib=$(${CC:-cc} -print-file-name=libtsan.so 2>/dev/null)
    if [ ! -f "$lib" ]; then
        echo "  skip: the compiler has no ThreadSanitizer runtime (libtsan)"
        echo "test-tsan: 0 passed, 0 failed"
        exit 0
    fi
    bad "$TS not built (make tests-build)"
    echo "test-tsan: $pass passed, $fail failed"
    exit 1
fi
# exitcode 66: a report makes the exit status tell, whatever the command's
export TSAN_OPTIONS="halt_on_error=0 exitcode=66"
# ThreadSanitizer needs a fixed address-space layout on kernels with many
# random mmap bits; setarch -R gives it one (same pid: setarch execs)
run_ts=("$TS")
if command -v setarch >/dev/null 2>&1 && setarch "$(uname -m)" -R true 2>/dev/null; then
    run_ts=(setarch "$(uname -m)" -R "$TS")
fi

# $1 name, $2 expected status, $3 stderr file, $4 status
verdict() {
    local name=$1 want=$2 err=$3 rc=$4 n
    n=$(grep -c 'WARNING: ThreadSanitizer' "$err")
    if [ "$rc" -eq "$want" ] && [ "$n" -eq 0 ]; then
        ok "$name"
    else
        bad "$name: exit $rc (expected $want), $n ThreadSanitizer report(s)"
        grep -A 14 'WARNING: ThreadSanitizer' "$err" | head -40
    fi
}

# A reader that opens the FIFO and never reads ($1 the FIFO).
stalled_reader() {
    mkfifo "$1"
    sleep 60 <"$1" &
    readers="$readers $!"
}

# --- run, paced, stalled CSV reader, SIGINT ------------------------------------
stalled_reader "$tmp/csv.fifo"
timeout 60 "${run_ts[@]}" run --duration 2 --can "log:$tmp/p.log" --csv "$tmp/csv.fifo" \
    >"$tmp/p.out" 2>"$tmp/p.err" &
pid=$!
sleep 0.8
kill -INT "$pid"
wait "$pid"
rc=$?
verdict "run (paced), stalled --csv FIFO, SIGINT: exit 0, no report" 0 "$tmp/p.err" "$rc"
if grep -q 'the reader stalled' "$tmp/p.err" && grep -q 'stopped by SIGINT' "$tmp/p.err"; then
    ok "run (paced): the stalled FIFO abandoned, stopped by SIGINT"
else
    bad "run (paced): no stall / SIGINT message: $(head -c 300 "$tmp/p.err")"
fi

# --- run --fast, stalled candump reader, SIGTERM --------------------------------
stalled_reader "$tmp/can.fifo"
timeout 60 "${run_ts[@]}" run --fast --duration 30 --can "log:$tmp/can.fifo" \
    --csv "$tmp/f.csv" >"$tmp/f.out" 2>"$tmp/f.err" &
pid=$!
sleep 0.8
kill -TERM "$pid"
wait "$pid"
rc=$?
verdict "run --fast, stalled candump FIFO, SIGTERM: exit 0, no report" 0 "$tmp/f.err" "$rc"

# --- run --fast to the end ------------------------------------------------------
timeout 60 "${run_ts[@]}" run --fast --duration 2 --can "log:$tmp/e.log" --csv "$tmp/e.csv" \
    >"$tmp/e.out" 2>"$tmp/e.err"
rc=$?
verdict "run --fast --duration 2: exit 0, no report" 0 "$tmp/e.err" "$rc"
rows=$(($(wc -l <"$tmp/e.csv") - 1))
if [ "$rows" -eq 2000 ] && grep -q "$(wc -l <"$tmp/e.log") candump lines" "$tmp/e.err"; then
    ok "run --fast: 2000 CSV rows, every candump line written"
else
    bad "run --fast: $rows CSV rows, $(wc -l <"$tmp/e.log") candump lines"
fi

# --- optimize, SIGINT to the pool's helper threads ------------------------------
timeout 120 "${run_ts[@]}" optimize --model track --duration 0.5 --budget 0.02 --threads 2 \
    --out "$tmp/o.csv" >"$tmp/o.out" 2>"$tmp/o.err" &
pid=$!
sleep 1.5
ps_pid=$(pgrep -P "$pid" | head -n 1) # the command under timeout
# the pool's helper: the newest thread (ThreadSanitizer's own starts first)
helper=$(ls /proc/"${ps_pid:-none}"/task 2>/dev/null | sort -n | tail -n 1)
if [ -n "$helper" ] && [ "$helper" != "$ps_pid" ]; then
    # blocked in the helper: SIGINT (bit 1) and SIGTERM (bit 14) of SigBlk
    blk=$(awk '/^SigBlk:/ { print $2 }' /proc/"$ps_pid"/task/"$helper"/status 2>/dev/null)
    if [ -n "$blk" ] && (((0x$blk >> 1) & 1)) && (((0x$blk >> 14) & 1)); then
        ok "optimize: the pool's helper thread blocks SIGINT and SIGTERM"
    else
        bad "optimize: the pool's helper thread does not block SIGINT / SIGTERM (SigBlk ${blk:-?})"
    fi
    kill -INT "$helper"
else
    bad "optimize: no helper thread to signal (pid '${ps_pid:-}')"
    kill -INT "$pid"
fi
wait "$pid"
rc=$?
verdict "optimize --threads 2, SIGINT to the helper thread: exit 0, no report" 0 \
    "$tmp/o.err" "$rc"
if [ -s "$tmp/o.csv" ] && grep -q 'interrupted: best so far' "$tmp/o.out"; then
    ok "optimize: interrupted, the best so far written"
else
    bad "optimize: no table or not interrupted: $(head -c 300 "$tmp/o.out")"
fi

echo "test-tsan: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
