# Malformed, inconsistent and foreign abstraction samples from a test publisher are rejected (or
# ignored as duplicates / other sessions) and counted, never crash the Actor and never corrupt
# its estimate: the run equals a clean one.
source "$(dirname "$0")/common.sh"
SET=(--set "templates=$(cd "$(dirname "$0")/../.." && pwd)/scenarios/templates/sensor7x7-10.txt" --set "sensor.window=[7, 7]")
timeout 120 "$TBIN/mapcomm-fake-sensor" "$SCENARIO" 4 $DOMAIN inject 0 "${SET[@]}" > "$WORK/fake.log" 2>&1 &
fake=$!
timeout 120 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --seed 4 --out "$WORK/a" "${SET[@]}" > "$WORK/actor.log" 2>&1 || { cat "$WORK/actor.log"; fail "actor"; }
wait $fake || { cat "$WORK/fake.log"; fail "fake sensor"; }
count() { awk -v k="$1" '$1 == k { print $2 }' "$WORK/fake.log"; }
echo "injected: rejectable $(count rejectable), duplicates $(count duplicates), foreign $(count foreign)"
echo "counted:  rejected $(json "$WORK/a/summary.json" rejected_samples), duplicates $(json "$WORK/a/summary.json" duplicate_samples), foreign $(json "$WORK/a/summary.json" foreign_samples)"
[ "$(count rejectable)" -gt 0 ] || fail "nothing injected"
[ "$(json "$WORK/a/summary.json" rejected_samples)" = "$(count rejectable)" ] || { grep rejected "$WORK/actor.log"; fail "rejected count"; }
[ "$(json "$WORK/a/summary.json" duplicate_samples)" = "$(count duplicates)" ] || fail "duplicate count"
[ "$(json "$WORK/a/summary.json" foreign_samples)" = "$(count foreign)" ] || fail "foreign count"
grep -q "out of range" "$WORK/actor.log" || fail "no index rejection logged"
grep -q "needs" "$WORK/actor.log" || fail "no length rejection logged"
grep -q "future step" "$WORK/actor.log" || fail "no future-step rejection logged"
"$BIN/mapcomm-simulate" "$SCENARIO" --framework as --seed 4 --out "$WORK/clean" "${SET[@]}" > /dev/null
cmp "$WORK/a/estimate.csv" "$WORK/clean/estimate.csv" || fail "estimate differs from the clean run"
[ "$(json "$WORK/a/summary.json" accumulated_cost)" = "$(json "$WORK/clean/summary.json" accumulated_cost)" ] || fail "cost"
echo "every injected sample was refused and counted; the run equals the clean one"
