#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# test-vcan-up.sh - hil/vcan-up.sh's command line and decisions on the host,
# against a stand-in `ip` and `modprobe` (first on PATH, keeping their state
# in a temporary folder), so no interface or module of this machine is
# touched: --help, unknown options and invalid names (exit 2, nothing run),
# creating a missing interface, idempotence (an up vcan is left alone, a down
# one only set up), a non-vcan interface of that name, a kernel without vcan,
# and creating without root (exit 1, what to do). The real thing runs in the
# VM (tests/test-vm-smoke.sh).
# Ends with "vcan_up: N passed, M failed".
set -u
cd "$(dirname "$0")/.." || exit 1
pass=0
fail=0
ok() { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1${2:+: $2}"; fail=$((fail + 1)); }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
chmod 755 "$tmp"
mkdir "$tmp/bin" "$tmp/links"
# the stand-in ip: `ip -d link show dev X`, `ip link add dev X type vcan`,
# `ip link set up dev X`; every call is appended to calls
cat >"$tmp/bin/ip" <<EOS
#!/bin/bash
echo "ip \$*" >>"$tmp/calls"
L="$tmp/links"
case "\$*" in
"-d link show dev "*)
    n=\${5}
    [ -f "\$L/\$n" ] || { echo "Device \"\$n\" does not exist." >&2; exit 1; }
    . "\$L/\$n"
    echo "7: \$n: <NOARP\${up:+,UP,LOWER_UP}> mtu 72 qdisc noqueue state UNKNOWN"
    echo "    link/\$kind promiscuity 0 minmtu 0 maxmtu 0 "
    echo "    \$type numtxqueues 1 numrxqueues 1"
    ;;
"link add dev "*" type vcan")
    [ -f "$tmp/no-vcan" ] && { echo "Error: Unknown device type." >&2; exit 2; }
    printf 'kind=can\ntype=vcan\nup=\n' >"\$L/\$4"
    ;;
"link set up dev "*)
    sed -i 's/^up=.*/up=1/' "\$L/\$5"
    ;;
*) echo "stand-in ip: unexpected: \$*" >&2; exit 99 ;;
esac
EOS
cat >"$tmp/bin/modprobe" <<EOS
#!/bin/bash
echo "modprobe \$*" >>"$tmp/calls"
[ -f "$tmp/no-vcan" ] && { echo "modprobe: FATAL: Module vcan not found in directory /lib/modules/x" >&2; exit 1; }
exit 0
EOS
chmod 755 "$tmp/bin/ip" "$tmp/bin/modprobe"
export PATH="$tmp/bin:$PATH"

# vu NAME WANT_RC ERR_REGEX [ARGS...]: run, check the exit status and stderr
vu() {
    local name=$1 want=$2 regex=$3
    shift 3
    : >"$tmp/calls"
    bash hil/vcan-up.sh "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    if [ $rc -eq "$want" ] && grep -Eq -- "$regex" "$tmp/err" "$tmp/out"; then
        ok "$name (exit $rc): $(cat "$tmp/err" "$tmp/out" | head -n 1)"
    else
        bad "$name" "exit $rc (wanted $want), stdout '$(cat "$tmp/out")', stderr '$(cat "$tmp/err")'"
    fi
}
nothing_run() {
    if [ -s "$tmp/calls" ]; then bad "$1: nothing run" "$(cat "$tmp/calls")"; else ok "$1: nothing run"; fi
}

vu "--help" 0 '^Usage: hil/vcan-up.sh \[IFACE\.\.\.\]' --help
nothing_run "--help"
vu "-h" 0 '^Usage:' -h
vu "an unknown option" 2 "vcan-up: '-x': unknown option" -x
nothing_run "an unknown option"
vu "--help after a name" 2 "'--help': unknown option" vcan0 --help
nothing_run "--help after a name"
vu "a name with a space" 2 "'bad name' is not a valid interface name" 'bad name'
vu "a name of 16 characters" 2 "longer than 15 characters" abcdefghijklmnop
vu "an empty name" 2 "'' is not a valid interface name" ''
nothing_run "invalid names"

vu "create vcan0" 0 '^vcan-up: vcan0 up$'
if grep -q 'ip link add dev vcan0 type vcan' "$tmp/calls" && grep -q 'ip link set up dev vcan0' "$tmp/calls"; then
    ok "create vcan0: added and set up"
else
    bad "create vcan0: added and set up" "$(cat "$tmp/calls")"
fi
vu "again: already up" 0 '^vcan-up: vcan0 up \(already\)$' vcan0
if grep -q 'link add\|link set' "$tmp/calls"; then bad "again: nothing changed" "$(cat "$tmp/calls")"; else ok "again: nothing changed"; fi
sed -i 's/^up=.*/up=/' "$tmp/links/vcan0"
vu "a down vcan0" 0 '^vcan-up: vcan0 up$' vcan0
if grep -q 'link add' "$tmp/calls" || ! grep -q 'link set up dev vcan0' "$tmp/calls"; then
    bad "a down vcan0: only set up" "$(cat "$tmp/calls")"
else
    ok "a down vcan0: only set up"
fi
printf 'kind=ether\ntype=\nup=1\n' >"$tmp/links/eth9"
vu "a non-vcan interface" 1 'vcan-up: eth9 exists but is not a vcan interface' eth9
if [ -d /sys/module/vcan ]; then
    echo "  info vcan is loaded here: the script does not call modprobe, 'a kernel without vcan' not checked"
else
    touch "$tmp/no-vcan"
    vu "a kernel without vcan" 1 'cannot load the vcan module: modprobe: FATAL' vcan1
    rm -f "$tmp/no-vcan"
fi
if command -v setpriv >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    : >"$tmp/calls"
    chmod 666 "$tmp/calls"
    chmod 777 "$tmp/links"
    setpriv --reuid=65534 --regid=65534 --clear-groups env PATH="$PATH" bash hil/vcan-up.sh vcan0 vcan3 \
        >"$tmp/out" 2>"$tmp/err"
    rc=$?
    if [ $rc -eq 1 ] && grep -q 'vcan0 up (already)' "$tmp/out" &&
        grep -q 'vcan3 does not exist and creating it needs root: sudo' "$tmp/err" && ! grep -q 'link add' "$tmp/calls"; then
        ok "not root: the existing one reported, the missing one named (exit 1)"
    else
        bad "not root" "exit $rc, stdout '$(cat "$tmp/out")', stderr '$(cat "$tmp/err")'"
    fi
fi

echo "vcan_up: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
