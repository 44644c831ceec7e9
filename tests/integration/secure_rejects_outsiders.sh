# A secured Actor never pairs with, nor takes an abstraction from, a Sensor without keys or with
# keys of another CA: it ends as a run without its Sensor (uninformed, no message, the timeout
# counted), and that Sensor ends without its Actor (exit 3). An identity may not create the
# endpoints its permissions do not grant.
source "$(dirname "$0")/common.sh"
SOURCE=$(cd "$(dirname "$0")/../.." && pwd)
"$SOURCE/scripts/make-security" "$WORK/sec" > /dev/null || fail "make-security"
"$SOURCE/scripts/make-security" "$WORK/other" > /dev/null || fail "make-security (other CA)"
outsider() {  # name, extra sensor flags...
  local name=$1; shift
  timeout 60 "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --framework as --session s --out "$WORK/$name-s" \
    --handshake-timeout 6 "$@" > "$WORK/$name-sensor.log" 2>&1 &
  local sensor=$!
  timeout 60 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --session s --out "$WORK/$name-a" \
    --handshake-timeout 4 --security "$WORK/sec" > "$WORK/$name-actor.log" 2>&1 ||
    { cat "$WORK/$name-actor.log"; fail "$name: actor failed"; }
  set +e; wait $sensor; local rc=$?; set -e
  ! grep -q "Sensor found" "$WORK/$name-actor.log" || { cat "$WORK/$name-actor.log"; fail "$name: the Actor paired"; }
  [ "$(json "$WORK/$name-a/summary.json" messages)" = 0 ] || fail "$name: the Actor took abstractions"
  [ "$(json "$WORK/$name-a/summary.json" sensor_timeouts)" -ge 1 ] || fail "$name: no sensor timeout counted"
  [ "$(json "$WORK/$name-a/summary.json" reached_goal)" = "True" ] || fail "$name: goal not reached"
  [ $rc = 3 ] || { cat "$WORK/$name-sensor.log"; fail "$name: the Sensor exited $rc, expected 3 (no Actor)"; }
  echo "$name: the Actor ran uninformed, the Sensor found no Actor"
}
outsider no-keys
# Under LeakSanitizer (scripts/test --sanitize): Fast DDS's failed handshakes leak inside OpenSSL
# (tests/sanitizers/lsan-failed-handshake.supp), for this run only.
saved_lsan=${LSAN_OPTIONS-}
if [ -n "$saved_lsan" ]; then
  cat "$SOURCE/tests/sanitizers/lsan.supp" "$SOURCE/tests/sanitizers/lsan-failed-handshake.supp" > "$WORK/lsan.supp"
  export LSAN_OPTIONS="$saved_lsan:suppressions=$WORK/lsan.supp"
fi
outsider other-ca --security "$WORK/other"
[ -z "$saved_lsan" ] || export LSAN_OPTIONS="$saved_lsan"
# Access control: an Actor started with the Sensor's identity and permissions (valid, signed by the
# right CA) may not create the Actor's endpoints: Fast DDS refuses them, the program exits 2.
mkdir "$WORK/impostor"
cp "$WORK/sec/ca.pem" "$WORK/sec/governance.p7s" "$WORK/impostor/"
cp "$WORK/sec/sensor.pem" "$WORK/impostor/actor.pem"
cp "$WORK/sec/sensor.key" "$WORK/impostor/actor.key"
cp "$WORK/sec/permissions-sensor.p7s" "$WORK/impostor/permissions-actor.p7s"
set +e
timeout 60 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --out "$WORK/impostor-a" --handshake-timeout 2 \
  --security "$WORK/impostor" > "$WORK/impostor.log" 2>&1
rc=$?
set -e
[ $rc = 2 ] && grep -q "not found in allow rule" "$WORK/impostor.log" ||
  { cat "$WORK/impostor.log"; fail "an Actor with the Sensor's permissions: exit $rc, expected 2 (access denied)"; }
echo "impostor: an Actor with the Sensor's identity may not create the Actor's endpoints"
