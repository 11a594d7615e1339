#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# test-trainer-vm.sh - the smart-trainer closed loop on a real SocketCAN vcan
# (issue 6): pedalsim run's trainer model + the reference controller
# ps-trainer (hil/trainer), in one boot of the VM harness (hil/vm/run-in-vm.sh;
# natively on a host whose kernel has vcan), lock-stepped and unpaced so the
# simulator's step counter is the clock however slow the VM is:
#   - ERG 200 -> 400 W with the rider holding 90 rpm: per-revolution power
#     within +-5 %, no sustained oscillation, settle time and overshoot;
#   - cadence 90 -> 50 rpm at 400 W: the low-cadence guard engages as
#     documented (P = 400 W x cadence / 60 rpm), no stall;
#   - SIM 0 -> 8 %: speed and cadence fall, power rises, and matches the road
#     formula computed independently in the checker;
#   - controller killed mid-session: the simulator's fallback within 100 ms,
#     flagged; controller restarted: control resumes; the controller fails
#     safe once the simulator's frames stop;
#   - the same scenario twice: bit-identical CSV.
# Recording happens in the VM (tests/trainer/vm-session.sh); the checks run
# here (tests/trainer/check_trainer.py, DBC decoding by python3-canmatrix).
# Never skips: no VM or no vcan is a failure.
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
    echo "test-trainer-vm: $pass passed, $fail failed"
    [ $fail -eq 0 ]
    exit $?
}

for b in pedalsim ps-trainer; do
    if [ ! -x "$BUILD/$b" ]; then
        bad "$BUILD/$b not built"
        finish
    fi
done
BUILD=$(cd "$BUILD" && pwd)
export BUILD
out="$BUILD/trainer-vm"
rm -rf "$out"
mkdir -p "$out"

t0=$(date +%s.%N)
(cd "$repo" && hil/vm/run-in-vm.sh --timeout 400 --rw "$out" --timing -- \
    bash "$here/trainer/vm-session.sh" "$out") >"$out/vm.out" 2>"$out/vm.err"
rc=$?
t1=$(date +%s.%N)
grep "^run-in-vm" "$out/vm.err" | sed 's/^/    /'
if [ $rc -ne 0 ] || ! grep -q "^done" "$out/status.txt" 2>/dev/null; then
    bad "the VM session ran (run-in-vm exit $rc; see $out/vm.err)"
    tail -n 20 "$out/vm.err" | sed 's/^/    /'
    finish
fi
ok "one VM boot ran the sessions ($(awk "BEGIN{printf \"%.1f\", $t1 - $t0}") s wall)"

(cd "$repo" && "$PYTHON" "$here/trainer/check_trainer.py" "$out") >"$out/check.out" 2>&1
rc=$?
grep -v "passed, .* failed" "$out/check.out" | sed 's/^/  /'
line=$(grep -E "^check_trainer: [0-9]+ passed, [0-9]+ failed" "$out/check.out" | tail -n 1)
if [ -n "$line" ]; then
    p=$(echo "$line" | sed -E 's/.* ([0-9]+) passed.*/\1/')
    f=$(echo "$line" | sed -E 's/.* ([0-9]+) failed.*/\1/')
    pass=$((pass + p))
    fail=$((fail + f))
    [ $rc -eq 0 ] || [ "$f" -ne 0 ] || bad "check_trainer.py exit $rc"
else
    bad "check_trainer.py gave no result (exit $rc)"
fi
finish
