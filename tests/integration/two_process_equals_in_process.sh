# The two-process DDS run and the core's in-process loop give the same template sequence,
# cost and bits for the same seed, in AS, FI and ASW, and in AS with the other planner and
# decoder settings (planner.ties: cost-to-go, decoder: kalman-sparse).
source "$(dirname "$0")/common.sh"
for f in as fi asw as-other; do
  framework=${f%-other}
  sets=()
  [ "$f" = as-other ] && sets=(--set planner.ties=cost-to-go --set decoder=kalman-sparse)
  timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework $framework --seed 5 "${sets[@]}" --out "$WORK/dds-$f" > "$WORK/run-$f.log" || { cat "$WORK/run-$f.log"; fail "mapcomm-run $f"; }
  "$BIN/mapcomm-simulate" "$SCENARIO" --framework $framework --seed 5 "${sets[@]}" --out "$WORK/sim-$f" > /dev/null
  # step, positions, theta, k, bits, cdr_bytes, packed_bytes
  diff <(cut -d, -f1-12,17,18 "$WORK/dds-$f/steps.csv") <(cut -d, -f1-12,17,18 "$WORK/sim-$f/steps.csv") || fail "$f: steps differ"
  for key in accumulated_cost bits_total cdr_bytes_total messages exchanges reached_goal; do
    a=$(json "$WORK/dds-$f/summary.json" $key); b=$(json "$WORK/sim-$f/summary.json" $key)
    [ "$a" = "$b" ] || fail "$f: $key differs: dds $a, in-process $b"
  done
  cmp "$WORK/dds-$f/estimate.csv" "$WORK/sim-$f/estimate.csv" || fail "$f: final estimates differ"
  [ "$(json "$WORK/dds-$f/summary.json" reached_goal)" = "True" ] || fail "$f: goal not reached"
  echo "$f: identical ($(json "$WORK/dds-$f/summary.json" messages) messages, $(json "$WORK/dds-$f/summary.json" bits_total) bits)"
done
