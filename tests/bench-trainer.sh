#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# bench-trainer.sh - figures of the smart-trainer loop (make bench; not a
# timed test):
#   1. command-to-effect latency: a paced `pedalsim run` (trainer model,
#      500 Hz, the rider holding 90 rpm) with ps-trainer in --bench-torque
#      mode on vcan0 (VM harness, or natively): the brake command alternates
#      5 / 15 N*m every second; ps-trainer times each change from sending
#      the BrakeCommand to the first streamed Flywheel.BrakeTorqueActual that
#      moved 5 % of the step, and to 63 % (wall clock, and bus time). In the
#      VM the wall clock is TCG's: the bus-time figures are the plant's own.
#   2. the same from the simulator's record in simulation time (its candump
#      with the received BrakeCommand frames), in lock-step mode: the
#      deterministic part (one step, the Flywheel frame phase, the actuator).
#   3. closed-loop ERG settle time and overshoot in-process
#      (build/tests/test_erg, no CAN).
# The sessions' records stay in $BUILD/bench-trainer (replaced by each run).
# A missing program, a VM session that did not complete (VM not
# provisioned: tests/install-deps.sh), a simulator run that failed or a
# figure missing from the records fails the benchmark (exit 1, with the
# reason); figures are printed only from sessions that completed.
set -u
BUILD=${BUILD:-build}
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
BUILD=$(cd "$BUILD" && pwd)
export BUILD
for p in "$BUILD/ps-trainer" "$BUILD/pedalsim" "$BUILD/tests/test_erg"; do
    if [ ! -x "$p" ]; then
        echo "bench-trainer: FAILED: $p not built (make bench builds it)"
        exit 1
    fi
done
out="$BUILD/bench-trainer"
rm -rf "$out"
mkdir -p "$out"
status=0
cat >"$out/inside.sh" <<EOF
cd "$repo"
"$BUILD/ps-trainer" --can socketcan:vcan0 --bench-torque 5:15:1 --ready "$out/ready" \\
    --sim-timeout 1000 2>"$out/paced.ctl.err" &
c=\$!
for i in \$(seq 100); do [ -e "$out/ready" ] && break; sleep 0.1; done
"$BUILD/pedalsim" run --model trainer --table cruise --cadence 90 --rate 500 --duration 12 \\
    --can socketcan:vcan0 --quiet 2>"$out/paced.sim.err"
echo "paced_sim_exit \$?" >>"$out/status.txt"
kill -TERM \$c; wait \$c
rm -f "$out/ready"
"$BUILD/ps-trainer" --can socketcan:vcan0 --bench-torque 5:15:1 --ready "$out/ready" \\
    --sim-timeout 5000 2>"$out/lock.ctl.err" &
c=\$!
for i in \$(seq 100); do [ -e "$out/ready" ] && break; sleep 0.1; done
"$BUILD/pedalsim" run --model trainer --table cruise --cadence 90 --rate 1000 --duration 12 \\
    --fast --lockstep 5000 --can socketcan:vcan0 --candump "$out/lock.bus.log" --quiet \\
    2>"$out/lock.sim.err"
echo "lock_sim_exit \$?" >>"$out/status.txt"
kill -TERM \$c; wait \$c
EOF
echo "bench-trainer: load average $(cut -d' ' -f1-3 /proc/loadavg) before, $(nproc) CPUs shared"
(cd "$repo" && hil/vm/run-in-vm.sh --timeout 300 --rw "$out" --timing -- bash "$out/inside.sh") \
    >"$out/vm.out" 2>"$out/vm.err"
rc=$?
echo "bench-trainer: load average $(cut -d' ' -f1-3 /proc/loadavg) after"
grep "^run-in-vm" "$out/vm.err"
if [ $rc -ne 0 ]; then
    echo "bench-trainer: FAILED: the VM session did not complete (run-in-vm exit $rc; $out/vm.err):"
    tail -n 10 "$out/vm.err" | sed 's/^/  /'
    exit 1
fi
for k in paced lock; do
    if ! grep -qx "${k}_sim_exit 0" "$out/status.txt" 2>/dev/null; then
        echo "bench-trainer: FAILED: the $k pedalsim run:" \
            "$(grep "^${k}_sim_exit " "$out/status.txt" 2>/dev/null || echo "no exit status recorded")" \
            "($out/$k.sim.err)"
        status=1
    fi
done
# steps FILE LABEL: ps-trainer's torque-step line, or a failure
steps() {
    echo "$2"
    if grep -q "torque steps" "$1" 2>/dev/null; then
        grep "torque steps" "$1" | sed 's/^ps-trainer: /  /'
    else
        echo "  FAILED: no torque-step figures in $1"
        status=1
    fi
}
steps "$out/paced.ctl.err" "paced 500 Hz on vcan (VM, TCG wall clock):"
steps "$out/lock.ctl.err" "lock-step 1 kHz (bus time = simulation time):"
/usr/bin/python3 - "$out/lock.bus.log" <<'EOF' || status=1
import sys
sys.path.insert(0, "tests/can")
import os
import pslog
if not os.path.exists(sys.argv[1]):
    print("  FAILED: no simulator record %s" % sys.argv[1])
    sys.exit(1)
db = pslog.load_db()
fr = pslog.parse_candump(sys.argv[1])
cmd, fly = [], []
for f in fr:
    if f.id == 0x101:
        cmd.append((f.t_us, pslog.decode(db, f)["BrakeTorque"]))
    elif f.id == 0x112:
        fly.append((f.t_us, pslog.decode(db, f)["BrakeTorqueActual"]))
first, t63 = [], []
prev = None
for t, v in cmd:
    # the benchmark's 5 <-> 15 N*m steps, once the eddy-current limit no
    # longer binds (after the start-up)
    if prev is not None and v != prev and {v, prev} == {5.0, 15.0} and t > 3e6:
        old = [a for (tt, a) in fly if tt <= t][-1]
        step = v - old
        eff = [tt for (tt, a) in fly if tt > t and (a - old) * step > 0.05 * step * step]
        s63 = [tt for (tt, a) in fly if tt > t and (a - old) * step >= 0.632 * step * step]
        if eff and s63:
            first.append((eff[0] - t) / 1e3)
            t63.append((s63[0] - t) / 1e3)
    prev = v
if first:
    print("  simulation time, from the BrakeCommand's arrival: first streamed effect "
          "%.1f..%.1f ms, 63 %% %.1f..%.1f ms (%d steps)"
          % (min(first), max(first), min(t63), max(t63), len(first)))
else:
    print("  FAILED: no 5 <-> 15 N*m steps in the simulator's record %s" % sys.argv[1])
    sys.exit(1)
EOF
echo "closed-loop ERG in-process (build/tests/test_erg):"
if "$BUILD/tests/test_erg" >"$out/test_erg.out" 2>&1 && grep -q "settles" "$out/test_erg.out"; then
    grep "settles" "$out/test_erg.out" | sed 's/^  info erg_step_200_to_400: /  /'
else
    echo "  FAILED: test_erg (see $out/test_erg.out)"
    status=1
fi
[ $status -eq 0 ] || echo "bench-trainer: FAILED (above)"
exit $status
