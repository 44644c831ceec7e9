# mapcomm-run reports how its programs ended: a Sensor killed by a signal is exit 5 (not a raw
# 137) with the signal named, the results line lists only the files that exist, and a child's
# failure is reported with the child's own error line, without terminal colour codes.
source "$(dirname "$0")/common.sh"
# A Sensor killed (SIGKILL) as soon as it runs: the Actor goes on uninformed and finishes.
set +e
"$BIN/mapcomm-run" "$SCENARIO" --framework as --out "$WORK/killed" --handshake-timeout 3 --timeout 100 > "$WORK/killed.log" 2>&1 &
run=$!
sensor=
for _ in $(seq 1 200); do
  sensor=$(pgrep -P $run -x mapcomm-sensor) && break
  sleep 0.05
done
[ -n "$sensor" ] || fail "no mapcomm-sensor child of mapcomm-run $run"
kill -KILL "$sensor"
wait $run; rc=$?
set -e
cat "$WORK/killed.log"
[ $rc = 5 ] || fail "a killed Sensor: mapcomm-run exit $rc, expected 5"
grep -q "sensor (killed by signal 9" "$WORK/killed.log" || fail "the signal is not named"
results=$(grep "^mapcomm-run: results in " "$WORK/killed.log") || fail "no results line"
[[ $results == *summary.json* && $results == *steps.csv* ]] || fail "the Actor's files are not listed: $results"
[[ $results != *sensor_steps.csv* && $results != *sensor_summary.json* ]] || fail "files the killed Sensor never wrote are listed: $results"
[ -f "$WORK/killed/summary.json" ] && [ ! -e "$WORK/killed/sensor_summary.json" ] || fail "result files differ from the report"
# A profile Fast DDS refuses (well-formed XML, an unknown element: Fast DDS logs its own lines
# first): both programs refuse it; mapcomm-run prints their own error lines.
printf '%s\n' '<?xml version="1.0"?>' \
  '<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>' \
  '<participant profile_name="x" is_default_profile="true"><rtps><bogusElement>1</bogusElement></rtps></participant>' \
  '</profiles></dds>' > "$WORK/broken.xml"
set +e
timeout 60 "$BIN/mapcomm-run" "$SCENARIO" --framework as --out "$WORK/broken" --profile "$WORK/broken.xml" > "$WORK/broken.log" 2>&1
rc=$?
set -e
cat "$WORK/broken.log"
[ $rc = 2 ] || fail "a malformed profile: mapcomm-run exit $rc, expected 2"
grep -q "^  actor (exit 2): mapcomm-actor: error: " "$WORK/broken.log" || fail "the Actor's own error line is not shown"
grep -q "^  sensor (exit 2): mapcomm-sensor: error: " "$WORK/broken.log" || fail "the Sensor's own error line is not shown"
! grep -q $'\x1b' "$WORK/broken.log" || fail "terminal colour codes in mapcomm-run's output"
grep -q "^mapcomm-run: no results in " "$WORK/broken.log" || fail "a run without results claims some"
echo "killed Sensor: exit 5; malformed profile: exit 2 with both programs' own lines"
