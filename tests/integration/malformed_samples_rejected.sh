# Malformed and inconsistent abstraction samples from a test publisher are rejected and
# counted, never crash the Actor and never corrupt its estimate: the run equals a clean one.
source "$(dirname "$0")/common.sh"
SET=(--set "templates=$(cd "$(dirname "$0")/../.." && pwd)/scenarios/templates/sensor7x7-10.txt" --set "sensor.window=[7, 7]")
timeout 120 "$TBIN/mapcomm-fake-sensor" "$SCENARIO" 4 $DOMAIN inject 0 "${SET[@]}" > "$WORK/fake.log" 2>&1 &
fake=$!
timeout 120 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --seed 4 --out "$WORK/a" "${SET[@]}" > "$WORK/actor.log" 2>&1 || { cat "$WORK/actor.log"; fail "actor"; }
wait $fake || { cat "$WORK/fake.log"; fail "fake sensor"; }
injected=$(awk '/injected/ { print $2 }' "$WORK/fake.log")
rejected=$(json "$WORK/a/summary.json" rejected_samples)
echo "injected $injected, rejected $rejected"
[ "$injected" -gt 0 ] || fail "nothing injected"
[ "$rejected" = "$injected" ] || { grep -c rejected "$WORK/actor.log"; fail "rejected $rejected != injected $injected"; }
grep -q "out of range" "$WORK/actor.log" || fail "no index rejection logged"
grep -q "needs" "$WORK/actor.log" || fail "no length rejection logged"
grep -q "is off the" "$WORK/actor.log" || fail "no position rejection logged"
grep -q "duplicate" "$WORK/actor.log" || fail "no duplicate rejection logged"
"$BIN/mapcomm-simulate" "$SCENARIO" --framework as --seed 4 --out "$WORK/clean" "${SET[@]}" > /dev/null
cmp "$WORK/a/estimate.csv" "$WORK/clean/estimate.csv" || fail "estimate differs from the clean run"
[ "$(json "$WORK/a/summary.json" accumulated_cost)" = "$(json "$WORK/clean/summary.json" accumulated_cost)" ] || fail "cost"
