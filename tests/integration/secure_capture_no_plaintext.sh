# A loopback capture of a secured run holds no plaintext abstraction or plan sample.
# How: capture an unsecured run and a secured run of the same seed on this test's DDS ports.
# From the unsecured capture, rtps_capture.py takes every user sample that travels in a plain DATA
# submessage (CDR payload, not a Hello) less its encapsulation and session id: step, length and
# bit-packed payload, the bytes a rerun repeats exactly (the session id is random). None of these
# byte strings may occur anywhere in the secured capture's UDP payloads, and the secured capture
# must carry encrypted submessages (SEC_BODY). Needs root and dumpcap (skipped otherwise;
# under CI=true that fails).
source "$(dirname "$0")/common.sh"
SOURCE=$(cd "$(dirname "$0")/../.." && pwd)
[ "$(id -u)" = 0 ] && command -v dumpcap > /dev/null || skip_without_rights "needs root and dumpcap"  # CI=true: fails
"$SOURCE/scripts/make-security" "$WORK/sec" > /dev/null || fail "make-security"
capture() { capture_run "$1" 5 "${@:2}"; }  # name, mapcomm-run flags...
capture plain
capture secured --security "$WORK/sec"
python3 "$SOURCE/tests/integration/rtps_capture.py" samples "$WORK/plain.pcap" > "$WORK/samples.hex"
n=$(wc -l < "$WORK/samples.hex")
messages=$(json "$WORK/plain/summary.json" messages)
[ "$n" -ge "$messages" ] || fail "found $n plain samples in the unsecured capture, fewer than its $messages abstractions"
[ "$(python3 "$SOURCE/tests/integration/rtps_capture.py" search "$WORK/plain.pcap" "$WORK/samples.hex")" = "$n" ] ||
  fail "the search does not find the samples in their own capture"
found=$(python3 "$SOURCE/tests/integration/rtps_capture.py" search "$WORK/secured.pcap" "$WORK/samples.hex")
[ "$found" = 0 ] || fail "$found of $n plaintext samples occur in the secured capture"
encrypted=$(python3 "$SOURCE/tests/integration/rtps_capture.py" kinds "$WORK/secured.pcap" | awk '$1 == "SEC_BODY" { print $2 }')
[ "${encrypted:-0}" -ge "$messages" ] || fail "only ${encrypted:-0} SEC_BODY submessages for $messages abstractions"
[ "$(json "$WORK/secured/summary.json" messages)" = "$messages" ] || fail "the secured run exchanged another number of messages"
echo "none of $n plaintext samples in the secured capture; $encrypted encrypted submessages"
