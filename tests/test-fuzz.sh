#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# test-fuzz.sh - every fuzzer of tests/fuzz (tests/fuzz/module.mk) runs a
# fixed number of inputs from a fixed seed (-seed=1 -runs=N), starting from
# its committed corpus tests/fuzz/corpus/NAME (every file of it is run
# first, so a crash once found and added there stays a regression test).
# Inputs libFuzzer finds go to a scratch folder, never into the committed
# corpus. A fuzzer whose source exists but whose program is not built (no
# clang: tests/install-deps.sh installs it) is a failure, as is any crash,
# sanitizer report, leak or timeout of one input (-timeout=10 s).
#   PS_FUZZ_SCALE=K multiplies every run count (default 1).
set -u
BUILD=${BUILD:-build}
SCALE=${PS_FUZZ_SCALE:-1}
pass=0
fail=0
ok() { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# inputs per fuzzer: about 5-15 s each on this 2-core machine
runs_of() {
    case $1 in
    config | scenario) echo 150000 ;;
    candump) echo 2000000 ;;
    table) echo 15000 ;;
    tctl) echo 40000 ;;
    run) echo 1500 ;;
    sim) echo 1000 ;;
    opts) echo 200000 ;;
    *) echo 10000 ;;
    esac
}

case $SCALE in
'' | *[!0-9]* | 0)
    bad "PS_FUZZ_SCALE: '$SCALE' is not a whole number >= 1"
    echo "fuzz: $pass passed, $fail failed"
    exit 1
    ;;
esac

for src in tests/fuzz/fuzz_*.c; do
    name=$(basename "$src" .c)
    n=${name#fuzz_}
    prog=$BUILD/fuzz/$name
    if [ ! -x "$prog" ]; then
        bad "$name: $prog is not built (clang with libFuzzer: tests/install-deps.sh)"
        continue
    fi
    runs=$(($(runs_of "$n") * SCALE))
    mkdir -p "$tmp/$n"
    # shellcheck disable=SC2046
    if "$prog" -seed=1 -runs="$runs" -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix="$tmp/" $(cat "tests/fuzz/corpus/$n.options" 2>/dev/null) \
        "$tmp/$n" "tests/fuzz/corpus/$n" >"$tmp/$n.log" 2>&1; then
        ok "$name: $(grep -oE '^Done [0-9]+ runs' "$tmp/$n.log" | tail -n 1 | cut -c6-),\
 $(grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+' "$tmp/$n.log" | tail -n 1)"
    else
        bad "$name (exit $?): the input and the report:"
        grep -E 'ERROR|SUMMARY|runtime error|deadly|Test unit written|Base64' "$tmp/$n.log" |
            head -n 12 | sed 's/^/       /'
        for a in "$tmp"/crash-* "$tmp"/leak-* "$tmp"/timeout-* "$tmp"/oom-*; do
            [ -f "$a" ] || continue
            mkdir -p "$BUILD/fuzz"
            cp "$a" "$BUILD/fuzz/" && echo "       kept: $BUILD/fuzz/$(basename "$a")"
        done
        rm -f "$tmp"/crash-* "$tmp"/leak-* "$tmp"/timeout-* "$tmp"/oom-*
    fi
done
echo "fuzz: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
