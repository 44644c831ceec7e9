# mapcomm-run --resume: both programs of a mapcomm-run killed with SIGKILL mid-run (as after a
# power cut) are resumed from their journals in the same folder and end with exactly the
# uninterrupted run's results; the session name comes from the journals.
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/resume_common.sh"
timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed $SEED --out "$WORK/base" > "$WORK/base.log" ||
  { cat "$WORK/base.log"; fail "uninterrupted mapcomm-run"; }
# The Sensor stops itself once it has sent abstraction 10 (the test-only stall point, SIGSTOP),
# so that the kill comes mid-run however fast the run is: the Actor is then waiting in a later
# exchange. The Actor has no point of that name.
MAPCOMM_TEST_STALL=sent:10 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed $SEED --out "$WORK/run" --log-level debug \
  --timeout 100 > "$WORK/run-1.log" &
run=$!
stopped=""
for _ in $(seq 600); do
  sensor=$(pgrep -P $run -f mapcomm-sensor || true)
  [ -n "$sensor" ] && [ "$(ps -o stat= -p $sensor 2>/dev/null | cut -c1)" = T ] && { stopped=yes; break; }
  sleep 0.02
done
[ -n "$stopped" ] || fail "the Sensor did not stop after abstraction 10"
children=$(pgrep -P $run) || fail "mapcomm-run has no programs running"
kill -KILL $children  # both programs at once (mapcomm-run goes on, and sees them die)
set +e
wait $run; rc=$?
set -e
[ $rc != 0 ] || fail "mapcomm-run with both programs killed exited 0"
timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed $SEED --out "$WORK/run" --resume > "$WORK/run-2.log" ||
  { cat "$WORK/run-2.log" "$WORK/run/actor.log" "$WORK/run/sensor.log"; fail "mapcomm-run --resume"; }
same_results "$WORK/base" "$WORK/base" "$WORK/run" "$WORK/run" || fail "the resumed run differs from the uninterrupted one"
grep "replayed" "$WORK/run/actor.log" || fail "the Actor did not resume from its journal"
grep "replayed" "$WORK/run/sensor.log" || fail "the Sensor did not resume from its journal"
steps=$(( $(grep -c . "$WORK/base/steps.csv") - 1 ))
grep -q "replayed $steps steps" "$WORK/run/actor.log" && fail "the Actor had finished its $steps steps before it was killed"
echo "mapcomm-run --resume: identical to the uninterrupted run ($(json "$WORK/run/summary.json" steps) steps)"
