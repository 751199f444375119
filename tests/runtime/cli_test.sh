#!/usr/bin/env bash
# The vmsim command line as a user runs it: exit codes, error messages, overrides, SIGINT/SIGTERM
# and SIGUSR1, the progress line, models, schema, --set and checkpoints.
#   cli_test.sh VMSIM SOURCE_DIR WORK_DIR
set -uo pipefail
vmsim=$1
src=$2
work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$src"
pass=0
fail=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $name" >&2
  fi
}
contains() { grep -qF -- "$2" "$1"; }

# --help of every subcommand, and a bad command line
for sub in "" run validate models bench schema; do
  $vmsim $sub --help >"$work/help.txt" 2>&1
  check "vmsim $sub --help exits 0" test $? -eq 0
  check "vmsim $sub --help documents the exit codes" contains "$work/help.txt" "Exit codes: 0 success"
done
$vmsim frobnicate >/dev/null 2>&1
check "an unknown subcommand exits 2" test $? -eq 2
$vmsim run scenarios/vehicle_demo.yaml --mode fast >/dev/null 2>&1
check "a bad --mode exits 2" test $? -eq 2

# misspelt subcommands and options: exit 2 and the closest spelling
typo() {  # typo "MESSAGE" ARGS...: vmsim ARGS exits 2 and says MESSAGE on stderr
  local want=$1
  shift
  $vmsim "$@" >"$work/typo.txt" 2>&1
  local rc=$?
  check "vmsim $* exits 2" test $rc -eq 2
  check "vmsim $* says: $want" contains "$work/typo.txt" "$want"
}
typo "vmsim: unknown subcommand 'rnu' (did you mean 'run'?)" rnu scenarios/vehicle_demo.yaml
typo "vmsim run: unknown option '--mdoe' (did you mean '--mode'?)" run scenarios/vehicle_demo.yaml --mdoe sil
typo "vmsim run: unknown option '--mdoe' (did you mean '--mode'?)" run scenarios/vehicle_demo.yaml --mdoe=sil
typo "vmsim validate: unknown option '--verbsoe' (did you mean '--verbose'?)" validate scenarios/vehicle_demo.yaml --verbsoe
typo "vmsim: unknown option '--verison' (did you mean '--version'?)" --verison
typo "vmsim: unknown subcommand 'frobnicate'; vmsim --help lists what it takes" frobnicate
if $vmsim --help | grep -q '^  ert '; then
  typo "vmsim ert: unknown subcommand 'inti' (did you mean 'init'?)" ert inti
fi

# real-time options in a SIL run are refused, not ignored
for opt in "--speed 2" "--fifo 10" "--cpu 0" "--mlock" "--overrun stop"; do
  # shellcheck disable=SC2086
  $vmsim run scenarios/vehicle_demo.yaml --duration 1 $opt --out "$work/rt_in_sil" >"$work/rt_in_sil.txt" 2>&1
  check "$opt without --mode realtime exits 2" test $? -eq 2
  check "$opt without --mode realtime says why" contains "$work/rt_in_sil.txt" \
    "vmsim run: ${opt%% *} applies to real-time runs only, and this one is in SIL (the scenario's mode); run with --mode realtime or leave it out"
done
$vmsim run scenarios/vehicle_demo.yaml --mode sil --speed 2 --fifo 5 >"$work/rt_in_sil.txt" 2>&1
check "--speed with --mode sil exits 2" test $? -eq 2
check "and names both options and --mode sil" contains "$work/rt_in_sil.txt" "vmsim run: --speed, --fifo apply to real-time runs only, and this one is in SIL (--mode sil); run with --mode realtime or leave them out"
check "a refused run starts nothing" test ! -e "$work/rt_in_sil"

# validate
$vmsim validate scenarios/*.yaml >"$work/validate.txt" 2>&1
check "every scenario in scenarios/ validates" test $? -eq 0
check "validate prints OK" contains "$work/validate.txt" "vehicle_demo.yaml: OK"
printf 'scenario: bad\nduration_s: 1\nmodel:\n  name: vehicle\n  solver: {method: rk4, substeps: -1}\n' >"$work/bad.yaml"
$vmsim validate scenarios/vehicle_demo.yaml "$work/bad.yaml" >"$work/validate_bad.txt" 2>&1
check "validate of a bad file exits 2" test $? -eq 2
check "the error names file, line, column and key" contains "$work/validate_bad.txt" \
  "$work/bad.yaml:5:35: model.solver.substeps: -1 is out of range: must be in [1, 1000]"
$vmsim run "$work/bad.yaml" --out "$work/bad_out" >/dev/null 2>&1
check "run of a bad scenario exits 2" test $? -eq 2
check "and starts nothing (no output folder)" test ! -e "$work/bad_out"

# a run with overrides
$vmsim run scenarios/vehicle_demo.yaml --duration 2 --seed 42 --out "$work/short" >"$work/short.txt" 2>&1
check "a short SIL run exits 0" test $? -eq 0
check "the duration override holds" contains "$work/short/summary.json" '"sim_time_s": 2.0'
check "the seed override holds" contains "$work/short/summary.json" '"seed": 42'
check "the statistics are printed" contains "$work/short.txt" "execution time per task:"
check "the log is complete" test -f "$work/short/log.csv" -a ! -e "$work/short/log.csv.part"

# a failing run: exit 1, the log kept as .part
cat >"$work/blow.yaml" <<'YAML'
scenario: blow
duration_s: 5
base_rate_hz: 200
rates: {plant: 200, operator: 100, log: 200}
model:
  name: vehicle
  solver: euler
  initial_state: {z_W_m: 1.3}
  inputs: {brake_torque_fl_Nm: 4000, brake_torque_fr_Nm: 4000, drive_torque_rl_Nm: 500}
outputs: {logs: [{file: log.csv, signals: [chassis_z_W_m], decimation: 1}]}
YAML
$vmsim run "$work/blow.yaml" --out "$work/blow" >"$work/blow.txt" 2>&1
check "a run whose state turns non-finite exits 1" test $? -eq 1
check "it says which state turned non-finite" contains "$work/blow.txt" "FAILED: model 'vehicle': state "
check "the log is kept as .part" test -s "$work/blow/log.csv.part" -a ! -e "$work/blow/log.csv"

# SIGINT in real time: finish the tick, flush, statistics, exit 0
$vmsim run scenarios/vehicle_demo.yaml --mode realtime --out "$work/rt" >"$work/rt.txt" 2>&1 &
pid=$!
sleep 1.5
kill -INT $pid
wait $pid
check "SIGINT ends a real-time run with exit 0" test $? -eq 0
check "it reports the stop" contains "$work/rt.txt" "stopped after"
check "it prints the wake-up latency" contains "$work/rt.txt" "wake-up latency:"
check "its log is complete" test -s "$work/rt/log.csv"
check "its summary says signal" contains "$work/rt/summary.json" '"stop_reason": "signal"'

check "it ends with a real-time verdict" grep -qE '^real time: (kept: all [0-9]+ ticks|NOT kept: [0-9]+ of [0-9]+ ticks)' "$work/rt.txt"
check "its summary holds the verdict" grep -qE '"verdict": "(NOT )?kept: ' "$work/rt/summary.json"
if grep -q '"overruns": 0,' "$work/rt/summary.json"; then
  check "no overrun: the verdict is kept" grep -q '"kept_real_time": true' "$work/rt/summary.json"
else
  check "overruns: the verdict is not kept" grep -q '"kept_real_time": false' "$work/rt/summary.json"
fi

# SIGTERM works the same way; SIGUSR1 prints the statistics without stopping; --progress shows the
# real-time status line
$vmsim run scenarios/vehicle_demo.yaml --mode realtime --speed 2 --progress --out "$work/rt2" >"$work/rt2.txt" 2>&1 &
pid=$!
sleep 1
kill -USR1 $pid
sleep 0.5
kill -TERM $pid
wait $pid
check "SIGTERM ends a real-time run with exit 0" test $? -eq 0
check "SIGUSR1 printed the statistics while running" contains "$work/rt2.txt" "vmsim: statistics at t ="
check "the summary records the speed" contains "$work/rt2/summary.json" '"speed": 2.0'
check "the real-time status line shows time, real-time factor and overruns" \
  grep -qE '^t = [0-9.]+ / 45.0 s \([0-9]+%\), [0-9.]+x real time, overruns [0-9]+' "$work/rt2.txt"
# on a terminal (script(1) gives the run one): the status line by default, rewritten in place; none with -q
check "script(1) is there to give a run a terminal (bsdutils)" command -v script
script -qec "$vmsim run scenarios/vehicle_demo.yaml --mode realtime --duration 1 --out $work/tty" /dev/null \
  >"$work/tty.txt" 2>&1
check "a real-time run on a terminal exits 0" test $? -eq 0
check "it shows the status line by default, in place" grep -qE $'\rt = [0-9.]+ / 1.0 s .*x real time, overruns [0-9]+' \
  "$work/tty.txt"
script -qec "$vmsim run scenarios/vehicle_demo.yaml --mode realtime --duration 0.6 -q --out $work/rt3" /dev/null \
  >"$work/rt3.txt" 2>&1
check "a quiet real-time run on a terminal exits 0" test $? -eq 0
check "it shows no status line" test "$(grep -c 'x real time' "$work/rt3.txt")" -eq 0
check "and still prints its verdict" grep -qE '^real time: (NOT )?kept: ' "$work/rt3.txt"

# the progress line, when asked for (stderr is not a terminal here), also with -q
$vmsim run scenarios/vehicle_demo.yaml --duration 200 --progress -q --out "$work/prog" >/dev/null 2>"$work/prog.txt"
check "a long SIL run with --progress exits 0" test $? -eq 0
check "it printed a progress line" contains "$work/prog.txt" "x real time"
check "the progress line shows the simulated time" grep -qE '^t = [0-9.]+ / 200.0 s' "$work/prog.txt"

# bench, briefly (its numbers are measured by hand, never asserted)
$vmsim bench --steps 5 --sil-duration 0.5 --rt-seconds 0.2 --json "$work/bench.json" >"$work/bench.txt" 2>&1
check "vmsim bench runs" test $? -eq 0
check "bench reports every model's step cost" contains "$work/bench.txt" "arm_controller"
check "bench reports the SIL real-time factor" contains "$work/bench.txt" "x real time ("
check "bench reports the wake-up latency" contains "$work/bench.txt" "vmsim run --mode realtime"
check "bench reports cyclictest or says why not" grep -qE 'cyclictest( -m|: NOT RUN)' "$work/bench.txt"
check "bench writes its JSON" contains "$work/bench.json" '"step_cost"'

$vmsim models vehicle >"$work/models.txt" 2>&1
check "vmsim models vehicle" contains "$work/models.txt" "chassis_vx_B_mps"
check "vmsim models vehicle prints the parameters' ranges" grep -qE 'chassis_mass_kg +10000 +kg +\(0, inf\)' \
  "$work/models.txt"
# --set: any key by its dotted path, checked like the file
demo=scenarios/vehicle_demo.yaml
$vmsim run $demo --duration 1 --out "$work/set_bad" --set model.params.chassis_mass_kg=0 >"$work/set_bad.txt" 2>&1
check "an out-of-range parameter given with --set exits 2" test $? -eq 2
check "and names the assignment, the parameter, the value and the range" contains "$work/set_bad.txt" \
  "--set model.params.chassis_mass_kg=0: model.params.chassis_mass_kg: chassis_mass_kg = 0 kg is outside its range (0, inf) kg"
$vmsim run $demo --duration 1 --out "$work/set_bad" --set model.params.chassis_mas_kg=9000 >"$work/set_bad.txt" 2>&1
check "an unknown parameter given with --set exits 2" test $? -eq 2
check "and says which names come close" contains "$work/set_bad.txt" "closest: chassis_mass_kg"
$vmsim run $demo --duration 1 --out "$work/set_bad" --set model[0].solver=rk4 >"$work/set_bad.txt" 2>&1
check "an index into a map is refused" contains "$work/set_bad.txt" "--set model[0].solver=rk4: model is not a list"
$vmsim run $demo --duration 1 --out "$work/set_ok" -q --set model.params.tire_rolling_resistance=0.02 \
  --set controller.drive.kp_Nm_per_mps=3000 >"$work/set_ok.txt" 2>&1
check "in-range --set values run" test $? -eq 0
$vmsim validate scenarios/validation.yaml --set model[0].params.boom_mass_kg=2000 \
  --set operator.sources.human.delay_s=0.3 >"$work/set_val.txt" 2>&1
check "validate takes --set too, list items included" test $? -eq 0

# vmsim schema: every block's keys from its declaration
$vmsim schema >"$work/schema.txt" 2>&1
check "vmsim schema lists the blocks" contains "$work/schema.txt" "drive"
$vmsim schema drive >"$work/schema_drive.txt" 2>&1
check "vmsim schema drive prints the drive controller's keys with units and defaults" \
  grep -qE 'kp_Nm_per_mps +number, \[0, 1e\+07\] N m/\(m/s\), default 4000' "$work/schema_drive.txt"
$vmsim schema drvie >/dev/null 2>"$work/schema_bad.txt"
check "an unknown block exits 2 with a suggestion" contains "$work/schema_bad.txt" "did you mean 'drive'?"
$vmsim --version >"$work/version.txt" 2>&1
check "vmsim --version exits 0" test $? -eq 0
check "vmsim --version: the project's version, and git describe in a checkout" \
  grep -qE '^vmsim [0-9]+\.[0-9]+\.[0-9]+( \(git [0-9A-Za-z._-]+\))?$' "$work/version.txt"
check "summary.json names the same version" contains "$work/short/summary.json" \
  "\"vmsim_version\": \"$(sed 's/^vmsim //' "$work/version.txt")\""

# integer seeds for vmsim validation, checked before the tool runs; echo's and dds-send's defaults
if $vmsim --help | grep -q '^  validation '; then
  for bad in abc -1 1.5; do
    $vmsim validation scenarios/validation.yaml --seed "$bad" --out "$work/val_seed" >"$work/val_seed.txt" 2>&1
    check "vmsim validation --seed $bad exits 2" test $? -eq 2
    check "vmsim validation --seed $bad names the option" contains "$work/val_seed.txt" "--seed"
    check "vmsim validation --seed $bad: no usage of the tool behind it" \
      test "$(grep -c 'shared_control.py' "$work/val_seed.txt")" -eq 0
  done
fi
$vmsim run scenarios/vehicle_demo.yaml --seed -1 --out "$work/neg_seed" >"$work/neg_seed.txt" 2>&1
check "vmsim run --seed -1 exits 2" test $? -eq 2
if $vmsim --help | grep -q '^  echo '; then
  $vmsim echo --help >"$work/echo_help.txt" 2>&1
  check "vmsim echo --help shows the defaults" grep -qE -- '--timeout FLOAT.*=0' "$work/echo_help.txt"
  $vmsim dds-send --help >"$work/send_help.txt" 2>&1
  check "vmsim dds-send --help shows the rate's default" grep -qE -- '--rate FLOAT.*=50' "$work/send_help.txt"
  check "vmsim dds-send --help shows the duration's default" grep -qE -- '--duration FLOAT.*=5' "$work/send_help.txt"
fi

# checkpoints: save halfway, resume, refuse what does not fit (tests/golden/golden.py resume checks the rows)
$vmsim run $demo --duration 4 --out "$work/ck" -q --checkpoint-at 2 --checkpoint-out "$work/ck.bin" >"$work/ck.txt" 2>&1
check "--checkpoint-at writes a checkpoint and the run completes" test $? -eq 0 -a -s "$work/ck.bin"
$vmsim run $demo --duration 4 --out "$work/resumed" -q --resume "$work/ck.bin" >"$work/resumed.txt" 2>&1
check "--resume continues it" contains "$work/resumed.txt" "status: completed"
$vmsim run scenarios/vehicle_pedals.yaml --duration 4 --out "$work/other" -q --resume "$work/ck.bin" >"$work/other.txt" 2>&1
check "another scenario's checkpoint exits 2" test $? -eq 2
check "and says why" contains "$work/other.txt" "made by scenario 'vehicle_demo'"
$vmsim run $demo --duration 4 --out "$work/ck2" -q --checkpoint-at 9 >"$work/ck_late.txt" 2>&1
check "a checkpoint time outside the run exits 2" test $? -eq 2

# In a sanitizer build a report fails the process (its exit code fails a check above); show it.
for f in "$work"/*.txt; do
  if grep -qE "^SUMMARY: [A-Za-z]+Sanitizer:" "$f"; then
    cat "$f" >&2
    check "no sanitizer report in $(basename "$f")" false
  fi
done

echo "cli_test: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
