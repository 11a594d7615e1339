#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# The bare-metal Cortex-M7 image (targets/cortex-m7) under QEMU, against
# its host twin (targets/host-ref): same portable application, same core.
#
#   image    section layout inside 1 MiB flash / 512 KiB RAM (computed from
#            the ELF's section headers, independently of the linker script),
#            no undefined symbols, no heap and no C library (no malloc/sbrk/
#            end symbols, no libc objects in the link map); the libgcc
#            helpers that were linked are listed
#   console  `hello` output and exit statuses through semihosting
#   faults   integer division by zero and an undefined instruction end in the
#            UsageFault report, a core assertion in the assert report, each
#            with its exit status
#   selftest arithmetic, formatter, math library and CAN path: the image's
#            output (all but '#' lines) is byte-identical to the host twin's
#   tick     SysTick step tick and time base in a paced 1 kHz loop
#   replay   the scenario's CAN frames (candump lines) and summary: byte-
#            identical to the host twin's (only when the build has the
#            scenario, i.e. the simulator)
#   stack    worst static call chain (GCC -fstack-usage/-fcallgraph-info)
#            of the simulation step and of the whole program, and the
#            measured high-water mark of each run, within the 32 KiB stack
# (cppcheck and clang-tidy over targets/cortex-m7, targets/replay and
# targets/host-ref, with the freestanding Cortex-M7 flags: `make lint`,
# tests/lint.sh, run by tests/test-lint.sh.)
# Skips (0 passed, 0 failed) when arm-none-eabi-gcc or qemu-system-arm with
# the mps2-an500 machine is missing; tests/install-deps.sh installs both.
set -u
BUILD=${BUILD:-build}
PYTHON=${PYTHON:-/usr/bin/python3}
ELF=$BUILD/cm7/pedalsim-cm7.elf
MAP=$BUILD/cm7/pedalsim-cm7.map
HOST=$BUILD/host-ref/pedalsim-host-ref
ASAN_HOST=$BUILD/asan/host-ref/pedalsim-host-ref
QEMU=${QEMU:-qemu-system-arm}
NM=arm-none-eabi-nm
READELF=arm-none-eabi-readelf
FLASH_BASE=0x00000000
FLASH_SIZE=1048576
RAM_BASE=0x20000000
RAM_SIZE=524288
pass=0
fail=0
ok()   { echo "  ok   $1"; pass=$((pass + 1)); }
bad()  { echo "  FAIL $1"; fail=$((fail + 1)); }
info() { echo "  info $1"; }
finish() {
    echo "cortex-m7: $pass passed, $fail failed"
    [ "$fail" -eq 0 ]
    exit
}

if ! command -v arm-none-eabi-gcc >/dev/null 2>&1 || ! command -v "$QEMU" >/dev/null 2>&1; then
    echo "  skip: arm-none-eabi-gcc or $QEMU not installed (tests/install-deps.sh)"
    finish
fi
if ! "$QEMU" -M help | grep -q '^mps2-an500 '; then
    echo "  skip: this $QEMU has no mps2-an500 machine"
    finish
fi
for f in "$ELF" "$HOST"; do
    if [ ! -f "$f" ]; then
        bad "$f missing (run make first)"
        finish
    fi
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# qemu_run OUT TIMEOUT_S ARG... -> exit status of the image; stdout in OUT.
# The semihosting command line is "pedalsim-cm7 ARG...". QEMU_EXTRA adds
# options (the paced run uses -icount).
QEMU_EXTRA=""
qemu_run() {
    local out=$1 tmo=$2
    shift 2
    local args=arg=pedalsim-cm7 a
    for a in "$@"; do args="$args,arg=$a"; done
    # shellcheck disable=SC2086
    timeout --kill-after=5 "$tmo" "$QEMU" -M mps2-an500 -cpu cortex-m7 -nographic \
        -monitor none -serial none $QEMU_EXTRA -semihosting-config "enable=on,target=native,$args" \
        -kernel "$ELF" >"$out" 2>"$out.err"
}

# ---- image --------------------------------------------------------------------
# Allocated sections: flags contain A. Flash holds everything below RAM plus
# the initial values of .data (its load address is in flash).
sections=$("$READELF" -S -W "$ELF" | sed -n 's/^ *\[ *[0-9]*\] //p' |
    awk '$0 ~ / [WAXMSIL]*A[WAXMSIL]* / { print $1, $2, $3, $5 }')
layout_ok=1
flash_used=0
ram_used=0
while read -r name type addr size; do
    a=$((16#$addr))
    s=$((16#$size))
    [ "$s" -eq 0 ] && continue
    if [ "$a" -ge $((FLASH_BASE)) ] && [ $((a + s)) -le $((FLASH_BASE + FLASH_SIZE)) ]; then
        flash_used=$((flash_used + s))
    elif [ "$a" -ge $((RAM_BASE)) ] && [ $((a + s)) -le $((RAM_BASE + RAM_SIZE)) ]; then
        ram_used=$((ram_used + s))
        if [ "$type" = "PROGBITS" ]; then
            flash_used=$((flash_used + s)) # initial values stored in flash
        fi
    else
        echo "       section $name at 0x$addr size $s outside flash and RAM"
        layout_ok=0
    fi
done <<EOF
$sections
EOF
info "flash $flash_used of $FLASH_SIZE bytes, RAM $ram_used of $RAM_SIZE bytes (stack included)"
if [ "$layout_ok" -eq 1 ] && [ "$flash_used" -le "$FLASH_SIZE" ] && [ "$ram_used" -le "$RAM_SIZE" ] &&
    [ "$flash_used" -gt 0 ]; then
    ok "image fits 1 MiB flash / 512 KiB RAM, every section inside a region"
else
    bad "image layout or size"
fi
# The .data load address must be in flash too.
data_lma=$("$READELF" -l -W "$ELF" | awk '$1 == "LOAD" && $3 ~ /^0x2/ { print $4 }' | head -n 1)
if [ -z "$data_lma" ] || [ $((data_lma)) -lt $((FLASH_BASE + FLASH_SIZE)) ]; then
    ok "initialised data loads from flash (LMA ${data_lma:-none})"
else
    bad "initialised data load address $data_lma not in flash"
fi

undef=$("$NM" -u "$ELF")
if [ -z "$undef" ]; then
    ok "no undefined symbols (arm-none-eabi-nm -u)"
else
    echo "$undef" | sed 's/^/       /'
    bad "undefined symbols in the image"
fi

heap=$("$NM" "$ELF" | awk '{ print $NF }' |
    grep -E '^(_?sbrk|_sbrk_r|malloc|_malloc_r|free|calloc|realloc|end|_end|__end__|__heap_.*|_heap.*|_impure_ptr|printf|puts|__libc_init_array|_exit|exit|abort)$' || true)
libc=$(grep -E '/lib(c|g|nosys|rdimon|m)(_nano)?\.a\(' "$MAP" | head -n 3 || true)
if [ -z "$heap" ] && [ -z "$libc" ] && ! "$READELF" -S -W "$ELF" | grep -q ' \.heap '; then
    ok "no heap, no C library (no malloc/sbrk/end symbols, no libc/libm/libnosys objects)"
else
    echo "$heap $libc" | sed 's/^/       /'
    bad "heap or C library symbols in the image"
fi
# libgcc helpers in the image and who calls them (the link map's cross
# reference table: a definer line, then one indented line per referencing
# object).
xref=$(awk '/^Cross Reference Table/ { on = 1; next }
    on && /^[^ ]/ { sym = $1; def = $2; next }
    on && /^ +[^ ]/ && def ~ /libgcc\.a/ { sub(/^ +/, ""); print sym, $0 }' "$MAP")
libgcc=$(grep -oE 'libgcc\.a\([^)]*\)' "$MAP" | sort -u | sed 's/libgcc\.a(\(.*\))/\1/' | tr '\n' ' ')
info "libgcc objects linked: ${libgcc:-none}"
core_users=$(echo "$xref" | grep -E 'libpedalsim\.a\(' | sed -E 's/ .*libpedalsim\.a\(([^)]*)\)/ (\1)/' |
    sort -u | tr '\n' ' ')
info "libgcc helpers called by the core: ${core_users:-none}"

# One floating-point policy: no fused multiply-add in compiled code
# (-ffp-contract=off). VMLA/VMLS are VFP's chained forms (product rounded
# before the add: the same bits as VMUL + VADD). libgcc's double->64-bit
# integer helpers use VFMS to split a value into halves, where the result
# is exact by construction; they are reported, not failed.
fused_fns=$(arm-none-eabi-objdump -d "$ELF" | awk '/^[0-9a-f]+ <.*>:$/ { fn = $2; gsub(/[<>:]/, "", fn) }
    /\tvf(n)?m[as]\.f(32|64)\t/ { print fn }' | sort -u)
chained=$(arm-none-eabi-objdump -d "$ELF" | grep -cE '\sv(n)?ml[as]\.f(32|64)\s' || true)
own_fused=""
for fn in $fused_fns; do
    def=$(awk -v s="$fn" '/^Cross Reference Table/ { on = 1; next } on && $1 == s { print $2; exit }' "$MAP")
    case "$def" in
    *libgcc.a*) info "fused multiply-add in libgcc's $fn ($(basename "$def")): exact integer split, not arithmetic" ;;
    *) own_fused="$own_fused $fn" ;;
    esac
done
if [ -z "$own_fused" ]; then
    ok "no fused multiply-add in the project's code ($chained chained VMLA/VMLS-family: same bits as mul + add)"
else
    bad "fused multiply-add instructions in:$own_fused"
fi

# ---- console and exit status ---------------------------------------------------------
qemu_run "$tmp/hello" 30 hello
rc=$?
qemu_run "$tmp/hello42" 30 hello 42
rc42=$?
qemu_run "$tmp/usage" 30 no-such-command
rcu=$?
# hello 2 exits with the usage status's value but is no usage error: no hint
qemu_run "$tmp/hello2" 30 hello 2
rc2=$?
if [ $rc2 -eq 2 ] && grep -qx 'hello from pedalsim' "$tmp/hello2" &&
    ! grep -q "target-only command" "$tmp/hello2"; then
    ok "hello 2: exit 2 without the usage hint (it named fault-test as after a bad command)"
else
    bad "hello 2 -> exit $rc2: $(head -c 300 "$tmp/hello2")"
fi
# a tick shorter than the port can serve (1 us = 25 cycles at 25 MHz) is refused
qemu_run "$tmp/tick1" 30 tick 10 1
rct=$?
if [ $rct -eq 2 ] && grep -q "^error: tick: the port cannot make this period: 1 us$" "$tmp/tick1"; then
    ok "a 1-us step tick (25 core cycles) is refused by the port (exit 2), not started"
else
    bad "tick 10 1 -> exit $rct: $(head -c 200 "$tmp/tick1")"
fi
if [ $rc -eq 0 ] && grep -qx 'hello from pedalsim' "$tmp/hello" && [ $rc42 -eq 42 ] && [ $rcu -eq 2 ] &&
    grep -q "^error: unknown command 'no-such-command'" "$tmp/usage" &&
    grep -qx "# cm7 target-only command: fault-test div0 | udf | assert" "$tmp/usage"; then
    ok "semihosting console and exit status (hello: 0, hello 42: 42, bad command: 2, naming fault-test)"
else
    bad "console/exit status (hello $rc, hello 42 $rc42, bad command $rcu)"
    cat "$tmp/hello" "$tmp/hello.err" | sed 's/^/       /'
fi

# a command line longer than the port's 255 bytes is refused (exit 2), not
# dropped (an empty line would run the whole replay and exit 0)
long=$(printf 'x%.0s' $(seq 1 300))
qemu_run "$tmp/longcmd" 30 hello "$long"
rcl=$?
if [ $rcl -eq 2 ] && grep -qx 'error: command line longer than 255 bytes' "$tmp/longcmd" &&
    ! grep -q '^scenario ' "$tmp/longcmd"; then
    ok "a 319-byte command line: refused with its limit named (exit 2)"
else
    bad "a 319-byte command line: exit $rcl: $(head -c 200 "$tmp/longcmd")"
fi

# a console the host cannot write (QEMU's standard output over the file
# size limit: SYS_WRITE reports bytes not written) is a runtime failure, as
# on the host twin: exit 1 and the error on standard error, never exit 0
# with a truncated output. ulimit -f counts 1024-byte blocks; SIGXFSZ is
# ignored, so write() fails with EFBIG.
(
    trap '' XFSZ
    ulimit -f 16
    qemu_run "$tmp/short" 30 selftest
)
rcs=$?
got=$(wc -c <"$tmp/short")
if [ $rcs -eq 1 ] && [ "$got" -le 16384 ] && grep -qx 'pedalsim-cm7: write error on the console' "$tmp/short.err"; then
    ok "selftest into a file over the size limit: exit 1, write error on stderr ($got bytes written)"
else
    bad "selftest into a file over the size limit: exit $rcs ($got bytes), stderr: $(head -c 200 "$tmp/short.err")"
fi

# ---- faults ---------------------------------------------------------------------------------
qemu_run "$tmp/div0" 30 fault-test div0
rcd=$?
qemu_run "$tmp/udf" 30 fault-test udf
rcf=$?
qemu_run "$tmp/assert" 30 fault-test assert
rca=$?
if [ $rcd -eq 71 ] && grep -q '^FAULT usagefault .*cfsr=0x02000000' "$tmp/div0" &&
    [ $rcf -eq 71 ] && grep -q '^FAULT usagefault .*cfsr=0x00010000' "$tmp/udf" &&
    [ $rca -eq 70 ] && grep -qE '^FAULT assert targets/cortex-m7/main.c:[0-9]+$' "$tmp/assert"; then
    ok "fault path: division by zero and UDF -> UsageFault report (exit 71), assert -> report (exit 70)"
else
    bad "fault path (div0 exit $rcd, udf exit $rcf, assert exit $rca)"
    cat "$tmp/div0" "$tmp/udf" "$tmp/assert" | sed 's/^/       /'
fi

# a KIND that is not one of the three words, or has a word after it, is a
# usage error (the prefix "div0" of "div0x" once provoked the fault)
qemu_run "$tmp/ftx" 30 fault-test div0x
rcx=$?
qemu_run "$tmp/fta" 30 fault-test assert now
rcn=$?
if [ $rcx -eq 2 ] && grep -qx "error: fault-test KIND: div0 | udf | assert, not 'div0x'" "$tmp/ftx" &&
    [ $rcn -eq 2 ] && grep -qx "error: fault-test KIND: div0 | udf | assert, not 'assert now'" "$tmp/fta"; then
    ok "fault-test div0x and fault-test assert now: refused with the KIND named (exit 2)"
else
    bad "fault-test div0x -> exit $rcx, fault-test assert now -> exit $rcn: $(head -c 120 "$tmp/ftx") $(head -c 120 "$tmp/fta")"
fi

# ---- compare a command between the image and the host twin --------------------------------
# compare NAME TIMEOUT ARG... : both exit 0, outputs without '#' lines equal.
compare() {
    local name=$1 tmo=$2
    shift 2
    local t0 t1
    t0=$(date +%s.%N)
    qemu_run "$tmp/$name.cm7" "$tmo" "$@"
    local rct=$?
    t1=$(date +%s.%N)
    "$HOST" "$@" >"$tmp/$name.host" 2>"$tmp/$name.host.err"
    local rch=$?
    grep -v '^#' "$tmp/$name.cm7" >"$tmp/$name.cm7.cmp"
    grep -v '^#' "$tmp/$name.host" >"$tmp/$name.host.cmp"
    local n
    n=$(wc -l <"$tmp/$name.cm7.cmp")
    info "$name: $n lines, QEMU run $(awk "BEGIN{printf \"%.1f\", $t1 - $t0}") s, exit $rct (host $rch)"
    if [ $rct -ne 0 ] || [ $rch -ne 0 ]; then
        bad "$name: exit status image $rct, host $rch"
        tail -n 5 "$tmp/$name.cm7" "$tmp/$name.cm7.err" "$tmp/$name.host" | sed 's/^/       /'
        return 1
    fi
    if cmp -s "$tmp/$name.cm7.cmp" "$tmp/$name.host.cmp" && [ "$n" -gt 0 ]; then
        ok "$name: image output byte-identical to the host twin ($n lines)"
    else
        bad "$name: image and host twin differ"
        diff "$tmp/$name.cm7.cmp" "$tmp/$name.host.cmp" | head -n 20 | sed 's/^/       /'
        return 1
    fi
    return 0
}

stack_used() { sed -n 's/^# cm7 stack_used_bytes=\([0-9]*\) .*/\1/p' "$1"; }

if compare selftest 120 selftest; then
    for sec in arith tie conv fmt mem math canrx cancount table check; do
        printf '%s=%s ' "$sec" "$(grep -c "^$sec " "$tmp/selftest.cm7.cmp")"
    done | sed 's/^/  info selftest lines: /'
    echo
    if grep -q '^selftest pass 0$' "$tmp/selftest.cm7.cmp"; then
        ok "selftest: on-target checks pass ($(grep -c '^check .* ok$' "$tmp/selftest.cm7.cmp") checks)"
    else
        bad "selftest: on-target check failed"
        grep '^check' "$tmp/selftest.cm7.cmp" | sed 's/^/       /'
    fi
fi

# bad command lines: the same error line and exit 2 on both (words longer
# than the parser's 15 characters among them: the image once printed the
# stack bytes after such a word)
usage_same=1
while IFS= read -r args; do
    # shellcheck disable=SC2086
    qemu_run "$tmp/usage.cm7" 30 $args
    rcc=$?
    # shellcheck disable=SC2086
    "$HOST" $args 2>/dev/null | grep -v '^#' >"$tmp/usage.host"
    rch=${PIPESTATUS[0]}
    grep -v '^#' "$tmp/usage.cm7" >"$tmp/usage.cm7.cmp"
    if [ $rcc -ne 2 ] || [ $rch -ne 2 ] || ! cmp -s "$tmp/usage.cm7.cmp" "$tmp/usage.host" ||
        ! grep -q '^error: ' "$tmp/usage.host"; then
        echo "       '$args': image exit $rcc '$(head -c 90 "$tmp/usage.cm7.cmp")', host exit $rch '$(head -c 90 "$tmp/usage.host")'"
        usage_same=0
    fi
done <<'EOF'
hello 1 aaaaaaaaaaaaaaaaaaaaaaaaaaaa
tick 1 1000 bbbbbbbbbbbbbbbbbbbbbbbbbbbb
replay cccccccccccccccccccccccccccc
no-such-command-longer-than-16
hello 99999999999999999999
bench -1
tick 10
EOF
if [ $usage_same -eq 1 ]; then
    ok "bad command lines: image and host twin print the same error line, exit 2"
else
    bad "bad command lines: image and host twin differ"
fi

# ---- step tick ----------------------------------------------------------------------------------
# 1000 scenario steps paced by SysTick at 1 kHz (1 s of QEMU's clock), and
# the same on the host twin (clock_nanosleep): both outputs equal, and their
# frames are exactly the first second of the batch replay's (pacing never
# changes the numbers). Timing figures are on the '#' line.
# QEMU runs with -icount shift=0 here (1 instruction = 1 ns of its clock).
# Without it the emulated SysTick follows the host clock: on a loaded host
# (runs with overruns) the time base was seen to lag the tick count by about
# one period at the end of the run, consistent with QEMU raising the SysTick
# interrupt from its timer thread after the counter it reports has already
# wrapped (on hardware both happen together). With -icount timers fire at
# instruction-count deadlines: the emulated machine is self-consistent and
# the run deterministic.
tick_cmp=0
QEMU_EXTRA="-icount shift=0,align=off,sleep=off"
if compare tick 120 tick 1000 1000; then
    tick_cmp=1
fi
QEMU_EXTRA=""
if grep -q '^check tick_count ok$' "$tmp/tick.cm7" && grep -q '^check tick_time_base ok$' "$tmp/tick.cm7" &&
    grep -q '^check tick_steps ok$' "$tmp/tick.cm7"; then
    ok "SysTick step tick and time base: 1000 paced scenario steps at 1 kHz"
else
    bad "tick checks"
    grep -E '^(check|error)' "$tmp/tick.cm7" | sed 's/^/       /'
fi
info "image (-icount: 1 insn = 1 ns): $(grep '^# tick' "$tmp/tick.cm7" | sed 's/^# //')"
info "host:  $(grep '^# tick' "$tmp/tick.host" | sed 's/^# //')"

# ---- replay ---------------------------------------------------------------------------------------
if "$NM" "$ELF" | grep -q ' T ps_scenario_step$'; then
    if compare replay 600 replay; then
        frames=$(grep -c '^([0-9]*\.[0-9]*) can0 ' "$tmp/replay.cm7.cmp")
        summary=$(grep -c '^summary ' "$tmp/replay.cm7.cmp")
        info "replay: $(grep -m1 '^scenario ' "$tmp/replay.cm7.cmp" | cut -d' ' -f2-12); $frames CAN frames, $summary summary lines"
        if [ "$frames" -gt 0 ] && grep -q '^summary status 0$' "$tmp/replay.cm7.cmp" &&
            grep -q '^summary can_tx_dropped 0$' "$tmp/replay.cm7.cmp" &&
            [ "$(sed -n 's/^summary frames //p' "$tmp/replay.cm7.cmp")" = "$frames" ]; then
            ok "replay: completed, every frame of the summary count printed, none dropped"
        else
            bad "replay: incomplete run, dropped or missing frames"
            grep '^summary' "$tmp/replay.cm7.cmp" | sed 's/^/       /'
        fi
        sed -n 's/^summary \([A-Za-z0-9_]*\) \([^ ]*\).*/\1=\2/p' "$tmp/replay.cm7.cmp" | tr '\n' ' ' |
            sed 's/^/  info replay summary: /'
        echo
        info "$(grep '^# sizes' "$tmp/replay.cm7" | sed 's/^# //')"
        if [ $tick_cmp -eq 1 ]; then
            grep ' can0 ' "$tmp/tick.cm7.cmp" >"$tmp/tick.frames"
            n_tick=$(wc -l <"$tmp/tick.frames")
            grep ' can0 ' "$tmp/replay.cm7.cmp" | head -n "$n_tick" >"$tmp/replay.head"
            last=$(tail -n 1 "$tmp/tick.frames" | cut -c2-19)
            if [ "$n_tick" -gt 0 ] && cmp -s "$tmp/tick.frames" "$tmp/replay.head" &&
                ! grep ' can0 ' "$tmp/replay.cm7.cmp" | sed -n "$((n_tick + 1))p" | grep -q "^($last"; then
                ok "paced run: its $n_tick frames are the batch replay's first second, byte for byte"
            else
                bad "paced run frames differ from the batch replay's"
            fi
        fi
    fi
    info "replay stack high-water mark: $(stack_used "$tmp/replay.cm7") bytes"
else
    echo "  skip replay: the image has no scenario (ps_scenario_step: needs the simulator)"
fi

# ---- the shared application under ASan + UBSan ----------------------------------------------------
if [ -x "$ASAN_HOST" ]; then
    asan_ok=1
    for cmd in selftest replay; do
        [ -f "$tmp/$cmd.host.cmp" ] || continue
        ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
            "$ASAN_HOST" "$cmd" >"$tmp/$cmd.asan" 2>"$tmp/$cmd.asan.err" || asan_ok=0
        grep -v '^#' "$tmp/$cmd.asan" | cmp -s - "$tmp/$cmd.host.cmp" || asan_ok=0
        [ -s "$tmp/$cmd.asan.err" ] && asan_ok=0
    done
    if [ $asan_ok -eq 1 ]; then
        ok "host twin under ASan + UBSan: selftest and replay clean, output unchanged"
    else
        bad "host twin under ASan + UBSan"
        cat "$tmp"/*.asan.err 2>/dev/null | head -n 20 | sed 's/^/       /'
    fi
else
    bad "$ASAN_HOST missing (make tests-build builds it)"
fi

# ---- stack -----------------------------------------------------------------------------------------
# the call graphs of the image's own objects (the core and
# targets/cortex-m7/module.mk's CM7_SRC), not every .ci in the folder: one
# left by a removed or renamed source would redefine its functions' frames
cis=()
for f in src/*.c src/*/*.c targets/cortex-m7/*.c targets/replay/*.c; do
    cis+=("$BUILD/cm7/obj/${f%.c}.ci")
done
roots="ps_cm7_main"
if "$NM" "$ELF" | grep -q ' T ps_scenario_step$'; then
    roots="ps_sim_step ps_scenario_step $roots"
fi
# Indirect calls with known targets: the RK stepper calls the simulator's
# right-hand side; the selftest's unary() calls the math functions it lists.
# shellcheck disable=SC2086
"$PYTHON" targets/cortex-m7/stack-report.py --elf "$ELF" --call ps_rk_step=src/sim.c:rhs \
    --call targets/replay/app_selftest_math.c:unary=ps_sin,ps_cos,ps_atan,ps_wrap_pi,ps_exp,ps_log,ps_sqrt,ps_sqrt_portable,ps_floor,ps_ceil,ps_round,ps_trunc,ps_fabs \
    $roots -- "${cis[@]}" >"$tmp/stack" 2>&1
stack_rc=$?
sed 's/^/       /' "$tmp/stack"
stack_size=$(sed -n 's/^# cm7 .*stack_size_bytes=\([0-9]*\).*/\1/p' "$tmp/hello")
main_static=$(sed -n 's/^ps_cm7_main: \([0-9]*\) bytes.*/\1/p' "$tmp/stack")
worst_dyn=0
for f in "$tmp"/*.cm7 "$tmp/hello"; do
    [ -f "$f" ] || continue
    u=$(stack_used "$f")
    [ -n "$u" ] && [ "$u" -gt "$worst_dyn" ] && worst_dyn=$u
done
info "stack: measured high-water mark $worst_dyn bytes of $stack_size; static chain of ps_cm7_main ${main_static:-?} bytes"
# An interrupt on top of the deepest chain: FP-extended exception frame
# (26 words = 104 bytes) plus the SysTick handler's frame (from its .su).
if [ $stack_rc -eq 0 ] && [ -n "$main_static" ] && [ -n "$stack_size" ] && [ "$worst_dyn" -gt 0 ] &&
    [ $((main_static + 104 + 64)) -lt "$stack_size" ] && [ $((worst_dyn * 2)) -lt "$stack_size" ]; then
    ok "stack: exact static worst chain (+ an interrupt's frame) and the measured use fit the stack (measured < half)"
else
    bad "stack budget (static ${main_static:-?}, measured $worst_dyn, size ${stack_size:-?})"
fi

finish
