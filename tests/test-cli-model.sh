#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# test-cli-model.sh - `pedalsim params` and `pedalsim sim`:
#   - params lists every table entry as `name = value unit` plus the derived
#     quantities; its parameter lines read back as a config file unchanged;
#   - sim runs, prints the summary, writes a CSV with unit-carrying columns,
#     %.17g numbers, the expected row count; two runs are bit-identical;
#   - bad options / config files / parameters: exit 2, a message naming the
#     option or file:line: key, and no output file (not even a temporary);
#   - a run that hits a singular KKT system: exit 1 with the step number and
#     no output file;
#   - plot: a bad table or config creates no output folder; on tables
#     shorter than a revolution: figures without NaN; file
#     names of any bytes in titles and legends: well-formed XML.
set -u
BUILD=${BUILD:-build}
PS=$BUILD/pedalsim
pass=0
fail=0
ok() { echo "  ok   $1"; pass=$((pass + 1)); }
bad() { echo "  FAIL $1"; fail=$((fail + 1)); }
check() { if eval "$1"; then ok "$2"; else bad "$2${3:+: $3}"; fi; }
. "$(dirname "$0")/sigwait.sh" # wait_sigint_handler, signal_when_ready

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ ! -x "$PS" ]; then
    bad "$PS not built"
    echo "test-cli-model: $pass passed, $fail failed"
    exit 1
fi

# --- params -------------------------------------------------------------------------
"$PS" params >"$tmp/p.txt" 2>"$tmp/p.err"
rc=$?
check '[ $rc -eq 0 ]' "params exits 0" "exit $rc"
np=$(grep -cE '^[a-z0-9_]+ = [-+0-9.e]+ [^ ]+  # ' "$tmp/p.txt")
nd=$(grep -c '# derived: ' "$tmp/p.txt")
check '[ "$np" -gt 120 ] && [ "$nd" -gt 20 ]' "params prints $np 'name = value unit' lines, $nd derived"
check 'grep -qx "rider_mass_kg = 86.200000000000003 kg  # \[Gardner07\] mean" "$tmp/p.txt"' \
    "params: rider_mass_kg = 86.2 kg with its source"
check 'grep -q "^thigh_length_m = 0.4365.* m  # derived: " "$tmp/p.txt"' "params: derived thigh length"
check 'grep -q "^ergo_inertia_kgm2 = .*(acts on the ergometer model only)$" "$tmp/p.txt" && grep -q "^tyre_mf_d = .*(acts on the track model only)$" "$tmp/p.txt" && grep -q "^rider_mass_kg = .*mean$" "$tmp/p.txt"' \
    "params: a parameter of some models only says which"
grep -v '# derived: ' "$tmp/p.txt" | grep -v '^#' >"$tmp/all.cfg"
"$PS" params --config "$tmp/all.cfg" | grep -v '^#' >"$tmp/p2.txt"
grep -v '^#' "$tmp/p.txt" >"$tmp/p1.txt"
check 'cmp -s "$tmp/p1.txt" "$tmp/p2.txt"' "the parameter lines read back as a config file unchanged"
"$PS" params --model track >"$tmp/pt.txt"
check 'grep -q "^#   tyre_fz_rear_N = " "$tmp/pt.txt"' "params --model track shows the static tyre loads"

expect_usage() { # label, expected message fragment, command...
    local label=$1 frag=$2
    shift 2
    "$@" >"$tmp/u.out" 2>"$tmp/u.err"
    local rc=$?
    if [ $rc -eq 2 ] && grep -qF -- "$frag" "$tmp/u.err"; then
        ok "$label"
    else
        bad "$label: exit $rc, stderr: $(head -2 "$tmp/u.err")"
    fi
}
# help: the command list, or one command's --help; an unknown command -> 2
"$PS" help sim >"$tmp/h.out" 2>&1
check '[ $? -eq 0 ] && head -n 1 "$tmp/h.out" | grep -q "^usage: pedalsim sim "' "help sim prints sim's help"
"$PS" help >"$tmp/h.out" 2>&1
check '[ $? -eq 0 ] && grep -q "^commands:" "$tmp/h.out"' "help prints the command list"
expect_usage "help: an unknown command -> 2" "pedalsim help: unknown command 'bogus'" "$PS" help bogus
expect_usage "help: two commands -> 2" "one command at most" "$PS" help sim run
expect_usage "params: unknown option -> 2" "unknown option '--bogus'" "$PS" params --bogus
expect_usage "params: unknown model -> 2" "unknown model 'bike'" "$PS" params --model bike
expect_usage "params: unreadable config -> 2" "$tmp/none.cfg: cannot open" \
    "$PS" params --config "$tmp/none.cfg"
# Baumgarte gains bounded by the step (sim.h): the product and the bound
# named, in sim, run and optimize (whose search stages run at 2.5 ms)
printf 'baumgarte_alpha_1_s = 1000\n' >"$tmp/bg.cfg"
expect_usage "sim: a Baumgarte gain too large for the step, the product named" \
    "parameter baumgarte_alpha_1_s: value out of range (1000 1/s at dt 0.001 s: baumgarte_alpha_1_s * dt = 1 is above the 0.25 the step allows" \
    "$PS" sim --model ergometer --config "$tmp/bg.cfg"
expect_usage "run: the same, named" "baumgarte_alpha_1_s * dt = 1 is above the 0.25" \
    "$PS" run --model ergometer --param baumgarte_alpha_1_s=1000 --duration 1 --fast --can log:/dev/null
printf 'baumgarte_beta_1_s = 150\n' >"$tmp/bg2.cfg"
"$PS" sim --model ergometer --config "$tmp/bg2.cfg" --duration 0.1 >"$tmp/u.out" 2>&1
check '[ $? -eq 0 ]' "sim: beta 150 1/s at 1 ms runs (0.15)"
expect_usage "optimize: a gain fine at dt but not at the search's 2.5 ms, named" \
    "cannot be set up at the search's step of 0.0025 s (the parameters of $tmp/bg2.cfg): parameter baumgarte_beta_1_s: value out of range (150 1/s at dt 0.0025 s: baumgarte_beta_1_s * dt = 0.375" \
    "$PS" optimize --model ergometer --config "$tmp/bg2.cfg" --duration 0.5 --quiet --out "$tmp/bg.csv"
check '[ ! -e "$tmp/bg.csv" ]' "optimize: nothing written"
# the joints' range over a run: said in the summary, warned about when a
# joint leaves the human range the model is valid in (it was checked at
# t = 0 only: with the hip 0.83 m high the knee reached -24 deg unsaid)
printf 'hip_z_m = 0.83\n' >"$tmp/hz.cfg"
"$PS" sim --model track --config "$tmp/hz.cfg" >"$tmp/hz.out" 2>"$tmp/hz.err"
check '[ $? -eq 0 ] && grep -q "^joint_range = OUTSIDE  (the right knee flexion reached -24\.[0-9]* deg at t = " "$tmp/hz.out" && grep -q "warning: a joint left the human range" "$tmp/hz.err"' \
    "sim: a joint outside the model's human range during the run is named, with a warning"
mkdir -p "$tmp/hzfig"
"$PS" plot --table builtin:track --config "$tmp/hz.cfg" --force --out "$tmp/hzfig" >"$tmp/hz.out" 2>&1
check '[ $? -eq 0 ] && grep -q "^  joint range: OUTSIDE  (the right knee flexion reached -2[0-9]\.[0-9]* deg" "$tmp/hz.out"' \
    "plot: the same, in its summary of the table"
"$PS" sim --model track --table builtin >"$tmp/hz.out" 2>"$tmp/hz.err"
check '[ $? -eq 0 ] && grep -q "^joint_range = within the human range" "$tmp/hz.out" && ! grep -q "warning: a joint" "$tmp/hz.err"' \
    "sim: the built-in track table stays within the human range"
# an option given twice is refused (the last value silently won)
expect_usage "sim: an option given twice refused" "pedalsim sim: option --model given twice (arguments 1 and 3): give it once" \
    "$PS" sim --model track --model ergometer
expect_usage "optimize: an option given twice refused" "option --seed given twice" \
    "$PS" optimize --model track --seed 1 --seed 2 --quiet --out "$tmp/twice.csv"
expect_usage "table2c: an option given twice refused" "option --out given twice" \
    "$PS" table2c --out "$tmp/a.c" --out "$tmp/b.c" results/track.csv
"$PS" params --model track >"$tmp/pm.out" 2>&1
check '[ $? -eq 0 ] && grep -q "^#   tyre_fz_rear_N = 524\.00" "$tmp/pm.out" && grep -q "^#   energy_J = 948\.74" "$tmp/pm.out"' \
    "params --model track: the initial state's static loads and energy"
expect_usage "params --model: the gain named, at the default step" \
    "params: --model ergometer: cannot set up the model at the default step of 1 ms: parameter baumgarte_alpha_1_s: value out of range (1000 1/s" \
    "$PS" params --model ergometer --config "$tmp/bg.cfg"
printf 'gear_ratio = 4\n\nfoo_bar = 1\n' >"$tmp/bad1.cfg"
expect_usage "params: unknown key -> 2 with file:line: key" "$tmp/bad1.cfg:3: foo_bar: unknown" \
    "$PS" params --config "$tmp/bad1.cfg"

# --- sim: a good run -----------------------------------------------------------------------
"$PS" sim --model ergometer --duration 0.5 --log "$tmp/e.csv" --every 10 >"$tmp/s.out" 2>"$tmp/s.err"
rc=$?
check '[ $rc -eq 0 ]' "sim --model ergometer exits 0" "exit $rc: $(head -2 "$tmp/s.err")"
for k in distance_m cadence_end_rpm peak_power_W peak_torque_Nm max_constraint_error_m \
    energy_residual_J; do
    check 'grep -q "^$k = " "$tmp/s.out"' "sim summary has $k"
done
hdr=$(head -1 "$tmp/e.csv")
for c in t_s cadence_rpm crank_torque_Nm crank_power_W hip_r_rad knee_l_rad_s ankle_r_rad_s2 \
    hip_r_active_Nm knee_r_passive_Nm act_hip_ext_r u_ankle_df_l tyre_fz_rear_N \
    constraint_pos_m energy_residual_J; do
    check 'echo "$hdr" | tr , "\n" | grep -qx "$c"' "CSV column $c"
done
rows=$(($(wc -l <"$tmp/e.csv") - 1))
check '[ "$rows" -eq 51 ]' "CSV rows: t = 0 plus every 10th of 500 steps = 51" "$rows"
ncol=$(echo "$hdr" | tr , '\n' | wc -l)
check '[ -z "$(awk -F, -v n="$ncol" "NF != n" "$tmp/e.csv")" ]' "every CSV row has $ncol fields"
# %.17g: every number reads back and prints again as the same text (a
# shorter format would print most of them differently); -0 prints as 0 in awk
check 'awk -F, "NR > 1 { for (i = 1; i <= NF; i++) if (\$i != \"-0\" && sprintf(\"%.17g\", \$i + 0) != \$i) bad++ } END { exit bad > 0 }" "$tmp/e.csv"' \
    "CSV numbers are printed with %.17g (every field of every row)"
"$PS" sim --model ergometer --duration 0.5 --log "$tmp/e2.csv" --every 10 >/dev/null 2>&1
check 'cmp -s "$tmp/e.csv" "$tmp/e2.csv"' "two runs give bit-identical logs"
"$PS" sim --model track --duration 0.2 --method rk3 --excitation none --log "$tmp/t.csv" \
    >/dev/null 2>&1
rc=$?
check '[ $rc -eq 0 ] && [ "$(wc -l <"$tmp/t.csv")" -eq 202 ]' "sim --model track --method rk3 --excitation none"

# --- sim: bad input -> exit 2, nothing written -------------------------------------------------
expect_nolog() { # label, fragment, args...
    local label=$1 frag=$2
    shift 2
    rm -f "$tmp"/out.csv*
    "$PS" sim --log "$tmp/out.csv" "$@" >"$tmp/u.out" 2>"$tmp/u.err"
    local rc=$?
    local left
    left=$(ls "$tmp"/out.csv* 2>/dev/null)
    if [ $rc -eq 2 ] && grep -qF -- "$frag" "$tmp/u.err" && [ -z "$left" ]; then
        ok "$label"
    else
        bad "$label: exit $rc, files '$left', stderr: $(head -2 "$tmp/u.err")"
    fi
}
expect_nolog "sim without --model" "--model is required"
expect_nolog "sim unknown model" "unknown model 'bmx'" --model bmx
expect_nolog "sim unknown option" "unknown option '--fast'" --model track --fast
expect_nolog "sim option without value" "option --dt needs a value" --model track --dt
expect_nolog "sim option whose value is an option" "--config: missing value (the next argument '--duration' is an option" --model track --config --duration 0.01
# an option where a value belongs: no file named after the option, for every command
psabs=$(readlink -f "$PS")
for cmdline in "sim --model track --duration 0.01 --log --every 2" \
               "optimize --model track --out --quiet" \
               "plot --table builtin --out --model track" \
               "table2c --out --force x.csv" \
               "params --config --model track" \
               "run --fast --duration 0.01 --can log:k.log --csv --quiet"; do
    # shellcheck disable=SC2086
    (cd "$tmp" && "$psabs" $cmdline >"$tmp/v.out" 2>"$tmp/v.err")
    rc=$?
    made=$(cd "$tmp" && ls -d -- --* 2>/dev/null)
    if [ $rc -eq 2 ] && grep -q "missing value (the next argument '--" "$tmp/v.err" && [ -z "$made" ]; then
        ok "pedalsim $cmdline -> the value is missing, exit 2, nothing named after an option"
    else
        bad "pedalsim $cmdline: exit $rc, made '$made', stderr: $(head -2 "$tmp/v.err")"
    fi
    (cd "$tmp" && rm -rf -- --* k.log)
done
expect_nolog "sim --dt 0" "--dt: 0 out of range" --model track --dt 0
expect_nolog "sim --dt nan" "--dt: not a finite number: 'nan'" --model track --dt nan
expect_nolog "sim --duration -1" "--duration: -1 out of range" --model track --duration -1
expect_nolog "sim --dt hex float" "--dt: not a number: '0x1p-10'" --model track --dt 0x1p-10
expect_nolog "sim --duration 1e-400 (underflow)" "--duration: '1e-400' is below the smallest normal" \
    --model track --duration 1e-400
expect_nolog "sim --duration 0.0015 at 1 ms (1.5 steps)" \
    "--duration 0.0015 s is not a whole number of --dt 0.001 s steps (1.5)" \
    --model track --duration 0.0015
expect_nolog "sim --duration 0.0004 at 1 ms (0.4 steps)" "is not a whole number of --dt" \
    --model track --duration 0.0004
expect_nolog "sim --duration 1 at --dt 0.0003 (3333.3 steps)" "is not a whole number of --dt" \
    --model ergometer --duration 1 --dt 0.0003
expect_nolog "sim --table: --duration 0.0105 at the table's 1 ms" \
    "is not a whole number of the table's dt 0.001 s steps" --model track --table builtin \
    --duration 0.0105
# a foot angle set in a config would be replaced by the table's without a
# word: refused (from a file table and the built-in one, with --force too)
printf 'init_foot_angle_l_rad = -0.9\n' >"$tmp/foot.cfg"
expect_nolog "sim --table FILE with a config's foot angle" \
    "the parameters set init_foot_angle_l_rad = -0.9 rad, the table's initial left foot angle is" \
    --model track --table results/track.csv --config "$tmp/foot.cfg" --force
expect_nolog "sim --table builtin with a config's foot angle" \
    "builtin: the parameters set init_foot_angle_l_rad = -0.9 rad" \
    --model track --table builtin --config "$tmp/foot.cfg"
# an option that cannot act is refused, not ignored
expect_nolog "sim --force without --table" "--force only applies to --table" --model track \
    --duration 0.01 --force
expect_nolog "sim --excitation with --table" "--excitation and --table exclude each other" \
    --model track --table builtin --excitation none
expect_nolog "sim --brake on the track model" "--brake: the track model has no brake" \
    --model track --duration 0.01 --brake 20
"$PS" sim --model track --duration 0.01 --every 5 >"$tmp/u.out" 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 2 ] && grep -q "every only applies to --log" "$tmp/u.err" && [ ! -s "$tmp/u.out" ]' \
    "sim --every without --log: exit 2, nothing run" "exit $rc: $(head -1 "$tmp/u.err")"
# a long path: the message holds it whole, and what is wrong after it
deep="$tmp/$(printf 'd%.0s' $(seq 1 60))"
deep="$deep/$(basename "$deep")/$(basename "$deep")/$(basename "$deep")/$(basename "$deep")"
deep="$deep/$(basename "$deep")/$(basename "$deep")/$(basename "$deep")/$(basename "$deep")"
mkdir -p "$deep"
printf 'gear_ratio = 30\n' >"$deep/range.cfg"
expect_nolog "sim --config PATH of ${#deep} characters: the whole message" \
    "$deep/range.cfg:1: gear_ratio: 30 out of range [1, 8] 1" --model track --config "$deep/range.cfg"
"$PS" params --config "$deep/range.cfg" >/dev/null 2>"$tmp/u.err"
check '[ $? -eq 2 ] && grep -qF "$deep/range.cfg:1: gear_ratio: 30 out of range [1, 8] 1" "$tmp/u.err"' \
    "params --config PATH of ${#deep} characters: the whole message"
# optimize, plot, table2c: paths beyond 1 kB (messages were cut at 1023
# bytes, before the file name and what is wrong; plot refused a folder of
# about 1000 characters as too long, after making it)
deep2="$deep/$(basename "$deep")/$(basename "$deep")/$(basename "$deep")/$(basename "$deep")"
deep2="$deep2/$(basename "$deep")/$(basename "$deep")/$(basename "$deep")/$(basename "$deep")"
deep2="$deep2/$(basename "$deep")/$(basename "$deep")/$(basename "$deep")/$(basename "$deep")"
mkdir -p "$deep2"
cp "$deep/range.cfg" "$deep2/range.cfg"
head -n 5 results/track.csv >"$deep2/cut.csv"
expect_usage "optimize --config PATH of ${#deep2} characters: the whole message" \
    "$deep2/range.cfg:1: gear_ratio: 30 out of range [1, 8] 1" \
    "$PS" optimize --model track --duration 0.5 --config "$deep2/range.cfg" --out "$tmp/o.csv"
expect_usage "optimize --start PATH of ${#deep2} characters: the whole message" \
    "$deep2/cut.csv:6: file ends in the header" \
    "$PS" optimize --model track --duration 0.5 --start "$deep2/cut.csv" --out "$tmp/o.csv"
expect_usage "optimize --out PATH of ${#deep2} characters: the whole message" \
    "$deep2/no/o.csv: cannot create a file in its folder" \
    "$PS" optimize --model track --duration 0.5 --out "$deep2/no/o.csv"
expect_usage "plot --table PATH of ${#deep2} characters: the whole message" \
    "$deep2/cut.csv:6: file ends in the header" \
    "$PS" plot --table "$deep2/cut.csv" --out "$tmp/lfig"
expect_usage "plot --config PATH of ${#deep2} characters: the whole message" \
    "$deep2/range.cfg:1: gear_ratio: 30 out of range [1, 8] 1" \
    "$PS" plot --table builtin --config "$deep2/range.cfg" --out "$tmp/lfig"
expect_usage "table2c TABLE of ${#deep2} characters: the whole message" \
    "$deep2/cut.csv:6: file ends in the header" "$PS" table2c --out "$tmp/l.c" "$deep2/cut.csv"
expect_usage "table2c --out PATH of ${#deep2} characters: the whole message" \
    "$deep2/no/l.c: cannot create a file in its folder" \
    "$PS" table2c --out "$deep2/no/l.c" results/track.csv
expect_usage "sim --table PATH of ${#deep2} characters: the whole message" \
    "$deep2/cut.csv:" "$PS" sim --model track --table "$deep2/cut.csv"
"$PS" plot --table builtin --out "$deep2/figs" >"$tmp/u.out" 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 0 ] && [ "$(ls "$deep2/figs" | grep -c "\.svg$")" -eq 3 ]' \
    "plot --out FOLDER of $((${#deep2} + 5)) characters: the three figures" \
    "exit $rc: $(head -1 "$tmp/u.err" | tail -c 120)"
# a folder whose figure paths exceed PATH_MAX: refused before it is made
far=$(printf './%.0s' $(seq 1 2040))far
(cd "$tmp" && "$psabs" plot --table builtin --out "$far" >"$tmp/u.out" 2>"$tmp/u.err")
rc=$?
check '[ $rc -eq 2 ] && grep -q "joint_angles.svg: path too long (more than 4095 bytes)" "$tmp/u.err" && [ ! -e "$tmp/far" ]' \
    "plot --out FOLDER of ${#far} characters (figures beyond PATH_MAX): exit 2, no folder made" \
    "exit $rc, $(ls -d "$tmp/far" 2>&1): $(head -1 "$tmp/u.err" | tail -c 120)"
# parameters that pass the reader but that the model cannot start from: the cause
printf 'gravity_m_s2 = 0\n' >"$tmp/g0.cfg"
expect_nolog "sim track, gravity 0: the tyre equilibrium named" \
    "value out of range (no static equilibrium on both tyres" --model track --config "$tmp/g0.cfg"
"$PS" params --model track --config "$tmp/g0.cfg" >"$tmp/u.out" 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 2 ] && [ ! -s "$tmp/u.out" ] && grep -q "params: --model track: cannot set up the model at the default step of 1 ms: value out of range (no static equilibrium" "$tmp/u.err"' \
    "params --model track with parameters it cannot start from: exit 2, nothing printed" \
    "exit $rc: $(head -1 "$tmp/u.err")"
"$PS" params --config "$tmp/g0.cfg" >"$tmp/u.out" 2>"$tmp/u.err"
check '[ $? -eq 0 ] && grep -q "^gravity_m_s2 = 0 " "$tmp/u.out"' "params without --model lists the same file"
expect_nolog "sim --method rk5" "unknown method 'rk5'" --model track --method rk5
expect_nolog "sim --excitation file" "--excitation: unknown 'table.csv'" --model track \
    --excitation table.csv
expect_nolog "sim --every 0" "--every: '0' is out of range 1..1000000000" --model track --every 0
expect_nolog "sim --every 1.5" "--every: '1.5' is not a whole number" --model track --every 1.5
# decimal digits only: these read as doubles were 2 and 1000
expect_nolog "sim --every 1.99999999999999999" "--every: '1.99999999999999999' is not a whole number" \
    --model track --every 1.99999999999999999
expect_nolog "sim --every 1e3" "--every: '1e3' is not a whole number" --model track --every 1e3
expect_nolog "sim unreadable config" "$tmp/missing.cfg: cannot open" --model track \
    --config "$tmp/missing.cfg"
printf 'rider_mass_kg = 80\nrider_mass_kg = 81\n' >"$tmp/dup.cfg"
expect_nolog "sim duplicate key" "$tmp/dup.cfg:2: rider_mass_kg: duplicate key" --model track \
    --config "$tmp/dup.cfg"
printf 'gear_ratio = 20\n' >"$tmp/range.cfg"
expect_nolog "sim out-of-range value" "$tmp/range.cfg:1: gear_ratio: 20 out of range" \
    --model track --config "$tmp/range.cfg"
printf 'hip_z_m = inf\n' >"$tmp/inf.cfg"
expect_nolog "sim non-finite value" "$tmp/inf.cfg:1: hip_z_m: value is not finite" \
    --model track --config "$tmp/inf.cfg"
printf 'rider_mass_kg = 0x50\n' >"$tmp/hex.cfg"
expect_nolog "sim hexadecimal value" "$tmp/hex.cfg:1: rider_mass_kg: malformed value '0x50'" \
    --model track --config "$tmp/hex.cfg"
printf 'rider_mass_kg = 80 m\n' >"$tmp/unit.cfg"
expect_nolog "sim wrong unit" "$tmp/unit.cfg:1: rider_mass_kg: malformed value '80 m'" \
    --model track --config "$tmp/unit.cfg"
printf 'rider_stature_m 1.8\n' >"$tmp/mal.cfg"
expect_nolog "sim malformed line" "$tmp/mal.cfg:1: malformed line" --model track \
    --config "$tmp/mal.cfg"
printf 'hip_z_m = 1.2\n' >"$tmp/reach.cfg"
expect_nolog "sim pedal out of reach" \
    "cannot set up the ergometer model: value out of range (a pedal out of the leg's reach" \
    --model ergometer --config "$tmp/reach.cfg"
# the legs close, but only with the thigh folded back through the trunk: refused
# up front (it ran into MN*m passive moments and a non-finite state at step 3)
printf 'hip_z_m = 0.3\n' >"$tmp/fold.cfg"
expect_nolog "sim posture outside the human range" \
    "cannot set up the track model: value out of range (the legs close at the initial crank and foot angles only with the right hip flexion at -176.0 deg, outside the human range -30..150 deg" \
    --model track --config "$tmp/fold.cfg"
mkdir -p "$tmp/ro"
chmod 555 "$tmp/ro"
if [ "$(id -u)" != "0" ]; then
    "$PS" sim --model ergometer --duration 0.01 --log "$tmp/ro/x.csv" >/dev/null 2>"$tmp/u.err"
    rc=$?
    check '[ $rc -eq 2 ] && grep -q "ro/x.csv: cannot create" "$tmp/u.err"' \
        "unwritable log directory -> exit 2"
fi
# a folder that cannot exist (a regular file in the path): the same for root
echo x >"$tmp/plain"
"$PS" sim --model ergometer --duration 0.01 --log "$tmp/plain/x.csv" >/dev/null 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 2 ] && grep -q "plain/x.csv: Not a directory" "$tmp/u.err" && [ "$(cat "$tmp/plain")" = x ]' \
    "log path under a regular file -> exit 2, nothing written" "exit $rc: $(head -1 "$tmp/u.err")"

# --- sim: singular KKT during the run -> exit 1 with the step, nothing written ---------------
printf 'foot_pedal_x_m = 0\nfoot_pedal_z_m = 0\nkkt_pivot_min = 1e-3\n' >"$tmp/sing.cfg"
rm -f "$tmp"/out.csv*
"$PS" sim --model ergometer --config "$tmp/sing.cfg" --log "$tmp/out.csv" >/dev/null 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 1 ] && grep -qE "stopped at step [0-9]+ .*singular" "$tmp/u.err" && [ -z "$(ls "$tmp"/out.csv* 2>/dev/null)" ]' \
    "singular KKT (spindle at the ankle) -> exit 1, step number, no log" \
    "exit $rc: $(head -1 "$tmp/u.err")"

# plot whose replay fails after --out was made: the folder it made goes again
# (it used to stay behind, empty); an existing folder stays
rm -rf "$tmp/newfig"
"$PS" plot --table builtin:ergometer --config "$tmp/sing.cfg" --force --out "$tmp/newfig" \
    >/dev/null 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 1 ] && grep -q "replay stopped at step" "$tmp/u.err" && [ ! -e "$tmp/newfig" ]' \
    "plot: a replay that fails -> exit 1, the --out folder it made removed" "exit $rc: $(tail -1 "$tmp/u.err")"
mkdir "$tmp/oldfig"
"$PS" plot --table builtin:ergometer --config "$tmp/sing.cfg" --force --out "$tmp/oldfig" \
    >/dev/null 2>&1
check '[ $? -eq 1 ] && [ -d "$tmp/oldfig" ]' "plot: the same into an existing folder -> exit 1, the folder kept"
# a parameter of the other model: the track table plots as it is, with a warning
printf 'ergo_inertia_kgm2 = 5\n' >"$tmp/ergo.cfg"
"$PS" plot --table builtin:track --config "$tmp/ergo.cfg" --out "$tmp/ofig" >"$tmp/u.out" 2>"$tmp/u.err"
check '[ $? -eq 0 ] && grep -q "reproduced exactly" "$tmp/u.out" && grep -q "^pedalsim plot: warning: ergo_inertia_kgm2 = 5 acts on the ergometer model only" "$tmp/u.err"' \
    "plot: another model's parameter warns and changes nothing" "$(head -2 "$tmp/u.err")"

# --- sim: a state going non-finite -> exit 1 with the step, nothing written -----------------
rm -f "$tmp"/out.csv*
"$PS" sim --model ergometer --method euler --dt 0.02 --log "$tmp/out.csv" >/dev/null 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 1 ] && grep -qE "stopped at step [0-9]+ .*non-finite" "$tmp/u.err" && [ -z "$(ls "$tmp"/out.csv* 2>/dev/null)" ]' \
    "explicit Euler at 20 ms blows up -> exit 1, step number, no log" \
    "exit $rc: $(head -1 "$tmp/u.err")"
# ... the track bicycle's frame goes below the track first: outside the model
"$PS" sim --model track --method euler --dt 0.02 --log "$tmp/out.csv" >/dev/null 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 1 ] && grep -qE "stopped at step [0-9]+ .*the bicycle tipped over" "$tmp/u.err" && [ -z "$(ls "$tmp"/out.csv* 2>/dev/null)" ]' \
    "the same on the track model: the frame below the track -> exit 1, step number, no log" \
    "exit $rc: $(head -1 "$tmp/u.err")"
# a rider strong enough to flip the bicycle backwards: the run stops when the
# frame meets the track (it went on with the rider below the track)
printf 'strength_scale = 2.5\n' >"$tmp/flip.cfg"
"$PS" sim --model track --config "$tmp/flip.cfg" >/dev/null 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 1 ] && grep -q "stopped at step 1004 (t = 1.004000 s): the bicycle tipped over" "$tmp/u.err"' \
    "a flip backwards (strength_scale 2.5) -> exit 1 at the step the frame meets the track" \
    "exit $rc: $(head -1 "$tmp/u.err")"
# a rolling radius above the unloaded one (the drive force under the track)
# and tyres too soft to keep the frame above the track: refused, said why
printf 'wheel_radius_m = 0.4\ntyre_free_radius_m = 0.2\n' >"$tmp/wr.cfg"
expect_usage "track: a rolling radius above the unloaded radius -> 2, named" \
    "wheel_radius_m, the rolling radius, is above tyre_free_radius_m" \
    "$PS" sim --model track --config "$tmp/wr.cfg"
printf 'tyre_kz_N_m = 1000\n' >"$tmp/kz.cfg"
expect_usage "track: tyres too soft for the weight -> 2, named" \
    "the bicycle tipped over (frame or rider below the track) (at its static equilibrium" \
    "$PS" sim --model track --config "$tmp/kz.cfg"

# --- sim --table: the committed tables replay to their own distance ---------------------
# They were written by earlier builds (see their headers), and the built-in
# tables are generated from them: this build (pedalsim is linked with LTO,
# see the Makefile) must compute the same bits, so each 6-s replay ends at
# the distance its table records, to the last bit.
for mt in track:results/track.csv ergometer:results/ergometer.csv track:builtin ergometer:builtin \
    ergometer:builtin:ergometer; do
    "$PS" sim --model "${mt%%:*}" --table "${mt#*:}" >"$tmp/rep.out" 2>"$tmp/rep.err"
    rc=$?
    check '[ $rc -eq 0 ] && grep -qx "table_distance_reproduced = exactly" "$tmp/rep.out"' \
        "sim --model ${mt%%:*} --table ${mt#*:}: the table's distance reproduced exactly" \
        "exit $rc: $(grep -E '^table|^distance_m' "$tmp/rep.out" | tr '\n' ' ')$(head -c 200 "$tmp/rep.err")"
done

# --- sim and plot report the same peaks: the maxima over the rows ------------------------
# (sim used to report the signed value of largest magnitude: a replay spinning
# backwards from init_cadence_rpm = -100 gave peak_power_W = -44946 where plot
# said 31363.4 W)
printf 'init_cadence_rpm = -100\n' >"$tmp/back.cfg"
"$PS" sim --model ergometer --table builtin --config "$tmp/back.cfg" --force >"$tmp/pk.out" 2>/dev/null
"$PS" plot --table builtin:ergometer --config "$tmp/back.cfg" --force --out "$tmp/pkfig" \
    >"$tmp/pk.plot" 2>&1
pk_sim=$(sed -n 's/^peak_power_W = //p' "$tmp/pk.out")
pk_plot=$(sed -n 's/.*peak power \([-0-9.]*\) W.*/\1/p' "$tmp/pk.plot")
check '[ -n "$pk_sim" ] && [ "$(printf "%.1f" "$pk_sim")" = "$pk_plot" ] && awk "BEGIN { exit !($pk_sim > 0) }"' \
    "sim and plot: the same peak power on a replay spinning backwards ($pk_sim W, $pk_plot W)" \
    "sim '$pk_sim', plot '$pk_plot'"

expect_usage "sim --table builtin:MODEL of another model -> 2, names both" \
    "--table builtin:ergometer: not the --model (sim replays the built-in table of its --model track" \
    "$PS" sim --model track --table builtin:ergometer

# --- sim --table: a table too short for a map ---------------------------------------------
# 100 steps of the committed track table (end state = row 100): less than one
# revolution, so no map: a warning at open; a run longer than the table is
# refused before it starts and the old log is kept, no temporary file left
R=results/track.csv
# the header (its policy lines included) and the column line, then rows
nh=$(( $(grep -c '^#' "$R") + 1 ))
ec=$(sed -n "$((nh + 101))p" "$R" | cut -d, -f32)
ed=$(sed -n "$((nh + 101))p" "$R" | cut -d, -f33)
head -n "$((nh + 100))" "$R" | sed "s/^# steps: 6000/# steps: 100/; s/^# end_crank_angle_rad: .*/# end_crank_angle_rad: $ec/; s/^# end_cadence_rpm: .*/# end_cadence_rpm: $ed/" >"$tmp/short.csv"
echo GOOD >"$tmp/keep.csv"
"$PS" sim --model track --table "$tmp/short.csv" --duration 0.2 --log "$tmp/keep.csv" >"$tmp/u.out" 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 2 ] && grep -q "warning: .*short.csv: no crank-angle x cadence map" "$tmp/u.err" && grep -q "longer than the table (100 steps" "$tmp/u.err" && [ "$(cat "$tmp/keep.csv")" = GOOD ] && [ -z "$(ls "$tmp"/keep.csv.* 2>/dev/null)" ]' \
    "sim --table with no map, run longer than the table: warning, exit 2, old log kept, no temporary" \
    "exit $rc: $(tail -1 "$tmp/u.err")"
"$PS" sim --model track --table "$tmp/short.csv" --log "$tmp/keep.csv" >"$tmp/u.out" 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 0 ] && grep -q "warning: .*no crank-angle x cadence map" "$tmp/u.err" && [ "$(wc -l <"$tmp/keep.csv")" -eq 102 ]' \
    "sim --table with no map, the table's own length: runs with the warning, 101 log rows" \
    "exit $rc: $(tail -1 "$tmp/u.err")"

# --- table excitation rounding, optimize horizon, plot tables -------------------------------
# a table excitation that is not a multiple of 2^-15 is rounded, with a warning
awk -F, 'BEGIN { OFS = "," } /^#/ || /^t_s/ || done { print; next } { $2 = "0.50000001"; done = 1; print }' \
    results/track.csv >"$tmp/round.csv"
"$PS" sim --model track --table "$tmp/round.csv" --duration 0.01 >"$tmp/u.out" 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 0 ] && grep -q "warning: .*round.csv: 1 excitations were not multiples of 2^-15" "$tmp/u.err"' \
    "sim --table warns about excitations rounded to 2^-15" "exit $rc: $(tail -1 "$tmp/u.err")"
expect_usage "optimize --duration 0.1005 (100.5 steps) refused" "not a whole number of --dt" \
    "$PS" optimize --model track --duration 0.1005 --quiet --out "$tmp/o.csv"
expect_usage "optimize --dt 0.003 --duration 0.1 (33.3 steps) refused" "not a whole number of --dt" \
    "$PS" optimize --model track --duration 0.1 --dt 0.003 --quiet --out "$tmp/o.csv"
# a table read from a pipe: plot reads each file once
cat results/track.csv | "$PS" plot --table /dev/stdin --out "$tmp/plpipe" >"$tmp/u.out" 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 0 ] && [ -s "$tmp/plpipe/crank_track.svg" ] && [ -s "$tmp/plpipe/joint_torque_track.svg" ]' \
    "plot --table /dev/stdin (a pipe): the figures" "exit $rc: $(tail -1 "$tmp/u.err")"
expect_usage "plot: two tables of one model refused (same figure names)" "a second track table" \
    "$PS" plot --table builtin --table builtin --out "$tmp/figs"
# --model only chooses the model of a plain `builtin`: with table files
# or builtin:MODEL only it cannot act (it was ignored: a track table
# plotted with --model ergometer), refused
expect_usage "plot --model with no plain builtin table refused" \
    "--model only applies to a plain --table builtin" \
    "$PS" plot --table results/track.csv --model ergometer --out "$tmp/figs"
# a bad table, --config or model refuses the plot before its folder is made
for args in "--table $tmp/bad1.cfg" "--table builtin --config $tmp/bad1.cfg" \
    "--table builtin:bike" "--table builtin:trainer" "--table builtin --table builtin" \
    "--table builtin:track --model ergometer"; do
    rm -rf "$tmp/nofig"
    # shellcheck disable=SC2086
    "$PS" plot $args --out "$tmp/nofig" >"$tmp/u.out" 2>"$tmp/u.err"
    rc=$?
    check '[ $rc -eq 2 ] && [ ! -e "$tmp/nofig" ]' \
        "plot ${args//$tmp\//}: exit 2, no output folder made" "exit $rc: $(head -1 "$tmp/u.err")"
done
# a table shorter than a revolution: most stroke bins have no data; the
# joint-angle bands leave gaps there, no NaN in a coordinate
"$PS" plot --table "$tmp/short.csv" --out "$tmp/sfig" >"$tmp/u.out" 2>"$tmp/u.err"
rc=$?
check '[ $rc -eq 0 ] && [ -s "$tmp/sfig/joint_angles.svg" ] && ! grep -qiE "nan|inf" "$tmp"/sfig/*.svg' \
    "plot of a table shorter than a revolution: exit 0, no NaN or inf in the figures" \
    "exit $rc: $(grep -oiE ".{30}(nan|inf).{10}" "$tmp"/sfig/*.svg | head -1)"
# file names go into titles and legends: markup characters, a control
# character, bytes that are not UTF-8, a long non-ASCII name cut by the
# legend: every figure stays well-formed XML
PYTHON=${PYTHON:-/usr/bin/python3}
for name in "a&b<c>'\"$(printf '\001')x.csv" "$(printf 'ab\377\376').csv" \
    "x$("$PYTHON" -c 'print("\u00e9" * 40, end="")').csv"; do
    rm -rf "$tmp/nfig"
    cp "$tmp/short.csv" "$tmp/$name"
    "$PS" plot --table "$tmp/$name" --out "$tmp/nfig" >"$tmp/u.out" 2>"$tmp/u.err"
    rc=$?
    "$PYTHON" -c '
import sys, xml.etree.ElementTree as ET
for p in sys.argv[1:]:
    ET.parse(p)' "$tmp"/nfig/*.svg >"$tmp/x.err" 2>&1
    xrc=$?
    check '[ $rc -eq 0 ] && [ $xrc -eq 0 ] && [ "$(ls "$tmp"/nfig/*.svg | wc -l)" -eq 3 ]' \
        "plot --table $(printf '%q' "$name" | LC_ALL=C tr -c '[:print:]' '?' | cut -c1-24): the figures are well-formed XML" \
        "exit $rc: $(tail -1 "$tmp/x.err")"
done

# --- sim: the step limit, an interrupt, the documented exit codes --------------------------
"$PS" sim --model track --duration 1e6 --dt 1e-6 --log "$tmp/huge.csv" >"$tmp/huge.out" 2>&1
rc=$?
check '[ $rc -eq 2 ] && grep -q "more than the limit of 1e+09 steps" "$tmp/huge.out" && [ ! -e "$tmp/huge.csv" ] && [ -z "$(ls "$tmp" | grep "huge.csv.tmp")" ]' \
    "sim: 1e12 steps refused up front naming the limit (exit 2, no file)" "exit $rc: $(head -c 300 "$tmp/huge.out")"
"$PS" sim --model track --duration 1000 --dt 1 >"$tmp/dtbig.out" 2>&1
check '[ $? -eq 2 ]' "sim: --dt above its range still refused"
"$PS" sim --model track --duration 1000 --dt 1e-6 --excitation none >"$tmp/lim.out" 2>&1 &
pid=$!
signal_when_ready $pid "$PS" INT 0.5
rc=$?
check '[ $rc -eq 130 ] && grep -q "interrupted at step .* of 1000000000 " "$tmp/lim.out"' \
    "sim: exactly 1e9 steps accepted (runs until SIGINT: exit 130)" "exit $rc: $(head -c 300 "$tmp/lim.out")"
"$PS" sim --model track --duration 10000 >"$tmp/sint.out" 2>"$tmp/sint.err" &
pid=$!
signal_when_ready $pid "$PS" TERM 0.5
rc=$?
check '[ $rc -eq 130 ] && grep -q "interrupted at step" "$tmp/sint.err" && ! grep -q "^distance_m" "$tmp/sint.out"' \
    "sim: SIGTERM stops the run: exit 130, 'interrupted', no summary" "exit $rc: $(cat "$tmp/sint.err")"
echo "  info $(cat "$tmp/sint.err")"
"$PS" sim --help >"$tmp/shelp.out" 2>&1
check 'grep -q "Exit status: 0 done; 1 " "$tmp/shelp.out" && grep -q "130 interrupted" "$tmp/shelp.out" && grep -q "At most 1e9 steps" "$tmp/shelp.out"' \
    "sim --help documents the exit codes and the step limit"
for c in run sim params optimize table2c plot; do
    "$PS" "$c" --help >"$tmp/help-$c.out" 2>&1
    check 'tr -s " \n" "  " <"$tmp/help-$c.out" | grep -Eq "Exit status: 0 .*[;,] 1 .*[;,] 2 bad"' \
        "$c --help states the exit statuses 0, 1 and 2" "$(tail -n 4 "$tmp/help-$c.out")"
done

echo "test-cli-model: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
