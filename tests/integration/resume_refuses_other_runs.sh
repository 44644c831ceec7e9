# --resume refuses a journal of another run (seed, scenario, framework, role) or a file that is
# not a journal, with a message and exit 2, and resumes a torn journal from its last whole
# record (with the uninterrupted result). --peer-timeout out of range is refused, naming the flag.
source "$(dirname "$0")/common.sh"
expect_refusal() {  # expect_refusal WHAT PATTERN COMMAND...
  local what=$1 pattern=$2; shift 2
  set +e
  timeout 60 "$@" > "$WORK/refused.log" 2>&1
  local rc=$?
  set -e
  [ $rc = 2 ] || { cat "$WORK/refused.log"; fail "$what: exit $rc, expected 2"; }
  grep -q -- "$pattern" "$WORK/refused.log" || { cat "$WORK/refused.log"; fail "$what: no message matching '$pattern'"; }
  echo "$what: refused ($(grep -m1 -- "$pattern" "$WORK/refused.log"))"
}
u=(--scenario "$SCENARIO" --framework u --seed 5)
u6=(--scenario "$SCENARIO" --framework u --seed 6)
timeout 60 "$BIN/mapcomm-actor" "${u[@]}" --out "$WORK/base" > /dev/null 2>&1 || fail "uninterrupted U run"
set +e
MAPCOMM_TEST_CRASH=step:20 timeout 60 "$BIN/mapcomm-actor" "${u[@]}" --out "$WORK/torn" > /dev/null 2>&1
rc=$?
set -e
[ $rc = 137 ] || fail "the crash point did not kill the Actor (exit $rc)"
cp "$WORK/torn/actor.journal" "$WORK/whole.journal"
truncate -s -3 "$WORK/torn/actor.journal"  # the last step record loses its last bytes
expect_refusal "another seed" "seed differs (journal 5, this run 6)" "$BIN/mapcomm-actor" "${u6[@]}" --resume --out "$WORK/torn"
expect_refusal "another scenario" "scenario (hash" "$BIN/mapcomm-actor" "${u[@]}" --set actor.noise_variance=2e-3 --resume --out "$WORK/torn"
expect_refusal "another framework" "framework differs" "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --seed 5 --resume --out "$WORK/torn"
mkdir -p "$WORK/swapped" && cp "$WORK/whole.journal" "$WORK/swapped/sensor.journal"
expect_refusal "the Actor's journal for a Sensor" "role differs" "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --framework as --seed 5 --resume --out "$WORK/swapped"
mkdir -p "$WORK/garbage" && echo "step,actor_row" > "$WORK/garbage/actor.journal"
expect_refusal "not a journal" "not a mapcomm journal" "$BIN/mapcomm-actor" "${u[@]}" --resume --out "$WORK/garbage"
# The torn journal resumes from its last whole record.
timeout 60 "$BIN/mapcomm-actor" "${u[@]}" --resume --out "$WORK/torn" > "$WORK/torn.log" 2>&1 || { cat "$WORK/torn.log"; fail "resume of a torn journal"; }
grep -q "dropped a torn last record" "$WORK/torn.log" || fail "the torn record was not reported"
grep -q "replayed 19 steps" "$WORK/torn.log" || { cat "$WORK/torn.log"; fail "expected the 19 whole step records (0..18) before the torn one"; }
diff <(cut -d, -f1-12,16-18 "$WORK/base/steps.csv") <(cut -d, -f1-12,16-18 "$WORK/torn/steps.csv") > /dev/null || fail "torn: steps differ"
cmp "$WORK/base/estimate.csv" "$WORK/torn/estimate.csv" || fail "torn: final estimates differ"
echo "torn journal: resumed from its last whole record, identical to the uninterrupted run"
# --peer-timeout out of range.
expect_refusal "actor --peer-timeout 0" "--peer-timeout must be in 1..3600" "$BIN/mapcomm-actor" "${u[@]}" --peer-timeout 0 --out "$WORK/x"
expect_refusal "sensor --peer-timeout 4000" "--peer-timeout must be in 1..3600" "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --peer-timeout 4000 --out "$WORK/x"
expect_refusal "mapcomm-run --peer-timeout 0" "--peer-timeout must be in 1..3600" "$BIN/mapcomm-run" "$SCENARIO" --peer-timeout 0 --out "$WORK/x"
expect_refusal "mapcomm-run --peer-timeout 0.5" "--peer-timeout must be in 1..3600 seconds, got 0.5" "$BIN/mapcomm-run" "$SCENARIO" --peer-timeout 0.5 --out "$WORK/x"
expect_refusal "mapcomm-run --resume without journals" "no journal" "$BIN/mapcomm-run" "$SCENARIO" --resume --out "$WORK/empty"
