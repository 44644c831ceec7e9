# The surviving side waits --peer-timeout, and an Actor that went on uninformed takes its Sensor
# back when it returns:
#  1. a Sensor stopped (SIGSTOP) for 3 s, within --peer-timeout 10: the run equals the
#     uninterrupted one and both programs exit 0 (before: the Actor gave up after channel.timeout
#     and the Sensor exited 3);
#  2. a Sensor stopped for longer than --peer-timeout 1: the Actor goes on uninformed, takes the
#     Sensor back after SIGCONT, and reports the steps without it in sensor_gaps;
#  3. a Sensor killed and resumed after the Actor gave up on it: likewise.
# In 2 and 3 the Actor's steps last 100 ms (--view-step-ms) so that it is still running then.
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/resume_common.sh"
baseline as
baseline asw
stall_for() {  # stall_for PID SECONDS: once the program under `timeout` PID has stopped itself, continue it after SECONDS
  local program
  for _ in $(seq 1500); do
    program=$(pgrep -P $1) && [[ $(ps -o stat= -p $program) == T* ]] && break
    sleep 0.02
  done
  [[ $(ps -o stat= -p $program) == T* ]] || fail "the Sensor never reached its stall point"
  sleep $2
  kill -CONT $program
}
# A step of the Actor informed after its first sensor gap: the Sensor was taken back.
informed_after_gap() {
  python3 - "$1" <<'PY'
import csv, json, sys
folder = sys.argv[1]
gaps = json.load(open(folder + "/summary.json"))["sensor_gaps"]
rows = list(csv.DictReader(open(folder + "/steps.csv")))
assert gaps, "no sensor gap reported"
after = [int(r["step"]) for r in rows if int(r["step"]) > gaps[0][1] and r["exchange"] == "1"]
assert after, "no abstraction applied after the gap %s" % gaps
gap_steps = {s for a, b in gaps for s in range(a, b + 1)}
assert not any(int(r["step"]) in gap_steps and r["exchange"] == "1" for r in rows), "an informed step inside a gap"
print("gaps %s, then informed again from step %d" % (gaps, after[0]))
PY
}

# 1. A short stall.
out=$WORK/short; mkdir -p "$out"
MAPCOMM_TEST_STALL=sent:8 timeout 120 "$BIN/mapcomm-sensor" $(args short as --peer-timeout 10) --out "$out/s" > "$out/sensor.log" 2>&1 &
sensor=$!
timeout 120 "$BIN/mapcomm-actor" $(args short as --peer-timeout 10) --out "$out/a" > "$out/actor.log" 2>&1 &
actor=$!
stall_for $sensor 3
wait $actor || { cat "$out/actor.log"; fail "short stall: the Actor failed"; }
wait $sensor || { cat "$out/sensor.log"; fail "short stall: the Sensor failed (exit 3: it lost its Actor?)"; }
same_as_baseline "$out" as || fail "short stall: the run differs from the uninterrupted one"
[ "$(json "$out/a/summary.json" sensor_timeouts)" = 1 ] || fail "short stall: expected one sensor timeout (3 s > channel.timeout)"
echo "short stall: identical to the uninterrupted run, both exited 0"

# 2. A long stall, in AS and in ASW (where the Sensor's last abstraction named a later exchange
#    that the Actor, which never got it, does not keep).
for f in as asw; do
  out=$WORK/long-$f; mkdir -p "$out"
  MAPCOMM_TEST_STALL=sent:$(answered_step $f 3) timeout 120 "$BIN/mapcomm-sensor" $(args long-$f $f --peer-timeout 10) \
    --out "$out/s" > "$out/sensor.log" 2>&1 &
  sensor=$!
  timeout 120 "$BIN/mapcomm-actor" $(args long-$f $f --peer-timeout 1) --view "$(free_port)" --view-step-ms 100 --out "$out/a" \
    > "$out/actor.log" 2>&1 &
  actor=$!
  stall_for $sensor 2.5
  wait $actor || { cat "$out/actor.log"; fail "long stall $f: the Actor failed"; }
  wait $sensor || { cat "$out/sensor.log"; fail "long stall $f: the Sensor failed"; }
  informed_after_gap "$out/a" || { cat "$out/actor.log"; fail "long stall $f: the Actor did not take its Sensor back"; }
  grep -q "the Sensor is back" "$out/actor.log" || fail "long stall $f: no log line for the Sensor's return"
  [ "$(json "$out/a/summary.json" sensor_timeouts)" = 1 ] || fail "long stall $f: expected one sensor timeout"
done

# 3. A restart after the Actor gave up.
out=$WORK/restart; mkdir -p "$out"
timeout 120 "$BIN/mapcomm-actor" $(args restart as --peer-timeout 1) --view "$(free_port)" --view-step-ms 100 --out "$out/a" > "$out/actor.log" 2>&1 &
actor=$!
set +e
MAPCOMM_TEST_CRASH=step:8 timeout 120 "$BIN/mapcomm-sensor" $(args restart as) --out "$out/s" > "$out/sensor-1.log" 2>&1
rc=$?
set -e
[ $rc = 137 ] || fail "restart: the Sensor exited $rc, not killed"
sleep 2
timeout 120 "$BIN/mapcomm-sensor" $(args restart as) --resume --out "$out/s" > "$out/sensor-2.log" 2>&1 || { cat "$out/sensor-2.log"; fail "restart: the resumed Sensor failed"; }
wait $actor || { cat "$out/actor.log"; fail "restart: the Actor failed"; }
informed_after_gap "$out/a" || { cat "$out/actor.log"; fail "restart: the Actor did not take its Sensor back"; }
