#!/bin/bash
# DDS round-trip latency of vmsim's JointState (vmsim-dds bench ping/pong) next to ddsperf's
# ping/pong on the same machine, both on the loopback-only configuration (docs/dds.md).
# Usage: runtime/dds/tools/bench_vs_ddsperf.sh BUILD_DIR [RATE_HZ] [SECONDS]
set -euo pipefail
build=${1:?build dir, e.g. build/release}
rate=${2:-200}
secs=${3:-10}
tool=$build/runtime/dds/vmsim-dds
command -v ddsperf > /dev/null || { echo "FAIL: ddsperf missing (Debian package cyclonedds-tools)"; exit 1; }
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
echo "vmsim-dds bench: JointState (4 joints), $rate Hz, $n round trips"
"$tool" bench pong --domain 91 --loopback > /dev/null &
"$tool" bench ping --domain 91 --loopback --samples "$n" --rate "$rate"
wait
echo "ddsperf ping/pong: 150-byte samples, $rate Hz, $secs s (per-second lines; whole-run median of their 50 % and 99 %)"
export CYCLONEDDS_URI=file://$work/lo.xml
ddsperf -i 92 -D $((secs + 3)) pong waitset > /dev/null 2>&1 &
ddsperf -i 92 -D "$secs" ping "${rate}Hz" size 150 waitset > "$work/ping.txt" 2>&1 || true
wait
python3 - "$work/ping.txt" << 'PY'
import re, statistics, sys
p50, p99 = [], []
for l in open(sys.argv[1]):
    m = re.search(r"50% ([\d.]+)us .* 99% ([\d.]+)us", l)
    if m:
        p50.append(float(m.group(1))); p99.append(float(m.group(2)))
if not p50:
    sys.exit("FAIL: no ddsperf latency lines")
print('{"ddsperf_rtt_p50_us":%.1f,"ddsperf_rtt_p99_us":%.1f,"seconds":%d}' % (statistics.median(p50), statistics.median(p99), len(p50)))
PY
