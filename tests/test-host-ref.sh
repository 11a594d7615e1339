#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# The host twin of the Cortex-M7 image (targets/host-ref): its command line
# and exit statuses (targets/replay/app.h, targets/host-ref/host_ref.h),
# without QEMU:
#   usage    bad commands and arguments exit 2 with an "error:" line
#   status   hello [STATUS] exits STATUS; replay and selftest exit 0
#   output   standard output that cannot be written (a file over the
#            process's file size limit, so write() fails with EFBIG) is a
#            runtime failure: exit 1 and the error on stderr, never 0 with
#            a truncated output
set -u
BUILD=${BUILD:-build}
HOST=$BUILD/host-ref/pedalsim-host-ref
pass=0
fail=0
ok()  { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }
finish() {
    echo "host-ref: $pass passed, $fail failed"
    [ "$fail" -eq 0 ]
    exit
}
if [ ! -x "$HOST" ]; then
    bad "$HOST missing (run make first)"
    finish
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# ---- usage: exit 2 and an error line ------------------------------------------
usage_ok=1
while IFS= read -r args; do
    # shellcheck disable=SC2086
    "$HOST" $args >"$tmp/out" 2>"$tmp/err"
    rc=$?
    if [ "$rc" -ne 2 ] || ! grep -q '^error: ' "$tmp/out"; then
        echo "       '$args': exit $rc: $(head -n 1 "$tmp/out")"
        usage_ok=0
    fi
done <<'EOF'
no-such-command
hello 256
hello x
hello 1 2
selftest 1
replay x
bench
bench 0
bench 10 foo
bench 1000000000
tick 10
tick 0 1000
tick 6001 1000
tick 10 0
tick 10 1000001
tick 10 1000 3
EOF
if [ $usage_ok -eq 1 ]; then
    ok "bad commands and arguments: exit 2 with an error line"
else
    bad "bad commands and arguments"
fi
# the error names the offending word; one longer than the 15 characters the
# parser holds is shown by its first 12 and "..." (it was printed
# unterminated: what followed on the stack came out with it)
names_ok=1
while IFS='|' read -r args want; do
    # shellcheck disable=SC2086
    "$HOST" $args >"$tmp/out" 2>"$tmp/err"
    rc=$?
    got=$(head -n 1 "$tmp/out" | sed 's/; usage: .*//')
    if [ "$rc" -ne 2 ] || [ "$got" != "$want" ]; then
        echo "       '$args': exit $rc: '$got', want '$want'"
        names_ok=0
    fi
done <<'EOF'
hello 1 aaaaaaaaaaaaaaaaaaaaaaaaaaaa|error: too many arguments at 'aaaaaaaaaaaa...'
no-such-command-longer-than-16|error: unknown command 'no-such-comm...'
tick 18446744073709551617 1|error: not a decimal number of at most 9 digits '184467440737...'
hello 0000000001|error: not a decimal number of at most 9 digits '0000000001'
bench -1|error: bench STEPS: not a decimal number of at most 9 digits '-1'
bench 1 simulation-of-the-start|error: bench: second argument must be scenario or sim, not 'simulation-o...'
tick 10|error: tick needs STEPS PERIOD_US
EOF
if [ $names_ok -eq 1 ]; then
    ok "errors name the offending word (long words cut to 12 characters and ...)"
else
    bad "errors do not name the offending word"
fi
long=$(printf 'x%.0s' $(seq 1 1100))
"$HOST" hello "$long" >"$tmp/out" 2>"$tmp/err"
rc=$?
# the limit is exact: 1023 bytes run ("hello" and spaces), 1024 do not
max=$(printf 'hello%1018s' '')
"$HOST" "$max" >"$tmp/out.max" 2>"$tmp/err.max"
rcm=$?
"$HOST" "$max" x >"$tmp/out.over" 2>"$tmp/err.over"
rco=$?
if [ $rc -eq 2 ] && grep -qx 'pedalsim-host-ref: command line longer than 1023 bytes' "$tmp/err" &&
    [ $rcm -eq 0 ] && grep -qx 'hello from pedalsim' "$tmp/out.max" &&
    [ $rco -eq 2 ] && grep -q 'longer than 1023 bytes' "$tmp/err.over"; then
    ok "command line: 1023 bytes run, 1025 and 1106 refused with the limit named (exit 2)"
else
    bad "command line limit: 1106 bytes exit $rc, 1023 bytes exit $rcm, 1025 bytes exit $rco: $(head -c 100 "$tmp/err.max")"
fi

# ---- statuses of good runs ----------------------------------------------------------
"$HOST" hello 3 >"$tmp/out" 2>&1
rc3=$?
"$HOST" hello >"$tmp/out" 2>&1
rc0=$?
"$HOST" selftest >"$tmp/selftest" 2>&1
rcs=$?
"$HOST" replay >"$tmp/replay" 2>"$tmp/replay.err"
rcr=$?
if [ $rc3 -eq 3 ] && [ $rc0 -eq 0 ] && [ $rcs -eq 0 ] && [ $rcr -eq 0 ] &&
    grep -q '^summary status 0$' "$tmp/replay" && [ ! -s "$tmp/replay.err" ]; then
    ok "hello 3: 3, hello: 0, selftest: 0, replay: 0 with its summary"
else
    bad "good runs (hello 3: $rc3, hello: $rc0, selftest: $rcs, replay: $rcr)"
fi

# ---- standard output that cannot be written -------------------------------------------
# ulimit -f counts 1024-byte blocks; SIGXFSZ ignored, so write() fails (EFBIG).
size=$(wc -c <"$tmp/replay")
(
    trap '' XFSZ
    ulimit -f 16
    exec "$HOST" replay >"$tmp/short" 2>"$tmp/short.err"
)
rc=$?
got=$(wc -c <"$tmp/short")
if [ "$size" -gt 16384 ] && [ "$got" -lt "$size" ] && [ $rc -eq 1 ] &&
    grep -q 'write error on standard output' "$tmp/short.err"; then
    ok "replay into a file over the size limit: exit 1, write error on stderr ($got of $size bytes)"
else
    bad "replay into a file over the size limit: exit $rc ($got of $size bytes), stderr: $(head -c 200 "$tmp/short.err")"
fi
# (stderr through a pipe: a file could not grow either)
(
    trap '' XFSZ
    ulimit -f 0
    exec "$HOST" hello >"$tmp/short0"
) 2>&1 | cat >"$tmp/short0.err"
rc=${PIPESTATUS[0]}
if [ "$rc" -eq 1 ] && grep -q 'write error on standard output' "$tmp/short0.err"; then
    ok "hello into a file that cannot grow: exit 1"
else
    bad "hello into a file that cannot grow: exit $rc"
fi

finish
