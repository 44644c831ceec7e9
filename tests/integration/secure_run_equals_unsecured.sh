# A run with DDS-Security (authentication, access control, encrypted data topics; files made by
# scripts/make-security) gives exactly the result of the in-process loop, as an unsecured run
# does (two_process_equals_in_process.sh): same steps, templates, bits, cost and final estimate.
source "$(dirname "$0")/common.sh"
SOURCE=$(cd "$(dirname "$0")/../.." && pwd)
"$SOURCE/scripts/make-security" "$WORK/sec" > "$WORK/make.log" || { cat "$WORK/make.log"; fail "make-security"; }
timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed 5 --out "$WORK/dds" --security "$WORK/sec" > "$WORK/run.log" ||
  { cat "$WORK/run.log" "$WORK/dds/actor.log" "$WORK/dds/sensor.log"; fail "secured mapcomm-run"; }
"$BIN/mapcomm-simulate" "$SCENARIO" --framework as --seed 5 --out "$WORK/sim" > /dev/null
diff <(cut -d, -f1-12 "$WORK/dds/steps.csv") <(cut -d, -f1-12 "$WORK/sim/steps.csv") || fail "steps differ"
for key in accumulated_cost bits_total cdr_bytes_total messages reached_goal; do
  a=$(json "$WORK/dds/summary.json" $key); b=$(json "$WORK/sim/summary.json" $key)
  [ "$a" = "$b" ] || fail "$key differs: secured $a, in-process $b"
done
cmp "$WORK/dds/estimate.csv" "$WORK/sim/estimate.csv" || fail "final estimates differ"
[ "$(json "$WORK/dds/summary.json" messages)" -gt 0 ] || fail "no abstraction was exchanged"
# The same folder through the environment variable, with the programs started one by one and
# without a session name (the default partition).
export MAPCOMM_DDS_SECURITY="$WORK/sec"
timeout 120 "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --framework as --seed 5 --out "$WORK/env" > "$WORK/sensor-env.log" 2>&1 &
sensor=$!
timeout 120 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --seed 5 --out "$WORK/env" > "$WORK/actor-env.log" 2>&1 ||
  { cat "$WORK/actor-env.log"; fail "actor with MAPCOMM_DDS_SECURITY"; }
wait $sensor || { cat "$WORK/sensor-env.log"; fail "sensor with MAPCOMM_DDS_SECURITY"; }
diff <(cut -d, -f1-12 "$WORK/env/steps.csv") <(cut -d, -f1-12 "$WORK/sim/steps.csv") || fail "env: steps differ"
echo "secured run identical to the in-process run ($(json "$WORK/dds/summary.json" messages) messages), by flag and by environment"
