#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# test-can-vm.sh - `pedalsim run` on a real SocketCAN vcan, with real
# can-utils, in one boot of the VM harness (hil/vm/run-in-vm.sh; natively on
# a host whose kernel has vcan):
#   (1) the runner streams on vcan0 at 500 Hz (--rt) for about 9 s while
#       `candump -L` records: frame counts per message exactly per the DBC
#       schedule, wall-clock rates per message, CRC / alive counters, values
#       decoded with python3-canmatrix against the runner's CSV log;
#   (2) Control frames sent with `cansend` start, stop and reset the
#       simulation (seen in Status / RunInfo frames);
#   (3) malformed frames and two `cangen` floods are rejected and counted and
#       the stream keeps its rate;
#   (4) `canplayer` replays a recorded slice onto vcan1 and a consumer sees
#       the same values.
#   (5) the bus taken down for 1 s under the runner (trainer model) and the
#       controller ps-trainer (tests/can/vm-bus-down.sh): both name the
#       failure, go on when it works again, and exit 1.
# Also the interface errors: unknown interface, interface down, not a CAN
# interface -> clear message, exit 1.
# The plan is built and the recordings are checked on the host
# (tests/can/make_plan.py, tests/can/check_session.py); only recording and
# driving happen where vcan is. This test never skips: no VM or no vcan is a
# failure.
set -u
BUILD=${BUILD:-build}
PYTHON=${PYTHON:-/usr/bin/python3}
export BUILD
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
pass=0
fail=0
ok() { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }
finish() {
    echo "test-can-vm: $pass passed, $fail failed"
    [ $fail -eq 0 ]
    exit $?
}

if [ ! -x "$BUILD/pedalsim" ]; then
    bad "$BUILD/pedalsim not built"
    finish
fi
BUILD=$(cd "$BUILD" && pwd) # the session changes directory
out="$BUILD/can-vm"
rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)

if ! "$PYTHON" "$here/can/make_plan.py" "$out"; then
    bad "building the control plan (tests/can/make_plan.py)"
    finish
fi

# The session and the interface-error cases, in one VM boot.
cat >"$out/inside.sh" <<EOF
bash "$here/can/vm-session.sh" "$out"
echo "session_exit \$?" >>"$out/session.txt"
cd "$out"
bash "$here/can/vm-bus-down.sh" "$out"
ip link set down vcan1
for spec in socketcan:vcan9 socketcan:vcan1 socketcan:lo; do
    "$BUILD/pedalsim" run --can "\$spec" --duration 1 >/dev/null 2>"err.\${spec#socketcan:}"
    echo "iface_exit \${spec#socketcan:} \$?" >>"$out/session.txt"
done
EOF
t0=$(date +%s.%N)
(cd "$repo" && hil/vm/run-in-vm.sh --timeout 240 --mem 512 --rw "$out" --timing -- bash "$out/inside.sh") \
    >"$out/vm.out" 2>"$out/vm.err"
rc=$?
t1=$(date +%s.%N)
grep "^run-in-vm" "$out/vm.err" | sed 's/^/    /'
if [ $rc -ne 0 ] || [ ! -s "$out/bus.log" ]; then
    bad "the VM session ran (run-in-vm exit $rc; see $out/vm.err)"
    sed 's/^/    /' "$out/vm.err" | tail -n 20
    finish
fi
ok "one VM boot ran the whole session ($(awk "BEGIN{printf \"%.1f\", $t1 - $t0}") s wall)"

"$PYTHON" "$here/can/check_session.py" "$out" >"$out/check.out" 2>&1
rc=$?
sed 's/^/  /' "$out/check.out" | grep -v "passed, .* failed"
line=$(grep -E "^check_session: [0-9]+ passed, [0-9]+ failed" "$out/check.out" | tail -n 1)
if [ -n "$line" ]; then
    p=$(echo "$line" | sed -E 's/.* ([0-9]+) passed.*/\1/')
    f=$(echo "$line" | sed -E 's/.* ([0-9]+) failed.*/\1/')
    pass=$((pass + p))
    fail=$((fail + f))
    [ $rc -eq 0 ] || [ "$f" -ne 0 ] || bad "check_session.py exit $rc"
else
    bad "check_session.py gave no result (exit $rc)"
fi

iface_case() {
    local ifc=$1 want=$2
    local rc
    rc=$(awk -v i="$ifc" '$1 == "iface_exit" && $2 == i {print $3}' "$out/session.txt")
    if [ "$rc" = 1 ] && grep -q "socketcan:$ifc: $want" "$out/err.$ifc"; then
        ok "socketcan:$ifc -> exit 1: $(head -n 1 "$out/err.$ifc")"
    else
        bad "socketcan:$ifc -> exit ${rc:-?} (want 1 and '$want'): $(cat "$out/err.$ifc" 2>/dev/null)"
    fi
}
# the bus taken down for 1 s mid-session: both ends say so, go on, exit 1
busdown() { awk -v k="busdown_$1" '$1 == k {print $2}' "$out/session.txt"; }
rrc=$(busdown run_exit)
crc=$(busdown ctl_exit)
acc=$(awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "rx_accepted") k = i} END {print $k}' \
    "$out/busdown.csv" 2>/dev/null)
acc_at() { # BrakeCommand frames accepted by simulated time $1
    awk -F, -v t="$1" 'NR == 1 {for (i = 1; i <= NF; i++) {if ($i == "rx_accepted") k = i; if ($i == "t_s") c = i}} NR > 1 && $c <= t {a = $k} END {print a}' \
        "$out/busdown.csv" 2>/dev/null
}
acc1=$(acc_at 0.7)
acc2=$(acc_at 2.5)
if [ "$rrc" = 1 ] && grep -q "pedalsim run: socketcan:vcan1: the bus failed: [1-9][0-9]* send and [0-9]* receive errors" "$out/busdown.run.err" &&
    [ -n "$acc" ] && [ -n "$acc1" ] && [ -n "$acc2" ] && [ "$acc1" -gt 0 ] && [ "$acc" -gt "$acc2" ]; then
    ok "runner: vcan1 down for 1 s -> the bus failure named at the end, exit 1; the controller's commands accepted before (${acc1} by 0.7 s) and after (${acc2} -> ${acc} in the last 0.5 s)"
else
    bad "runner: vcan1 down for 1 s -> exit ${rrc:-?}, accepted ${acc1:-?} / ${acc2:-?} / ${acc:-?}: $(grep "bus failed" "$out/busdown.run.err" 2>/dev/null)"
fi
if [ "$crc" = 1 ] && grep -q "ps-trainer: vcan1: the bus failed (.*: Network is down); retrying" "$out/busdown.ctl.err" &&
    grep -q "ps-trainer: vcan1: the bus works again after" "$out/busdown.ctl.err" &&
    grep -q "ps-trainer: vcan1: the bus failed 1 time(s) (" "$out/busdown.ctl.err"; then
    ok "ps-trainer: vcan1 down for 1 s -> reported when it failed and when it worked again, exit 1"
else
    bad "ps-trainer: vcan1 down for 1 s -> exit ${crc:-?}: $(head -c 400 "$out/busdown.ctl.err" 2>/dev/null)"
fi
iface_case vcan9 "no such network interface"
iface_case vcan1 "the interface is down"
iface_case lo "not a CAN interface"
finish
