#!/bin/bash
# run-in-vm.sh - run a command where SocketCAN vcan works: natively when this
# host's kernel has vcan, otherwise inside a small qemu VM that boots Debian's
# own kernel (software emulation, TCG: no KVM needed) over this machine's own
# root filesystem, so the command runs the host-built binaries unchanged.
#
# Usage:
#   hil/vm/run-in-vm.sh [OPTIONS] -- CMD [ARG...]
#
# Options (several also settable by the environment variable shown):
#   --timeout S       hard limit for the whole run, boot included, in whole
#                     seconds 1..86400 (PS_VM_TIMEOUT, default 120). When it is
#                     reached qemu (or, natively, CMD) is killed and the exit
#                     status is 124. Boot + power-off cost 2-3 s on a 2-core
#                     machine (more when it is busy): allow for it.
#   --vm | --native   force the VM, or forbid it (PS_VM_MODE=vm|native|auto;
#                     default auto: native when socket(PF_CAN) works here and
#                     vcan0 is up or can be created (as root, hil/vcan-up.sh),
#                     else the VM).
#   --rw DIR          make the existing host folder DIR writable inside the VM
#                     (repeatable); what CMD writes there is kept. Anything
#                     else CMD writes goes to a tmpfs and is lost at power-off.
#                     Natively a no-op.
#   --env NAME=VALUE  set a variable for CMD (repeatable).
#   --mem MIB         guest memory, 128..4096 (PS_VM_MEM, default 512).
#   --verbose         show the guest console (kernel and /init messages) on
#                     stderr while it runs (PS_VM_VERBOSE=1).
#   --timing          print "run-in-vm: timing ..." on stderr at the end:
#                     kernel start to CMD start, CMD, total wall time
#                     (PS_VM_TIMING=1).
#   -h, --help        this text.
# Also read: PS_VM_KEEP=1 keeps the job folder (job.sh, stdout, stderr,
# status, console.log) for debugging; PS_VM_CACHE and PS_VM_KABI (vm-env.sh).
#
# What CMD sees inside the VM:
#   - vcan0 and vcan1, up (classic and FD frames, MTU 72), as root (uid 0);
#     CAN_RAW, CAN_BCM, CAN_ISOTP, CAN_GW and vxcan are loaded as well.
#   - the host's file system, read-only underneath and writable through an
#     overlay (writes are discarded, except under --rw folders); the host's
#     current directory as its working directory.
#   - a clean environment: PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:
#     /usr/bin:/sbin:/bin, HOME=/root, USER=LOGNAME=root, SHELL=/bin/bash,
#     LANG=C.UTF-8, TERM=dumb, TMPDIR=/tmp, then the host's values of BUILD,
#     PYTHON, CC, TZ, ASAN_OPTIONS, UBSAN_OPTIONS, LSAN_OPTIONS and every
#     PS_* variable but PS_VM_MODE, then the --env settings. Stdin is
#     /dev/null. /dev/fd, /dev/stdin, /dev/stdout, /dev/stderr exist.
#   - PS_VCAN_MODE=vm (natively: native) and PS_VCAN_IFACES="vcan0 vcan1"
#     (natively: the interfaces that are up), in both modes.
#   - 1 CPU, --mem MiB of RAM, no network, guest clock from the host's.
#     Timing inside TCG is not the host's: test function there, measure
#     real-time behaviour on the host.
# Natively CMD runs as this user, in this directory, with the host's full
# environment plus PS_VCAN_MODE, PS_VCAN_IFACES and the --env settings, stdin
# /dev/null and the same timeout.
#
# Output: CMD's stdout goes to this script's stdout, its stderr to stderr, once
# CMD has finished (in the VM they are collected in files, so the two streams
# are not interleaved). Harness messages start with "run-in-vm:" and go to
# stderr.
#
# Exit status: CMD's own (0..255); 124 when the timeout was reached; 125 when
# the harness itself failed: bad usage, qemu or the kernel not installed (run
# tests/install-deps.sh as root), the VM did not boot or /init failed (the
# tail of the guest console is printed).
#
# Cost: each VM run boots a fresh guest (2.3-2.5 s wall on a quiet 2-core
# machine, 1 CPU busy), then CMD runs slower than natively (measured:
# sha256sum 3x, a bash loop 13x); each exec of a dynamically linked program
# costs about 25-30 ms: prefer one test process that does many things over
# shell loops. Several runs may go in parallel (each has its own job folder
# and qemu).
#
# Examples:
#   hil/vm/run-in-vm.sh -- build/hil/vm/vcan_smoke -n 1000
#   hil/vm/run-in-vm.sh --timeout 60 --rw build/out -- bash tests/my-can-test.sh --inside
#
# Provisioning (kernel download, initramfs): hil/vm/fetch-kernel.sh, run by
# tests/install-deps.sh. Settings and cache layout: hil/vm/vm-env.sh.
set -u

# shellcheck source=hil/vm/vm-env.sh
. "$(dirname "$0")/vm-env.sh"

say() { echo "run-in-vm: $*" >&2; }
fail() {
    say "$*"
    exit 125
}
usage() {
    sed -n '2,/^set -u$/p' "$0" | sed -e '$d' -e 's/^# \{0,1\}//'
}

timeout_s=${PS_VM_TIMEOUT:-120}
mode=${PS_VM_MODE:-auto}
mem=${PS_VM_MEM:-512}
verbose=${PS_VM_VERBOSE:-0}
timing=${PS_VM_TIMING:-0}
rw_dirs=()
user_env=()

# a whole number of at most 9 digits (beyond, test's -ge would fail with
# "integer expression expected" instead of the message naming the value)
is_uint() { case $1 in '' | *[!0-9]*) return 1 ;; *) [ ${#1} -le 9 ] ;; esac; }

while [ $# -gt 0 ]; do
    case $1 in
    --timeout)
        [ $# -ge 2 ] || fail "--timeout needs a value"
        timeout_s=$2
        shift 2
        ;;
    --vm) mode=vm; shift ;;
    --native) mode=native; shift ;;
    --rw)
        [ $# -ge 2 ] || fail "--rw needs a folder"
        rw_dirs+=("$2")
        shift 2
        ;;
    --env)
        [ $# -ge 2 ] || fail "--env needs NAME=VALUE"
        case $2 in
        [A-Za-z_]*=*) ;;
        *) fail "--env '$2': expected NAME=VALUE" ;;
        esac
        n=${2%%=*}
        case $n in *[!A-Za-z0-9_]*) fail "--env '$2': '$n' is not a variable name" ;; esac
        user_env+=("$2")
        shift 2
        ;;
    --mem)
        [ $# -ge 2 ] || fail "--mem needs a value"
        mem=$2
        shift 2
        ;;
    --verbose) verbose=1; shift ;;
    --timing) timing=1; shift ;;
    -h | --help) usage; exit 0 ;;
    --) shift; break ;;
    *) fail "unknown option '$1' (usage: $0 [OPTIONS] -- CMD [ARG...]; see --help)" ;;
    esac
done
[ $# -ge 1 ] || fail "no command given (usage: $0 [OPTIONS] -- CMD [ARG...])"
is_uint "$timeout_s" && [ "$timeout_s" -ge 1 ] && [ "$timeout_s" -le 86400 ] ||
    fail "timeout '$timeout_s' is not a whole number of seconds in 1..86400"
is_uint "$mem" && [ "$mem" -ge 128 ] && [ "$mem" -le 4096 ] ||
    fail "memory '$mem' is not a whole number of MiB in 128..4096"
case $mode in auto | vm | native) ;; *) fail "PS_VM_MODE '$mode': expected auto, vm or native" ;; esac
case $1 in *=*) fail "command '$1' contains '=': call it through a path or 'env'" ;; esac

# --- native: this kernel has vcan -------------------------------------------------
# /proc/net/can exists once the CAN core is loaded; otherwise socket(PF_CAN)
# tells (and makes the kernel load the module, if it has one).
can_socket_works() {
    [ -d /proc/net/can ] && return 0
    [ -x /usr/bin/python3 ] &&
        /usr/bin/python3 -c 'import socket; socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW).close()' \
            2>/dev/null
}
# One `ip` call, matched in the shell: each exec is expensive under TCG.
vcan_is_up() {
    local d
    d=$(ip -d link show dev "$1" 2>/dev/null) || return 1
    [[ $d == *[[:space:]]vcan[[:space:]]* ]] && [[ $d == *[\<,]UP[,\>]* ]]
}
native_ifaces=""
native_possible() {
    can_socket_works || return 1
    command -v ip >/dev/null 2>&1 || return 1
    local i
    for i in vcan0 vcan1; do
        if ! vcan_is_up "$i" && [ "$EUID" = 0 ]; then
            bash "$ps_vm_here/../vcan-up.sh" "$i" >/dev/null 2>&1
        fi
        if vcan_is_up "$i"; then
            native_ifaces="${native_ifaces:+$native_ifaces }$i"
        fi
    done
    case " $native_ifaces " in *" vcan0 "*) return 0 ;; esac
    return 1
}

run_native() {
    local t0 t1 rc
    t0=$EPOCHREALTIME
    env PS_VCAN_MODE=native PS_VCAN_IFACES="$native_ifaces" "${user_env[@]}" \
        timeout -k 5 "$timeout_s" "$@" </dev/null
    rc=$?
    t1=$EPOCHREALTIME
    if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then
        say "timed out after $timeout_s s (command killed)"
        rc=124
    fi
    [ "$timing" = 1 ] && say "timing mode native: total $(awk "BEGIN{printf \"%.2f\", $t1 - $t0}") s"
    exit $rc
}

if [ "$mode" != vm ]; then
    if native_possible; then
        run_native "$@"
    elif [ "$mode" = native ]; then
        fail "native mode asked for, but this kernel has no usable vcan0 (socket(PF_CAN) or vcan0 missing; as root, hil/vcan-up.sh sets it up)"
    fi
fi

# --- the VM ---------------------------------------------------------------------------
qemu=$(command -v qemu-system-x86_64) ||
    fail "qemu-system-x86_64 not found: run tests/install-deps.sh as root (Debian package qemu-system-x86)"
kdir=$(ps_vm_kernel_dir) ||
    fail "the VM kernel is not provisioned in $(ps_vm_cache_root): run tests/install-deps.sh as root (or hil/vm/fetch-kernel.sh)"
initrd=$(ps_vm_initramfs "$kdir") || fail "busybox not found: run tests/install-deps.sh as root (package busybox-static)"
if [ ! -s "$initrd" ]; then
    bash "$ps_vm_here/mkinitramfs.sh" "$kdir" "$initrd" || fail "cannot build the initramfs $initrd"
fi

# Paths reach the kernel command line (no spaces) and qemu options (commas are
# doubled below): the job folder's own path must be plain.
plain_path() { case $1 in *[!A-Za-z0-9_./+-]*) return 1 ;; *) return 0 ;; esac; }
tmpbase=${TMPDIR:-/tmp}
plain_path "$tmpbase" || tmpbase=/tmp
job=$(mktemp -d "$tmpbase/pedalsim-vm.XXXXXX") || fail "cannot create a job folder in $tmpbase"
job=$(cd "$job" && pwd -P)
qpid=""
cleanup() {
    [ -n "$qpid" ] && kill -TERM "$qpid" 2>/dev/null
    [ "${PS_VM_KEEP:-0}" = 1 ] && say "job folder kept: $job" || rm -rf "$job"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

qopt_path() { printf '%s' "${1//,/,,}"; }

virtfs=(-virtfs "local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap"
    -virtfs "local,path=$(qopt_path "$job"),mount_tag=psjob,security_model=none,multidevs=remap")
: >"$job/mounts"
k=0
for d in "${rw_dirs[@]}"; do
    [ -d "$d" ] || fail "--rw $d: no such folder"
    d=$(cd "$d" && pwd -P)
    case $d in *[[:space:]]*) fail "--rw $d: folder paths with white space are not supported" ;; esac
    [ "$d" != / ] || fail "--rw /: refusing to share the whole root writable"
    virtfs+=(-virtfs "local,path=$(qopt_path "$d"),mount_tag=psrw$k,security_model=none,multidevs=remap")
    echo "psrw$k $d" >>"$job/mounts"
    k=$((k + 1))
done

# The job script, run by the guest's /init in the chroot with bash.
{
    echo '# written by hil/vm/run-in-vm.sh'
    printf 'cd -- %q || { echo "run-in-vm: cannot enter %q in the VM" >&2; exit 126; }\n' "$PWD" "$PWD"
    envs=(PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME=/root USER=root
        LOGNAME=root SHELL=/bin/bash LANG=C.UTF-8 TERM=dumb TMPDIR=/tmp)
    while IFS= read -r n; do
        case $n in
        BUILD | PYTHON | CC | TZ | ASAN_OPTIONS | UBSAN_OPTIONS | LSAN_OPTIONS | PS_*)
            case $n in PS_VM_MODE | PS_VCAN_MODE | PS_VCAN_IFACES) ;; *) envs+=("$n=${!n}") ;; esac
            ;;
        esac
    done < <(compgen -e)
    envs+=(PS_VCAN_MODE=vm "PS_VCAN_IFACES=vcan0 vcan1" "${user_env[@]}")
    printf 'exec /usr/bin/env -i'
    printf ' %q' "${envs[@]}" "$@"
    printf '\n'
} >"$job/job.sh"

append="console=ttyS0 quiet loglevel=1 panic=-1 mitigations=off cryptomgr.notests"
append="$append i8042.noaux i8042.nokbd i8042.nopnp random.trust_cpu=on ps.job=$job"

t0=$EPOCHREALTIME
if [ "$verbose" = 1 ]; then
    exec 8>&2
else
    exec 8>"$job/console.log"
fi
timeout -k 3 "$timeout_s" "$qemu" -M q35 -accel tcg -cpu max -smp 1 -m "$mem" \
    -nodefaults -no-user-config -no-reboot -display none -serial stdio \
    -kernel "$kdir/vmlinux" -initrd "$initrd" -append "$append" \
    "${virtfs[@]}" </dev/null >&8 2>&8 &
qpid=$!
wait "$qpid"
qrc=$?
qpid=""
exec 8>&-
t1=$EPOCHREALTIME

[ -f "$job/stdout" ] && cat "$job/stdout"
[ -f "$job/stderr" ] && cat "$job/stderr" >&2

console_tail() {
    if [ "$verbose" != 1 ] && [ -s "$job/console.log" ]; then
        say "last lines of the guest console:"
        tail -n 25 "$job/console.log" | tr -d '\r' | sed 's/^/  | /' >&2
    fi
}
if [ $qrc -eq 124 ] || [ $qrc -eq 137 ]; then
    say "timed out after $timeout_s s (qemu killed)"
    console_tail
    exit 124
fi
status=""
[ -f "$job/status" ] && status=$(cat "$job/status")
if ! is_uint "$status"; then
    say "the VM ended without running the command (qemu exit $qrc)"
    console_tail
    exit 125
fi
if [ "$timing" = 1 ]; then
    ts=$(cat "$job/t_start" 2>/dev/null || echo 0)
    te=$(cat "$job/t_end" 2>/dev/null || echo 0)
    say "timing mode vm: kernel start to command start $ts s, command" \
        "$(awk "BEGIN{printf \"%.2f\", $te - $ts}") s, total $(awk "BEGIN{printf \"%.2f\", $t1 - $t0}") s wall" \
        "(the rest is qemu start-up and power-off)"
fi
exit "$status"
