#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# targets/cortex-m7/stack-report.py, the worst-stack-chain report of
# tests/test-cortex-m7.sh and tests/bench-model-stack.sh, on small programs
# compiled here (host gcc, -O2 -fstack-usage -fcallgraph-info=su):
#   bounded  a frame GCC marks "dynamic,bounded" (x86-64: a call whose
#            arguments are pushed) has a reliable maximum (GCC manual,
#            -fstack-usage): summed as it is, the total exact (exit 0)
#   dynamic  a variable-length array ("dynamic" alone): the total is a
#            lower bound, reported as such (exit 1)
set -u
CC=${CC:-gcc}
PYTHON=${PYTHON:-/usr/bin/python3}
REPORT=targets/cortex-m7/stack-report.py
pass=0
fail=0
ok()  { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cat >"$tmp/bounded.c" <<'C'
int f10(int a, int b, int c, int d, int e, int f, int g, int h, int i, int j);
int caller(int x);
__attribute__((noinline)) int f10(int a, int b, int c, int d, int e, int f, int g, int h, int i,
                                  int j)
{
    volatile int s[8];
    s[a & 7] = b + c + d + e + f + g + h + i + j;
    return s[0];
}
int caller(int x) { return f10(x, 1, 2, 3, 4, 5, 6, 7, 8, 9) + 1; }
C
cat >"$tmp/vla.c" <<'C'
int sum_n(int n);
int sum_n(int n)
{
    volatile int a[n > 0 ? n : 1];
    a[0] = n;
    return a[0];
}
C
for f in bounded vla; do
    (cd "$tmp" && "$CC" -std=c99 -O2 -fstack-usage -fcallgraph-info=su -c "$f.c" -o "$f.o") || {
        bad "cannot compile $f.c"
    }
done
kind=$(awk '$1 ~ /:caller$/ { print $3 }' "$tmp/bounded.su")
frame=$(awk '$1 ~ /:caller$/ { print $2 }' "$tmp/bounded.su")
callee=$(awk '$1 ~ /:f10$/ { print $2 }' "$tmp/bounded.su")
"$PYTHON" "$REPORT" caller -- "$tmp/bounded.ci" >"$tmp/bounded.out" 2>&1
rc=$?
if [ "$kind" != "dynamic,bounded" ]; then
    echo "  info this compiler gives caller a '$kind' frame: the bounded case is not exercised"
elif [ $rc -eq 0 ] && grep -qx "caller: $((frame + callee)) bytes" "$tmp/bounded.out"; then
    ok "a dynamic,bounded frame is summed as its maximum: caller $frame + f10 $callee bytes, exact"
else
    sed 's/^/       /' "$tmp/bounded.out"
    bad "a dynamic,bounded frame (exit $rc)"
fi
"$PYTHON" "$REPORT" sum_n -- "$tmp/vla.ci" >"$tmp/vla.out" 2>&1
rc=$?
if [ $rc -eq 1 ] && grep -q '^sum_n: [0-9]* bytes (lower bound)$' "$tmp/vla.out" &&
    grep -q 'unknown: dynamic frame' "$tmp/vla.out"; then
    ok "a variable-length array makes the total a lower bound (exit 1)"
else
    sed 's/^/       /' "$tmp/vla.out"
    bad "a dynamic frame (exit $rc)"
fi
echo "stack-report: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
