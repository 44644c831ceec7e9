# Two programs with different scenarios (here: a different Actor noise) refuse each other.
source "$(dirname "$0")/common.sh"
set +e
timeout 60 "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --framework as --out "$WORK/s" --handshake-timeout 4 > "$WORK/sensor.log" 2>&1 &
sensor=$!
timeout 60 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --out "$WORK/a" --handshake-timeout 4 \
  --set actor.noise_variance=2e-3 > "$WORK/actor.log" 2>&1
actor_rc=$?
wait $sensor; sensor_rc=$?
set -e
cat "$WORK/actor.log" "$WORK/sensor.log"
[ $actor_rc = 2 ] || fail "actor exit $actor_rc, expected 2"
[ $sensor_rc = 2 ] || fail "sensor exit $sensor_rc, expected 2"
grep -q "refusing the Sensor: .*scenario" "$WORK/actor.log" || fail "actor message"
grep -q "refusing the Actor: .*scenario" "$WORK/sensor.log" || fail "sensor message"
# A framework mismatch is refused too.
set +e
timeout 60 "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --framework fi --out "$WORK/s2" --handshake-timeout 4 > "$WORK/sensor2.log" 2>&1 &
sensor=$!
timeout 60 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --out "$WORK/a2" --handshake-timeout 4 > "$WORK/actor2.log" 2>&1
actor_rc=$?
wait $sensor; sensor_rc=$?
set -e
cat "$WORK/actor2.log" "$WORK/sensor2.log"
[ $actor_rc = 2 ] || fail "framework mismatch: actor exit $actor_rc, expected 2"
[ $sensor_rc = 2 ] || fail "framework mismatch: sensor exit $sensor_rc, expected 2"
grep -q "refusing the Sensor: .*framework" "$WORK/actor2.log" || fail "framework mismatch: actor message"
grep -q "refusing the Actor: .*framework" "$WORK/sensor2.log" || fail "framework mismatch: sensor message"
echo "mismatches refused"
