#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# The core (src/) is freestanding and stateless. Checks the host build and
# the Cortex-M7 build when present:
#   symbols  its objects reference no external symbol but the "core
#            imports:" line of include/pedalsim/port.h (the fault hook and
#            mem*): no libc, libm, libgcc helper or port function
#   headers  every core file compiles with -nostdinc against the compiler's
#            own headers only (so no C library header can be reached, with
#            <> or ""), and names only freestanding C99 headers
#   state    no object has initialised or zeroed writable data (.data,
#            .bss, thread-local or common symbols; the host's .data.rel.ro
#            is read-only after relocation): the core has no mutable statics
# and proves that each check catches what it is for (a printf and a
# malloc, a quoted hosted include, a static counter, a call into the port):
# a checker that cannot fail checks nothing.
set -u
BUILD=${BUILD:-build}
PORT_H=include/pedalsim/port.h
# The core's imports, as the port contract lists them.
imports=$(sed -n 's/^ \*[[:space:]]*core imports:[[:space:]]*//p' "$PORT_H" | head -n 1)
if [ -z "$imports" ]; then
    echo "  FAIL no 'core imports:' line in $PORT_H"
    echo "freestanding: 0 passed, 1 failed"
    exit 1
fi
ALLOWED="^($(echo "$imports" | tr -s ' ' '|'))\$"
HEADERS='^(stdint|stddef|stdbool|float|limits|stdarg|iso646)\.h$'
pass=0
fail=0
ok()  { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }

# elf_globals READELF u|d OBJ... -> the names of the global (or weak)
# symbols the objects' ELF symbol tables leave undefined (u) or define (d).
# readelf, not nm: nm reads a fat LTO object (the host build's, see the
# Makefile) through the compiler's plugin, whose symbol table lists the
# functions a builtin may become (sqrt for __builtin_sqrt) even where the
# machine code has the instruction; the ELF table is the code's own.
elf_globals() {
    local re=$1 mode=$2
    shift 2
    "$re" -sW "$@" | awk -v m="$mode" '$1 ~ /^[0-9]+:$/ && NF >= 8 &&
        ($5 == "GLOBAL" || $5 == "WEAK") && ((m == "u") == ($7 == "UND")) { print $8 }'
}

# undefined_symbols READELF OBJ... -> "obj: sym" lines for symbols not
# allowed: undefined in an object and defined by none of the given objects
# (calls between core objects, e.g. into the math library, are internal).
undefined_symbols() {
    local re=$1
    shift
    local o s defined
    defined=$(elf_globals "$re" d "$@" 2>/dev/null | sort -u)
    for o in "$@"; do
        for s in $(elf_globals "$re" u "$o"); do
            if ! echo "$s" | grep -Eq "$ALLOWED" && ! echo "$defined" | grep -qxF "$s"; then
                echo "$o: $s"
            fi
        done
    done
}

# writable_data OBJDUMP OBJ... -> "obj: section (N bytes)" for every
# non-empty writable data section (.data*, .bss*, .tdata*, .tbss*; not the
# host's .data.rel.ro*, read-only once relocated) and "obj: common SYM" for
# common symbols: state that would outlive a call.
writable_data() {
    local od=$1
    shift
    local o
    for o in "$@"; do
        "$od" -h "$o" | awk -v o="$o" '$1 ~ /^[0-9]+$/ && $2 ~ /^\.(data|bss|tdata|tbss)/ &&
            $2 !~ /^\.data\.rel\.ro/ && $3 !~ /^0+$/ { printf "%s: %s (0x%s bytes)\n", o, $2, $3 }'
        "${od%objdump}nm" "$o" | awk -v o="$o" '$(NF-1) == "C" { print o ": common " $NF }'
    done
}

# freestanding_compile CC FLAGS... -- FILE... -> the files that do not
# compile with -nostdinc and only the compiler's own header folder, with
# the first error line. Needs no object: -fsyntax-only.
freestanding_compile() {
    local cc=$1
    shift
    local flags=()
    while [ "$1" != "--" ]; do
        flags+=("$1")
        shift
    done
    shift
    local inc f err
    inc=$("$cc" "${flags[@]}" -print-file-name=include)
    for f in "$@"; do
        if ! err=$("$cc" -std=c99 -ffreestanding -nostdinc -isystem "$inc" -Iinclude "${flags[@]}" \
            -fsyntax-only "$f" 2>&1); then
            echo "$f: $(echo "$err" | grep -m1 -E 'error|fatal')"
        fi
    done
}

CROSS_FLAGS=(-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb)

# The core's sources; their objects are what the checks look at (not
# whatever *.o a folder holds: an object left by a removed or renamed source
# could define a symbol the current core lacks, or fail for code gone).
core_files=$(ls src/*.c src/*/*.c 2>/dev/null)

check_objs() {
    local label=$1 tools=$2 dir=$3
    local objs="" missing="" f o
    for f in $core_files; do
        o=$dir/${f%.c}.o
        if [ -f "$o" ]; then
            objs="$objs $o"
        else
            missing="$missing $o"
        fi
    done
    if [ -n "$missing" ]; then
        bad "$label: core objects not built (make tests-build):$(echo "$missing" | cut -c1-300)"
        return
    fi
    local n
    n=$(echo $objs | wc -w)
    local out
    # shellcheck disable=SC2086
    out=$(undefined_symbols "${tools}readelf" $objs)
    if [ -z "$out" ]; then
        ok "$label: $n core objects reference nothing outside the core but: $imports"
    else
        echo "$out" | sed 's/^/       /'
        bad "$label: core objects reference external symbols"
    fi
    # shellcheck disable=SC2086
    out=$(writable_data "${tools}objdump" $objs)
    if [ -z "$out" ]; then
        ok "$label: no writable static data in the $n core objects (no .data/.bss/common)"
    else
        echo "$out" | sed 's/^/       /'
        bad "$label: core objects have writable static data (mutable state)"
    fi
}

check_objs "host" "" "$BUILD/obj"
# make tests-build builds the cross core whenever the cross compiler exists
if command -v arm-none-eabi-gcc >/dev/null 2>&1 || [ -d "$BUILD/cm7/obj/src" ]; then
    check_objs "cortex-m7" arm-none-eabi- "$BUILD/cm7/obj"
fi

# shellcheck disable=SC2086
out=$(freestanding_compile "${CC:-gcc}" -- $core_files)
if [ -z "$out" ]; then
    ok "host: every core file compiles with -nostdinc and only the compiler's headers"
else
    echo "$out" | sed 's/^/       /'
    bad "host: core files need headers beyond the compiler's own"
fi
if command -v arm-none-eabi-gcc >/dev/null 2>&1; then
    # shellcheck disable=SC2086
    out=$(freestanding_compile arm-none-eabi-gcc "${CROSS_FLAGS[@]}" -- $core_files)
    if [ -z "$out" ]; then
        ok "cortex-m7: every core file compiles with -nostdinc and only the compiler's headers"
    else
        echo "$out" | sed 's/^/       /'
        bad "cortex-m7: core files need headers beyond the compiler's own"
    fi
fi

# Headers by name: every #include <...> in src/ and include/pedalsim/ is a
# freestanding C99 header.
badinc=$(grep -rHnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*<' src include/pedalsim 2>/dev/null |
    while IFS= read -r line; do
        h=$(echo "$line" | sed -E 's/.*<([^>]*)>.*/\1/')
        echo "$h" | grep -Eq "$HEADERS" || echo "$line"
    done)
if [ -z "$badinc" ]; then
    ok "src/ and include/pedalsim/ include only freestanding C99 headers"
else
    echo "$badinc" | sed 's/^/       /'
    bad "non-freestanding #include in the core"
fi

# Each checker must catch what it is for, in code compiled like the core.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/bad.c" <<'C'
int printf(const char *fmt, ...);
void *malloc(unsigned long n);
unsigned long long ps_port_time_us(void);
int ps_bad(int x);
int ps_bad(int x) { printf("%d", x); return malloc(4) != 0 && ps_port_time_us() != 0u; }
C
cat > "$tmp/state.c" <<'C'
int ps_bad_count(void);
int ps_bad_seed(void);
static int calls;
int ps_bad_count(void) { return ++calls; }
int ps_bad_seed(void) { static int seed = 7; return seed++; }
C
cat > "$tmp/hosted.c" <<'C'
#include "stdio.h"
int ps_bad_eof(void);
int ps_bad_eof(void) { return EOF; }
C
ccf=(-std=c99 -ffreestanding -fno-stack-protector -fno-common -O2)
${CC:-gcc} "${ccf[@]}" -c "$tmp/state.c" -o "$tmp/state.o"
for form in plain lto; do
    lto=()
    [ $form = lto ] && lto=(-flto -ffat-lto-objects)
    ${CC:-gcc} "${ccf[@]}" "${lto[@]}" -c "$tmp/bad.c" -o "$tmp/bad-$form.o"
    caught=$(undefined_symbols readelf "$tmp/bad-$form.o")
    if echo "$caught" | grep -q printf && echo "$caught" | grep -q malloc &&
        echo "$caught" | grep -q ps_port_time_us; then
        ok "the symbol check rejects printf, malloc and a call into the port ($form object)"
    else
        bad "the symbol check missed printf/malloc/ps_port_time_us in a test object ($form)"
    fi
done
# ...and passes a fat LTO object whose code has the square-root instruction
# (nm, through GCC 12's LTO plugin, lists sqrt as undefined there)
cat > "$tmp/root.c" <<'C'
double ps_root(double x);
double ps_root(double x) { return __builtin_sqrt(x); }
C
${CC:-gcc} "${ccf[@]}" -fno-math-errno -flto -ffat-lto-objects -c "$tmp/root.c" -o "$tmp/root.o"
caught=$(undefined_symbols readelf "$tmp/root.o")
if [ -z "$caught" ]; then
    ok "the symbol check reads the code's own symbols: a fat LTO object's sqrt instruction passes"
else
    bad "the symbol check flags a fat LTO object's sqrt instruction: $caught"
fi
caught=$(writable_data objdump "$tmp/state.o")
if echo "$caught" | grep -q '\.bss' && echo "$caught" | grep -q '\.data'; then
    ok "the state check rejects a static counter (.bss) and a function-local static (.data)"
else
    bad "the state check missed static variables in a test object"
fi
if ${CC:-gcc} -std=c99 -fsyntax-only "$tmp/hosted.c" 2>/dev/null &&
    [ -n "$(freestanding_compile "${CC:-gcc}" -- "$tmp/hosted.c")" ]; then
    ok "the header check rejects a quoted hosted header (#include \"stdio.h\")"
else
    bad "the header check missed #include \"stdio.h\""
fi

echo "freestanding: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
