# SIGTERM ends the programs cleanly, with what they have so far written out: the Actor while it
# waits for a Sensor that went silent after 5 abstractions, the Sensor while it waits for an Actor.
source "$(dirname "$0")/common.sh"
timeout 120 "$TBIN/mapcomm-fake-sensor" "$SCENARIO" 1 $DOMAIN pause-after 5 > "$WORK/fake.log" 2>&1 &
fake=$!
timeout 120 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --out "$WORK/a" --log-level debug \
  --set channel.timeout=60 > "$WORK/actor.log" 2>&1 &
actor=$!
while ! grep -q "^mapcomm-actor: debug: step 4 " "$WORK/actor.log" 2>/dev/null; do sleep 0.05; done
sleep 0.5
kill -TERM $actor
set +e
wait $actor; actor_rc=$?
kill $fake; wait $fake 2>/dev/null
set -e
tail -1 "$WORK/actor.log"
[ $actor_rc = 130 ] || fail "actor exit $actor_rc, expected 130"
for f in summary.json steps.csv estimate.csv final_map.png; do [ -f "$WORK/a/$f" ] || fail "actor: $f missing"; done
[ "$(json "$WORK/a/summary.json" reached_goal)" = "False" ] || fail "reached_goal should be false"
[ "$(json "$WORK/a/summary.json" steps)" = 6 ] || fail "expected 5 informed steps and the interrupted one"
[ "$(json "$WORK/a/summary.json" messages)" = 5 ] || fail "messages"
# LOG FOLDER SECONDS PROGRAM ARGS...: runs PROGRAM (output to LOG), waits until it has created
# its output FOLDER (it installs its signal handlers before that; a loaded machine can take a
# while to start it), then sends it SIGTERM after SECONDS and prints its exit code.
term_after() {
  local log=$1 folder=$2 seconds=$3 pid rc waited=0
  shift 3
  "$@" > "$log" 2>&1 &
  pid=$!
  while [ ! -d "$folder" ] && [ $waited -lt 600 ] && kill -0 $pid 2>/dev/null; do sleep 0.05; waited=$((waited + 1)); done
  sleep "$seconds"
  kill -TERM $pid
  wait $pid && rc=0 || rc=$?
  echo $rc
}
# The Sensor, stopped while it waits for its Actor.
sensor_rc=$(term_after "$WORK/sensor.log" "$WORK/s" 1 timeout 60 "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --framework as --out "$WORK/s")
[ $sensor_rc = 130 ] || fail "sensor exit $sensor_rc, expected 130"
[ -f "$WORK/s/sensor_summary.json" ] || fail "sensor results missing"
echo "both stopped cleanly; actor after 6 steps"
# mapcomm-simulate, stopped during the Mars run: the steps so far. With the Kalman decoder the
# whole run takes about 1 s on an idle machine, so the QP decoder (tens of ms a step, 2 minutes
# in all) keeps the run going when the signal comes.
MARS=$(cd "$(dirname "$0")/../.." && pwd)/scenarios/mars/scenario.yaml
sim_rc=$(term_after "$WORK/sim.log" "$WORK/sim" 1 "$BIN/mapcomm-simulate" "$MARS" --framework as --set decoder=qp --out "$WORK/sim")
cat "$WORK/sim.log"
[ $sim_rc = 130 ] || fail "simulate exit $sim_rc, expected 130"
[ "$(json "$WORK/sim/summary.json" reached_goal)" = "False" ] || fail "simulate: reached_goal should be false"
[ "$(json "$WORK/sim/summary.json" steps)" -lt 188 ] || fail "simulate: the whole run, not the steps so far"
[ "$(($(wc -l < "$WORK/sim/steps.csv") - 1))" = "$(json "$WORK/sim/summary.json" steps)" ] || fail "simulate: steps.csv and summary.json disagree"
echo "mapcomm-simulate stopped after $(json "$WORK/sim/summary.json" steps) steps, results written"
