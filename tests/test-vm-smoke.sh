#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# test-vm-smoke.sh - the vcan test harness (hil/vm/run-in-vm.sh) end to end.
#
# On a kernel without CAN (CI, the developer machines) this boots the test
# VM; on a host with vcan the same checks run natively (the harness decides).
# A CAN check that cannot run is a failure, never a skip: if the VM cannot
# boot, everything in it fails.
#
# Inside (one VM boot, `--guest`):
#   vcan_smoke     $BUILD/hil/vm/vcan_smoke writes and reads back frames on
#                  vcan0 with payload checks (plus 29-bit, RTR, filter, FD);
#   asan/vcan_smoke  the same built with ASan + UBSan;
#   can-utils      candump -L sees a frame sent with cansend, in candump's
#                  log format;
#   python-can     /usr/bin/python3 `import can`: two socketcan buses on vcan0
#                  exchange a frame;
#   vcan-up        hil/vcan-up.sh is idempotent on vcan0 and creates vcan2;
#   native-mode    run-in-vm.sh, where vcan works, runs the command natively.
# Outside (the harness contract):
#   exit-status    CMD's status, stdout, stderr, working directory and an
#                  --env variable come back as they were in the VM;
#   timeout        --timeout kills a hanging run (exit 124) in time;
#   not-provisioned  with an empty kernel cache: a clear message naming
#                  tests/install-deps.sh and exit 125, at once;
#   vcan-up-args   hil/vcan-up.sh rejects a bad interface name (exit 2).
# Prints the boot + test + power-off time and ends with
#   vm-smoke: N passed, M failed
set -u
cd "$(dirname "$0")/.." || exit 1
BUILD=${BUILD:-build}
export BUILD
RUN=hil/vm/run-in-vm.sh
SMOKE_FRAMES=${PS_VM_SMOKE_FRAMES:-1000}

pass=0
fail=0
ok() {
    echo "  ok   $1"
    pass=$((pass + 1))
}
bad() {
    echo "  FAIL $1${2:+: $2}"
    fail=$((fail + 1))
}
now() { echo "$EPOCHREALTIME"; }
secs() { awk "BEGIN{printf \"%.2f\", $2 - $1}"; }

# ---------------------------------------------------------------------------------------
# The part that runs where vcan works (inside the VM, or natively).
guest() {
    local out rc t0 t1 tmp
    tmp=$(mktemp -d)
    echo "  info mode $PS_VCAN_MODE, interfaces $PS_VCAN_IFACES, kernel $(uname -r)"

    if [ -x "$BUILD/hil/vm/vcan_smoke" ]; then
        # to a file, not a pipe: a reader process would share the one CPU
        "$BUILD/hil/vm/vcan_smoke" -i vcan0 -n "$SMOKE_FRAMES" >"$tmp/smoke" 2>&1
        rc=$?
        sed 's/^/    /' "$tmp/smoke"
        [ "$rc" -eq 0 ] && ok vcan_smoke || bad vcan_smoke "exit $rc"
    else
        bad vcan_smoke "$BUILD/hil/vm/vcan_smoke not built (make tests-build)"
    fi
    if [ -x "$BUILD/asan/hil/vm/vcan_smoke" ]; then
        PS_SANITIZE=1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
            "$BUILD/asan/hil/vm/vcan_smoke" -i vcan0 -n 200 >"$tmp/smoke" 2>&1
        rc=$?
        sed 's/^/    /' "$tmp/smoke"
        [ "$rc" -eq 0 ] && ok asan/vcan_smoke || bad asan/vcan_smoke "exit $rc"
    else
        bad asan/vcan_smoke "$BUILD/asan/hil/vm/vcan_smoke not built (make tests-build)"
    fi

    # candump must be listening before cansend writes: retry the send until
    # candump (-n 1: exit after one frame) has seen it.
    candump -L -n 1 vcan0 >"$tmp/dump" 2>"$tmp/dump.err" &
    local dpid=$! tries=0
    while kill -0 "$dpid" 2>/dev/null && [ $tries -lt 20 ]; do
        sleep 0.2
        cansend vcan0 123#DEADBEEF
        tries=$((tries + 1))
    done
    kill "$dpid" 2>/dev/null
    wait "$dpid" 2>/dev/null
    out=$(cat "$tmp/dump")
    echo "    candump -L: $out"
    if echo "$out" | grep -Eq '^\([0-9]+\.[0-9]{6}\) vcan0 123#DEADBEEF$'; then
        ok can-utils
    else
        bad can-utils "candump -L printed '$out' $(cat "$tmp/dump.err")"
    fi

    t0=$(now)
    out=$(/usr/bin/python3 - 2>&1 <<'EOF'
import time
t0 = time.monotonic()
import can
t1 = time.monotonic()
with can.Bus(interface="socketcan", channel="vcan0") as a, \
        can.Bus(interface="socketcan", channel="vcan0") as b:
    a.send(can.Message(arbitration_id=0x18FF50E5, is_extended_id=True,
                       data=bytes(range(1, 9))))
    m = b.recv(timeout=5.0)
assert m is not None, "no frame received"
assert m.arbitration_id == 0x18FF50E5 and m.is_extended_id, hex(m.arbitration_id)
assert bytes(m.data) == bytes(range(1, 9)), bytes(m.data)
print("python-can %s: frame 0x%X came back; import took %.2f s" % (can.__version__, m.arbitration_id, t1 - t0))
EOF
    )
    rc=$?
    t1=$(now)
    echo "$out" | tail -n 5 | sed "s/^/    /"
    [ $rc -eq 0 ] && ok python-can || bad python-can "exit $rc"
    echo "  info python-can check took $(secs "$t0" "$t1") s"

    if out=$(bash hil/vcan-up.sh vcan0 vcan2 2>&1) && out2=$(bash hil/vcan-up.sh vcan2 2>&1) &&
        ip -d link show dev vcan2 | grep -qw vcan && echo "$out2" | grep -q 'already'; then
        ok vcan-up
    else
        bad vcan-up "$out ${out2:-}"
    fi

    out=$(bash "$RUN" --timeout 30 -- sh -c 'echo "$PS_VCAN_MODE"' 2>&1)
    [ "$out" = native ] && ok native-mode || bad native-mode "printed '$out'"

    rm -rf "$tmp"
    echo "vm-smoke-guest: $pass passed, $fail failed"
    [ $fail -eq 0 ]
}

if [ "${1:-}" = --guest ]; then
    guest
    exit
fi

# ---------------------------------------------------------------------------------------
# Host side.
GUEST_CHECKS=6
t0=$(now)
out=$(bash "$RUN" --timeout 120 --timing -- bash tests/test-vm-smoke.sh --guest 2>&1)
rc=$?
t1=$(now)
echo "$out" | grep -v '^vm-smoke-guest:' | grep -v '^  \(ok  \|FAIL\) '
gp=$(echo "$out" | grep -c '^  ok   ')
gf=$(echo "$out" | grep -c '^  FAIL ')
echo "$out" | grep '^  \(ok  \|FAIL\) '
pass=$((pass + gp))
fail=$((fail + gf))
if [ $rc -ne 0 ] || [ $((gp + gf)) -ne $GUEST_CHECKS ] || ! echo "$out" | grep -q '^vm-smoke-guest: '; then
    # A boot failure, a crash or a missing check: every check not reported fails.
    missing=$((GUEST_CHECKS - gp - gf))
    [ $missing -gt 0 ] || missing=0
    bad guest-run "exit $rc, $gp passed, $gf failed, $missing not run"
    fail=$((fail + missing))
fi
echo "  info boot + checks + power-off: $(secs "$t0" "$t1") s wall"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The timeout check runs alongside the next one (each VM uses one CPU).
(
    t0=$(now)
    bash "$RUN" --timeout 4 -- sleep 600 >"$tmp/to.out" 2>"$tmp/to.err"
    echo "$? $(secs "$t0" "$(now)")" >"$tmp/to.rc"
) &
to_pid=$!
t0=$(now)
bash "$RUN" --timeout 60 --env PS_SMOKE_WORD='two words $x' -- \
    bash -c 'pwd; echo "$PS_SMOKE_WORD"; echo to-stderr >&2; exit 7' >"$tmp/out" 2>"$tmp/err"
rc=$?
t1=$(now)
want_out=$(printf '%s\n%s' "$PWD" 'two words $x')
if [ $rc -eq 7 ] && [ "$(cat "$tmp/out")" = "$want_out" ] && grep -qx to-stderr "$tmp/err"; then
    ok exit-status
else
    bad exit-status "exit $rc, stdout '$(cat "$tmp/out")', stderr '$(cat "$tmp/err")'"
fi
echo "  info run of a trivial command: $(secs "$t0" "$t1") s wall"


wait $to_pid
read -r rc el <"$tmp/to.rc"
if [ "$rc" -eq 124 ] && awk "BEGIN{exit !($el < 15)}"; then
    ok timeout
else
    bad timeout "exit $rc after $el s (want 124 within 15 s) $(head -c 300 "$tmp/to.err")"
fi
echo "  info --timeout 4 returned after $el s"

mkdir "$tmp/empty-cache"
PS_VM_CACHE="$tmp/empty-cache" bash "$RUN" --vm -- true >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ $rc -eq 125 ] && grep -q 'tests/install-deps.sh' "$tmp/err"; then
    ok not-provisioned
else
    bad not-provisioned "exit $rc, stderr '$(cat "$tmp/err")'"
fi

bash hil/vcan-up.sh 'bad name' >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ $rc -eq 2 ] && grep -q 'not a valid interface name' "$tmp/err"; then
    ok vcan-up-args
else
    bad vcan-up-args "exit $rc, stderr '$(cat "$tmp/err")'"
fi

echo "vm-smoke: $pass passed, $fail failed"
[ $fail -eq 0 ]
