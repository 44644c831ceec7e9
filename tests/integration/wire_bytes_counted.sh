# The programs count the bytes they put on the wire themselves (summary.json and
# sensor_summary.json wire_bytes_sent: IPv4 bytes, counted in the lean transport): both together
# are within 1 % of a packet capture's IPv4 bytes of the same run, and so are their datagrams.
# The split adds up (discovery + data = total), and data is at least one datagram per
# abstraction the Actor applied. How: capture_run (dumpcap on lo, this test's DDS ports) around
# an AS run of mapcomm-run; rtps_capture.py ipv4 sums the IP total length of every captured
# packet. Needs root and dumpcap (skipped otherwise; under CI=true that fails).
source "$(dirname "$0")/common.sh"
SOURCE=$(cd "$(dirname "$0")/../.." && pwd)
[ "$(id -u)" = 0 ] && command -v dumpcap > /dev/null || skip_without_rights "needs root and dumpcap"  # CI=true: fails
capture_run counted 4
A=$WORK/counted/summary.json S=$WORK/counted/sensor_summary.json
for key in wire_datagrams_sent wire_bytes_sent; do
  for f in "$A" "$S"; do
    total=$(json "$f" $key) discovery=$(json "$f" ${key}_discovery) data=$(json "$f" ${key}_data)
    [ $(( discovery + data )) = "$total" ] || fail "$f: $key $total != discovery $discovery + data $data"
  done
done
messages=$(json "$A" messages)
[ "$messages" -gt 0 ] || fail "the run exchanged no abstraction"
[ "$(json "$S" wire_datagrams_sent_data)" -ge "$messages" ] || fail "fewer Sensor data datagrams than the $messages abstractions applied"
[ "$(json "$A" wire_datagrams_sent_data)" -ge "$messages" ] || fail "fewer Actor data datagrams than the $messages plans answered"
read -r _ captured_datagrams _ captured_bytes < <(python3 "$SOURCE/tests/integration/rtps_capture.py" ipv4 "$WORK/counted.pcap")
counted_bytes=$(( $(json "$A" wire_bytes_sent) + $(json "$S" wire_bytes_sent) ))
counted_datagrams=$(( $(json "$A" wire_datagrams_sent) + $(json "$S" wire_datagrams_sent) ))
echo "captured $captured_datagrams datagrams, $captured_bytes IPv4 bytes; counted $counted_datagrams datagrams, $counted_bytes bytes"
within() {  # counted, captured: |counted - captured| <= 1 % of captured
  python3 -c "import sys; c, r = int(sys.argv[1]), int(sys.argv[2]); sys.exit(0 if r > 0 and abs(c - r) <= 0.01 * r else 1)" "$1" "$2"
}
within "$counted_bytes" "$captured_bytes" || fail "counted $counted_bytes bytes, captured $captured_bytes (more than 1 % apart)"
within "$counted_datagrams" "$captured_datagrams" || fail "counted $counted_datagrams datagrams, captured $captured_datagrams"
# In-process there is no wire: no wire_* key at all (not zeros that look measured).
"$BIN/mapcomm-simulate" "$SCENARIO" --framework as --seed 4 --out "$WORK/inprocess" > /dev/null || fail "mapcomm-simulate"
! grep -q wire_ "$WORK/inprocess/summary.json" || fail "the in-process summary.json has wire_* keys"
# report.html, redrawn by mapcomm-run's merge: both programs' counts and the merged encoder timings.
grep -q "<tr><th>Sensor</th><td>$(json "$S" wire_datagrams_sent)</td><td>$(json "$S" wire_bytes_sent)</td>" "$WORK/counted/report.html" ||
  fail "report.html does not show the Sensor's wire counts"
grep -q "<tr><th>both</th><td>$counted_datagrams</td><td>$counted_bytes</td>" "$WORK/counted/report.html" || fail "report.html: no total of both"
grep -q "encoder ms p50 / p99" "$WORK/counted/report.html" || fail "report.html shows no encoder timings after the merge"
! grep -q "until mapcomm-run merges" "$WORK/counted/report.html" || fail "report.html still says the timings are missing"
echo "same bytes counted as captured; report.html shows them"
