#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# The committed codec (include/pedalsim/can_db.h, src/can_db.c) is what
# hil/tools/dbcgen.py makes of hil/pedalsim.dbc today: regenerate into a
# temporary folder and compare byte for byte, so changing the DBC without
# regenerating fails `make test`. Also: the generator is deterministic, the
# bus load stays under 50 %, and each rule of the generator's validation
# rejects a DBC broken that way, naming the right line; the outputs (one
# file under two names refused, devices written directly, the pair replaced
# together) and input that is no DBC (too large, NUL bytes).
#
# Regenerate after editing the DBC with:
#   /usr/bin/python3 hil/tools/dbcgen.py hil/pedalsim.dbc include/pedalsim/can_db.h src/can_db.c
set -u
PYTHON=${PYTHON:-/usr/bin/python3}
GEN=hil/tools/dbcgen.py
DBC=hil/pedalsim.dbc
pass=0
fail=0
ok() { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if "$PYTHON" "$GEN" "$DBC" "$tmp/can_db.h" "$tmp/can_db.c"; then
    if cmp -s "$tmp/can_db.h" include/pedalsim/can_db.h && cmp -s "$tmp/can_db.c" src/can_db.c; then
        ok "committed codec matches a fresh generation from $DBC"
    else
        diff -u include/pedalsim/can_db.h "$tmp/can_db.h" | head -20
        diff -u src/can_db.c "$tmp/can_db.c" | head -20
        bad "include/pedalsim/can_db.h / src/can_db.c differ from $DBC: regenerate (see the header of this script)"
    fi
    mkdir -p "$tmp/again"
    "$PYTHON" "$GEN" "$DBC" "$tmp/again/can_db.h" "$tmp/again/can_db.c"
    if cmp -s "$tmp/can_db.c" "$tmp/again/can_db.c" && cmp -s "$tmp/can_db.h" "$tmp/again/can_db.h"; then
        ok "generation is deterministic"
    else
        bad "two generations differ"
    fi
else
    bad "$GEN failed on $DBC"
fi

if out=$("$PYTHON" "$GEN" --busload "$DBC"); then
    echo "$out" | sed 's/^/       /'
    ok "bus load under 50 % of 500 kbit/s with worst-case stuffing"
else
    echo "$out" | sed 's/^/       /'
    bad "bus load check"
fi

# expect_error NAME SED-SCRIPT REGEX LINE: the DBC edited by the sed script must
# be rejected with exit 2 and one message line "<file>:<line>: ..." matching
# REGEX (no traceback), where <line> is LINE.
expect_error() {
    local name=$1 script=$2 regex=$3 line=$4
    local f="$tmp/broken.dbc"
    sed -e "$script" "$DBC" > "$f"
    if cmp -s "$f" "$DBC"; then
        bad "$name: the edit did not change the DBC (test is stale)"
        return
    fi
    local msg rc
    msg=$("$PYTHON" "$GEN" --check "$f" 2>&1)
    rc=$?
    if [ $rc -eq 2 ] && echo "$msg" | grep -Eq "^$f:$line: .*$regex" && [ "$(echo "$msg" | wc -l)" -eq 1 ]; then
        ok "$name rejected: ${msg#"$f":}"
    else
        bad "$name: exit $rc, message '$msg' (wanted line $line, /$regex/)"
    fi
}

lineof() { grep -n -F -- "$1" "$DBC" | head -n 1 | cut -d: -f1; }

L=$(lineof ' SG_ Model : 4|4@1+ (1,0) [0|2] "" PEDALSIM')
expect_error "overlapping signals" "${L}s/4|4@1+/3|4@1+/" "overlaps Command at bit 3" "$L"
L=$(lineof ' SG_ CrankAngle : 32|16@1+')
expect_error "signal beyond 64 bits" "${L}s/32|16@1+/50|16@1+/" "beyond the 64 payload bits" "$L"
L=$(lineof ' SG_ TorqueLeft : 32|16@1-')
expect_error "big-endian signal" "${L}s/32|16@1-/32|16@0-/" "big-endian" "$L"
L=$(lineof ' SG_ TorqueLeft : 32|16@1-')
expect_error "a signal line cut short after its unit" "${L}s/\"N\*m\" .*/\"N*m\"/" \
    "CrankTorque.TorqueLeft has no receiver" "$L"
L=$(lineof 'BO_ 272 CrankTorque: 8 PEDALSIM')
expect_error "DLC other than 8" "${L}s/: 8 /: 6 /" "DLC 6" "$L"
L=$(lineof 'BO_ 273 CrankMotion: 8 PEDALSIM')
expect_error "duplicate identifier" "${L}s/BO_ 273/BO_ 272/" "duplicate identifier 0x110" "$L"
L=$(lineof 'BO_ 277 Speed: 8 PEDALSIM')
C=$(lineof 'BA_ "GenMsgCycleTime" BO_ 277 50;')
expect_error "missing cycle time" "${C}d" "Speed has no GenMsgCycleTime" "$L"
L=$(lineof 'BO_ 288 TrainerStatus: 8 TRAINER')
expect_error "extended identifier" "${L}s/BO_ 288/BO_ 2147483936/" "extended" "$L"
L=$(lineof ' SG_ AliveCounter : 52|4@1+ (1,0) [0|15] "" PEDALSIM')
expect_error "alive counter elsewhere" "${L}s/52|4@1+/12|4@1+/" "AliveCounter must be 52\\|4" "$L"
L=$(lineof ' SG_ EffortLevel : 16|8@1+ (0.5,0) [0|100] "%" PEDALSIM')
expect_error "range off the raw grid" "${L}s/\[0|100\]/[0|100.2]/" "not on the raw grid" "$L"
L=$(lineof ' SG_ HipRightAngle m0 :')
expect_error "signal wider than 32 bits" "${L}s/0|16@1-/0|40@1-/" "at most 32" "$L"
L=$(lineof 'VAL_ 280 State')
expect_error "value table for a missing signal" "${L}s/VAL_ 280 State/VAL_ 280 Stat/" "no signal Stat" "$L"
L=$(lineof 'VAL_ 256 Command ')
expect_error "a value table naming two values alike" "${L}s/1 \"START\"/1 \"NONE\"/" \
    "VAL_ of Control.Command: name NONE given twice" "$L"
expect_error "a value table giving one value two names" "${L}s/1 \"START\"/0 \"START\"/" \
    "VAL_ of Control.Command: value 0 given twice" "$L"
L=$(lineof 'CM_ BO_ 306 ')
B=$(lineof 'BO_ 306 AppResistance: 8 APP')
expect_error "message without comment" "${L}d" "AppResistance has no CM_" "$B"
expect_error "unknown statement" "1s/^VERSION/VERSIOM/" "unknown or unsupported statement" 1
L=$(lineof 'BA_DEF_ BO_ "GenMsgCycleTime" INT 0 65535;')
expect_error "INT attribute limits that are not integers" "${L}s/INT 0 65535/INT 0 x/" \
    "GenMsgCycleTime: INT limits must be two integers" "$L"
expect_error "cycle time defined as a STRING" "${L}s/INT 0 65535/STRING/" \
    "GenMsgCycleTime must be defined INT" "$L"
expect_error "cycle time defined as a FLOAT" "${L}s/INT 0 65535/FLOAT 0 65535/" \
    "GenMsgCycleTime must be defined INT" "$L"
C=$(lineof 'BA_ "GenMsgCycleTime" BO_ 256 100;')
expect_error "cycle time beyond 16 bits" "${L}s/INT 0 65535/INT 0 1000000/;${C}s/ 100;/ 100000;/" \
    "Control GenMsgCycleTime 100000 outside 0..65535 ms" "$C"
B=$(lineof 'BA_ "Baudrate" 500000;')
D=$(lineof 'BA_DEF_ "Baudrate" INT 0 1000000;')
expect_error "a FLOAT attribute given a string" "${D}s/INT/FLOAT/;${B}s/500000/\"x\"/" \
    "attribute Baudrate wants a number" "$B"
N=$(($(wc -l <"$DBC") + 1))
L=$(lineof 'BA_DEF_DEF_ "BusType" "CAN";')
expect_error "a STRING attribute's default unquoted" "${L}s/\"CAN\";/CAN FD;/" \
    "attribute BusType \(STRING\) wants a quoted string, got CAN FD" "$L"
L=$(lineof 'BA_ "BusType" "CAN";')
expect_error "a STRING attribute given a number" "${L}s/\"CAN\";/5;/" \
    "attribute BusType \(STRING\) wants a quoted string, got 5" "$L"
expect_error "a second cycle time for a message" "\$a BA_ \"GenMsgCycleTime\" BO_ 256 50;" \
    "second BA_ \"GenMsgCycleTime\" for message Control \(first at line $C\)" "$N"
S=$(lineof 'BA_ "GenSigStartValue" SG_ 256 EffortLevel 200;')
expect_error "a second start value for a signal" "\$a BA_ \"GenSigStartValue\" SG_ 256 EffortLevel 100;" \
    "second BA_ \"GenSigStartValue\" for signal Control.EffortLevel \(first at line $S\)" "$N"
expect_error "a signal after the last message's other statements" \
    "\$a SG_ Extra : 44|4@1+ (1,0) [0|15] \"\" PEDALSIM" "SG_ outside a BO_" "$N"
L=$(lineof 'CM_ BO_ 256 ')
expect_error "a signal after a comment" "${L}a SG_ Extra : 44|4@1+ (1,0) [0|15] \"\" PEDALSIM" \
    "SG_ outside a BO_" "$((L + 1))"
D=$(lineof 'BA_DEF_ SG_ "GenSigStartValue"')
expect_error "a signal attribute's value outside its BA_DEF_ limits" \
    "${D}a BA_DEF_ SG_ \"PsLevel\" INT 0 3;
\$a BA_ \"PsLevel\" SG_ 256 Command 99;" "attribute PsLevel = 99 outside 0..3" "$((N + 1))"
expect_error "a signal attribute's value of the wrong type" \
    "${D}a BA_DEF_ SG_ \"PsLevel\" INT 0 3;
\$a BA_ \"PsLevel\" SG_ 256 Command 1.5;" "attribute PsLevel wants an integer, got 1.5" "$((N + 1))"
S=$(lineof 'CM_ BU_ APP ')
expect_error "a second comment for a node" "\$a CM_ BU_ APP \"again\";" \
    "second CM_ for node APP \(first at line $S\)" "$N"
expect_error "a message attribute given to a node" "\$a BA_ \"GenMsgCycleTime\" BU_ APP 5;" \
    "attribute GenMsgCycleTime is not a node \(BU_\) attribute" "$N"
expect_error "a second BA_ of one attribute for a node" \
    "${D}a BA_DEF_ BU_ \"PsLevel\" INT 0 3;
\$a BA_ \"PsLevel\" BU_ APP 1;
\$a BA_ \"PsLevel\" BU_ APP 2;" "second BA_ \"PsLevel\" for node APP \(first at line $((N + 1))\)" "$((N + 2))"
S=$(lineof 'CM_ SG_ 256 Command ')
expect_error "a second comment for a signal" "\$a CM_ SG_ 256 Command \"again\";" \
    "second CM_ for signal Control.Command \(first at line $S\)" "$N"
S=$(lineof 'CM_ BO_ 256 ')
expect_error "a second comment for a message" "\$a CM_ BO_ 256 \"again\";" \
    "second CM_ for message Control \(first at line $S\)" "$N"
L=$(lineof 'BO_ 281 RunInfo: 8 PEDALSIM')
M=$(lineof 'BO_ 273 CrankMotion: 8 PEDALSIM')
expect_error "two messages with one C name" "${L}s/RunInfo/Crank_Motion/" \
    "messages Crank_Motion and CrankMotion \(line $M\) have the same C name crank_motion" "$L"
L=$(lineof 'BO_ 277 Speed: 8 PEDALSIM')
M=$(lineof ' SG_ Table : 8|4@1+ (1,0) [0|3] "" PEDALSIM')
expect_error "a message and a signal with one C name" "${L}s/ Speed:/ ControlTable:/" \
    "message ControlTable makes the C name ps_can_control_table_encode, as does signal Control.Table \(line $M\)" "$L"
expect_error "a message named like a fixed C name" "${L}s/ Speed:/ Max:/" \
    "message Max makes the C name PS_CAN_MAX_OFFSET, as does the generator" "$L"
L=$(lineof ' SG_ TargetCadence : ')
expect_error "a signal whose C name is a C keyword" \
    "${L}s/ TargetCadence / Int /;/SG_ 256 TargetCadence /d" \
    "signal Control.Int has the C name int, a C keyword" "$L"
L=$(lineof 'BU_: ')
expect_error "two nodes with one C name" "${L}s/\$/ App/" \
    "nodes APP and App have the same C name APP" "$L"
L=$(lineof ' SG_ Model : 4|4@1+ (1,0) [0|2] "" PEDALSIM')
M=$(lineof ' SG_ Command : 0|4@1+ (1,0) [0|3] "" PEDALSIM')
expect_error "two signals with one C name" "${L}s/ Model / COMMAND /;/^CM_ SG_ 256 Model /d;/^VAL_ 256 Model /d" \
    "signals Control.COMMAND and Command \(line $M\) have the same C name command" "$L"

# DBC text that ends up inside C comments (the general and message comments,
# signal comments, units): a */ in it must not end the comment early, nor a
# /* trip -Wcomment; the generated header still compiles
CC=${CC:-cc}
mkdir -p "$tmp/cm/pedalsim"
sed -e '/^CM_ "/s/";$/ *\/ general \/* ";/' -e '/^CM_ BO_ 256 /s/";$/ *\/ message \/*";/' \
    -e '/^CM_ SG_ 256 Command /s/";$/ *\/ signal \/*";/' \
    -e 's/^\( SG_ TorqueLeft : .*\)"N\*m"/\1"N*\/m\/*"/' "$DBC" > "$tmp/cm/in.dbc"
if [ "$(grep -c '\*/' "$tmp/cm/in.dbc")" -ne 4 ]; then
    bad "comment markers: the edit did not change the DBC (test is stale)"
elif ! "$PYTHON" "$GEN" "$tmp/cm/in.dbc" "$tmp/cm/pedalsim/can_db.h" "$tmp/cm/can_db.c"; then
    bad "comment markers in the DBC's text: dbcgen.py refused it"
elif msg=$(printf '#include "pedalsim/can_db.h"\n' |
               "$CC" -std=c99 -Wall -Wextra -Werror -fsyntax-only -I"$tmp/cm" -x c - 2>&1); then
    ok "*/ and /* in comments and units: the generated header compiles"
else
    echo "$msg" | head -5 | sed 's/^/       /'
    bad "*/ or /* in the DBC's comments or units broke the generated header"
fi

# a unit in the C string table: ??/ must not become a trigraph (-std=c99), a
# unit split over two lines (a lost quote) is refused
mkdir -p "$tmp/tg/pedalsim"
sed -e 's/^\( SG_ TorqueLeft : .*\)"N\*m"/\1"N??\/m"/' "$DBC" > "$tmp/tg/in.dbc"
if cmp -s "$tmp/tg/in.dbc" "$DBC"; then
    bad "trigraph in a unit: the edit did not change the DBC (test is stale)"
elif ! "$PYTHON" "$GEN" "$tmp/tg/in.dbc" "$tmp/tg/pedalsim/can_db.h" "$tmp/tg/can_db.c"; then
    bad "trigraph in a unit: dbcgen.py refused it"
elif msg=$("$CC" -std=c99 -Wall -Wextra -Werror -fsyntax-only -I"$tmp/tg" -Iinclude \
               "$tmp/tg/can_db.c" 2>&1) && grep -qF '"N\?\?/m"' "$tmp/tg/can_db.c"; then
    ok "??/ in a unit: escaped in the generated source, which compiles"
else
    echo "$msg" | head -5 | sed 's/^/       /'
    bad "??/ in a unit became a trigraph in the generated source"
fi
L=$(lineof ' SG_ TorqueLeft : 32|16@1-')
expect_error "a unit split over two lines" "${L}s/\"N\*m\"/\"N\\
*m\"/" "unit of CrankTorque.TorqueLeft spans lines" "$L"

# an escaped quote in a comment (which the CM_ syntax allows) does not leave
# the string open: the comment is read, the next statement too
L=$(lineof 'CM_ BO_ 256 ')
sed -e "${L}s/\";\$/ (a 5\\\\\" wheel)\";/" "$DBC" > "$tmp/esc.dbc"
if ! grep -qF '5\" wheel)";' "$tmp/esc.dbc"; then
    bad "escaped quote: the edit did not change the DBC (test is stale)"
elif msg=$("$PYTHON" "$GEN" "$tmp/esc.dbc" "$tmp/esc.h" "$tmp/esc.c" 2>&1) &&
        grep -qF '5\"' "$tmp/esc.h"; then
    ok "an escaped quote in a comment is read as part of it"
else
    bad "an escaped quote in a comment: '$msg'"
fi

# the command line: --help on stdout (exit 0), bad usage exit 2
out=$("$PYTHON" "$GEN" --help 2>"$tmp/help.err")
rc=$?
if [ $rc -eq 0 ] && echo "$out" | grep -q '^Usage:'; then ok "--help: the usage on stdout, exit 0"; else bad "--help: exit $rc"; fi
for args in "" "--check" "--check $DBC extra" "--bogus $DBC"; do
    # shellcheck disable=SC2086
    msg=$("$PYTHON" "$GEN" $args 2>&1 >"$tmp/usage.out")
    rc=$?
    if [ $rc -eq 2 ] && echo "$msg" | grep -q '^Usage:'; then
        ok "dbcgen.py $args: bad usage, exit 2"
    else
        bad "dbcgen.py $args: exit $rc, '$msg'"
    fi
done

# an output naming the input (here through a symbolic link) or the other output
cp "$DBC" "$tmp/in.dbc"
ln -s in.dbc "$tmp/link.dbc"
for outs in "$tmp/link.dbc $tmp/o.c" "$tmp/o.h $tmp/in.dbc" "$tmp/o.h $tmp/o.h"; do
    # shellcheck disable=SC2086
    msg=$("$PYTHON" "$GEN" "$tmp/in.dbc" $outs 2>&1)
    rc=$?
    if [ $rc -eq 2 ] && echo "$msg" | grep -q 'nothing written' && cmp -s "$tmp/in.dbc" "$DBC" &&
        [ ! -e "$tmp/o.h" ] && [ ! -e "$tmp/o.c" ]; then
        ok "outputs $outs: refused, the DBC intact: $msg"
    else
        bad "outputs $outs: exit $rc, '$msg'"
        cp "$DBC" "$tmp/in.dbc"
        rm -f "$tmp/o.h" "$tmp/o.c"
    fi
done

# a number beyond a double's range: refused at once (exact arithmetic on
# 1e999999999 used to build a gigantic integer and hang)
L=$(lineof ' SG_ CrankAngle : 32|16@1+')
sed -e "${L}s/(0.01,0)/(1e999999999,0)/" "$DBC" >"$tmp/huge.dbc"
msg=$(timeout 20 "$PYTHON" "$GEN" --check "$tmp/huge.dbc" 2>&1)
rc=$?
if [ $rc -eq 2 ] && echo "$msg" | grep -q "^$tmp/huge.dbc:$L: number 1e999999999 of CrankMotion.CrankAngle is beyond a double's range"; then
    ok "a factor of 1e999999999 refused at once: ${msg#"$tmp/huge.dbc":}"
else
    bad "a factor of 1e999999999: exit $rc, '$msg'"
fi

# the bus load is computed at the DBC's own Baudrate; a Baudrate of 0 is refused
sed -e 's/^BA_ "Baudrate" 500000;/BA_ "Baudrate" 250000;/' "$DBC" >"$tmp/b250.dbc"
msg=$("$PYTHON" "$GEN" --busload "$tmp/b250.dbc" 2>&1 | tail -n 1)
if echo "$msg" | grep -q "= 34.91 % of 250000 bit/s"; then
    ok "bus load at the DBC's Baudrate 250000: $msg"
else
    bad "bus load at Baudrate 250000: '$msg'"
fi
L=$(lineof 'BA_ "Baudrate" 500000;')
expect_error "Baudrate 0" "${L}s/500000/0/" "Baudrate 0: expected a whole number of bit/s" "$L"

# the pair is written as a pair: when the second output cannot be written,
# the first keeps its old contents and no temporary file is left
echo OLD >"$tmp/keep.h"
msg=$("$PYTHON" "$GEN" "$DBC" "$tmp/keep.h" "$tmp/no/such/dir/o.c" 2>&1)
rc=$?
if [ $rc -eq 1 ] && echo "$msg" | grep -q "cannot write" && [ "$(cat "$tmp/keep.h")" = OLD ] &&
    [ -z "$(ls "$tmp"/keep.h.tmp.* 2>/dev/null)" ]; then
    ok "OUT_C unwritable: exit 1, OUT_H unchanged, no temporary left: $msg"
else
    bad "OUT_C unwritable: exit $rc, OUT_H '$(head -c 20 "$tmp/keep.h")', '$msg'"
fi
# OUT_C a folder: refused before OUT_H is replaced (the rename onto the
# folder used to fail after OUT_H had been written)
mkdir "$tmp/cdir"
msg=$("$PYTHON" "$GEN" "$DBC" "$tmp/keep.h" "$tmp/cdir" 2>&1)
rc=$?
if [ $rc -eq 1 ] && echo "$msg" | grep -q "cannot write $tmp/cdir: Is a directory (nothing changed)" &&
    [ "$(cat "$tmp/keep.h")" = OLD ] && [ -z "$(ls "$tmp"/keep.h.tmp.* "$tmp"/cdir.tmp.* 2>/dev/null)" ]; then
    ok "OUT_C a folder: exit 1, OUT_H unchanged: $msg"
else
    bad "OUT_C a folder: exit $rc, OUT_H '$(head -c 20 "$tmp/keep.h")', '$msg'"
fi
# through a symbolic link the link stays and its target is written
echo OLD >"$tmp/real.h"
ln -s real.h "$tmp/lnk.h"
"$PYTHON" "$GEN" "$DBC" "$tmp/lnk.h" "$tmp/lnk.c" >/dev/null 2>&1
rc=$?
if [ $rc -eq 0 ] && [ -L "$tmp/lnk.h" ] && cmp -s "$tmp/real.h" include/pedalsim/can_db.h; then
    ok "OUT_H a symbolic link: the link kept, its target written"
else
    bad "OUT_H a symbolic link: exit $rc, link $( [ -L "$tmp/lnk.h" ] && echo kept || echo replaced)"
fi

# two links to one file that does not exist yet: one file, refused (both
# used to be written, the source over the header, exit 0)
ln -s one.x "$tmp/l1.h"
ln -s one.x "$tmp/l2.c"
msg=$("$PYTHON" "$GEN" "$DBC" "$tmp/l1.h" "$tmp/l2.c" 2>&1)
rc=$?
if [ $rc -eq 2 ] && echo "$msg" | grep -q "OUT_H and OUT_C are one file" && [ ! -e "$tmp/one.x" ]; then
    ok "OUT_H and OUT_C links to one new file: refused, nothing written: $msg"
else
    bad "OUT_H and OUT_C links to one new file: exit $rc, '$msg'"
fi
# a device is written directly, never replaced by a regular file (made here,
# never the system's; mknod needs root)
if mknod -m 666 "$tmp/nul" c 1 3 2>/dev/null && mknod -m 666 "$tmp/full" c 1 7 2>/dev/null; then
    msg=$("$PYTHON" "$GEN" "$DBC" "$tmp/nul" "$tmp/d.c" 2>&1)
    rc=$?
    if [ $rc -eq 0 ] && [ -c "$tmp/nul" ] && cmp -s "$tmp/d.c" src/can_db.c; then
        ok "OUT_H a null device: written to, still a device, OUT_C written"
    else
        bad "OUT_H a null device: exit $rc, $(ls -l "$tmp/nul" | cut -c1), '$msg'"
    fi
    echo OLD >"$tmp/keep.c"
    msg=$("$PYTHON" "$GEN" "$DBC" "$tmp/full" "$tmp/keep.c" 2>&1)
    rc=$?
    if [ $rc -eq 1 ] && [ -c "$tmp/full" ] && echo "$msg" | grep -q "cannot write $tmp/full: No space left" &&
        [ "$(cat "$tmp/keep.c")" = OLD ] && [ -z "$(ls "$tmp"/keep.c.tmp.* 2>/dev/null)" ]; then
        ok "OUT_H a full device: exit 1, still a device, OUT_C unchanged: $msg"
    else
        bad "OUT_H a full device: exit $rc, $(ls -l "$tmp/full" | cut -c1), '$msg'"
    fi
else
    echo "  note: mknod not permitted; the device checks did not run"
fi
"$PYTHON" "$GEN" "$DBC" /dev/stdout "$tmp/p.c" 2>"$tmp/p.err" | cat >"$tmp/p.h"
rc=${PIPESTATUS[0]}
if [ $rc -eq 0 ] && cmp -s "$tmp/p.h" include/pedalsim/can_db.h; then
    ok "OUT_H /dev/stdout on a pipe: the header goes down the pipe"
else
    bad "OUT_H /dev/stdout on a pipe: exit $rc, '$(head -n 1 "$tmp/p.err")'"
fi
# input that is no DBC: a 2-GB sparse file is refused at once by its size (it
# took 35 s and 10 GB of memory, and printed its 2 GB of NUL bytes in the
# message), a NUL byte or another control character by its line and column
truncate -s 2G "$tmp/sparse.dbc"
timeout 20 "$PYTHON" "$GEN" --check "$tmp/sparse.dbc" >"$tmp/sparse.err" 2>&1
rc=$?
msg=$(head -c 300 "$tmp/sparse.err")
if [ "$rc" -eq 2 ] && [ "$msg" = "$tmp/sparse.dbc: larger than 16 MiB: not a DBC" ]; then
    ok "a 2-GB sparse DBC: refused at once, exit 2: ${msg#"$tmp/"}"
else
    bad "a 2-GB sparse DBC: exit $rc, '$(echo "$msg" | tr -d '\0')'"
fi
rm -f "$tmp/sparse.dbc"
L=$(lineof ' SG_ CrankAngle : 32|16@1+')
sed -e "${L}s/CrankAngle/Crank\x00Angle/" "$DBC" >"$tmp/nul.dbc"
msg=$("$PYTHON" "$GEN" --check "$tmp/nul.dbc" 2>&1 | tr -d '\0')
if echo "$msg" | grep -q "^$tmp/nul.dbc:$L: column 11: NUL byte (not a text file)$"; then
    ok "a NUL byte in the DBC: named by line and column: ${msg#"$tmp/nul.dbc":}"
else
    bad "a NUL byte in the DBC: '$msg'"
fi

echo "dbc_generated: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
