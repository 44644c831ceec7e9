# The default profile discovers endpoints statically (config/dds/README.md, "Discovery"): a run
# sends no SEDP submessage at all, and gives the result of a run with dynamic discovery (SEDP).
# How: capture a run with the default profile and one with loopback-shared.xml (SEDP) on this
# test's DDS ports; count the DATA / HEARTBEAT / ACKNACK / GAP submessages of the builtin SEDP
# endpoints (rtps_capture.py endpoints). The SEDP count of the second run shows that the count
# sees SEDP when there is some. Needs root and dumpcap (skipped otherwise;
# under CI=true that fails).
source "$(dirname "$0")/common.sh"
SOURCE=$(cd "$(dirname "$0")/../.." && pwd)
[ "$(id -u)" = 0 ] && command -v dumpcap > /dev/null || skip_without_rights "needs root and dumpcap"  # CI=true: fails
capture() {  # name, mapcomm-run flags...
  capture_run "$1" 3 "${@:2}"
  python3 "$SOURCE/tests/integration/rtps_capture.py" endpoints "$WORK/$1.pcap" > "$WORK/$1.endpoints"
}
count() { awk -v k="$2" '$1 == k { print $2 }' "$WORK/$1.endpoints"; }
capture static
capture dynamic --profile "$SOURCE/config/dds/loopback-shared.xml"
messages=$(json "$WORK/static/summary.json" messages)
[ "$messages" -gt 0 ] || fail "the static run exchanged no abstraction"
[ "$(count static sedp)" = 0 ] || fail "$(count static sedp) SEDP submessages with static discovery"
[ "$(count static user)" -ge "$messages" ] || fail "only $(count static user) user submessages for $messages abstractions"
[ "$(count dynamic sedp)" -gt 0 ] || fail "no SEDP submessage seen with dynamic discovery (the count is blind)"
cmp <(cut -d, -f1-12,16- "$WORK/static/steps.csv") <(cut -d, -f1-12,16- "$WORK/dynamic/steps.csv") ||
  fail "steps.csv differs between static and dynamic discovery"
cmp "$WORK/static/estimate.csv" "$WORK/dynamic/estimate.csv" || fail "estimate.csv differs"
echo "static: 0 SEDP submessages, $(count static user) user; dynamic: $(count dynamic sedp) SEDP; same results"
