#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# pedalsim optimize / sim --table / plot / table2c through the command line:
#  - a short optimisation gives byte-identical tables on 1 and 2 threads
#    (and again with the same seed), a different table with another seed;
#  - `sim --table` replays it and reproduces the table's distance exactly;
#  - bad tables and mismatches are refused with file:line messages, exit 2;
#  - parameters the model cannot start from: exit 2 before the search;
#  - Ctrl-C (SIGINT) during a search still writes the best table so far,
#    also early in the opening chains (a clean summary of the stages run);
#  - the summary reports the threads that actually started;
#  - `plot` writes well-formed SVG figures with titles, axis labels, legends;
#  - `table2c` output compiles with the core's flags.
# Last line: "optimize-cli: N passed, M failed".
set -u
BUILD=${BUILD:-build}
PYTHON=${PYTHON:-/usr/bin/python3}
PS=$BUILD/pedalsim
pass=0
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

ok() { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }
check() { if eval "$2"; then ok "$1"; else bad "$1"; fi; }
. "$(dirname "$0")/sigwait.sh" # wait_sigint_handler, signal_when_ready

if [ ! -x "$PS" ]; then
    echo "  FAIL $PS not built"
    echo "optimize-cli: 0 passed, 1 failed"
    exit 1
fi

# 1. determinism: threads and seeds
quick="--model ergometer --duration 1 --budget 0.02 --quiet"
$PS optimize $quick --threads 1 --seed 3 --out "$tmp/a1.csv" >"$tmp/a1.out" 2>&1
r1=$?
$PS optimize $quick --threads 2 --seed 3 --out "$tmp/a2.csv" >"$tmp/a2.out" 2>&1
r2=$?
$PS optimize $quick --threads 2 --seed 4 --out "$tmp/b.csv" >"$tmp/b.log" 2>&1
check "optimize exits 0" "[ $r1 -eq 0 ] && [ $r2 -eq 0 ]"
check "1 and 2 threads give byte-identical tables" "cmp -s '$tmp/a1.csv' '$tmp/a2.csv'"
check "another seed gives another table" "! cmp -s '$tmp/a1.csv' '$tmp/b.csv'"
check "the summary reports distance, refinement gain, time" \
    "grep -q '^distance_m = ' '$tmp/a1.out' && grep -q '^refinement_gain_pct = ' '$tmp/a1.out' && grep -q '^time_to_solution_s = ' '$tmp/a1.out'"
check "--quiet: no progress lines" "! grep -q '^optimize: stage' '$tmp/a1.out'"
# --out -: standard output carries the table alone (the report, which went
# there too and broke the table, goes to stderr)
$PS optimize $quick --threads 1 --seed 3 --out - >"$tmp/a3.csv" 2>"$tmp/a3.err"
check "--out -: the table on stdout, byte-identical, the report on stderr" \
    "[ $? -eq 0 ] && cmp -s '$tmp/a1.csv' '$tmp/a3.csv' && grep -q '^distance_m = ' '$tmp/a3.err'"
# the energy residual is printed with its sign: its label is no absolute
# value (it said |E - E0 - W_in + W_loss| beside -1.879e-01)
check "the energy residual's label says signed, not |...|" \
    "grep -q '^energy_residual_J = [-0-9.e+]*  (E - E0 - W_in + W_loss at the end, signed)$' '$tmp/a1.out'"
# a seed beyond 2^53 is kept exactly (no rounding through a double); a
# seed that is not a whole decimal number is refused
$PS optimize --model ergometer --duration 0.5 --budget 0.001 --quiet --seed 9007199254740993 \
    --out "$tmp/s53.csv" >"$tmp/s53.log" 2>&1
check "--seed 2^53 + 1 is recorded exactly" "grep -qx '# seed: 9007199254740993' '$tmp/s53.csv'"
for s in -1 1.5 1e3 0x10 9223372036854775808; do
    $PS optimize --model ergometer --duration 0.5 --budget 0.001 --quiet --seed "$s" \
        --out "$tmp/sbad.csv" >"$tmp/sbad.log" 2>"$tmp/sbad.err"
    check "--seed $s refused (exit 2)" "[ $? -eq 2 ] && grep -q -- \"--seed: '$s'\" '$tmp/sbad.err' && [ ! -e '$tmp/sbad.csv' ]"
done

# 1b. --dt 0.02 (its limit): RK4 blows the track model up. A failed run
#     counts at most 1000 m of its broken distance, less the failure
#     penalty of 1e6 m (the search
#     used to climb blow-ups to 1e32 m), the progress calls a failed best a
#     failure, the failing start is announced before the search, and the
#     failed final trajectory writes nothing (exit 1)
$PS optimize --model track --duration 0.2 --dt 0.02 --budget 0.02 --threads 1 \
    --out "$tmp/coarse.csv" >"$tmp/coarse.out" 2>"$tmp/coarse.err"
rc=$?
check "--dt 0.02 track: exit 1, the final trajectory failed, no table" \
    "[ $rc -eq 1 ] && grep -q 'the final trajectory failed' '$tmp/coarse.err' && [ ! -e '$tmp/coarse.csv' ]"
check "--dt 0.02 track: no stage scores above 1000 - 1e6 m (a failure never does)" \
    "grep -q ' done: ' '$tmp/coarse.err' && grep ' done: ' '$tmp/coarse.err' | sed 's/.*-> \([^ ]*\) .*/\1/' | awk '\$1 > -999000 { bad = 1 } END { exit bad }'"
check "--dt 0.02 track: the progress shows no blown-up distance as the best" \
    "grep -q 'best: a failed run (score -' '$tmp/coarse.err' && ! grep -E 'best +[0-9]{3,}' '$tmp/coarse.err' | grep -q ."
check "--dt 0.02 track: the failing start is announced before the search" \
    "head -n 1 '$tmp/coarse.err' | grep -q 'warning: the starting excitation (the built-in windows) fails at dt 0.02 s'"

# 2. replay reproduces the distance exactly
$PS sim --model ergometer --table "$tmp/a1.csv" >"$tmp/sim.out" 2>&1
check "sim --table reproduces the table's distance exactly" \
    "grep -q '^table_distance_reproduced = exactly' '$tmp/sim.out'"
want=$(grep '^# distance_m: ' "$tmp/a1.csv" | sed 's/# distance_m: //')
got=$(grep '^table = ' "$tmp/sim.out" | sed -E 's/.*distance ([^ ]+) m\)/\1/')
check "the printed distance is the header's ($want)" "[ -n '$want' ] && [ '$want' = '$got' ]"
check "sim --table reproduces every recorded column of every row" \
    "grep -q '^table_trajectory_reproduced = exactly  (activations, net active torques, crank angle and cadence of its [0-9]* rows and the end state)' '$tmp/sim.out'"
# a table whose recorded columns are not its trajectory (row 40's knee
# torque changed; the excitations, and so the distance, are untouched):
# named, where the distance alone said "exactly"
awk -F, 'BEGIN{OFS=","} !/^#/ && !/^t_s/ {r++} r==40{$27=$27+1; r++}1' "$tmp/a1.csv" >"$tmp/tq.csv"
$PS sim --model ergometer --table "$tmp/tq.csv" >"$tmp/tq.out" 2>&1
check "a recorded column that is not the trajectory is named (row, column, both values)" \
    "[ $? -eq 0 ] && grep -q '^table_distance_reproduced = exactly' '$tmp/tq.out' && grep -q '^table_trajectory_reproduced = NO  (row 39, t = 0.039000 s: tau_r_knee_Nm is ' '$tmp/tq.out'"

# a trajectory with activations below the normal range (fast deactivation):
# the file records them as 0, and the replay compares its values so
# (it reported row 1379's 1.6e-308 as not reproduced)
printf 'tau_deact_s = 0.001\ntau_act_s = 0.001\n' >"$tmp/fastact.cfg"
$PS optimize --model ergometer --duration 2 --budget 0.001 --quiet --config "$tmp/fastact.cfg" \
    --out "$tmp/fastact.csv" >/dev/null 2>&1
$PS sim --model ergometer --config "$tmp/fastact.cfg" --table "$tmp/fastact.csv" >"$tmp/fastact.out" 2>&1
check "subnormal activations: the table replays every column exactly" \
    "grep -q '^table_trajectory_reproduced = exactly' '$tmp/fastact.out'"

# 3. refusals
expect_refusal() { # name, file, model, pattern, [more sim options]
    local out rc
    out=$($PS sim --model "$3" --table "$2" "${@:5}" 2>&1)
    rc=$?
    if [ $rc -eq 2 ] && echo "$out" | grep -q -- "$4"; then ok "$1"; else
        bad "$1 (exit $rc: $out)"
    fi
}
expect_refusal "model mismatch refused" "$tmp/a1.csv" track "for the ergometer model, not track"
h=$(grep '^# param_hash: ' "$tmp/a1.csv" | sed 's/^# param_hash: //')
h2=$(printf '0x%016x' $((h ^ 1))) # another hash: the lowest bit flipped
sed "s/^# param_hash: .*/# param_hash: $h2/" "$tmp/a1.csv" >"$tmp/hash.csv"
expect_refusal "parameter hash mismatch refused" "$tmp/hash.csv" ergometer "parameter hash mismatch"
out=$($PS sim --model ergometer --table "$tmp/hash.csv" --force 2>&1)
check "--force replays past a hash mismatch with a warning" \
    "[ $? -eq 0 ] && echo \"\$out\" | grep -q 'warning: .*parameter hash mismatch'"
# a parameter of another model changes neither the replay nor the hash, and
# says so; one of the table's own model is a hash mismatch
printf 'tyre_mf_d = 1.2\ntrainer_inertia_kgm2 = 3\n' >"$tmp/other.cfg"
out=$($PS sim --model ergometer --table "$tmp/a1.csv" --config "$tmp/other.cfg" 2>&1)
check "another model's parameters: the table replays, its distance exactly" \
    "[ $? -eq 0 ] && echo \"\$out\" | grep -q '^table_distance_reproduced = exactly'"
check "another model's parameters: one warning each, naming the models they act on" \
    "[ \$(echo \"\$out\" | grep -c 'warning: .* acts on the .* model only: it changes nothing on the ergometer model') -eq 2 ] && echo \"\$out\" | grep -q 'tyre_mf_d = 1.2 acts on the track model only'"
printf 'ergo_viscous_Nms = 0.03\n' >"$tmp/own.cfg"
expect_refusal "a parameter of the table's own model changes the hash" "$tmp/a1.csv" \
    ergometer "parameter hash mismatch" --config "$tmp/own.cfg"
# the built-in excitation pattern is a policy, not the rider: no hash
# mismatch (it was refused as made for "another rider/bicycle")
printf 'exc_level = 0.5\nexc_knee_ext_on_rad = 1\n' >"$tmp/exc.cfg"
$PS sim --model ergometer --table "$tmp/a1.csv" --config "$tmp/exc.cfg" >"$tmp/exc.out" 2>&1
check "the excitation pattern's parameters leave the hash alone: the table replays exactly" \
    "[ $? -eq 0 ] && grep -q '^table_trajectory_reproduced = exactly' '$tmp/exc.out' && ! grep -q 'mismatch' '$tmp/exc.out'"
{ head -n 2 "$tmp/a1.csv"; printf '# note: %09000d\n' 0; tail -n +3 "$tmp/a1.csv"; } >"$tmp/long.csv"
expect_refusal "a line over the limit is refused, the limit named (file:line)" "$tmp/long.csv" \
    ergometer "long.csv:3: line over 8191 characters"
sed '1s/v1/v7/' "$tmp/a1.csv" >"$tmp/v7.csv"
expect_refusal "wrong version refused (file:line)" "$tmp/v7.csv" ergometer "v7.csv:1: unsupported"
head -n 300 "$tmp/a1.csv" >"$tmp/trunc.csv"
expect_refusal "truncated file refused (file:line)" "$tmp/trunc.csv" ergometer "trunc.csv:300: truncated"
# a short file claiming 1e7 steps (2.9 GB of rows): truncated where it ends,
# also under a 1-GB address-space limit (it was "out of memory")
sed 's/^# steps: .*/# steps: 10000000/' "$tmp/trunc.csv" >"$tmp/claim.csv"
out=$(ulimit -v 1000000; $PS sim --model ergometer --table "$tmp/claim.csv" 2>&1)
check "a step count the file cannot hold: truncated where it ends, no allocation for it" \
    "[ $? -eq 2 ] && echo \"\$out\" | grep -q 'claim.csv:300: truncated: the header says 10000000 steps, the file ends after'"
awk 'NR==40{sub(/,[^,]*$/, ",nan")}1' "$tmp/a1.csv" >"$tmp/nan.csv"
expect_refusal "NaN refused (file:line)" "$tmp/nan.csv" ergometer "nan.csv:40: .*not finite"
awk -F, 'NR==41{$1="0.5"}1' OFS=, "$tmp/a1.csv" >"$tmp/time.csv"
expect_refusal "non-uniform time refused (file:line)" "$tmp/time.csv" ergometer "time.csv:41: .*non-"
expect_refusal "missing file refused" "$tmp/none.csv" ergometer "No such file"
$PS sim --model ergometer --table "$tmp/a1.csv" --dt 0.002 >"$tmp/dt.log" 2>&1
check "a --dt other than the table's is refused" "[ $? -eq 2 ]"

# 4. SIGINT keeps the best so far
$PS optimize --model ergometer --duration 2 --budget 5 --quiet --out "$tmp/int.csv" \
    >"$tmp/int.out" 2>&1 &
pid=$!
signal_when_ready $pid "$PS" INT 3
rc=$?
check "SIGINT: exit 0 and a table written" "[ $rc -eq 0 ] && [ -s '$tmp/int.csv' ]"
check "SIGINT: the table says interrupted" "grep -q '^# solver: pedalsim optimize (interrupted)' '$tmp/int.csv'"
$PS sim --model ergometer --table "$tmp/int.csv" >"$tmp/int.sim" 2>&1
check "SIGINT: the interrupted table replays exactly" \
    "grep -q '^table_distance_reproduced = exactly' '$tmp/int.sim'"

# 4b. an early interrupt (during the opening chains; at 0.05 s in their first
#     stage): the summary covers only the stages that ran, says "interrupted",
#     holds no garbage, and the table written replays to the distance the
#     summary gives
for d in 0.05 0.3 1.0; do
    $PS optimize --model track --duration 0.5 --budget 0.3 --threads 1 \
        --out "$tmp/early$d.csv" >"$tmp/early$d.out" 2>"$tmp/early$d.err" &
    pid=$!
    signal_when_ready $pid "$PS" INT $d
    rc=$?
    check "SIGINT after $d s: exit 0, a table, the summary says interrupted" \
        "[ $rc -eq 0 ] && [ -s '$tmp/early$d.csv' ] && grep -q '^model = track  (interrupted' '$tmp/early$d.out'"
    check "SIGINT after $d s: no (null), inf or nan in the summary and progress" \
        "! grep -qiE '\\(null\\)|(^|[^a-z])-?(inf|nan)([^a-z]|$)' '$tmp/early$d.out' '$tmp/early$d.err'"
    check "SIGINT after $d s: every stage listed ran (gens > 0 or the interrupted one)" \
        "! grep -E '^stage_' '$tmp/early$d.out' | grep -vE 'stop interrupted' | grep -qE ':  +0 gens'"
    want=$(sed -n 's/^distance_m = \([^ ]*\) .*/\1/p' "$tmp/early$d.out")
    $PS sim --model track --table "$tmp/early$d.csv" >"$tmp/early$d.sim" 2>&1
    got=$(sed -n 's/^distance_m = \([^ ]*\)$/\1/p' "$tmp/early$d.sim")
    check "SIGINT after $d s: the table replays exactly to the summary's $want m" \
        "[ -n '$want' ] && [ '$want' = '$got' ] && grep -q '^table_distance_reproduced = exactly' '$tmp/early$d.sim'"
    phased=$(sed -n 's/^phased_solution_m = \([^ ]*\) .*/\1/p' "$tmp/early$d.out")
    # no stage after the phased ones ran: the phased solution is the answer,
    # distance for distance (it was the score, with its joint-bound penalty:
    # -100.454 % after 0.001 s on 1 s)
    if ! grep -q '^stage_4 ' "$tmp/early$d.out"; then
        check "SIGINT after $d s: only phased stages ran: phased solution = answer, gain 0" \
            "[ '$phased' = '$want' ] && grep -qE '^refinement_gain_pct = 0\.000( |$)' '$tmp/early$d.out'"
    fi
    echo "  info SIGINT after $d s: $(grep -c '^stage_' "$tmp/early$d.out") stage(s), distance $want m, phased $phased m"
done

# 4d. SIGTERM in the opening chains, with no muscle strength (gravity
#     pulls a joint past its bound whatever the excitations: every score is
#     far below its distance): the same as SIGINT, and the refinement gain
#     is 0, distance for distance (it was -100.003 %, the distance over
#     the score)
printf 'strength_scale = 0\n' >"$tmp/weak.cfg"
$PS optimize --model track --duration 0.5 --budget 1 --threads 1 --config "$tmp/weak.cfg" \
    --out "$tmp/term.csv" >"$tmp/term.out" 2>"$tmp/term.err" &
pid=$!
sleep 0.05
kill -TERM $pid
wait $pid
rc=$?
want=$(sed -n 's/^distance_m = \([^ ]*\) .*/\1/p' "$tmp/term.out")
phased=$(sed -n 's/^phased_solution_m = \([^ ]*\) .*/\1/p' "$tmp/term.out")
check "SIGTERM: exit 0, the table says interrupted" \
    "[ $rc -eq 0 ] && grep -q '^# solver: pedalsim optimize (interrupted)' '$tmp/term.csv'"
check "SIGTERM in the opening chains: phased solution = answer ($want m), gain 0.000" \
    "! grep -q '^stage_4 ' '$tmp/term.out' && [ -n '$want' ] && [ '$phased' = '$want' ] && grep -qE '^refinement_gain_pct = 0\.000( |$)' '$tmp/term.out'"

# 4e. SIGINT during the check (--check): the answer is complete, so its
#     table and summary are not marked interrupted, and the check decides
#     nothing (it said "criterion < 0.5: met" after 2 generations)
$PS optimize --model ergometer --duration 1 --budget 0.2 --check --out "$tmp/ck.csv" \
    >"$tmp/ck.out" 2>"$tmp/ck.err" &
pid=$!
for i in $(seq 1 600); do grep -q 'stage 8/8' "$tmp/ck.err" && break; sleep 0.05; done
kill -INT $pid
wait $pid
rc=$?
check "SIGINT in the check: exit 0, the check stage was interrupted" \
    "[ $rc -eq 0 ] && grep -q '^stage_8 = check-finer .*stop interrupted' '$tmp/ck.out'"
check "SIGINT in the check: the answer's table and summary are not marked interrupted" \
    "grep -qx 'model = ergometer' '$tmp/ck.out' && grep -q '^# solver: pedalsim optimize: maximise' '$tmp/ck.csv'"
# (a gain below 0.5 % so far decides nothing; one of 0.5 % or more is NOT
# met however far the check got, as under --budget)
ckg=$(sed -n 's/^finer_parametrisation_gain_pct = \([-0-9.]*\) .*/\1/p' "$tmp/ck.out")
if awk -v g="$ckg" 'BEGIN { exit !(g < 0.5) }'; then
    ckwant='criterion < 0.5: not decided, the check was interrupted after [0-9]* of [0-9]* generations)'
else
    ckwant='criterion < 0.5: NOT met, found before the check was interrupted after [0-9]* of [0-9]* generations)'
fi
check "SIGINT in the check: the criterion is not met by it (gain $ckg %)" \
    "[ -n '$ckg' ] && grep -q '^finer_parametrisation_gain_pct = .*$ckwant' '$tmp/ck.out' && ! grep -q ': met)' '$tmp/ck.out'"

# 4g. the stop is acknowledged on stderr as the signal comes (also with
#     --quiet: it answers the user's key), and a second signal ends the
#     process at once: the default action (status 128 + 2), no table and no
#     temporary file left, in the search and while the table is written
check "SIGINT: acknowledged on stderr, with --quiet too" \
    "grep -q '^pedalsim optimize: interrupted: stopping after the runs under way, then writing the best table so far (Ctrl-C again quits at once, writing nothing)\$' '$tmp/int.out'"
mkdir "$tmp/twice"
$PS optimize --model ergometer --duration 2 --budget 5 --out "$tmp/twice/t.csv" \
    >"$tmp/twice.out" 2>"$tmp/twice.err" &
pid=$!
if wait_sigint_handler $pid "$PS"; then
    sleep 0.5
    kill -INT $pid
    for i in $(seq 1 400); do grep -q '^pedalsim optimize: interrupted' "$tmp/twice.err" && break; sleep 0.01; done
    kill -INT $pid
fi
wait $pid
rc=$?
check "a second SIGINT in the search: killed by it (status $rc), nothing written" \
    "[ $rc -eq 130 ] && [ -z \"\$(ls -A '$tmp/twice')\" ]"
# while the table is written (0.26 s of the 8 s of this run)
$PS optimize --model ergometer --duration 3 --dt 0.0001 --budget 0.001 --quiet \
    --out "$tmp/twice/w.csv" >/dev/null 2>"$tmp/twice-w.err" &
pid=$!
seen=0
while kill -0 $pid 2>/dev/null; do
    if compgen -G "$tmp/twice/w.csv.tmp.*" >/dev/null; then
        seen=1
        kill -INT $pid
        sleep 0.01
        kill -INT $pid
        break
    fi
    sleep 0.005
done
wait $pid
rc=$?
check "a second SIGINT while the table is written: killed (status $rc), its temporary file removed" \
    "[ $seen -eq 1 ] && [ $rc -eq 130 ] && [ -z \"\$(ls -A '$tmp/twice')\" ]"

# 4f. a check cut by --budget decides nothing either: 16 generations over
#     1193 variables (1 a window of the 16) found +0.408 % and said "met", where a larger budget
#     beats that answer by 67 %
$PS optimize --model ergometer --duration 1 --budget 0.002 --check --quiet --out "$tmp/cr.csv" \
    >"$tmp/cr.out" 2>/dev/null
check "a check cut by --budget: not decided (not 'met')" \
    "[ $? -eq 0 ] && grep -q '^finer_parametrisation_gain_pct = .*criterion < 0.5: not decided, --budget cut the check to 16 generations, the full check runs 960)' '$tmp/cr.out' && ! grep -q ': met)' '$tmp/cr.out'"

# 4c. a process limit that lets only 2 threads start: --threads 8 runs on 2
#     and says so (a warning, and "2 threads" in the summary); run as nobody
#     (root ignores RLIMIT_NPROC), root and setpriv/prlimit only
if [ "$(id -u)" -eq 0 ] && command -v setpriv >"$tmp/which.log" 2>&1 && command -v prlimit >>"$tmp/which.log" 2>&1 &&
    [ "$(ps -u 65534 -o pid= | wc -l)" -eq 0 ]; then
    mkdir "$tmp/thr" && chmod 777 "$tmp/thr" && chmod o+x "$tmp"
    setpriv --reuid=65534 --regid=65534 --clear-groups prlimit --nproc=2 \
        $PS optimize --model track --duration 0.5 --budget 0.01 --threads 8 --quiet \
        --out "$tmp/thr/t.csv" >"$tmp/thr.out" 2>"$tmp/thr.err"
    rc=$?
    check "--threads 8 under a 2-process limit: exit 0, runs and reports 2 threads" \
        "[ $rc -eq 0 ] && grep -q 'only 2 of 8 threads could be started' '$tmp/thr.err' && grep -q '^time_to_solution_s = .*(2 threads;' '$tmp/thr.out'"
    echo "  info $(grep '^time_to_solution_s' "$tmp/thr.out")"
else
    echo "  not run: the thread-limit check (needs root, setpriv, prlimit, no process of uid 65534)"
fi

# 5. figures: well-formed SVG with the expected content
$PS plot --table "$tmp/a1.csv" --out "$tmp/fig" >"$tmp/plot.out" 2>&1
check "plot exits 0 and reproduces the distance and the trajectory" \
    "[ $? -eq 0 ] && grep -q 'distance reproduced exactly' '$tmp/plot.out' && ! grep -q 'NOT reproduced' '$tmp/plot.out' && grep -q '^  joint range: within the human range' '$tmp/plot.out'"
# a recorded column that is not the trajectory (the torque changed above):
# named, where the distance alone said "reproduced exactly"
$PS plot --table "$tmp/tq.csv" --out "$tmp/fig" >"$tmp/plottq.out" 2>&1
check "plot names a recorded column that is not the replay's" \
    "[ $? -eq 0 ] && grep -q '^  trajectory NOT reproduced: row 39, t = 0.039000 s: tau_r_knee_Nm is ' '$tmp/plottq.out'"
$PYTHON - "$tmp/fig" <<'EOF'
import sys, os
import xml.etree.ElementTree as ET
d = sys.argv[1]
ns = "{http://www.w3.org/2000/svg}"
want = {
    "joint_angles.svg": ["Hip", "Knee", "Ankle", "right crank angle (deg", "hip flexion (deg)"],
    "crank_ergometer.svg": ["Cadence", "Crank torque", "Crank power", "time (s)", "power (W)"],
    "joint_torque_ergometer.svg": ["Hip (+ extension)", "Knee (+ flexion)",
                                   "Ankle (+ plantarflexion)", "right leg", "left leg"],
}
bad = 0
for name, texts in want.items():
    p = os.path.join(d, name)
    try:
        root = ET.parse(p).getroot()
    except Exception as e:  # not well-formed
        print("  FAIL %s: %s" % (name, e)); bad += 1; continue
    alltext = " ".join(t.text or "" for t in root.iter(ns + "text"))
    lines = len(list(root.iter(ns + "polyline")))
    missing = [t for t in texts if t not in alltext]
    if root.tag != ns + "svg" or missing or lines < 3:
        print("  FAIL %s: root %s, missing %s, %d polylines" % (name, root.tag, missing, lines))
        bad += 1
    else:
        print("  ok   %s well-formed, %d texts, %d polylines" % (
            name, len(list(root.iter(ns + "text"))), lines))
sys.exit(1 if bad else 0)
EOF
check "the figures are well-formed SVG with titles, labels and legends" "[ $? -eq 0 ]"

# 6. table2c output compiles with the core flags (the 2-s table: the map
#    needs a full revolution)
$PS table2c --out "$tmp/tb.c" "$tmp/int.csv" >"$tmp/t2c.out" 2>&1
check "table2c writes a source" "[ $? -eq 0 ] && grep -q 'ergometer_u_q' '$tmp/tb.c'"
${CC:-gcc} -std=c99 -pedantic -Wall -Wextra -Werror -Wconversion -ffreestanding -Iinclude \
    -c "$tmp/tb.c" -o "$tmp/tb.o" 2>"$tmp/cc.out"
check "the generated source compiles freestanding without warnings" "[ $? -eq 0 ]"
$PS table2c --out "$tmp/tb2.c" "$tmp/int.csv" "$tmp/int.csv" >"$tmp/t2c2.out" 2>&1
check "table2c refuses two tables of one model" "[ $? -eq 2 ]"
$PS table2c --out "$tmp/tb3.c" "$tmp/a1.csv" >"$tmp/t2c3.out" 2>&1
check "table2c refuses a table shorter than a revolution" \
    "[ $? -eq 2 ] && grep -q 'one revolution' '$tmp/t2c3.out'"

# 7. --start: a search resumed from the policy a table was made from
check "the table carries its policy (one policy line, 17 node lines)" \
    "[ \$(grep -c '^# policy: time free 17 ' '$tmp/a1.csv') -eq 1 ] && [ \$(grep -c '^# policy_node: ' '$tmp/a1.csv') -eq 17 ]"
$PS optimize $quick --start "$tmp/a1.csv" --out "$tmp/st1.csv" >"$tmp/st1.out" 2>"$tmp/st1.err"
r=$?
$PS optimize $quick --threads 1 --start "$tmp/a1.csv" --out "$tmp/st2.csv" >"$tmp/st2.out" 2>&1
check "--start: exit 0, the same table on 1 and 2 threads" \
    "[ $r -eq 0 ] && [ -s '$tmp/st1.csv' ] && cmp -s '$tmp/st1.csv' '$tmp/st2.csv'"
check "--start: only the refinement runs (windows-17 and final)" \
    "[ \"\$(grep -o '^stage_[0-9]* = [a-z0-9-]*' '$tmp/st1.out' | tr '\n' ' ')\" = 'stage_1 = windows-17 stage_2 = final ' ]"
check "--start: the gain is over the start, the solver line names it" \
    "grep -q '^start_solution_m = ' '$tmp/st1.out' && grep -q '^refinement_gain_pct = .*over the start' '$tmp/st1.out' && grep -q '^# solver: .* started from the policy of a table (model ergometer, param_hash 0x' '$tmp/st1.csv'"
check "--start --quiet: nothing on stderr" "[ ! -s '$tmp/st1.err' ]"
# a stage's best at 2 ms can score below its start at 1 ms: the committed
# ergometer table's policy, searched by short 2-ms sweeps, lost 0.17 m at 1 ms,
# the final stage recovered only part of it, and the table came out 0.05 %
# below the start
$PS optimize --model ergometer --budget 0.03 --start results/ergometer.csv \
    --out "$tmp/st5.csv" >"$tmp/st5.out" 2>"$tmp/st5.err"
check "--start: never below the start at the table's dt (the start is then the answer)" \
    "[ $? -eq 0 ] && grep -q 'below the start of a stage before it (93.5689 m): that start is the answer' '$tmp/st5.err' && grep -qE '^refinement_gain_pct = 0\.000 ' '$tmp/st5.out' && grep -q '^distance_m = 93.574723 ' '$tmp/st5.out'"
# a policy foot angle outside its parameter's range is refused by name
sed 's/^\(# policy: [a-z]* [a-z]* [0-9]*\) [^ ]* /\1 2.5 /' \
    results/track.csv >"$tmp/pf.csv"
$PS optimize --model track --start "$tmp/pf.csv" --budget 0.001 --quiet --out "$tmp/pf.out.csv" \
    >/dev/null 2>"$tmp/pf.err"
check "--start: a policy foot angle out of range is named (exit 2, nothing written)" \
    "[ $? -eq 2 ] && grep -q \"the policy of --start .*pf.csv): its initial right foot angle, init_foot_angle_r_rad = 2.5 rad, is outside the parameter's range \[\" '$tmp/pf.err' && [ ! -e '$tmp/pf.out.csv' ]"
# a valid run far past its bounds must outrank every failed run: at dt 4 ms
# and a tiny budget the ergometer's valid candidates carry penalties of
# 1000-2000 m, which once ranked them below the failures (-1000 m), and the
# search ended on a failed run (exit 1, no table)
$PS optimize --model ergometer --dt 0.004 --budget 0.001 --check --quiet --out "$tmp/pen.csv" \
    >"$tmp/pen.out" 2>"$tmp/pen.err"
check "heavily penalised valid runs outrank failed ones (a table, not a failed run)" \
    "[ $? -eq 0 ] && [ -s '$tmp/pen.csv' ] && grep -q '^joint_bound_max_excess_deg = ' '$tmp/pen.out'"
# that answer's score is negative (penalty above distance): a relative gain
# would read with the wrong sign, so the check decides nothing
check "--check over a score that is not positive: not decided (not 'met')" \
    "grep -q '^finer_parametrisation_gain_pct = n/a .*is not positive.*criterion < 0.5: not decided)' '$tmp/pen.out' && ! grep -q ': met)' '$tmp/pen.out'"
# activations decay below the normal double range under a short
# deactivation time: the table must still load (they are written as 0)
printf 'tau_deact_s = 0.001\n' >"$tmp/tau.cfg"
$PS optimize --model track --config "$tmp/tau.cfg" --budget 0.001 --quiet --out "$tmp/tau.csv" \
    >/dev/null 2>&1
r=$?
$PS sim --model track --config "$tmp/tau.cfg" --table "$tmp/tau.csv" >"$tmp/tau.out" 2>&1
check "a table with activations below the normal range loads and replays exactly" \
    "[ $r -eq 0 ] && [ $? -eq 0 ] && grep -q '^table_distance_reproduced = exactly' '$tmp/tau.out'"
printf 'rider_mass_kg = 80\n' >"$tmp/m80.cfg"
$PS optimize --model ergometer --duration 1 --budget 0.02 --config "$tmp/m80.cfg" \
    --start "$tmp/a1.csv" --out "$tmp/st4.csv" >"$tmp/st4.out" 2>"$tmp/st4.err"
check "--start with other parameters: runs, and says the table was made for other parameters" \
    "[ $? -eq 0 ] && grep -q 'starting from the policy of .*a1.csv (17 nodes; .* made for other parameters)' '$tmp/st4.err'"
start_refused() { # name, pattern, optimize arguments...
    local name=$1 pat=$2
    shift 2
    rm -f "$tmp/sr.csv"
    $PS optimize --budget 0.02 --quiet --out "$tmp/sr.csv" "$@" >"$tmp/sr.out" 2>"$tmp/sr.err"
    local rc=$?
    check "$name refused (exit 2, no table)" \
        "[ $rc -eq 2 ] && grep -q -- \"$pat\" '$tmp/sr.err' && [ ! -e '$tmp/sr.csv' ]"
}
start_refused "--start: a table of another model" "for the ergometer model, not track" \
    --model track --duration 1 --start "$tmp/a1.csv"
start_refused "--start: a table of another horizon" "spans 0 .. 1 s, the search 0 .. 0.5 s" \
    --model ergometer --duration 0.5 --start "$tmp/a1.csv"
sed '0,/^# policy_node: /s/^# policy_node: [^ ]*/# policy_node: -5/' "$tmp/a1.csv" >"$tmp/neg.csv"
start_refused "--start: a policy whose first node is not at 0 (no --duration hint)" \
    "policy starts at -5 s: a search's policy has its first node at 0 s" \
    --model ergometer --duration 1 --start "$tmp/neg.csv"
grep -v '^# policy' "$tmp/a1.csv" >"$tmp/nopol.csv"
start_refused "--start: a table without policy lines" "no policy lines" \
    --model ergometer --duration 1 --start "$tmp/nopol.csv"
sed '0,/^# policy_node: /s/^# policy_node: .*/# policy_node: 0 1 2/' "$tmp/a1.csv" >"$tmp/badpol.csv"
start_refused "--start: a malformed policy line (file:line)" "badpol.csv:15: policy_node: expected the node and 36 values" \
    --model ergometer --duration 1 --start "$tmp/badpol.csv"
start_refused "--start: a missing table" "nosuch.csv: No such file" \
    --model ergometer --duration 1 --start "$tmp/nosuch.csv"
# a table of a search interrupted in its opening: a phased (one-node)
# policy, constant in time, starts a search of any horizon
check "an early-interrupted table carries a one-node mirrored policy" \
    "grep -q '^# policy: time mirrored 1 ' '$tmp/early0.05.csv'"
$PS optimize --model track --duration 0.6 --budget 0.02 --quiet --start "$tmp/early0.05.csv" \
    --out "$tmp/st5.csv" >"$tmp/st5.out" 2>&1
check "--start from a one-node policy (0.5-s table, 0.6-s search): exit 0, a 17-node table" \
    "[ $? -eq 0 ] && grep -q '^# policy: time free 17 ' '$tmp/st5.csv'"
# parameters the model cannot start from are bad input before any search,
# as for sim and params --model (they used to run the whole search among
# failures and end with exit 1)
printf 'init_foot_angle_r_rad = 1.4\n' >"$tmp/foot.cfg"
start_refused "a config with no start posture, the joint named" \
    "cannot be set up at the search's start (the parameters of .*foot.cfg.*right ankle dorsiflexion at 78.4 deg" \
    --model ergometer --duration 0.5 --config "$tmp/foot.cfg"
printf 'hip_z_m = 1.2\n' >"$tmp/hip.cfg"
start_refused "--start with such a config, both named" \
    "the parameters of .*hip.cfg, initial foot angles .* from --start .*a1.csv.*out of the leg's reach" \
    --model ergometer --duration 1 --config "$tmp/hip.cfg" --start "$tmp/a1.csv"
cp "$tmp/a1.csv" "$tmp/same.csv"
$PS optimize $quick --start "$tmp/same.csv" --out "$tmp/same.csv" >"$tmp/same.out" 2>&1
check "--start: an --out that is the start table refused, the table kept" \
    "[ $? -eq 2 ] && grep -q 'is the --start table' '$tmp/same.out' && cmp -s '$tmp/a1.csv' '$tmp/same.csv'"

echo "optimize-cli: $pass passed, $fail failed"
[ $fail -eq 0 ]
