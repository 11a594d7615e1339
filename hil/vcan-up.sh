#!/bin/bash
# vcan-up.sh - bring up virtual CAN interfaces on a Linux host whose kernel
# has vcan (most desktop distributions): load the vcan module, create each
# interface and set it up. Idempotent: an interface that already exists as a
# vcan is only set up (if it is down); nothing is changed when all are up.
#
# Usage: hil/vcan-up.sh [IFACE...]          (default: vcan0)
#        hil/vcan-up.sh -h | --help          this text
#   IFACE  interface name: 1..15 characters of A-Z a-z 0-9 _ . -, not
#          starting with - (a word starting with - is an option)
# Needs root (or CAP_NET_ADMIN) unless every interface is already up, and the
# ip command (iproute2). Prints one line per interface ("vcan-up: vcan0 up").
# Exit status: 0 when every interface is an up vcan; 2 bad usage (an unknown
# option, an invalid interface name: nothing is changed); 1 otherwise, with a
# "vcan-up:" message saying what is missing (no vcan in this kernel, not root,
# a non-vcan interface of that name, ...). On a kernel without CAN (such as
# the CI machines), run the CAN tests through hil/vm/run-in-vm.sh instead.
set -u

say() { echo "vcan-up: $*"; }
err() { echo "vcan-up: $*" >&2; }

usage() { sed -n '7,10p' "$0" | sed 's/^# \{0,1\}//'; }

case ${1-} in
-h | --help)
    usage
    exit 0
    ;;
esac
[ $# -gt 0 ] || set -- vcan0
for i in "$@"; do
    case $i in
    -*)
        err "'$i': unknown option (usage: $0 [-h] [IFACE...])"
        exit 2
        ;;
    '' | *[!A-Za-z0-9_.-]* | . | ..)
        err "'$i' is not a valid interface name (1..15 of A-Z a-z 0-9 _ . -)"
        exit 2
        ;;
    esac
    if [ ${#i} -gt 15 ]; then
        err "'$i' is longer than 15 characters (IFNAMSIZ)"
        exit 2
    fi
done
command -v ip >/dev/null 2>&1 || { err "the ip command is missing (Debian package iproute2)"; exit 1; }

is_root() { [ "$EUID" = 0 ]; }
# link IFACE: `ip -d link show` of IFACE into $link (one exec per query).
link=""
query() { link=$(ip -d link show dev "$1" 2>/dev/null); }
exists() { query "$1"; }
is_vcan() { [[ $link == *[[:space:]]vcan[[:space:]]* ]]; }
is_up() { [[ $link == *[\<,]UP[,\>]* ]]; }

module_loaded=0
load_vcan() {
    [ $module_loaded = 1 ] && return 0
    if [ -d /sys/module/vcan ]; then
        module_loaded=1
        return 0
    fi
    local out
    if ! out=$(modprobe vcan 2>&1); then
        err "cannot load the vcan module: ${out:-modprobe failed}"
        err "this kernel has no vcan (on such machines use hil/vm/run-in-vm.sh)"
        return 1
    fi
    module_loaded=1
}

rc=0
for i in "$@"; do
    if exists "$i"; then
        if ! is_vcan "$i"; then
            err "$i exists but is not a vcan interface; choose another name"
            rc=1
            continue
        fi
        if is_up "$i"; then
            say "$i up (already)"
            continue
        fi
    else
        if ! is_root; then
            err "$i does not exist and creating it needs root: sudo $0 $*"
            rc=1
            continue
        fi
        load_vcan || { rc=1; break; }
        if ! out=$(ip link add dev "$i" type vcan 2>&1); then
            err "ip link add dev $i type vcan failed: $out"
            rc=1
            continue
        fi
    fi
    if ! out=$(ip link set up dev "$i" 2>&1); then
        err "ip link set up dev $i failed: $out${out:+ }$(is_root || echo '(not root?)')"
        rc=1
        continue
    fi
    say "$i up"
done
exit $rc
