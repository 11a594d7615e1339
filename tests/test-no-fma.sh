#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# No fused multiply-add in the core, even for an ISA that has one: every
# core file is compiled with the core's flags (CORE_CFLAGS from the
# Makefile) for x86-64 with FMA (-march=haswell; the assembler accepts it on
# any x86-64 host) and its code must hold no fused instruction (vfmadd,
# vfmsub, vfnmadd, vfnmsub, vfmaddsub, vfmsubadd). GCC's vectorizer fuses
# despite -ffp-contract=off (README, "Numerics"), so the check also proves
# it would catch one: src/model_project.c compiled with the vectorizer back
# on (-ftree-vectorize after the core's flags) must hold at least one.
set -u
CC=${CC:-cc}
pass=0
fail=0
ok()  { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

flags=$(make -s --no-print-directory print-core-cflags 2>/dev/null)
case " $flags " in
*" -ffp-contract=off "*) ;;
*)
    bad "CORE_CFLAGS from the Makefile: '$flags' (no -ffp-contract=off)"
    echo "no-fma: $pass passed, $fail failed"
    exit 1
    ;;
esac
if ! echo 'double f(double a, double b, double c) { return a * b + c; }' |
    $CC -march=haswell -x c -c -o "$tmp/probe.o" - 2>"$tmp/probe.err"; then
    bad "$CC cannot compile for -march=haswell: $(head -n 1 "$tmp/probe.err")"
    echo "no-fma: $pass passed, $fail failed"
    exit 1
fi

FUSED='\bv?f(n?m(add|sub)|maddsub|msubadd)[0-9]{3}'
# fused FILE.o -> the number of fused instructions in its code
fused() {
    objdump -d "$1" | grep -c -E "$FUSED"
}

# shellcheck disable=SC2086 # $flags is a list of options
compile() { # src obj [extra flags]
    local src=$1 obj=$2
    shift 2
    $CC $flags -march=haswell -Iinclude "$@" -c "$src" -o "$obj"
}

n=0
found=""
for src in src/*.c src/*/*.c; do
    obj="$tmp/$(echo "$src" | tr '/' '_').o"
    if ! compile "$src" "$obj" 2>"$tmp/err"; then
        found="$found $src(compile error: $(head -n 1 "$tmp/err"))"
        continue
    fi
    k=$(fused "$obj")
    n=$((n + 1))
    [ "$k" -eq 0 ] || found="$found $src($k)"
done
if [ -z "$found" ] && [ "$n" -gt 0 ]; then
    ok "$n core files compiled for -march=haswell with the core's flags: no fused multiply-add"
else
    bad "fused multiply-adds (or errors) in the core for -march=haswell:$found"
fi

if compile src/model_project.c "$tmp/vec.o" -ftree-vectorize 2>"$tmp/err"; then
    k=$(fused "$tmp/vec.o")
    if [ "$k" -gt 0 ]; then
        ok "the check finds them: model_project.c with -ftree-vectorize holds $k fused instruction(s)"
    else
        bad "model_project.c with -ftree-vectorize holds no fused instruction: the check proves nothing on this compiler ($($CC --version | head -n 1))"
    fi
else
    bad "model_project.c with -ftree-vectorize: $(head -n 1 "$tmp/err")"
fi

echo "no-fma: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
