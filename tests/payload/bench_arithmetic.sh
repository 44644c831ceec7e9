#!/usr/bin/env bash
# Runs a short payload benchmark (tiny scenario, sensor.horizon=5, AS and FI, default loopback
# profile) and checks its arithmetic independently of the benchmark's own checks:
#   - every captured datagram: IP bytes = sum of its parts (datagrams.csv);
#   - every row of payload.csv: wire_bytes = sum of its parts;
#   - the non-aggregate rows of a run add up to the run's total row and to all its datagrams;
#   - the abstraction rows' serialized_payload = the serialized size the programs report:
#     steps.csv cdr_bytes (Actor) and sensor_steps.csv cdr_bytes (Sensor), summed over
#     the abstraction samples found on the wire; and every sent abstraction was captured;
#   - the Sensor's byes: at least one, 16 CDR bytes each;
#   - figures.json (what the reports compare) against datagrams.csv: total, per topic, mean
#     abstraction datagram;
#   - the default (lean) profile: no HEARTBEAT / ACKNACK / GAP on the plan and abstraction topics;
#   - resends on the wire = summary.json plan_resends and sensor_summary.json abstraction_resends;
#     no foreign samples;
#   - the benchmark's own checks all passed.
#   usage: bench_arithmetic.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
BUILD=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
source "$SRC/tests/support/skip.sh"
fail() { echo "FAIL: $*" >&2; exit 1; }
# Skips (exit 77) without tshark, dumpcap or the right to capture on lo; under CI=true they fail.
command -v tshark > /dev/null || skip_without_rights "tshark is not installed (apt-get install tshark)"
command -v dumpcap > /dev/null || skip_without_rights "dumpcap is not installed (apt-get install tshark)"
WORK=$(mktemp -d /tmp/mapcomm-payload-test.XXXXXX)
trap '[ -n "${KEEP:-}" ] || rm -rf "$WORK"' EXIT
if ! timeout 20 dumpcap -i lo -f "udp port 9" -a duration:1 -q -w "$WORK/probe.pcapng" > "$WORK/probe.log" 2>&1; then
  skip_without_rights "cannot capture on lo (run as root or give dumpcap CAP_NET_RAW): $(grep -m 1 -i -E "permission|error|dumpcap:" "$WORK/probe.log" || tail -n 1 "$WORK/probe.log")"
fi
SCENARIO=$(timeout 60 "$BUILD/tests/bin/mapcomm-write-tiny-scenario" "$WORK/tiny")
timeout 270 "$SRC/bench/payload/run-payload-bench" --scenario "$SCENARIO" --build "$BUILD" --out "$WORK/out" \
  --set sensor.horizon=5 --run-timeout 60 --no-plots > "$WORK/bench.log" 2>&1 || { cat "$WORK/bench.log" >&2; fail "benchmark"; }
[ -s "$WORK/out/report.md" ] || fail "no report.md"
python3 - "$WORK/out" <<'PY'
import csv, json, os, re, sys
out = sys.argv[1]
figures = json.load(open(os.path.join(out, "figures.json")))["runs"]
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
    # abstraction datagrams: those carrying a step, and the byes (empty payload, no step: 16 CDR bytes)
    adata = [g for g in grams if g["traffic"] == "abstraction" and g["kind"] == "data"]
    byes = [g for g in adata if not g["abstraction_steps"]]
    wire_payload = sum(int(g["serialized_payload"]) for g in adata if g["abstraction_steps"])
    actor = sum(int(steps[s]["cdr_bytes"]) for s in on_wire)
    sent = sum(int(sensor[s]["cdr_bytes"]) for s in on_wire)
    row = [r for r in mine if r["traffic"] == "abstraction" and r["kind"] == "data" and r["aggregate"] == "0"
           and r["template"] != "bye"]
    if not (wire_payload == actor == sent == sum(int(r["serialized_payload"]) for r in row)
            == sum(int(r["program_cdr_bytes"]) for r in row)):
        bad.append(f"{fw}: serialized payload on the wire {wire_payload}, steps.csv {actor}, sensor_steps.csv {sent}, "
                   f"payload.csv {sum(int(r['serialized_payload']) for r in row)}")
    if not byes or any(int(g["serialized_payload"]) != 16 for g in byes):
        bad.append(f"{fw}: byes {[(g['frame'], g['serialized_payload']) for g in byes]} (expected >= 1, 16 CDR bytes each)")
    # figures.json (what the reports compare) against the datagrams and the programs' counters
    fig = [f for f in figures if (f["label"], f["framework"]) == (profile, fw)]
    if len(fig) != 1:
        bad.append(f"{fw}: {len(fig)} entries in figures.json")
        continue
    f = fig[0]
    by = {}
    for g in grams:
        by[g["traffic"]] = by.get(g["traffic"], 0) + int(g["ip_bytes"])
    if f["total"] != captured or f["abst_all"] + f["plan"] + f["discovery_hello"] != captured \
            or f["abst_all"] != by.get("abstraction", 0) or f["plan"] != by.get("plan", 0):
        bad.append(f"{fw}: figures.json total {f['total']}, abstraction {f['abst_all']}, plan {f['plan']}, "
                   f"discovery+hello {f['discovery_hello']}; datagrams {captured}, by class {by}")
    if abs(f["abst_mean_datagram"] * len(adata) - sum(int(g["ip_bytes"]) for g in adata)) > 0.01 * len(adata):
        bad.append(f"{fw}: mean abstraction datagram {f['abst_mean_datagram']} over {len(adata)} datagrams")
    # The default profile (the lean protocol): no RTPS control on the data topics, not even piggy-backed.
    control = [g for g in grams if g["traffic"] in ("abstraction", "plan")
               and re.search(r"\b(HEARTBEAT|ACKNACK|GAP)\b", g["submessages"])]
    if control or f["ctl_abstraction"] or f["ctl_plan"]:
        bad.append(f"{fw}: {len(control)} data-topic datagrams with RTPS control (figures: "
                   f"{f['ctl_abstraction']} + {f['ctl_plan']}); frames {[g['frame'] for g in control[:5]]}")
    # Every resend on the wire is one the programs counted (BEST_EFFORT: RTPS never repairs).
    summary = json.load(open(os.path.join(d, "summary.json")))
    ssum = json.load(open(os.path.join(d, "sensor_summary.json")))
    if f["wire_plans"] - f["wire_plan_steps"] != summary["plan_resends"] or \
            f["wire_abstractions"] - f["wire_abstraction_steps"] != ssum["abstraction_resends"] or \
            f["wire_abstraction_steps"] != len(sensor) or f["byes"] != len(byes):
        bad.append(f"{fw}: wire plans {f['wire_plans']} for {f['wire_plan_steps']} steps, plan_resends "
                   f"{summary['plan_resends']}; wire abstractions {f['wire_abstractions']} for "
                   f"{f['wire_abstraction_steps']} steps, abstraction_resends {ssum['abstraction_resends']}; "
                   f"byes {f['byes']} / {len(byes)}")
    if summary["foreign_samples"] or ssum["foreign_samples"]:  # one pair alone in its domain
        bad.append(f"{fw}: foreign samples {summary['foreign_samples']} / {ssum['foreign_samples']}")
    for s in on_wire:
        if int(steps[s]["cdr_bytes"]) != int(sensor[s]["cdr_bytes"]):
            bad.append(f"{fw} step {s}: steps.csv and sensor_steps.csv disagree")
    print(f"{fw}: {len(grams)} datagrams, {captured} bytes; {len(on_wire)} abstractions, "
          f"{wire_payload} serialized bytes = steps.csv = sensor_steps.csv")
if bad:
    print("\n".join(bad), file=sys.stderr)
    sys.exit(1)
PY
grep -q "FAILED" "$WORK/out/report.md" && fail "the benchmark's own checks failed (report.md)"
echo "payload benchmark arithmetic consistent"
