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

# Log outputs: each log its own file inside the output folder, none a file the run writes itself;
# refused by validate (exit 2) with file, line, column and key.
logs_case() {  # logs_case NAME 'LOGS (a YAML list)'
  printf 'scenario: %s\nduration_s: 0.2\nmodel: {name: vehicle}\noutputs:\n  folder: %s\n  logs: %s\n' \
    "$1" "$work/$1_out" "$2" >"$work/$1.yaml"
  $vmsim validate "$work/$1.yaml" >"$work/$1.txt" 2>&1
}
logs_case dup_logs '[{file: a.csv, signals: chassis_vx_B_mps}, {file: a.csv, signals: chassis_vy_B_mps}]'
check "two logs with one file: validate exits 2" test $? -eq 2
check "and names the second log's file key" contains "$work/dup_logs.txt" \
  "$work/dup_logs.yaml:6:59: outputs.logs[1].file: 'a.csv' is already the file of outputs.logs[0].file"
logs_case summary_log '[{file: summary.json, signals: chassis_vx_B_mps}]'
check "a log named summary.json: validate exits 2" test $? -eq 2
check "and says the run writes that file" contains "$work/summary_log.txt" \
  "outputs.logs[0].file: 'summary.json' is a file the run writes itself"
for name in . ..; do
  logs_case dot_log "[{file: '$name', signals: chassis_vx_B_mps}]"
  check "a log named '$name': validate exits 2" test $? -eq 2
  check "a log named '$name' is refused as a folder" contains "$work/dot_log.txt" \
    "outputs.logs[0].file: '$name' is a folder, not a file name"
done
mkdir -p "$work/dir_log_out/sub.csv/x"
logs_case dir_log '[{file: sub.csv, signals: chassis_vx_B_mps}]'
check "a log whose name is a folder in the output folder: validate exits 2" test $? -eq 2
check "and says so" contains "$work/dir_log.txt" "sub.csv' is a folder; a log needs a file of that name"
# Without kind, a log's kind follows its file's extension (.mat, .mcap, else csv).
logs_case mcap_log '[{file: run.mcap, signals: chassis_vx_B_mps}]'
rc=$?
if $vmsim schema log | grep -q '^  mcap '; then
  check "a .mcap log without kind is an mcap log in a build that has the kind" test $rc -eq 0
else
  check "a .mcap log without kind in a build without the mcap kind: validate exits 2" test $rc -eq 2
  check "and says the extension chose a kind this build does not have" contains "$work/mcap_log.txt" \
    "outputs.logs[0].file: a file named *.mcap is a log of kind 'mcap', which this build does not have"
fi
many=$(for i in $(seq 0 64); do printf '{file: l%d.csv, signals: chassis_vx_B_mps}, ' "$i"; done)
logs_case many_logs "[${many%, }]"
check "more than 64 logs: validate exits 2" test $? -eq 2
check "and names the 65th log and the limit" contains "$work/many_logs.txt" "outputs.logs[64]: more than 64 logs"

# 64 logs in real time: one writer thread, a prompt stop by SIGTERM, every log complete
many=$(for i in $(seq 0 63); do printf '{file: l%d.csv, signals: chassis_vx_B_mps}, ' "$i"; done)
printf 'scenario: rt_logs\nduration_s: 30\nmode: realtime\nmodel: {name: vehicle}\noutputs:\n  logs: [%s]\n' \
  "${many%, }" >"$work/rt_logs.yaml"
$vmsim run "$work/rt_logs.yaml" -q --out "$work/rt_logs" >"$work/rt_logs.txt" 2>&1 &
pid=$!
sleep 0.8
threads=$(awk '/^Threads:/ {print $2}' /proc/$pid/status 2>/dev/null || echo gone)
kill -TERM $pid
wait $pid
check "a real-time run with 64 logs stops on SIGTERM with exit 0" test $? -eq 0
check "it runs its 64 logs with a handful of threads, not one each (had $threads)" test "${threads:-99}" -lt 12
check "every one of its logs is complete" test "$(ls "$work/rt_logs"/l*.csv | wc -l)" -eq 64 \
  -a -z "$(ls "$work/rt_logs" | grep '\.part$')"

# Input files: regular files of bounded size; a folder is named as such
$vmsim validate /dev/zero >"$work/zero.txt" 2>&1
check "validate /dev/zero exits 2 at once" test $? -eq 2
check "and says it is not a regular file" contains "$work/zero.txt" "/dev/zero: is not a regular file"
$vmsim validate "$work" >"$work/dir_scen.txt" 2>&1
check "validate of a folder exits 2" test $? -eq 2
check "and says it is a folder" contains "$work/dir_scen.txt" "$work: is a folder, not a scenario file"
head -c $((17 << 20)) /dev/zero | tr '\0' '#' >"$work/huge.yaml"
$vmsim validate "$work/huge.yaml" >"$work/huge.txt" 2>&1
check "a scenario above 16 MiB exits 2" test $? -eq 2
check "and gives its size and the limit" contains "$work/huge.txt" "bytes; a scenario file has at most 16777216 bytes"
rm -f "$work/huge.yaml"
$vmsim devices check /dev/zero >"$work/dev_zero.txt" 2>&1
check "devices check /dev/zero exits 2" test $? -eq 2
check "and says it is not a regular file" contains "$work/dev_zero.txt" "/dev/zero: is not a regular file"
printf 'scenario: rz\nduration_s: 1\nmodel: {name: vehicle}\noperator:\n  sources:\n    rec: {kind: replay, file: /dev/zero}\n' \
  >"$work/replay_zero.yaml"
$vmsim validate "$work/replay_zero.yaml" >"$work/replay_zero.txt" 2>&1
check "a replay of /dev/zero exits 2 at once" test $? -eq 2
check "naming the scenario's key and the file" contains "$work/replay_zero.txt" "/dev/zero: is not a regular file"

# Write errors: the run ends at once (exit 1), the summary counts what reached the file, the
# message names the folder and the cause. The log's .part is the full device here.
printf 'scenario: full\nduration_s: 600\nbase_rate_hz: 200\nrates: {plant: 200, log: 200}\nmodel: {name: vehicle}\noutputs: {logs: [{file: log.csv, signals: "*"}]}\n' \
  >"$work/full.yaml"
mkdir -p "$work/full" && ln -sf /dev/full "$work/full/log.csv.part"
$vmsim run "$work/full.yaml" --out "$work/full" >"$work/full.txt" 2>&1
check "a log on a full device: the run exits 1" test $? -eq 1
check "it stops at the error, not at the end" python3 -c "import json,sys; s=json.load(open('$work/full/summary.json')); sys.exit(0 if s['sim_time_s'] < 60 else 1)"
check "the summary counts no row written" python3 -c "import json,sys; l=json.load(open('$work/full/summary.json'))['logs'][0]; sys.exit(0 if l['rows'] == 0 and not l['complete'] else 1)"
check "the message names the file, the folder and the cause" contains "$work/full.txt" \
  "write error on $work/full/log.csv.part (folder $work/full): No space left on device"
rm -rf "$work/full"
# A file-size limit (ulimit -f, in KiB): part of the log reaches the file; the summary counts its rows.
(ulimit -f 40 && exec $vmsim run "$work/full.yaml" --out "$work/fsize" -q >"$work/fsize.txt" 2>&1)
check "past a file-size limit the run exits 1" test $? -eq 1
check "and says why" contains "$work/fsize.txt" "File too large"
rows_file=$(($(wc -l <"$work/fsize/log.csv.part") - 1))
check "the summary's rows are the whole rows in the file ($rows_file)" python3 -c \
  "import json,sys; sys.exit(0 if json.load(open('$work/fsize/summary.json'))['logs'][0]['rows'] == $rows_file else 1)"

# SIGTERM while the scenario loads (a slow load: a long recorded log to replay): a stop, exit 0.
# The run is long, so a signal that comes after the load stops it the same way.
{
  echo 't [s],operator.steering_wheel_angle_rad [rad],operator.valid [1]'
  seq 0 299999 | awk '{printf "%.2f,0,1\n", $1 * 0.01}'
} >"$work/long_rec.csv"
printf 'scenario: early\nduration_s: 600\nmodel: {name: vehicle}\noperator:\n  sources:\n    rec: {kind: replay, file: long_rec.csv}\n' \
  >"$work/early.yaml"
$vmsim run "$work/early.yaml" --out "$work/early" >"$work/early.txt" 2>&1 &
pid=$!
sleep 0.1
kill -TERM $pid
wait $pid
check "SIGTERM during the scenario's load exits 0, as documented" test $? -eq 0
check "and the run is reported stopped" contains "$work/early.txt" "status: stopped"
rm -f "$work/long_rec.csv"

# Names that are not UTF-8: the summary is written (bytes replaced), and only then reported
out8=$(printf '%s/caf\xe9' "$work")
$vmsim run scenarios/vehicle_demo.yaml --duration 0.2 -q --out "$out8" >"$work/utf8.txt" 2>&1
check "an output folder that is not UTF-8 runs (exit 0)" test $? -eq 0
check "its summary is written" test -s "$out8/summary.json"
check "and reported" contains "$work/utf8.txt" "summary: "

# A DDS domain configured twice, differently: refused by validate at the second
printf 'scenario: dom\nduration_s: 1\nmodel: {name: vehicle}\nautomation: {mode: external, domain: 43}\ntasks:\n  - {kind: dds, domain: 43, loopback: true}\n' \
  >"$work/dom.yaml"
$vmsim validate "$work/dom.yaml" >"$work/dom.txt" 2>&1
check "one DDS domain with two configurations: validate exits 2" test $? -eq 2
check "naming both places" contains "$work/dom.txt" \
  "$work/dom.yaml:6:25: tasks[0].domain: DDS domain 43 is already used with another configuration at $work/dom.yaml:4:38: automation.domain"

# In a sanitizer build a report fails the process (its exit code fails a check above); show it.
for f in "$work"/*.txt; do
  if grep -qE "^SUMMARY: [A-Za-z]+Sanitizer:" "$f"; then
    cat "$f" >&2
    check "no sanitizer report in $(basename "$f")" false
  fi
done

echo "cli_test: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
