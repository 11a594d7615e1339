# sigwait.sh - sourced by the shell tests that interrupt a pedalsim command.
# Waits (up to 10 s) until process $1 runs program $2 (after the exec, not
# the shell's fork) and catches SIGINT (/proc/PID/status SigCgt, bit 1): a
# signal sent before the handler is installed is lost (a background job
# starts with SIGINT ignored), so no sleep has to guess the start-up time
# of a loaded machine.
wait_sigint_handler() {
    local n=0 cgt want
    want=$(readlink -f "$2")
    while [ $n -lt 1000 ]; do
        if [ "$(readlink "/proc/$1/exe" 2>/dev/null)" = "$want" ]; then
            cgt=$(sed -n 's/^SigCgt:[[:space:]]*//p' "/proc/$1/status" 2>/dev/null)
            if [ -n "$cgt" ] && [ $((0x$cgt & 2)) -ne 0 ]; then
                return 0
            fi
        fi
        sleep 0.01
        n=$((n + 1))
    done
    return 1
}

# Sends signal $3 (INT, TERM) to process $1 (program $2) $4 seconds after
# its handler is installed, and waits for it: returns its exit status.
signal_when_ready() {
    wait_sigint_handler "$1" "$2"
    sleep "$4"
    kill -"$3" "$1"
    wait "$1"
}
