#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# test-run-in-vm-args.sh - hil/vm/run-in-vm.sh refuses bad option values
# before any VM is booted: exit 125 and one message naming the value, no
# shell diagnostic (a number of 20 digits used to make test(1) print
# "integer expression expected" before the message); vcan_bench refuses
# its own bad values the same way (exit 2).
set -u
cd "$(dirname "$0")/.." || exit 1
pass=0
fail=0
ok() { echo "  ok   $*"; pass=$((pass + 1)); }
bad() { echo "  FAIL $*"; fail=$((fail + 1)); }

check() { # WANT ARGS... : exit 125, stderr exactly one line containing WANT
    local want=$1 err rc
    shift
    err=$(timeout 20 bash hil/vm/run-in-vm.sh "$@" -- true 2>&1 >/dev/null)
    rc=$?
    if [ $rc -eq 125 ] && [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] &&
        printf '%s' "$err" | grep -qF -- "$want"; then
        ok "run-in-vm.sh $*: exit 125, $err"
    else
        bad "run-in-vm.sh $*: exit $rc, '$err'"
    fi
}

check "timeout '99999999999999999999' is not a whole number of seconds in 1..86400" \
    --timeout 99999999999999999999
check "timeout '0' is not a whole number" --timeout 0
check "timeout '-5' is not a whole number" --timeout -5
check "memory '9223372036854775808' is not a whole number of MiB in 128..4096" \
    --mem 9223372036854775808
check "memory '1e3' is not a whole number" --mem 1e3
check "unknown option '--bogus'" --bogus

# vcan_bench (run inside the VM by bench-vcan.sh) refuses its bad values on
# the host as well, before any socket: exit 2 naming the option and value
# (-t 150.7 was cut to 150 and run)
VB=${BUILD:-build}/hil/vm/vcan_bench
if [ -x "$VB" ]; then
    for case in "-t|150.7|expected whole microseconds" "-t|99|expected whole microseconds" \
        "-b|2048.5|expected whole bytes" "-d|100|expected seconds"; do
        IFS='|' read -r opt val want <<<"$case"
        err=$("$VB" "$opt" "$val" 2>&1 >/dev/null)
        rc=$?
        if [ $rc -eq 2 ] && printf '%s' "$err" | grep -qF -- "vcan_bench: $opt '$val': $want"; then
            ok "vcan_bench $opt $val: exit 2, names it"
        else
            bad "vcan_bench $opt $val: exit $rc, '$err'"
        fi
    done
else
    bad "$VB not built"
fi

echo "run_in_vm_args: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
