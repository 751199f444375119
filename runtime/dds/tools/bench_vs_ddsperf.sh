#!/bin/bash
# DDS latency of vmsim next to ddsperf's on the same machine, in one run, all on the loopback-only
# configuration (docs/dds.md):
#   1. round trip of a JointState: vmsim-dds bench ping/pong;
#   2. round trip of ddsperf's ping/pong (150-byte samples). ddsperf prints half the round trip as
#      its latency; this script doubles it;
#   3. the simulator's end to end: scenarios/plant_dds.yaml in real time, joint_states from the
#      loop's step() to a subscriber in another process (vmsim echo), against ddsperf's one way,
#      with the loop under SCHED_FIFO 80 (as on a rig; the publisher thread then polls) and under
#      SCHED_OTHER; and the hand-over from step() to the publisher thread (summary.json, "dds").
# The four run in ROUNDS rounds, each round in another order (the host's load drifts over minutes,
# and whatever runs first after a pause meets a colder machine), SECONDS seconds each. Every figure
# is the median over all rounds' one-second windows of that second's percentile, as ddsperf reports
# it; vmsim's whole-run percentiles are printed too.
# Usage: runtime/dds/tools/bench_vs_ddsperf.sh BUILD_DIR [RATE_HZ] [SECONDS] [ROUNDS]
set -euo pipefail
build=${1:?build dir, e.g. build/release}
rate=${2:-200}
secs=${3:-10}
rounds=${4:-3}
tool=$build/runtime/dds/vmsim-dds
sim=$build/runtime/vmsim
src=$(cd "$(dirname "$0")/../../.." && pwd)
command -v ddsperf > /dev/null || { echo "FAIL: ddsperf missing (Debian package cyclonedds-tools)"; exit 1; }
[ -x "$tool" ] && [ -x "$sim" ] || { echo "FAIL: $tool or $sim missing: build $build first"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/lo.xml" << 'XML'
<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any">
<General><Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces><AllowMulticast>false</AllowMulticast></General>
<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
<Peers><Peer Address="127.0.0.1"/></Peers></Discovery>
<SharedMemory><Enable>false</Enable></SharedMemory></Domain></CycloneDDS>
XML
n=$((rate * secs))
bench_run() {  # round r
  echo "round $1/$rounds: vmsim-dds bench, JointState (4 joints), $rate Hz, $n round trips"
  "$tool" bench pong --domain 91 --loopback > /dev/null &
  "$tool" bench ping --domain 91 --loopback --samples "$n" --rate "$rate" > "$work/bench_$1.json"
  wait
}
ddsperf_run() {
  echo "round $1/$rounds: ddsperf ping/pong, 150-byte samples, $rate Hz, $secs s"
  (
    export CYCLONEDDS_URI=file://$work/lo.xml
    ddsperf -i 92 -D $((secs + 3)) pong waitset > /dev/null 2>&1 &
    ddsperf -i 92 -D "$secs" ping "${rate}Hz" size 150 waitset > "$work/ping_$1.txt" 2>&1 || true
    wait
  )
}
sim_run() {  # round, fifo|other
  local flags=() label="the loop SCHED_OTHER"
  if [ "$2" = fifo ]; then flags=(--fifo 80); label="the loop SCHED_FIFO 80, as on a rig"; fi
  echo "round $1/$rounds: simulator end to end ($label), scenarios/plant_dds.yaml in real time, joint_states at $rate Hz, $secs s"
  "$tool" echo joint_states --domain 93 --loopback --idle-exit 2 --timeout 30 > "$work/echo_$2_$1.jsonl" 2> /dev/null &
  sleep 1
  "$sim" run "$src/scenarios/plant_dds.yaml" --mode realtime --out "$work/run_$2_$1" --set duration_s="$secs" \
    --set 'tasks[0].domain=93' --set "tasks[0].rate=$rate" "${flags[@]}" > "$work/run_$2_$1.txt" 2>&1 ||
    { cat "$work/run_$2_$1.txt"; echo "FAIL: the simulator run failed"; exit 1; }
  wait
}
for r in $(seq "$rounds"); do
  # each round rotates the order: bench, ddsperf, fifo, other; then ddsperf, fifo, other, bench; ...
  order=(bench ddsperf fifo other)
  for k in 0 1 2 3; do
    case ${order[$(((k + r - 1) % 4))]} in
      bench) bench_run "$r" ;;
      ddsperf) ddsperf_run "$r" ;;
      fifo) sim_run "$r" fifo ;;
      other) sim_run "$r" other ;;
    esac
  done
done
python3 - "$work" "$rate" "$rounds" << 'PY'
import json, re, statistics, sys
work, rate, rounds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])

def pct(v, q):  # as vmsim-dds bench computes it
    v = sorted(v)
    return v[min(len(v) - 1, int(q * len(v)))]

def windows(v):  # ddsperf's statistic: each second's p50 and p99
    w = [v[i:i + rate] for i in range(0, len(v), rate) if len(v[i:i + rate]) == rate]
    return [pct(x, 0.5) for x in w], [pct(x, 0.99) for x in w]

def pooled(p50s, p99s):  # the median over every round's seconds
    return statistics.median(p50s), statistics.median(p99s), len(p50s)

benches = [json.load(open(f"{work}/bench_{r}.json")) for r in range(1, rounds + 1)]
b50 = [x for b in benches for x in b["rtt_p50_per_s_us"]]
b99 = [x for b in benches for x in b["rtt_p99_per_s_us"]]
if not b50:
    sys.exit("FAIL: vmsim-dds bench measured no whole second")
bench50, bench99, _ = pooled(b50, b99)
half50, half99 = [], []
for r in range(1, rounds + 1):
    for line in open(f"{work}/ping_{r}.txt"):
        m = re.search(r"50% ([\d.]+)us .* 99% ([\d.]+)us", line)
        if m:
            half50.append(float(m.group(1))); half99.append(float(m.group(2)))
if not half50:
    sys.exit("FAIL: no ddsperf latency lines")
dp_ow50, dp_ow99, _ = pooled(half50, half99)
def end_to_end(sched):
    lat, w50, w99, dds = [], [], [], []
    for r in range(1, rounds + 1):
        l = [json.loads(x)["latency_us"] for x in open(f"{work}/echo_{sched}_{r}.jsonl") if x.startswith("{")]
        if len(l) < 2 * rate:
            sys.exit(f"FAIL: the subscriber received {len(l)} joint_states samples ({sched}, round {r})")
        a, b = windows(l)
        lat += l; w50 += a; w99 += b
        dds.append(json.load(open(f"{work}/run_{sched}_{r}/summary.json"))["dds"])
    return lat, pooled(w50, w99), dds

e = {s: end_to_end(s) for s in ("fifo", "other")}
rows = [
    ("round trip, ddsperf ping/pong (2 x its latency)", 2 * dp_ow50, 2 * dp_ow99, None),
    ("round trip, vmsim-dds bench", bench50, bench99, (2 * dp_ow50, 2 * dp_ow99)),
    ("one way, ddsperf (its latency: half the round trip)", dp_ow50, dp_ow99, None),
    ("one way, simulator step() -> subscriber, SCHED_FIFO", e["fifo"][1][0], e["fifo"][1][1], (dp_ow50, dp_ow99)),
    ("one way, simulator step() -> subscriber, SCHED_OTHER", e["other"][1][0], e["other"][1][1], (dp_ow50, dp_ow99)),
]
print(f"{f'per-second percentiles, median over {rounds} rounds':55s} {'p50 us':>8s} {'p99 us':>8s}   vs ddsperf")
for name, p50, p99, ref in rows:
    r = f"{p50 / ref[0]:.2f}x {p99 / ref[1]:.2f}x" if ref else ""
    print(f"{name:55s} {p50:8.1f} {p99:8.1f}   {r}")
print("whole runs: bench round trip p50 " + ", ".join(f"{b['rtt_p50_us']:.1f}" for b in benches) +
      " p99 " + ", ".join(f"{b['rtt_p99_us']:.1f}" for b in benches) + " us")
for s in ("fifo", "other"):
    lat, _, dds = e[s]
    h50 = ", ".join(f"{d['handover_us']['p50']:.0f}" for d in dds)
    h99 = ", ".join(f"{d['handover_us']['p99']:.0f}" for d in dds)
    print(f"simulator, {s}: end to end p50 {pct(lat, 0.5):.1f} p99 {pct(lat, 0.99):.1f} us ({len(lat)} samples); "
          f"hand-over step() -> publisher thread p50 {h50} p99 {h99} us; publisher polling "
          f"{dds[0]['polling']} ({sum(d['batches_polled'] for d in dds)} rows found polling, "
          f"{sum(d['batches_woken'] for d in dds)} woken)")
r1 = lambda x: round(x, 1)
print(json.dumps({
    "ddsperf_rtt_p50_us": r1(2 * dp_ow50), "ddsperf_rtt_p99_us": r1(2 * dp_ow99),
    "rounds": rounds, "bench_rtt_p50_us": r1(bench50), "bench_rtt_p99_us": r1(bench99),
    "ddsperf_one_way_p50_us": r1(dp_ow50), "ddsperf_one_way_p99_us": r1(dp_ow99),
    **{f"end_to_end_{s}_p50_us": r1(e[s][1][0]) for s in e}, **{f"end_to_end_{s}_p99_us": r1(e[s][1][1]) for s in e},
    **{f"handover_{s}_p50_us": statistics.median(d["handover_us"]["p50"] for d in e[s][2]) for s in e},
    "rtt_ratio_p50": round(bench50 / (2 * dp_ow50), 2),
    "rtt_ratio_p99": round(bench99 / (2 * dp_ow99), 2),
    **{f"end_to_end_{s}_ratio_p50": round(e[s][1][0] / dp_ow50, 2) for s in e},
    **{f"end_to_end_{s}_ratio_p99": round(e[s][1][1] / dp_ow99, 2) for s in e},
}))
PY
