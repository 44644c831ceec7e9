# mapcomm-run --resume: both programs of a mapcomm-run killed with SIGKILL mid-run (as after a
# power cut) are resumed from their journals in the same folder and end with exactly the
# uninterrupted run's results; the session name comes from the journals.
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/resume_common.sh"
timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed $SEED --out "$WORK/base" > "$WORK/base.log" ||
  { cat "$WORK/base.log"; fail "uninterrupted mapcomm-run"; }
timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed $SEED --out "$WORK/run" --log-level debug > "$WORK/run-1.log" &
run=$!
for _ in $(seq 600); do grep -q "^mapcomm-actor: debug: step 10 " "$WORK/run/actor.log" 2>/dev/null && break; sleep 0.02; done
for child in $(pgrep -P $run); do kill -KILL $child; done  # both programs at once, mapcomm-run goes on
set +e
wait $run; rc=$?
set -e
[ $rc != 0 ] || fail "mapcomm-run with both programs killed exited 0"
timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed $SEED --out "$WORK/run" --resume > "$WORK/run-2.log" ||
  { cat "$WORK/run-2.log" "$WORK/run/actor.log" "$WORK/run/sensor.log"; fail "mapcomm-run --resume"; }
same_results "$WORK/base" "$WORK/base" "$WORK/run" "$WORK/run" || fail "the resumed run differs from the uninterrupted one"
grep -q "replayed" "$WORK/run/actor.log" || fail "the Actor did not resume from its journal"
grep -q "replayed" "$WORK/run/sensor.log" || fail "the Sensor did not resume from its journal"
echo "mapcomm-run --resume: identical to the uninterrupted run ($(json "$WORK/run/summary.json" steps) steps)"
