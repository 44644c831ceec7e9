#!/usr/bin/env bash
# System test: a second DDS implementation reads what mapcomm puts on the wire (issue 9, part 4).
# A Cyclone DDS C reader (mapcomm-cyclone-reader) subscribes to the abstraction topic, then
# mapcomm-run runs the Sensor and the Actor (Fast DDS) on the tiny scenario. Every abstraction the
# Actor applied must have been received and decoded by the Cyclone reader, with the payload
# length the Actor recorded and the payload bytes the Sensor sent (their CRC-32, which the
# Sensor's journal, sensor.journal, holds for every abstraction before it is sent).
#   usage: cyclone_reads_abstractions.sh BUILD_DIR
# Exit 0 pass, 1 fail, 77 skipped (the reader is not built: no Cyclone DDS).
# Network: loopback only (Fast DDS: loopback-shared.xml, whose dynamic endpoint discovery lets a
# third participant see the endpoints, which the default profile's static discovery does not;
# Cyclone: cyclone-loopback.xml, no multicast). Every command is bounded by `timeout`.
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../integration/common.sh"
READER=$TBIN/mapcomm-cyclone-reader
[ -x "$READER" ] || skip "$READER is not built (no Cyclone DDS)"
# A domain of one's own (MAPCOMM_INTEROP_DOMAIN overrides the pid-derived one of common.sh).
DOMAIN=${MAPCOMM_INTEROP_DOMAIN:-$DOMAIN}
export MAPCOMM_DDS_DOMAIN=$DOMAIN
export CYCLONEDDS_URI="file://$HERE/cyclone-loopback.xml"

# With --wait-for-readers (when mapcomm-run has it) the Sensor writes its first abstraction only
# once its writer has matched the Actor's reader and this one; without it, the reader is started
# first and has a head start for discovery, which usually, not always, suffices.
WAIT_ARGS=()
if timeout 20 "$BIN/mapcomm-run" --help 2>&1 | grep -q -- '--wait-for-readers'; then
  WAIT_ARGS=(--wait-for-readers 2)
fi

SESSION=interop-$$
timeout 200 "$READER" --domain "$DOMAIN" --partition "mapcomm/$SESSION" --timeout 180 > "$WORK/cyclone.csv" 2> "$WORK/cyclone.log" &
READER_PID=$!
stop_reader() { kill "$READER_PID" 2> /dev/null || true; wait "$READER_PID" 2> /dev/null || true; }
trap 'stop_reader; [ -n "${KEEP:-}" ] || rm -rf "$WORK"' EXIT
for _ in $(seq 100); do
  grep -q "cyclone-reader: ready" "$WORK/cyclone.log" && break
  kill -0 "$READER_PID" 2> /dev/null || { cat "$WORK/cyclone.log" >&2; fail "the Cyclone reader stopped before it was ready"; }
  sleep 0.1
done
grep -q "cyclone-reader: ready" "$WORK/cyclone.log" || fail "the Cyclone reader is not ready after 10 s"
[ ${#WAIT_ARGS[@]} -gt 0 ] || sleep 2  # the head start

SOURCE=$(cd "$HERE/../.." && pwd)
timeout 240 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed 1 --out "$WORK/run" --domain "$DOMAIN" --session "$SESSION" \
  --profile "$SOURCE/config/dds/loopback-shared.xml" \
  "${WAIT_ARGS[@]}" > "$WORK/run.log" 2>&1 || { cat "$WORK/run.log" >&2; fail "mapcomm-run failed"; }
MESSAGES=$(json "$WORK/run/summary.json" messages)
[ "$MESSAGES" -gt 0 ] || fail "the Actor applied no abstraction"

# The last samples may still be on their way: wait (bounded) until the reader has them all.
for _ in $(seq 100); do
  [ "$(wc -l < "$WORK/cyclone.csv")" -ge "$MESSAGES" ] && break
  sleep 0.1
done
stop_reader

# Each abstraction the Actor applied (steps.csv: a row with exchange = 1) must be in the reader's
# output with the same step, with the bytes the Sensor sent (above), and with
# the payload length the Actor recorded: packed_bytes, and cdr_bytes (the CDR size) = 16 + the
# payload length, the fixed part of Abstraction's CDR in every version of idl/mapcomm.idl. Without --wait-for-readers the Sensor may write before its
# writer has matched this reader (a volatile writer does not resend to late readers): then the
# first applied abstractions may be missing, but from the first one received on, none may be.
python3 - "$WORK/run/steps.csv" "$WORK/cyclone.csv" "$MESSAGES" "${#WAIT_ARGS[@]}" "$WORK/run/sensor.journal" <<'PY' || { sed -n '1,5p' "$WORK/cyclone.log" >&2; exit 1; }
import csv, struct, sys, zlib
steps_file, cyclone_file, messages, waited, journal_file = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4] != "0", sys.argv[5]
with open(steps_file) as f:
    rows = list(csv.DictReader(f))
if not rows:
    sys.exit("FAIL: steps.csv has no rows")
if "exchange" not in rows[0]:
    sys.exit(f"FAIL: steps.csv has no column 'exchange' (an abstraction applied): {list(rows[0])}")
applied = [r for r in rows if r["exchange"] == "1"]
if len(applied) != messages:
    sys.exit(f"FAIL: steps.csv has {len(applied)} rows with an applied abstraction, the summary says {messages}")

# The Sensor's journal (common/io/Journal.hpp; app/RunJournal.cpp): "MCJRNL01", then records of
# u32 length n, u32 CRC-32, u8 type, n - 1 data bytes (little-endian). An Answered record (type 2)
# is u32 step, u32 length + the plan body, f64 encoder ms, u32 CRC-32 of the abstraction payload.
journal = open(journal_file, "rb").read()
if journal[:8] != b"MCJRNL01":
    sys.exit(f"FAIL: {journal_file} is not a journal")
sent_crc, at = {}, 8
while at + 9 <= len(journal):
    n, _ = struct.unpack_from("<II", journal, at)
    kind, data = journal[at + 8], journal[at + 9:at + 8 + n]
    at += 8 + n
    if kind == 2:
        step, body = struct.unpack_from("<II", data)
        sent_crc[step] = struct.unpack_from("<I", data, 8 + body + 8)[0]
if len(sent_crc) < messages:
    sys.exit(f"FAIL: {journal_file} holds {len(sent_crc)} answered plans, fewer than the {messages} applied")

received, wrong_bytes = {}, []
for line in open(cyclone_file):
    step, length, hexdata = line.strip().split(",")
    if len(hexdata) != 2 * int(length):
        sys.exit(f"FAIL: the reader printed a payload of {len(hexdata) // 2} bytes for length {length}: {line!r}")
    received.setdefault(int(step), set()).add(int(length))
    if int(length) > 0 and zlib.crc32(bytes.fromhex(hexdata)) != sent_crc.get(int(step)):  # 0: a bye, not journaled
        wrong_bytes.append(f"step {step}: the payload Cyclone read is not the one the Sensor sent")
if wrong_bytes:
    sys.exit("FAIL: " + "; ".join(wrong_bytes[:5]) + f" ({len(wrong_bytes)} samples)")
problems = []
first = next((i for i, r in enumerate(applied) if int(r["step"]) in received), None)
if first is None:
    sys.exit(f"FAIL: the Cyclone reader received none of the {len(applied)} applied abstractions")
if not waited and first > 0:
    print(f"note: the Cyclone reader matched late and missed the first {first} abstractions "
          "(mapcomm-run has no --wait-for-readers)", file=sys.stderr)
    applied = applied[first:]
for r in applied:
    step = int(r["step"])
    if step not in received:
        problems.append(f"step {step}: not received")
        continue
    cdr, packed = int(r["cdr_bytes"]), int(r["packed_bytes"])
    if cdr - 16 not in received[step] or packed not in received[step]:
        problems.append(f"step {step}: received lengths {sorted(received[step])}, steps.csv cdr_bytes {cdr}, "
                        f"packed_bytes {packed}")
if problems:
    print(f"FAIL: {len(problems)} of {len(applied)} applied abstractions not read correctly by Cyclone DDS"
          + ("" if waited else " (mapcomm-run has no --wait-for-readers: a late match loses the first samples)"),
          file=sys.stderr)
    for p in problems[:10]:
        print("  " + p, file=sys.stderr)
    sys.exit(1)
print(f"Cyclone DDS read all {len(applied)} applied abstractions (from the first it received) with the Actor's payload lengths"
      f" and the Sensor's payload bytes"
      f" ({sum(len(v) for v in received.values())} distinct samples received)")
PY
