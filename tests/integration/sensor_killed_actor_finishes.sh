# A Sensor killed mid-run (SIGKILL after 12 abstractions) leaves the Actor finishing uninformed,
# with the timeout counted; an absent Sensor likewise; a Sensor without an Actor exits with a
# message. Nothing hangs.
source "$(dirname "$0")/common.sh"
timeout 120 "$TBIN/mapcomm-fake-sensor" "$SCENARIO" 1 $DOMAIN die-after 12 > "$WORK/fake.log" 2>&1 &
fake=$!
timeout 120 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --out "$WORK/a" --set channel.timeout=1 --peer-timeout 2 > "$WORK/actor.log" 2>&1 || { cat "$WORK/actor.log"; fail "actor failed"; }
wait $fake 2>/dev/null || true
cat "$WORK/actor.log"
[ "$(json "$WORK/a/summary.json" reached_goal)" = "True" ] || fail "goal not reached"
[ "$(json "$WORK/a/summary.json" sensor_timeouts)" = 1 ] || fail "timeout not counted once"
[ "$(json "$WORK/a/summary.json" messages)" = 12 ] || fail "expected the 12 abstractions sent before the crash"
# No Sensor at all.
timeout 60 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --out "$WORK/alone" --handshake-timeout 2 > "$WORK/alone.log" 2>&1 || fail "alone"
[ "$(json "$WORK/alone/summary.json" messages)" = 0 ] || fail "alone: messages"
[ "$(json "$WORK/alone/summary.json" sensor_timeouts)" = 1 ] || fail "alone: timeouts"
[ "$(json "$WORK/alone/summary.json" reached_goal)" = "True" ] || fail "alone: goal"
# A Sensor whose Actor never comes exits with a message.
set +e
timeout 60 "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --framework as --out "$WORK/s3" --handshake-timeout 2 > "$WORK/s3.log" 2>&1
rc=$?
set -e
[ $rc = 3 ] || fail "sensor without actor: exit $rc"
grep -q "no Actor" "$WORK/s3.log" || fail "sensor message"
echo "actor finished uninformed after the Sensor died at step 12"
