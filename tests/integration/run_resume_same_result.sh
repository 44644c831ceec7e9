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
# ... and once the Actor has journaled its step 10 (its log line comes after the journal record):
# it then waits for abstraction 11, which the stopped Sensor cannot send.
for _ in $(seq 600); do grep -q "^mapcomm-actor: debug: step 10 " "$WORK/run/actor.log" 2>/dev/null && break; sleep 0.02; done
grep -q "^mapcomm-actor: debug: step 10 " "$WORK/run/actor.log" || fail "the Actor did not finish step 10"
children=$(pgrep -P $run) || fail "mapcomm-run has no programs running"
kill -KILL $children  # both programs at once (mapcomm-run goes on, and sees them die)
set +e
wait $run; rc=$?
set -e
[ $rc != 0 ] || fail "mapcomm-run with both programs killed exited 0"
timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed $SEED --out "$WORK/run" --resume > "$WORK/run-2.log" ||
  { cat "$WORK/run-2.log" "$WORK/run/actor.log" "$WORK/run/sensor.log"; fail "mapcomm-run --resume"; }
same_results "$WORK/base" "$WORK/base" "$WORK/run" "$WORK/run" || fail "the resumed run differs from the uninterrupted one"
# A --resume that ignored the journals and started afresh would give the same results (the run is
# deterministic): each program must have replayed exactly what it had journaled by the kill,
# steps 0..10 (the baseline's rows up to step 10).
through10() { awk -F, 'NR > 1 && $1 <= 10' "$1" | wc -l; }
grep "replayed" "$WORK/run/actor.log" "$WORK/run/sensor.log" || fail "the programs did not resume from their journals"
grep -q ": replayed $(through10 "$WORK/base/steps.csv") steps; " "$WORK/run/actor.log" ||
  fail "the Actor did not replay its $(through10 "$WORK/base/steps.csv") journaled steps"
grep -q ": replayed $(through10 "$WORK/base/sensor_steps.csv") answered plans; " "$WORK/run/sensor.log" ||
  fail "the Sensor did not replay its $(through10 "$WORK/base/sensor_steps.csv") journaled answers"
echo "mapcomm-run --resume: identical to the uninterrupted run ($(json "$WORK/run/summary.json" steps) steps)"
