# Three pairs on ONE DDS domain, with no session names: two pairs run the same scenario and seed,
# the third another seed. Each Actor pairs with exactly one Sensor (the handshake's nonces), no
# sample crosses pairs, and every result equals its solo in-process run.
source "$(dirname "$0")/common.sh"
# Several pairs on one domain need the profile that announces to more participant ids.
export MAPCOMM_DDS_PROFILE=$(cd "$(dirname "$0")/../.." && pwd)/config/dds/loopback-shared.xml
SEEDS=(2 2 9)
pids=()
for i in 0 1 2; do
  timeout 120 "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --framework as --seed ${SEEDS[$i]} --out "$WORK/s$i" > "$WORK/sensor$i.log" 2>&1 &
  pids+=($!)
done
for i in 0 1 2; do
  timeout 120 "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --seed ${SEEDS[$i]} --out "$WORK/a$i" > "$WORK/actor$i.log" 2>&1 &
  pids+=($!)
done
for p in "${pids[@]}"; do wait $p || { cat "$WORK"/*.log; fail "a program failed"; }; done
for seed in 2 9; do "$BIN/mapcomm-simulate" "$SCENARIO" --framework as --seed $seed --out "$WORK/ref$seed" > /dev/null; done
for i in 0 1 2; do
  ref=$WORK/ref${SEEDS[$i]}
  diff <(cut -d, -f1-12 "$WORK/a$i/steps.csv") <(cut -d, -f1-12 "$ref/steps.csv") || fail "pair $i: steps differ from its solo run"
  cmp "$WORK/a$i/estimate.csv" "$ref/estimate.csv" || fail "pair $i: estimate differs"
  [ "$(json "$WORK/a$i/summary.json" sensor_seed)" = "${SEEDS[$i]}" ] || fail "pair $i: paired with a Sensor of another seed"
  [ "$(json "$WORK/a$i/summary.json" sensor_timeouts)" = 0 ] || fail "pair $i: timeouts"
  [ "$(json "$WORK/a$i/summary.json" rejected_samples)" = 0 ] || fail "pair $i: rejected samples (cross-talk)"
done
# Every Sensor served exactly one Actor: its abstractions are one Actor's messages.
sent=$(for i in 0 1 2; do json "$WORK/s$i/sensor_summary.json" messages_sent; done | sort | tr '\n' ' ')
got=$(for i in 0 1 2; do json "$WORK/a$i/summary.json" messages; done | sort | tr '\n' ' ')
[ "$sent" = "$got" ] || fail "Sensors sent [$sent], Actors applied [$got]"
echo "3 pairs on domain $DOMAIN: each equals its solo run; foreign samples dropped per Actor:" \
  $(for i in 0 1 2; do json "$WORK/a$i/summary.json" foreign_samples; done)
# Two mapcomm-run on one domain: each draws its own session name, so its pair gets a DDS
# partition of its own and not even a foreign sample reaches it.
for i in 0 1; do
  timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed 2 --domain $DOMAIN --out "$WORK/run$i" > "$WORK/run$i.log" 2>&1 &
  pids[$i]=$!
done
for i in 0 1; do wait ${pids[$i]} || { cat "$WORK/run$i.log"; fail "mapcomm-run $i"; }; done
for i in 0 1; do
  cmp "$WORK/run$i/estimate.csv" "$WORK/ref2/estimate.csv" || fail "mapcomm-run $i: estimate differs from the solo run"
  [ "$(json "$WORK/run$i/summary.json" foreign_samples)" = 0 ] || fail "mapcomm-run $i: foreign samples reached it"
done
echo "2 mapcomm-run on domain $DOMAIN: each equals its solo run, no foreign sample"
