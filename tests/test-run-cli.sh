#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# test-run-cli.sh - `pedalsim run` on the host, no CAN needed (log: backend):
#   - a --fast batch run: candump -L format (strict, and python-can's reader),
#     timestamps = simulated time per step, frames per message exactly per the
#     DBC cycle times, CRC and alive counters, values decoded with
#     python3-canmatrix against the CSV log (tests/can/check_fastlog.py);
#     the same at 500 Hz; log:- on stdout; two runs bit-identical; the last
#     frame is the final Status (STOPPED);
#   - a simulation fault -> exit 1, the final Status says FAULT;
#   - bad options -> exit 2 with a message naming the option (--rate and
#     --duration ranges as --help states them; --can-base in decimal or hex);
#   - the CSV and the candump log naming one file (also standard output as
#     "-" and as /dev/stdout or the file it is redirected to) -> exit 2;
#   - a refused command line (usage or CAN interface) leaves existing
#     --csv / candump files untouched;
#   - socketcan:nonexistent on this CAN-less kernel -> clear message, exit 1;
#   - SIGINT / SIGTERM of a paced run -> exit 0, statistics, complete logs
#     ending with the final Status (STOPPED);
#   - --idle holds the simulation at step 0; uncreatable log -> exit 2.
set -u
BUILD=${BUILD:-build}
PYTHON=${PYTHON:-/usr/bin/python3}
PS=$BUILD/pedalsim
here=$(cd "$(dirname "$0")" && pwd)
pass=0
fail=0
ok() { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }
check() { if eval "$1"; then ok "$2"; else bad "$2${3:+: $3}"; fi; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if [ ! -x "$PS" ]; then
    bad "$PS not built"
    echo "test-run-cli: $pass passed, $fail failed"
    exit 1
fi

# --- batch run, 1 kHz ------------------------------------------------------------
timeout 60 "$PS" run --fast --duration 3 --can "log:$tmp/a.log" --log-iface vcan0 \
    --csv "$tmp/a.csv" 2>"$tmp/a.err"
rc=$?
check '[ $rc -eq 0 ]' "--fast --duration 3 with log:FILE exits 0" "exit $rc: $(head -3 "$tmp/a.err")"
check 'grep -q "periods: 3000 of 1000 us" "$tmp/a.err"' "3000 periods of 1 ms reported"
"$PYTHON" "$here/can/check_fastlog.py" "$tmp/a.log" "$tmp/a.csv" 1000 3000 vcan0 >"$tmp/chk.out" 2>&1
rc=$?
sed 's/^/    /' "$tmp/chk.out" | grep -v "passed, .* failed"
check '[ $rc -eq 0 ]' "1 kHz batch log: $(tail -n 1 "$tmp/chk.out")"

# --- the same at 500 Hz ----------------------------------------------------------------
timeout 60 "$PS" run --fast --rate 500 --duration 2 --can "log:$tmp/b.log" --csv "$tmp/b.csv" \
    --quiet 2>"$tmp/b.err"
rc=$?
"$PYTHON" "$here/can/check_fastlog.py" "$tmp/b.log" "$tmp/b.csv" 2000 1000 can0 >"$tmp/chk.out" 2>&1
rc2=$?
grep -E "FAIL" "$tmp/chk.out" | sed 's/^/    /'
check '[ $rc -eq 0 ] && [ $rc2 -eq 0 ]' "500 Hz batch log: $(tail -n 1 "$tmp/chk.out")"

# --- determinism and stdout ---------------------------------------------------------------
timeout 60 "$PS" run --fast --duration 3 --can "log:$tmp/a2.log" --log-iface vcan0 \
    --csv "$tmp/a2.csv" --quiet 2>/dev/null
check 'cmp -s "$tmp/a.log" "$tmp/a2.log" && cmp -s "$tmp/a.csv" "$tmp/a2.csv"' \
    "two identical batch runs give bit-identical candump and CSV logs"
timeout 60 "$PS" run --fast --duration 3 --log-iface vcan0 --quiet >"$tmp/stdout.log" 2>/dev/null
check 'cmp -s "$tmp/a.log" "$tmp/stdout.log"' "log:- (the default) writes the same lines on stdout"

# --- a simulation fault: exit 1, the final Status says FAULT (SIM_FAULT flag) -------------------
timeout 60 "$PS" run --fast --duration 1 --param foot_pedal_x_m=0 --param foot_pedal_z_m=0 \
    --param kkt_pivot_min=1e-3 --can "log:$tmp/fault.log" >/dev/null 2>"$tmp/fault.err"
rc=$?
check '[ $rc -eq 1 ] && grep -q "state FAULT" "$tmp/fault.err" && "$PYTHON" -c "import sys; sys.path.insert(0, \"$here/can\"); import pslog; db = pslog.load_db(); f = pslog.parse_candump(\"$tmp/fault.log\")[-1]; d = pslog.decode(db, f); sys.exit(0 if f.id == 0x118 and int(d[\"State\"]) == 4 and int(d[\"FaultFlags\"]) & 64 and f.t_us == 1001000 else 1)"' \
    "a simulation fault (singular KKT): exit 1, the final Status says FAULT with SIM_FAULT" \
    "exit $rc: $(head -n 3 "$tmp/fault.err" | tr '\n' ' ') last: $(tail -n 1 "$tmp/fault.log")"

# --- bad usage: exit 2 with a message naming the option -----------------------------------
usage_case() {
    local want=$1
    shift
    local out rc
    out=$(timeout 10 "$PS" run "$@" 2>&1 >/dev/null)
    rc=$?
    if [ $rc -eq 2 ] && echo "$out" | grep -q -- "$want"; then
        ok "run $* -> exit 2: $(echo "$out" | head -n 1)"
    else
        bad "run $* -> exit $rc (want 2 and '$want'): $out"
    fi
}
usage_case "--rate" --rate abc
# 1e10 periods and a half-hundredth: not whole (a relative tolerance let
# it pass); its digits shown in full
usage_case "--duration 1000000.0000005 s is not a whole number of loop periods" --fast --idle \
    --rate 10000 --duration 1000000.0000005 --can log:/dev/null
usage_case "--param 'rider_mass_kg=90': the parameter is already set by an earlier --param" \
    --param rider_mass_kg=80 --param rider_mass_kg=90
# a control byte in an interface name would reach every candump line
usage_case "--log-iface '(not echoed)': expected 1..15 printable" --fast --duration 0.002 \
    --log-iface "$(printf 'c\033[31m')"
# --log-iface names log: lines only: with socketcan: it never acted (the
# candump file names the real interface), and was not even checked
usage_case "--log-iface only applies to --can log:" --duration 0.002 --can socketcan:vcan0 \
    --candump "$tmp/never.log" --log-iface mybus
usage_case "--can '(not echoed)': an interface name has 1..15 printable" --duration 0.002 \
    --can "socketcan:$(printf 'v\001can0')"
# an option that cannot act is refused, not ignored
usage_case "--csv-every only applies to --csv" --fast --duration 0.01 --can log:/dev/null --csv-every 5
usage_case "--rt-priority only applies to --rt" --fast --duration 0.01 --can log:/dev/null --rt-priority 50
usage_case "--sndbuf only applies to --can socketcan:IFACE, not --can log:/dev/null" --fast \
    --duration 0.01 --can log:/dev/null --sndbuf 8192
usage_case "--rx-max only applies to --can socketcan:IFACE" --fast --duration 0.01 \
    --can log:/dev/null --rx-max 4
usage_case "--force only applies to --table file:PATH" --fast --duration 0.01 --can log:/dev/null --force
usage_case "--rate" --rate 0
usage_case "--rate" --rate 3000
# a rate just off a valid one is refused and echoed in full, not rounded to it
usage_case "--rate 1000.0005: the loop period (999999.5" --rate 1000.0005 --fast --duration 0.01
usage_case "--duration" --duration -1
usage_case "--duration" --duration
usage_case "--model" --model bicycle
usage_case "--can" --can vcan0
usage_case "--can" --can socketcan:
usage_case "--effort" --effort 101
usage_case "--rk" --rk rk5
usage_case "--param" --param exc_level
usage_case "--param" --param no_such_parameter=1
# --param values: the range and kind named, the same number rules as a config file
usage_case "--param 'proj_max_iter=5.5': out of range (a whole number in \[1, 50\])" --param proj_max_iter=5.5
usage_case "--param 'trainer_crr=0.5': out of range (\[0, 0.1\])" --param trainer_crr=0.5
usage_case "--param 'rider_mass_kg=1e-400': '1e-400' is below the smallest normal double" \
    --param rider_mass_kg=1e-400
usage_case "'4.9999999999999999999' is not a whole number in decimal digits" \
    --param proj_max_iter=4.9999999999999999999
usage_case "--bogus" --bogus
usage_case "--csv" --csv - --can log:-
# the CSV and the candump log named differently but one file (neither exists
# yet: it used to pass and then fail on the log's lock, "another process")
ln -s same.log "$tmp/same2.log"
usage_case "--csv '$tmp/./same.log': the same file as the candump log '$tmp/same.log'" \
    --fast --duration 0.01 --can "log:$tmp/same.log" --csv "$tmp/./same.log"
usage_case "--csv '$tmp/same.log': the same file as the candump log '$tmp/same2.log'" \
    --fast --duration 0.01 --can "log:$tmp/same2.log" --csv "$tmp/same.log"
check '[ ! -e "$tmp/same.log" ]' "the same file under two names: nothing written"
# standard output under another name ("-" and /dev/stdout, /proc/self/fd/1,
# or the file it is redirected to): the two logs would interleave in it
# (they did, exit 0)
for spec in "log:- --csv /dev/stdout" "log:/dev/stdout --csv -" "log:/proc/self/fd/1 --csv -"; do
    # shellcheck disable=SC2086
    timeout 10 "$PS" run --fast --duration 0.01 --quiet --can $spec 2>"$tmp/so.err" | cat >"$tmp/so.out"
    rc=${PIPESTATUS[0]}
    check '[ $rc -eq 2 ] && grep -q "the same file as the candump log .* (standard output)" "$tmp/so.err" && [ ! -s "$tmp/so.out" ]' \
        "run --can $spec into a pipe -> exit 2, nothing written" "exit $rc: $(head -n 1 "$tmp/so.err")"
done
echo OLD >"$tmp/so.csv"
timeout 10 "$PS" run --fast --duration 0.01 --quiet --can log:- --csv "$tmp/so.csv" \
    2>"$tmp/so.err" >>"$tmp/so.csv"
rc=$?
check '[ $rc -eq 2 ] && grep -q "(standard output)" "$tmp/so.err" && [ "$(cat "$tmp/so.csv")" = OLD ]' \
    "run --can log:- --csv FILE >>FILE -> exit 2, FILE kept" "exit $rc: $(head -n 1 "$tmp/so.err")"
timeout 10 "$PS" run --fast --duration 0.01 --quiet --can log:/dev/null --csv /dev/null 2>"$tmp/so.err"
check '[ $? -eq 0 ]' "run --can log:/dev/null --csv /dev/null (one device, both logs) runs" "$(head -1 "$tmp/so.err")"
timeout 10 "$PS" run --fast --duration 0.01 --quiet --can log:- --csv /dev/null >/dev/null 2>"$tmp/so.err"
check '[ $? -eq 0 ]' "run --can log:- --csv /dev/null >/dev/null (a device both take) still runs" \
    "$(head -n 1 "$tmp/so.err")"
usage_case "--rt" --rt --fast
usage_case "--candump" --candump x.log --can log:-
usage_case "--can-base" --can-base 0x800
usage_case "--can-base" --can-base 0x7F0 --duration 0.01
usage_case "valid bases 0..0x7CC" --can-base 2000 --duration 0.01
# --duration 0 is refused (not "forever"); without --duration: until stopped
usage_case "--duration '0': expected a time 0 < S" --duration 0
# --rate: message, exit code and --help agree on the accepted rates
usage_case "--rate '10': expected a number in 500..10000" --rate 10
usage_case "--rate '40': expected a number in 500..10000" --rate 40
usage_case "--rate '400': expected a number in 500..10000" --rate 400
usage_case "valid rates: 500, 1000, 2000, 2500, 4000, 5000, 8000, 10000 Hz" --rate 625 --duration 0.01
usage_case "--log-iface" --log-iface ''
# --duration: a whole number of loop periods, never rounded (1.5 periods ran 2)
usage_case "--duration 0.0015 s is not a whole number of loop periods (--rate 1000 Hz: 0.001 s; 1.5 periods)" \
    --fast --duration 0.0015 --can log:-
usage_case "--duration 0.001 s is not a whole number of loop periods (--rate 500 Hz" \
    --fast --duration 0.001 --rate 500 --can log:-
usage_case "not a whole number of loop periods" --fast --duration 1e-5 --can log:-
usage_case "--table 'file': the table replay is file:PATH or file:builtin" --table file --duration 0.01
usage_case "--param: the parameters break a relation: the legs' mass fractions 2 x (thigh 0.3 + shank 0.15 + foot 0.1) = 1.1 must be below 0.9" \
    --duration 0.01 --param thigh_mass_frac=0.3 --param shank_mass_frac=0.15 --param foot_mass_frac=0.1
usage_case "--param: the parameters break a relation: anderson_hip_flex_c5_rad_s (2) must be above anderson_hip_flex_c4_rad_s (2.095)" \
    --duration 0.01 --param anderson_hip_flex_c5_rad_s=2
help=$(timeout 10 "$PS" run --help 2>&1 | tr -s ' \n' ' ')
rates_ok=1
for hz in 500 1000 2000 2500 4000 5000 8000 10000; do
    timeout 20 "$PS" run --fast --duration 0.01 --rate $hz --can "log:$tmp/rate.log" --quiet || rates_ok=0
done
check '[ $rates_ok -eq 1 ] && echo "$help" | grep -q "500, 1000, 2000, 2500, 4000, 5000, 8000 or 10000 Hz" && echo "$help" | grep -q "0 < S <= 1e7, a whole number of loop periods (without --duration: run until stopped"' \
    "--help lists the 8 loop rates the schedule accepts (each runs) and --duration's range"
# --can-base takes decimal or 0x hex, like ps-trainer's
timeout 10 "$PS" run --fast --duration 0.001 --can-base 0x200 --can "log:$tmp/base.log" --quiet
rc=$?
timeout 10 "$PS" run --fast --duration 0.001 --can-base 512 --can "log:$tmp/base10.log" --quiet
rc2=$?
check '[ $rc -eq 0 ] && [ $rc2 -eq 0 ] && head -n 1 "$tmp/base.log" | grep -q " can0 210#" && cmp -s "$tmp/base.log" "$tmp/base10.log"' \
    "--can-base 0x200 and 512 accepted, the stream moves to 0x200" "exit $rc/$rc2: $(head -n 1 "$tmp/base.log")"

# --- a refused command line leaves existing logs untouched --------------------------------------
keep_case() {
    local want=$1
    shift
    local rc
    echo GOOD >"$tmp/k.csv"
    echo GOOD >"$tmp/k.log"
    timeout 10 "$PS" run --fast --duration 0.01 --csv "$tmp/k.csv" "$@" >/dev/null 2>"$tmp/k.err"
    rc=$?
    check '[ $rc -eq $want ] && [ "$(cat "$tmp/k.csv")" = GOOD ] && [ "$(cat "$tmp/k.log")" = GOOD ]' \
        "run $* -> exit $want, existing CSV and candump files unchanged" \
        "exit $rc, csv $(head -c 40 "$tmp/k.csv"), log $(head -c 40 "$tmp/k.log"): $(head -n 1 "$tmp/k.err")"
}
keep_case 2 --rate 50 --can "log:$tmp/k.log"
keep_case 2 --rate 625 --can "log:$tmp/k.log"
keep_case 2 --can-base 2000 --can "log:$tmp/k.log"
keep_case 2 --table file --can "log:$tmp/k.log"
keep_case 2 --param thigh_mass_frac=0.3 --param shank_mass_frac=0.15 --param foot_mass_frac=0.1 \
    --can "log:$tmp/k.log"
keep_case 2 --can "log:$tmp/k.csv"
keep_case 1 --can socketcan:nosuch0 --candump "$tmp/k.log"
keep_case 2 --can "log:$tmp/k.log" --csv /nonexistent-dir/x.csv
# an output naming an input file (links followed) is refused; the input is kept
printf '0 effort 50\n0.05 end\n' >"$tmp/in.scn"
ln -sf "$tmp/in.scn" "$tmp/in-link.scn"
cp results/track.csv "$tmp/in-table.csv"
for outopt in "--csv $tmp/in-link.scn" "--can log:$tmp/in.scn" "--can socketcan:nosuch0 --candump $tmp/in.scn" \
              "--csv $tmp/in-table.csv"; do
    # shellcheck disable=SC2086
    timeout 10 "$PS" run --fast --duration 0.01 --model track --scenario "$tmp/in.scn" \
        --table "file:$tmp/in-table.csv" $outopt >/dev/null 2>"$tmp/in.err"
    rc=$?
    check '[ $rc -eq 2 ] && grep -q "(the same file): refusing to overwrite an input" "$tmp/in.err" && [ "$(cat "$tmp/in.scn")" = "$(printf "0 effort 50\n0.05 end")" ] && cmp -s results/track.csv "$tmp/in-table.csv"' \
        "run $outopt: an output that is the scenario or table file is refused, the input kept" \
        "exit $rc: $(head -n 1 "$tmp/in.err")"
done

out=$(timeout 10 "$PS" run --help 2>&1)
rc=$?
check '[ $rc -eq 0 ] && echo "$out" | grep -q "usage: pedalsim run"' "--help prints the usage, exit 0"

# --- no SocketCAN on this kernel -------------------------------------------------------------
out=$(timeout 10 "$PS" run --can socketcan:nonexistent --duration 1 2>&1)
rc=$?
echo "    $out" | head -n 2
check '[ $rc -eq 1 ] && echo "$out" | grep -q "socketcan:nonexistent: "' \
    "socketcan:nonexistent -> clear message naming it, exit 1 (not a crash, not a hang)" "exit $rc"

# --- unwritable logs ---------------------------------------------------------------------------
out=$(timeout 10 "$PS" run --fast --duration 0.1 --can log:/nonexistent-dir/x.log 2>&1)
rc=$?
check '[ $rc -eq 2 ] && echo "$out" | grep -q "/nonexistent-dir/x.log"' \
    "uncreatable candump log -> message naming the file, exit 2 (a bad path)" "exit $rc: $out"
out=$(timeout 10 "$PS" run --fast --duration 0.1 --can "log:$tmp/u.log" --csv /nonexistent-dir/x.csv 2>&1)
rc=$?
check '[ $rc -eq 2 ] && echo "$out" | grep -q "/nonexistent-dir/x.csv" && [ ! -e "$tmp/u.log" ]' \
    "uncreatable CSV log -> message naming the file, exit 2, the candump log not created" "exit $rc: $out"
# an empty name and a link into a missing folder are bad paths too (they
# passed the check and failed at the open: exit 1)
out=$(timeout 10 "$PS" run --fast --duration 0.1 --can "log:$tmp/u.log" --csv "" 2>&1)
rc=$?
check '[ $rc -eq 2 ] && echo "$out" | grep -q "cannot create CSV log: empty output path" && [ ! -e "$tmp/u.log" ]' \
    "--csv '' -> exit 2, the candump log not created" "exit $rc: $out"
ln -s "$tmp/no-such-dir/x.log" "$tmp/dangling.log"
out=$(timeout 10 "$PS" run --fast --duration 0.1 --can "log:$tmp/dangling.log" 2>&1)
rc=$?
check '[ $rc -eq 2 ] && echo "$out" | grep -q "no-such-dir/x.log: cannot create a file in its folder" && [ -L "$tmp/dangling.log" ]' \
    "a candump log that is a link into a missing folder -> exit 2, the link kept" "exit $rc: $out"
# a full disk: a "full" character device (1,7) made in the temporary folder
if mknod "$tmp/full" c 1 7 2>/dev/null; then
    # 60 s of simulated time (a fraction of a second of loop): the writer's
    # first write fails long before the end (1 s was sometimes over before
    # the writer thread ran: then the run ends as planned, exit 1 all the same)
    out=$(timeout 30 "$PS" run --fast --duration 60 --can "log:$tmp/full" 2>&1)
    rc=$?
    periods=$(echo "$out" | sed -n 's/^  periods: \([0-9]*\) of.*/\1/p')
    check '[ $rc -eq 1 ] && echo "$out" | grep -q "candump log .$tmp/full.: write error: No space left on device (0 lines written" && echo "$out" | grep -q "stopped by a log write error" && echo "$out" | grep -q "logs: 0 candump lines" && [ "${periods:-60000}" -lt 60000 ]' \
        "a full disk is reported naming the file, the --fast run stops early ($periods of 60000 periods), 0 lines claimed, exit 1" \
        "exit $rc: $(echo "$out" | head -n 2)"
else
    echo "  note: mknod not permitted; the full-device case did not run"
fi

# --- signals: clean stop of a paced run ---------------------------------------------------------
stop_case() {
    local sig=$1 name=$2
    "$PS" run --can "log:$tmp/$sig.log" --csv "$tmp/$sig.csv" 2>"$tmp/$sig.err" &
    local pid=$!
    sleep 1.5
    kill "-$sig" "$pid"
    local rc=0 waited=0
    while kill -0 "$pid" 2>/dev/null && [ $waited -lt 100 ]; do
        sleep 0.1
        waited=$((waited + 1))
    done
    if kill -0 "$pid" 2>/dev/null; then
        kill -KILL "$pid"
        bad "SIG$sig: still running 10 s later (killed)"
        return
    fi
    wait "$pid"
    rc=$?
    local periods rows
    periods=$(sed -n 's/^  periods: \([0-9]*\) of.*/\1/p' "$tmp/$sig.err")
    rows=$(($(wc -l <"$tmp/$sig.csv") - 1))
    sed 's/^/    /' "$tmp/$sig.err" | grep -E "stopped|periods|latency|compute|overruns|logs"
    check '[ $rc -eq 0 ] && grep -q "stopped by $name" "$tmp/$sig.err"' "$name stops the run, exit 0" "exit $rc"
    check 'grep -q "wake-up latency: min" "$tmp/$sig.err" && grep -q "tx frames:" "$tmp/$sig.err"' \
        "$name: statistics printed"
    check '[ -n "$periods" ] && [ "$periods" -gt 500 ] && [ "$rows" -eq "$periods" ]' \
        "$name: CSV complete (one row per period: $rows rows, $periods periods)"
    check '"$PYTHON" -c "import sys; sys.path.insert(0, \"$here/can\"); import pslog; f = pslog.parse_candump(\"$tmp/$sig.log\"); sys.exit(0 if len(f) > 0 else 1)"' \
        "$name: candump log complete and well-formed to its last line"
    check '"$PYTHON" -c "import sys; sys.path.insert(0, \"$here/can\"); import pslog; db = pslog.load_db(); f = pslog.parse_candump(\"$tmp/$sig.log\")[-1]; d = pslog.decode(db, f); sys.exit(0 if f.id == 0x118 and int(d[\"State\"]) == 3 and pslog.frame_crc(f.id, f.data) == f.data[7] else 1)"' \
        "$name: the last frame is a final Status with State STOPPED (valid Crc)"
}
stop_case INT SIGINT
stop_case TERM SIGTERM

# --- idle start ------------------------------------------------------------------------------------
timeout 20 "$PS" run --fast --idle --duration 0.5 --can "log:$tmp/idle.log" --csv "$tmp/idle.csv" --quiet
rc=$?
check '[ $rc -eq 0 ] && [ "$(($(wc -l <"$tmp/idle.csv") - 1))" -eq 500 ] && awk -F, "NR == 1 && (\$3 != \"state\" || \$6 != \"step\") {bad = 1} NR > 1 && (\$3 != 1 || \$6 != 0) {bad = 1} END {exit bad}" "$tmp/idle.csv"' \
    "--idle: 500 periods in state IDLE and step 0 throughout (waits for a Control START)" \
    "exit $rc, $(wc -l <"$tmp/idle.csv") lines"

# --- --rt: works where permitted, else a clear message ----------------------------------------------
out=$(timeout 20 "$PS" run --rt --duration 0.3 --can "log:$tmp/rt.log" 2>&1)
rc=$?
if [ $rc -eq 0 ]; then
    ok "--rt permitted here: SCHED_FIFO + mlockall run completed"
    echo "$out" | grep -E "latency|compute" | sed 's/^/    /'
else
    check '[ $rc -eq 1 ] && echo "$out" | grep -q -- "--rt: "' "--rt not permitted: clear message, exit 1" \
        "exit $rc: $out"
fi

# --rt refused (an unprivileged user: no SCHED_FIFO) is found before any
# log is opened: the old logs survive
if [ "$(id -u)" -eq 0 ] && command -v setpriv >/dev/null; then
    mkdir -p "$tmp/rtu" && chmod 777 "$tmp/rtu" && chmod o+x "$tmp"
    echo GOOD >"$tmp/rtu/k.csv" && echo GOOD >"$tmp/rtu/k.log" && chmod 666 "$tmp/rtu"/k.*
    out=$(timeout 20 setpriv --reuid=65534 --regid=65534 --clear-groups \
        "$PS" run --rt --duration 0.1 --csv "$tmp/rtu/k.csv" --can "log:$tmp/rtu/k.log" 2>&1)
    rc=$?
    check '[ $rc -eq 1 ] && echo "$out" | grep -q -- "--rt: cannot switch to SCHED_FIFO" && grep -qx GOOD "$tmp/rtu/k.csv" && grep -qx GOOD "$tmp/rtu/k.log"' \
        "--rt refused for an unprivileged user before any log is opened (old logs kept)" "exit $rc: $out"
else
    echo "  note: not root or no setpriv: the unprivileged --rt case did not run"
fi

# --- SIGINT then SIGTERM: the first signal is the one reported ---------------------------------
# Both sent back to back (often pending together: the kernel would run the
# second handler first); three rounds, each must say SIGINT.
first_ok=0
for round in 1 2 3; do
    "$PS" run --can "log:$tmp/it.log" 2>"$tmp/it.err" &
    pid=$!
    sleep 0.5
    kill -INT "$pid"
    kill -TERM "$pid"
    waited=0
    while kill -0 "$pid" 2>/dev/null && [ $waited -lt 100 ]; do
        sleep 0.1
        waited=$((waited + 1))
    done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid"
    wait "$pid"
    rc=$?
    if [ $rc -eq 0 ] && grep -q "stopped by SIGINT" "$tmp/it.err"; then
        first_ok=$((first_ok + 1))
    else
        echo "    round $round: exit $rc: $(head -1 "$tmp/it.err")"
    fi
done
check '[ $first_ok -eq 3 ]' "SIGINT then SIGTERM: reported as stopped by SIGINT, exit 0 ($first_ok of 3 rounds)"

# --- a closed pipe on stdout (log:-): EPIPE stops a --fast run at once, exit 1 -----------------
rc=$(timeout 30 "$PYTHON" -c '
import os, subprocess, sys
r, w = os.pipe()
os.close(r)
with open(sys.argv[1], "wb") as err:
    p = subprocess.run(sys.argv[2:], stdout=w, stderr=err)
print(p.returncode)' "$tmp/epipe.err" "$PS" run --fast --duration 3600 --can log:-)
check '[ "$rc" = 1 ] && grep -q "candump log .standard output.: write error: Broken pipe (0 lines written" "$tmp/epipe.err" && grep -q "stopped by a log write error" "$tmp/epipe.err"' \
    "log:- into a closed pipe: --fast run of 3600 s stops at once, names standard output, exit 1" \
    "exit $rc: $(head -2 "$tmp/epipe.err" | tr '\n' ' ')"

# --- a stalled log reader does not hold up SIGINT / SIGTERM ----------------------------------------
# release_fifo FIFO: open FIFO for writing and close it again (O_RDWR never
# blocks): a reader still blocked in open() because the command under test
# never opened the FIFO (it failed first) then reads end-of-file, so waiting
# for the reader cannot hang the test.
release_fifo() {
    local fd
    exec {fd}<>"$1"
    exec {fd}>&-
}
# The CSV goes into a FIFO whose reader sleeps 4 s before reading anything.
stall_case() { # label, first signal, second signal or "", extra options...
    local label=$1 s1=$2 s2=$3 pid rdr waited rc rows
    shift 3
    rm -f "$tmp/st.fifo" && mkfifo "$tmp/st.fifo"
    (sleep 4; cat) <"$tmp/st.fifo" >"$tmp/st.csv" &
    rdr=$!
    "$PS" run "$@" --can "log:$tmp/st.log" --csv "$tmp/st.fifo" 2>"$tmp/st.err" &
    pid=$!
    sleep 1
    kill "-$s1" "$pid"
    if [ -n "$s2" ]; then sleep 0.2; kill "-$s2" "$pid" 2>/dev/null; fi
    waited=0
    while kill -0 "$pid" 2>/dev/null && [ $waited -lt 50 ]; do
        sleep 0.1
        waited=$((waited + 1))
    done
    if kill -0 "$pid" 2>/dev/null; then
        kill -KILL "$pid"
        wait "$pid"
        release_fifo "$tmp/st.fifo"
        wait "$rdr"
        bad "$label: still running 5 s after SIG$s1 (killed)"
        return
    fi
    wait "$pid"
    rc=$?
    release_fifo "$tmp/st.fifo"
    wait "$rdr"
    rows=$(sed -n 's/^  logs: [0-9]* candump lines, \([0-9]*\) csv rows.*/\1/p' "$tmp/st.err")
    check '[ $rc -eq 0 ] && grep -q "stopped by SIG$s1" "$tmp/st.err" && grep -q "CSV log .$tmp/st.fifo.: the reader stalled" "$tmp/st.err" && grep -q "tx frames:" "$tmp/st.err"' \
        "$label: stops within $((waited / 10)).$((waited % 10)) s, stopped by SIG$s1, statistics, exit 0" \
        "exit $rc: $(grep -E "stopped|stalled" "$tmp/st.err" | tr '\n' ' ')"
    check '[ -n "$rows" ] && [ "$(($(wc -l <"$tmp/st.csv") - 1))" -eq "$rows" ] && awk -F, "NR == 1 {n = NF} NF != n {bad = 1} END {exit bad}" "$tmp/st.csv" && [ "$(tail -c 1 "$tmp/st.csv" | od -An -c | tr -d " ")" = "\n" ]' \
        "$label: the CSV has whole lines only, as many rows as reported ($rows)" \
        "$(wc -l <"$tmp/st.csv") lines"
    check '"$PYTHON" -c "import sys; sys.path.insert(0, \"$here/can\"); import pslog; db = pslog.load_db(); f = pslog.parse_candump(\"$tmp/st.log\")[-1]; d = pslog.decode(db, f); sys.exit(0 if f.id == 0x118 and int(d[\"State\"]) == 3 else 1)"' \
        "$label: the candump log ends with the final Status (STOPPED)"
}
stall_case "--fast, stalled CSV reader, SIGINT" INT "" --fast
stall_case "paced, stalled CSV reader, SIGINT then SIGTERM 0.2 s later" INT TERM
# the run had done all its periods when the signal came: it says so (it
# said "stopped by SIGINT")
rm -f "$tmp/st.fifo" && mkfifo "$tmp/st.fifo"
(sleep 4; cat) <"$tmp/st.fifo" >"$tmp/st.csv" &
rdr=$!
"$PS" run --duration 0.5 --can "log:$tmp/st.log" --csv "$tmp/st.fifo" 2>"$tmp/st.err" &
pid=$!
sleep 1.5
kill -INT "$pid"
wait "$pid"
rc=$?
release_fifo "$tmp/st.fifo"
wait "$rdr"
check '[ $rc -eq 0 ] && grep -q "finished (--duration 0.5 s), then SIGINT while the logs were written" "$tmp/st.err" && grep -q "periods: 500 of" "$tmp/st.err"' \
    "paced --duration 0.5, stalled reader, SIGINT after the last period: 'finished, then SIGINT while the logs were written'" \
    "exit $rc: $(grep -E "finished|stopped" "$tmp/st.err" | tr '\n' ' ')"

# --- two runs on the same log file: the second is refused, the first's file untouched ----------------
"$PS" run --duration 3 --can "log:$tmp/lk.log" --csv "$tmp/lk.csv" 2>"$tmp/lk1.err" &
pid=$!
sleep 1
out=$(timeout 10 "$PS" run --fast --duration 1 --can "log:$tmp/lk2.log" --csv "$tmp/lk.csv" 2>&1)
rc=$?
out2=$(timeout 10 "$PS" run --fast --duration 1 --can "log:$tmp/lk.log" 2>&1)
rc2=$?
wait "$pid"
rc1=$?
periods=$(sed -n 's/^  periods: \([0-9]*\) of.*/\1/p' "$tmp/lk1.err")
check '[ $rc -eq 1 ] && echo "$out" | grep -q "CSV log .$tmp/lk.csv. is being written by another process" && [ $rc2 -eq 1 ] && echo "$out2" | grep -q "candump log .$tmp/lk.log. is being written by another process"' \
    "a second run on a log file being written: refused naming the file, exit 1" "exit $rc/$rc2: $out $out2"
check '[ $rc1 -eq 0 ] && [ "$periods" = 3000 ] && [ "$(($(wc -l <"$tmp/lk.csv") - 1))" -eq 3000 ] && awk -F, "NR == 1 {n = NF} NF != n {bad = 1} END {exit bad}" "$tmp/lk.csv"' \
    "the first run's CSV is untouched by the refused one (3000 whole rows)" \
    "exit $rc1, periods $periods, $(wc -l <"$tmp/lk.csv") lines"

# --- --table file:T: an optimal table replayed by the runner ----------------------------------
# column of the CSV log by name, last row
col() { awk -F, -v c="$2" 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == c) k = i} END {print $k}' "$1"; }
T=results/track.csv
want=$(sed -n 's/^# distance_m: //p' "$T")
for spec in "$T" builtin; do
    rm -f "$tmp/tf.csv"
    timeout 60 "$PS" run --fast --model track --duration 6 --table "file:$spec" \
        --can "log:$tmp/tf.log" --csv "$tmp/tf.csv" --quiet
    rc=$?
    got=$(col "$tmp/tf.csv" distance_m)
    check '[ $rc -eq 0 ] && [ "$got" = "$want" ] && [ "$(col "$tmp/tf.csv" table)" = 1 ]' \
        "run --table file:$spec (track, 1 kHz): 6 s reach the table's distance $want m exactly" \
        "exit $rc, distance $got"
done
# past the table's end its map drives: the rider goes on pedalling
timeout 60 "$PS" run --fast --model track --duration 8 --table "file:$T" \
    --can "log:$tmp/tf.log" --csv "$tmp/tf8.csv" --quiet
rc=$?
cad=$(col "$tmp/tf8.csv" cadence_rpm)
check '[ $rc -eq 0 ] && awk -v c="$cad" "BEGIN {exit !(c > 60)}"' \
    "run --table file: 8 s, 2 s on the map after the table: still pedalling (cadence $cad rpm)" "exit $rc"
# a table excitation that is not a multiple of 2^-15: rounded, with a warning (as sim)
awk -F, 'BEGIN { OFS = "," } /^#/ || /^t_s/ || done { print; next } { $2 = "0.50000001"; done = 1; print }' \
    "$T" >"$tmp/round.csv"
out=$(timeout 20 "$PS" run --fast --model track --duration 0.1 --table "file:$tmp/round.csv" \
    --can "log:$tmp/tf.log" --quiet 2>&1)
rc=$?
check '[ $rc -eq 0 ] && echo "$out" | grep -q "pedalsim run: warning: .*round.csv: 1 excitations were not multiples of 2^-15"' \
    "run --table file: excitations off the 2^-15 grid are rounded with a warning" "exit $rc: $out"
# the trainer takes the ergometer's map from the start; --effort scales it
for eff in 100 50; do
    timeout 60 "$PS" run --fast --model trainer --duration 5 --effort $eff \
        --table "file:results/ergometer.csv" --can "log:$tmp/tt.log" --csv "$tmp/tt$eff.csv" --quiet
    echo "$?" >"$tmp/tt$eff.rc"
done
c100=$(col "$tmp/tt100.csv" cadence_rpm)
c50=$(col "$tmp/tt50.csv" cadence_rpm)
check '[ "$(cat "$tmp/tt100.rc")" = 0 ] && [ "$(cat "$tmp/tt50.rc")" = 0 ] && awk -v a="$c100" -v b="$c50" "BEGIN {exit !(a > 30 && b > 0 && b < a)}"' \
    "run --model trainer --table file:ergometer.csv: the map drives the trainer (5 s: $c100 rpm; --effort 50: $c50 rpm)"
# a scenario that switches to the table: refused without one, runs with one
printf '0 start\n0.1 table file\n0.2 reset\n0.5 end\n' >"$tmp/tf.scn"
out=$(timeout 20 "$PS" run --fast --model track --scenario "$tmp/tf.scn" --can "log:$tmp/tf.log" 2>&1)
rc=$?
out2=$(timeout 20 "$PS" run --fast --model track --scenario "$tmp/tf.scn" --table "file:$T" \
    --can "log:$tmp/tf.log" --csv "$tmp/tfs.csv" --quiet 2>&1)
rc2=$?
check '[ $rc -eq 2 ] && echo "$out" | grep -q "tf.scn:2: table file: no table to replay: give --table file:PATH" && [ $rc2 -eq 0 ] && [ "$(col "$tmp/tfs.csv" table)" = 1 ]' \
    "scenario 'table file': refused naming --table file:PATH without a table, replayed with one" \
    "exit $rc/$rc2: $out $out2"
# a scenario's param line that changes the parameters the table replays
# under is refused as --param is (its hash), replayed with --force
printf '0.01 param rider_mass_kg 80\n0.02 reset\n0.03 start\n' >"$tmp/pm.scn"
out=$(timeout 20 "$PS" run --fast --model track --scenario "$tmp/pm.scn" --table "file:$T" \
    --can "log:$tmp/pm.log" --duration 0.1 --quiet 2>&1)
rc=$?
out2=$(timeout 20 "$PS" run --fast --model track --scenario "$tmp/pm.scn" --table "file:$T" \
    --can "log:$tmp/pm.log" --duration 0.1 --quiet --force 2>&1)
rc2=$?
check '[ $rc -eq 2 ] && echo "$out" | grep -q "pm.scn:2: reset: the parameters set so far (the last: param rider_mass_kg on line 1) hash to 0x[0-9a-f]*, the table .* was optimised for 0x[0-9a-f]* (--force replays it anyway)" && [ $rc2 -eq 0 ] && echo "$out2" | grep -q "warning: .*pm.scn:2: reset: .*--force: replaying anyway"' \
    "scenario param line under a file table: refused (hash), replayed with --force and a warning" \
    "exit $rc/$rc2: $out $out2"
# a param line then a start from --idle: the start re-initialises and takes
# it (it was dropped), the run the same as with --param
printf '0 param rider_mass_kg 50\n0 start\n' >"$tmp/ps.scn"
timeout 20 "$PS" run --fast --idle --duration 0.3 --scenario "$tmp/ps.scn" --can log:/dev/null \
    --csv "$tmp/ps1.csv" --quiet 2>"$tmp/ps.err"
rc=$?
timeout 20 "$PS" run --fast --duration 0.3 --param rider_mass_kg=50 --can log:/dev/null \
    --csv "$tmp/ps2.csv" --quiet 2>/dev/null
check '[ $rc -eq 0 ] && cmp -s "$tmp/ps1.csv" "$tmp/ps2.csv" && [ ! -s "$tmp/ps.err" ]' \
    "scenario param + start from idle: taken at that start (the run of --param)" \
    "exit $rc: $(head -2 "$tmp/ps.err")"
# ... and without --idle the start finds the run running: nothing takes it, said
timeout 20 "$PS" run --fast --duration 0.1 --scenario "$tmp/ps.scn" --can log:/dev/null \
    --quiet 2>"$tmp/ps.err"
check '[ $? -eq 0 ] && grep -q "ps.scn:1: param rider_mass_kg: no reset or start from idle follows" "$tmp/ps.err"' \
    "scenario param that no re-initialisation follows: a warning" "$(head -2 "$tmp/ps.err")"
# a scenario cannot change a file table's foot angles (--force or not), as
# --param cannot
printf '0 param init_foot_angle_r_rad -0.2\n0 reset\n0 start\n' >"$tmp/pf.scn"
out=$(timeout 20 "$PS" run --fast --model track --scenario "$tmp/pf.scn" --table "file:$T" \
    --can "log:$tmp/pf.log" --duration 0.1 --quiet --force 2>&1)
check '[ $? -eq 2 ] && echo "$out" | grep -q "pf.scn:2: reset: the parameters set init_foot_angle_r_rad = -0.2 rad, the table.s initial right foot angle is .*a table brings its own"' \
    "scenario foot angle against a file table's: refused, --force or not" "$out"
# the simulator's brake acts on the trainer plant only
printf '0 brake torque 100\n' >"$tmp/pb.scn"
out=$(timeout 20 "$PS" run --fast --model ergometer --scenario "$tmp/pb.scn" \
    --can "log:$tmp/pb.log" --duration 0.1 --quiet 2>&1)
rc=$?
printf '0 model trainer\n0 reset\n0 start\n0.01 brake torque 10\n' >"$tmp/pb2.scn"
timeout 20 "$PS" run --fast --model ergometer --scenario "$tmp/pb2.scn" --can "log:$tmp/pb.log" \
    --duration 0.1 --quiet 2>/dev/null
rc2=$?
check '[ $rc -eq 2 ] && echo "$out" | grep -q "pb.scn:1: brake: the simulator.s brake acts on the trainer model only, and the model here is ergometer" && [ $rc2 -eq 0 ]' \
    "scenario brake line on the ergometer: refused; after 'model trainer' and a reset: taken" \
    "exit $rc/$rc2: $out"
# a parameter of another model changes neither the replay nor the hash:
# the scenario line is taken, --param says it acts on another model
printf '0.01 param ergo_inertia_kgm2 5\n0.02 reset\n0.03 start\n' >"$tmp/po.scn"
out=$(timeout 20 "$PS" run --fast --model track --scenario "$tmp/po.scn" --table "file:$T" \
    --can "log:$tmp/po.log" --duration 0.1 --quiet 2>&1)
rc=$?
out2=$(timeout 20 "$PS" run --fast --model track --param trainer_coulomb_Nm=1 --table "file:$T" \
    --can "log:$tmp/po.log" --duration 0.1 --quiet 2>&1)
rc2=$?
check '[ $rc -eq 0 ] && [ $rc2 -eq 0 ] && echo "$out" | grep -q "^pedalsim run: warning: .*po.scn:1: param ergo_inertia_kgm2 acts on the ergometer model only: it changes nothing on the track model the reset on line 2 sets up" && echo "$out2" | grep -q "^pedalsim run: warning: trainer_coulomb_Nm = 1 acts on the trainer model only: it changes nothing on the track model"' \
    "another model's parameter under a file table: taken, with a warning (scenario line, --param)" \
    "exit $rc/$rc2: $out $out2"
# refused before anything is written, naming what to change
refuse() { # label, fragment, args...
    local label=$1 frag=$2
    shift 2
    echo GOOD >"$tmp/rf.csv"
    timeout 20 "$PS" run --fast --duration 1 --can "log:$tmp/rf.log" --csv "$tmp/rf.csv" "$@" \
        >"$tmp/rf.out" 2>"$tmp/rf.err"
    local rc=$?
    if [ $rc -eq 2 ] && grep -qF -- "$frag" "$tmp/rf.err" && [ "$(cat "$tmp/rf.csv")" = GOOD ]; then
        ok "$label"
    else
        bad "$label: exit $rc, $(head -c 300 "$tmp/rf.err")"
    fi
}
refuse "--table file (no table) -> exit 2" "file:PATH or file:builtin" --table file
refuse "--table file: (empty) -> exit 2" "file: needs a table" --table file:
refuse "--table file:missing -> exit 2 naming it" "$tmp/none.csv" --model track --table "file:$tmp/none.csv"
refuse "--table file: an ergometer table on the track -> exit 2" "model" --model track \
    --table file:results/ergometer.csv
refuse "--table file: at 500 Hz, a 1-ms table -> exit 2 naming the rate" "give --rate 1000 --rk rk4" \
    --model track --rate 500 --table "file:$T"
refuse "--table file: with --rk rk3, an rk4 table -> exit 2" "give --rate 1000 --rk rk4" \
    --model track --rk rk3 --table "file:$T"
# the header (its policy lines included) and the column line, then rows
nh=$(( $(grep -c '^#' "$T") + 1 ))
ec=$(sed -n "$((nh + 101))p" "$T" | cut -d, -f32)
ed=$(sed -n "$((nh + 101))p" "$T" | cut -d, -f33)
head -n "$((nh + 100))" "$T" | sed "s/^# steps: 6000/# steps: 100/; s/^# end_crank_angle_rad: .*/# end_crank_angle_rad: $ec/; s/^# end_cadence_rpm: .*/# end_cadence_rpm: $ed/" >"$tmp/short.csv"
refuse "--table file: a table of less than one revolution (no map) -> exit 2" "no crank-angle x cadence map" \
    --model track --table "file:$tmp/short.csv"

# a scenario's AppUser masses a trainer refuses (a 600-kg rider): sent on
# the bus for the controller under test, refused by the simulator's own
# plant as a scenario event (it was counted as a rejected received frame,
# and Status carried RX_REJECT with nothing received)
printf '0 model trainer\n0 reset\n0 start\n0 user 600 10\n0.5 end\n' >"$tmp/user.scn"
out=$("$PS" run --fast --scenario "$tmp/user.scn" --can "log:$tmp/user.log" 2>&1)
rc=$?
check '[ $rc -eq 0 ] && grep -q " 133#" "$tmp/user.log" && echo "$out" | grep -q "rejected 0 " && echo "$out" | grep -q "5 of 5 events applied, 1 refused" && echo "$out" | grep -q "first refused: .*user.scn:4: user: value out of range"' \
    "scenario user 600 kg: on the bus, refused by the plant as an event, no frame rejected" "exit $rc: $out"

# a CSV that cannot be written: at most its 2 rows counted, not its header
# (it said "3 not"; how many are made before the run stops on the error
# depends on the writer thread: test_logwriter.c counts exactly)
out=$("$PS" run --fast --duration 0.01 --csv-every 5 --can log:/dev/null --csv /dev/full 2>&1)
rc=$?
check '[ $rc -eq 1 ] && echo "$out" | grep -qE "\(0 rows written, [012] not\)"' \
    "--csv /dev/full: exit 1, no more than the 2 rows counted as lost (not the header)" "exit $rc: $out"

# a trainer parameter on another model changes nothing: said, as for the
# model parameters (it was silent); on the trainer model, no word
out=$("$PS" run --fast --duration 0.01 --param trainer_crr=0.005 --can log:/dev/null 2>&1)
out2=$("$PS" run --fast --duration 0.01 --model trainer --param trainer_crr=0.005 --can log:/dev/null 2>&1)
check 'echo "$out" | grep -q "warning: trainer_crr = 0.005 acts on the trainer model only: it changes nothing on the ergometer model" && ! echo "$out2" | grep -q warning' \
    "--param trainer_crr on the ergometer: a warning; on the trainer: none" "$out / $out2"

# /dev/null as the scenario and the log: a character device is no input
# to protect (it was refused as "overwriting an input")
out=$("$PS" run --fast --duration 0.01 --scenario /dev/null --can log:/dev/null 2>&1)
rc=$?
check '[ $rc -eq 0 ]' "--scenario /dev/null with --can log:/dev/null runs" "exit $rc: $out"

echo "test-run-cli: $pass passed, $fail failed"
[ $fail -eq 0 ]
