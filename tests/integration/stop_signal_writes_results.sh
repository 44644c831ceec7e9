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
# The Sensor, stopped while it waits for its Actor.
timeout 60 "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --framework as --out "$WORK/s" > "$WORK/sensor.log" 2>&1 &
sensor=$!
sleep 1
kill -TERM $sensor
set +e
wait $sensor; sensor_rc=$?
set -e
[ $sensor_rc = 130 ] || fail "sensor exit $sensor_rc, expected 130"
[ -f "$WORK/s/sensor_summary.json" ] || fail "sensor results missing"
echo "both stopped cleanly; actor after 6 steps"
