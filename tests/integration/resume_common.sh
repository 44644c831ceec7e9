# Helpers of the restart tests (sourced after common.sh): a pair of programs started by hand on
# the test's domain, one of them killed with SIGKILL and resumed from its journal, and the
# comparison with the uninterrupted run of the same test.
SEED=5
# Per run: its own --session, so that a lingering process of an earlier run never pairs with it.
args() {  # args NAME FRAMEWORK [extra flags...]
  local name=$1 f=$2; shift 2
  echo --scenario "$SCENARIO" --framework "$f" --seed $SEED --session "$name" --handshake-timeout 30 "$@"
}

# baseline FRAMEWORK: the uninterrupted pair, in $WORK/base-FRAMEWORK/{a,s}.
baseline() {
  local f=$1 out=$WORK/base-$1
  mkdir -p "$out"
  timeout 120 "$BIN/mapcomm-sensor" $(args base-$f $f) --out "$out/s" > "$out/sensor.log" 2>&1 &
  local s=$!
  timeout 120 "$BIN/mapcomm-actor" $(args base-$f $f) --out "$out/a" > "$out/actor.log" 2>&1 || { cat "$out/actor.log"; fail "baseline $f: actor"; }
  wait $s || { cat "$out/sensor.log"; fail "baseline $f: sensor"; }
  python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); sys.exit(0 if s["sensor_gaps"] == [] and s["reached_goal"] else 1)' \
    "$out/a/summary.json" || fail "baseline $f: a sensor gap, or the goal not reached"
}

# same_results BASE_ACTOR BASE_SENSOR RUN_ACTOR RUN_SENSOR: the run's Actor and Sensor results
# (folders) equal the uninterrupted run's, timings and counters of resends aside.
same_results() {
  local ba=$1 bs=$2 ra=$3 rs=$4
  # step, positions, goal, sensor position, theta, k, bits, cdr bytes, packed bytes, entered cost, exchange, interval
  diff <(cut -d, -f1-12,16-18 "$ba/steps.csv") <(cut -d, -f1-12,16-18 "$ra/steps.csv") > "$ra/steps.diff" ||
    { head -5 "$ra/steps.diff"; return 1; }
  python3 - "$ba/summary.json" "$ra/summary.json" <<'PY' || return 1
import json, sys
base, run = (json.load(open(f)) for f in sys.argv[1:3])
for key in ("steps", "reached_goal", "accumulated_cost", "bits_total", "cdr_bytes_total", "packed_bytes_total",
            "messages", "sensor_gaps"):
    if base[key] != run[key]:
        sys.exit("%s: %s uninterrupted, %s resumed" % (key, base[key], run[key]))
PY
  cmp -s "$ba/estimate.csv" "$ra/estimate.csv" || { echo "final estimates differ"; return 1; }
  # The Sensor's side: step, position, theta, packed and CDR bytes, J(theta) of every template.
  diff <(cut -d, -f1-6,8 "$bs/sensor_steps.csv") <(cut -d, -f1-6,8 "$rs/sensor_steps.csv") > "$ra/sensor.diff" ||
    { echo "sensor_steps.csv differs:"; head -5 "$ra/sensor.diff"; return 1; }
}
same_as_baseline() { same_results "$WORK/base-$2/a" "$WORK/base-$2/s" "$1/a" "$1/s"; }  # RUN_DIR FRAMEWORK

# kill_and_resume VICTIM FRAMEWORK POINT: runs the pair with MAPCOMM_TEST_CRASH=POINT for VICTIM
# (actor|sensor), checks it died of SIGKILL, resumes it with --resume (POINT "external:N": the
# test kills it itself, with kill -9, after its log shows step N), and compares with the baseline.
kill_and_resume() {
  local victim=$1 f=$2 point=$3 name="$1-$2-${3//:/-}"
  local out=$WORK/$name other
  mkdir -p "$out"
  [ "$victim" = actor ] && other=sensor || other=actor
  local crash=$point extra=()
  if [[ $point == external:* ]]; then
    crash=""
    extra=(--log-level debug)
    # An Actor's step takes a few ms: slowed to 30 ms a step (a live view nobody watches), the kill
    # lands within a few steps of the one named, not past the Sensor's horizon.
    [ "$victim" = actor ] && extra+=(--view "$(free_port)" --view-step-ms 30)
  fi
  timeout 120 "$BIN/mapcomm-$other" $(args $name $f) --out "$out/${other:0:1}" > "$out/$other.log" 2>&1 &
  local survivor=$!
  MAPCOMM_TEST_CRASH=$crash timeout 120 "$BIN/mapcomm-$victim" $(args $name $f) "${extra[@]}" --out "$out/${victim:0:1}" \
    > "$out/$victim-1.log" 2>&1 &
  local first=$!
  if [[ $point == external:* ]]; then
    local pattern
    [ "$victim" = actor ] && pattern="^mapcomm-actor: debug: step ${point#external:} " || pattern="^mapcomm-sensor: debug: answered step ${point#external:} "
    for _ in $(seq 600); do grep -q "$pattern" "$out/$victim-1.log" 2>/dev/null && break; sleep 0.02; done
    pkill -KILL -P $first 2>/dev/null || true  # the program, child of `timeout`
  fi
  set +e
  wait $first; local rc=$?
  set -e
  [ $rc = 137 ] || { cat "$out/$victim-1.log"; fail "$name: the first $victim exited $rc, not killed by SIGKILL"; }
  timeout 120 "$BIN/mapcomm-$victim" $(args $name $f) --resume --out "$out/${victim:0:1}" > "$out/$victim-2.log" 2>&1 ||
    { cat "$out/$victim-2.log"; fail "$name: the resumed $victim failed"; }
  grep -h "replayed" "$out/$victim-2.log" | sed "s/^/  $name: /"
  # A resume that ignored its journal and started again would end with the same results (the run
  # is deterministic): the number replayed must be the one the kill point implies.
  local replayed range
  replayed=$(replayed_count "$out/$victim-2.log")
  range=$(expected_replayed $victim $f "$point")
  [ -n "$replayed" ] && [ "$replayed" -ge "${range% *}" ] && [ "$replayed" -le "${range#* }" ] ||
    fail "$name: the resumed $victim replayed '${replayed}' from its journal, expected ${range/ / to }"
  wait $survivor || { cat "$out/$other.log"; fail "$name: the surviving $other failed"; }
  same_as_baseline "$out" $f || { tail -5 "$out/$victim-2.log"; fail "$name: the resumed run differs from the uninterrupted one"; }
  echo "$name: identical to the uninterrupted run ($(grep -c . "$out/a/steps.csv") steps.csv lines, $(grep -c . "$out/s/sensor_steps.csv") sensor_steps.csv lines)"
  IDENTICAL=$((IDENTICAL + 1))
}
IDENTICAL=0
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

# replayed_count LOG: how many steps (Actor) or answered plans (Sensor) a resumed program's log
# says it replayed from its journal.
replayed_count() { sed -n 's/.*: replayed \([0-9]*\) \(steps\|answered plans\); .*/\1/p' "$1"; }
# answered_through FRAMEWORK STEP: the baseline Sensor's answered plans for steps 0..STEP.
answered_through() { awk -F, -v s="$2" 'NR > 1 && $1 <= s' "$WORK/base-$1/s/sensor_steps.csv" | wc -l; }
# expected_replayed VICTIM FRAMEWORK POINT: "MIN MAX", what a program killed at POINT replays. The
# Actor journals a step after its exchange, past crash point step:N (steps 0..N-1 replayed); the
# Sensor journals an answered plan before crash points step:N and sent:N. A kill from outside
# (external:N) comes after the log line of step N, so at least through step N.
expected_replayed() {
  local victim=$1 f=$2 point=$3 n=${3##*:}
  local steps=$(( $(grep -c . "$WORK/base-$f/a/steps.csv") - 1 ))
  local answers=$(( $(grep -c . "$WORK/base-$f/s/sensor_steps.csv") - 1 ))
  case $victim:$point in
    *:handshake) echo "0 0" ;;
    actor:step:*) echo "$n $n" ;;
    actor:done) echo "$steps $steps" ;;
    actor:external:*) echo "$(( n + 1 )) $steps" ;;
    sensor:step:* | sensor:sent:*) echo "$(answered_through $f $n) $(answered_through $f $n)" ;;
    sensor:external:*) echo "$(answered_through $f $n) $answers" ;;
    *) fail "expected_replayed: no rule for $victim at $point" ;;
  esac
}

# Steps of a baseline: the last step of the Actor, the Sensor's answered steps (ASW: the exchanges).
last_actor_step() { tail -1 "$WORK/base-$1/a/steps.csv" | cut -d, -f1; }
answered_step() { sed -n "$(( $2 + 2 ))p" "$WORK/base-$1/s/sensor_steps.csv" | cut -d, -f1; }  # the Nth (0-based)
last_answered_step() { tail -1 "$WORK/base-$1/s/sensor_steps.csv" | cut -d, -f1; }
