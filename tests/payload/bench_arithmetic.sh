#!/usr/bin/env bash
# Runs a short payload benchmark (tiny scenario, sensor.horizon=5, AS and FI, default loopback
# profile) and checks its arithmetic independently of the benchmark's own checks:
#   - every captured datagram: IP bytes = sum of its parts (datagrams.csv);
#   - every row of payload.csv: wire_bytes = sum of its parts;
#   - the non-aggregate rows of a run add up to the run's total row and to all its datagrams;
#   - the abstraction rows' serialized_payload = the serialized size the programs report:
#     steps.csv payload_bytes (Actor) and sensor_steps.csv serialized_bytes (Sensor), summed over
#     the abstraction samples found on the wire; and every sent abstraction was captured.
#   usage: bench_arithmetic.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
BUILD=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v tshark > /dev/null || skip "tshark is not installed (apt-get install tshark)"
command -v dumpcap > /dev/null || skip "dumpcap is not installed (apt-get install tshark)"
WORK=$(mktemp -d /tmp/mapcomm-payload-test.XXXXXX)
trap '[ -n "${KEEP:-}" ] || rm -rf "$WORK"' EXIT
if ! timeout 20 dumpcap -i lo -f "udp port 9" -a duration:1 -q -w "$WORK/probe.pcapng" > "$WORK/probe.log" 2>&1; then
  skip "cannot capture on lo (run as root or give dumpcap CAP_NET_RAW): $(grep -m 1 -i -E "permission|error|dumpcap:" "$WORK/probe.log" || tail -n 1 "$WORK/probe.log")"
fi
SCENARIO=$(timeout 60 "$BUILD/tests/bin/mapcomm-write-tiny-scenario" "$WORK/tiny")
timeout 270 "$SRC/bench/payload/run-payload-bench" --scenario "$SCENARIO" --build "$BUILD" --out "$WORK/out" \
  --set sensor.horizon=5 --run-timeout 60 --no-plots > "$WORK/bench.log" 2>&1 || { cat "$WORK/bench.log" >&2; fail "benchmark"; }
[ -s "$WORK/out/report.md" ] || fail "no report.md"
python3 - "$WORK/out" <<'PY'
import csv, os, sys
out = sys.argv[1]
PARTS = ["ip_udp", "rtps_header", "info_dst", "info_ts", "data_header", "serialized_payload", "cdr_padding",
         "data_frag_header", "data_frag_payload", "heartbeat", "acknack", "gap", "vendor", "other_submessages",
         "undecoded"]
bad = []
rows = list(csv.DictReader(open(os.path.join(out, "payload.csv"))))
for r in rows:
    if int(r["wire_bytes"]) != sum(int(r[p]) for p in PARTS):
        bad.append(f"payload.csv row {r['profile']}/{r['framework']}/{r['traffic']}/{r['kind']}/{r['template']}: "
                   f"wire_bytes {r['wire_bytes']} != sum of parts")
runs = sorted({(r["profile"], r["framework"]) for r in rows})
if sorted(fw for _, fw in runs) != ["as", "fi"]:
    bad.append(f"runs {runs}: expected one AS and one FI run")
for profile, fw in runs:
    mine = [r for r in rows if (r["profile"], r["framework"]) == (profile, fw)]
    total = [r for r in mine if r["traffic"] == "total"]
    parts_sum = sum(int(r["wire_bytes"]) for r in mine if r["aggregate"] == "0")
    d = os.path.join(out, "runs", profile, fw)
    grams = list(csv.DictReader(open(os.path.join(d, "datagrams.csv"))))
    for g in grams:
        if int(g["ip_bytes"]) != sum(int(g[p]) for p in PARTS):
            bad.append(f"{fw} frame {g['frame']}: {g['ip_bytes']} bytes != sum of its parts")
        if int(g["ip_bytes"]) - int(g["ip_udp"]) != 20 + sum(int(g[p]) for p in PARTS[2:]) or int(g["undecoded"]):
            bad.append(f"{fw} frame {g['frame']}: RTPS message is not 20 + its submessages")
    captured = sum(int(g["ip_bytes"]) for g in grams)
    if len(total) != 1 or int(total[0]["wire_bytes"]) != parts_sum or parts_sum != captured:
        bad.append(f"{fw}: rows {parts_sum}, total row {total[0]['wire_bytes'] if total else None}, datagrams {captured}")
    steps = {int(s["step"]): s for s in csv.DictReader(open(os.path.join(d, "steps.csv")))}
    sensor = {int(s["step"]): s for s in csv.DictReader(open(os.path.join(d, "sensor_steps.csv")))}
    on_wire = [int(x) for g in grams if g["traffic"] == "abstraction" and g["kind"] == "data"
               for x in g["abstraction_steps"].split(";") if x]
    if sorted(set(on_wire)) != sorted(sensor) or len(sensor) != 5:
        bad.append(f"{fw}: abstractions on the wire {sorted(set(on_wire))}, sent {sorted(sensor)} (expected 5)")
    wire_payload = sum(int(g["serialized_payload"]) for g in grams if g["traffic"] == "abstraction" and g["kind"] == "data")
    actor = sum(int(steps[s]["payload_bytes"]) for s in on_wire)
    sent = sum(int(sensor[s]["serialized_bytes"]) for s in on_wire)
    row = [r for r in mine if r["traffic"] == "abstraction" and r["kind"] == "data" and r["template"] == "all"]
    if not (wire_payload == actor == sent == int(row[0]["serialized_payload"]) == int(row[0]["program_serialized_bytes"])):
        bad.append(f"{fw}: serialized payload on the wire {wire_payload}, steps.csv {actor}, sensor_steps.csv {sent}, "
                   f"payload.csv {row[0]['serialized_payload'] if row else None}")
    for s in on_wire:
        if int(steps[s]["payload_bytes"]) != int(sensor[s]["serialized_bytes"]):
            bad.append(f"{fw} step {s}: steps.csv and sensor_steps.csv disagree")
    print(f"{fw}: {len(grams)} datagrams, {captured} bytes; {len(on_wire)} abstractions, "
          f"{wire_payload} serialized bytes = steps.csv = sensor_steps.csv")
if bad:
    print("\n".join(bad), file=sys.stderr)
    sys.exit(1)
PY
grep -q "FAILED" "$WORK/out/report.md" && fail "the benchmark's own checks failed (report.md)"
echo "payload benchmark arithmetic consistent"
