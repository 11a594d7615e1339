#!/bin/bash
# vm-bus-down.sh OUT_DIR - the part of tests/test-can-vm.sh where the bus
# fails mid-session (inside the VM, or natively where vcan works): the runner
# (trainer model) and the reference controller ps-trainer on vcan1; 0.8 s in,
# vcan1 is taken down for 1 s, then up again. Records their exit codes and
# stderr (busdown.run.err, busdown.ctl.err) and "busdown_* value" lines in
# OUT_DIR/session.txt for the checks on the host.
set -u
out=$1
BUILD=${BUILD:-build}
note() { echo "$*" >>"$out/session.txt"; }
ip link show vcan1 >/dev/null 2>&1 || exit 125
ip link set up vcan1
"$BUILD/ps-trainer" --can socketcan:vcan1 --duration 4 --ready "$out/busdown.ready" \
    2>"$out/busdown.ctl.err" &
ctl=$!
for _ in $(seq 100); do [ -e "$out/busdown.ready" ] && break; sleep 0.02; done
"$BUILD/pedalsim" run --model trainer --can socketcan:vcan1 --duration 3 \
    --csv "$out/busdown.csv" --csv-every 10 2>"$out/busdown.run.err" &
run=$!
sleep 0.8
ip link set down vcan1
note "busdown_down $EPOCHREALTIME"
sleep 1
ip link set up vcan1
note "busdown_up $EPOCHREALTIME"
wait "$run"
note "busdown_run_exit $?"
wait "$ctl"
note "busdown_ctl_exit $?"
