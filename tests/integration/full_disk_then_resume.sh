# A full disk after the input was accepted is a failure of the machine, not bad input: the
# program exits 6 with an error line naming the file and the system's reason, mapcomm-run reports
# it by name (exit 6), and once there is room `--resume` writes the outputs from the journals,
# which were complete: exit 0 and the uninterrupted run's results. For the Actor alone, the Sensor
# alone and both under mapcomm-run.
# The full disk is a tmpfs with room for the journals (their size in the uninterrupted run) and one
# page more, mounted in a mount namespace of this test's own (unshare -m), so that nothing leaks.
# Skipped (exit 77) with the reason where that is not allowed.
if [ -z "${MAPCOMM_OWN_MOUNTS:-}" ]; then
  if [ "$(id -u)" != 0 ]; then echo "SKIP: needs root to mount a tmpfs"; exit 77; fi
  if ! unshare -m true 2> /dev/null; then echo "SKIP: cannot create a mount namespace here"; exit 77; fi
  MAPCOMM_OWN_MOUNTS=1 exec unshare -m --propagation private bash "$0" "$@"
fi
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/resume_common.sh"
DISK=$WORK/disk
mkdir -p "$DISK"
trap 'umount "$DISK" 2> /dev/null || true; [ -n "${KEEP:-}" ] || rm -rf "$WORK"' EXIT
pages() { echo $(( ($(stat -c %s "$1") + 4095) / 4096 )); }  # tmpfs allocates 4 KiB pages
# full_disk PAGES: an empty tmpfs of PAGES pages at $DISK.
full_disk() {
  umount "$DISK" 2> /dev/null || true
  mount -t tmpfs -o size=$(( $1 * 4096 )) tmpfs "$DISK" || fail "cannot mount a tmpfs of $1 pages"
}
room() { mount -o remount,size=64m "$DISK" || fail "cannot enlarge the tmpfs"; }
# machine_failed LOG PROGRAM: the program's error line says that the machine failed, why, and what to do.
machine_failed() {
  grep -q "^$2: error: the machine failed: $DISK/.*No space left on device.*--resume" "$1" ||
    { cat "$1"; fail "$2: no error line naming the full disk and --resume"; }
}

baseline as
# Every run's --session has 7 characters like the baseline's "base-as": the journals (which hold
# it) then have the baseline's sizes.
A_PAGES=$(pages "$WORK/base-as/a/actor.journal")
S_PAGES=$(pages "$WORK/base-as/s/sensor.journal")

# The Actor: its journal fits, its outputs (steps.csv and more) do not.
full_disk $(( A_PAGES + 1 ))
timeout 120 "$BIN/mapcomm-sensor" $(args full-aa as) --out "$WORK/a-full/s" > "$WORK/a-full.sensor.log" 2>&1 &
s=$!
rc=0
timeout 120 "$BIN/mapcomm-actor" $(args full-aa as) --out "$DISK/a" > "$WORK/a-full.actor.log" 2>&1 || rc=$?
wait $s || { cat "$WORK/a-full.sensor.log"; fail "the Sensor of the Actor on a full disk"; }
[ $rc = 6 ] || { cat "$WORK/a-full.actor.log"; fail "the Actor on a full disk: exit $rc, expected 6"; }
machine_failed "$WORK/a-full.actor.log" mapcomm-actor
[ ! -e "$DISK/a/summary.json" ] || fail "the Actor wrote summary.json on a full disk"
room
timeout 60 "$BIN/mapcomm-actor" $(args full-aa as) --out "$DISK/a" --resume > "$WORK/a-resumed.log" 2>&1 ||
  { cat "$WORK/a-resumed.log"; fail "the Actor's --resume once there is room"; }
grep -q "^mapcomm-actor: done" "$WORK/a-resumed.log" || fail "the resumed Actor does not say done"
same_results "$WORK/base-as/a" "$WORK/base-as/s" "$DISK/a" "$WORK/a-full/s" || fail "the Actor's results after the full disk differ"

# The Sensor: its journal fits, its sensor_steps.csv does not.
full_disk $(( S_PAGES + 1 ))
timeout 120 "$BIN/mapcomm-sensor" $(args full-ss as) --out "$DISK/s" > "$WORK/s-full.sensor.log" 2>&1 &
s=$!
timeout 120 "$BIN/mapcomm-actor" $(args full-ss as) --out "$WORK/s-full/a" > "$WORK/s-full.actor.log" 2>&1 ||
  { cat "$WORK/s-full.actor.log"; fail "the Actor of the Sensor on a full disk"; }
rc=0
wait $s || rc=$?
[ $rc = 6 ] || { cat "$WORK/s-full.sensor.log"; fail "the Sensor on a full disk: exit $rc, expected 6"; }
machine_failed "$WORK/s-full.sensor.log" mapcomm-sensor
[ ! -e "$DISK/s/sensor_summary.json" ] || fail "the Sensor wrote sensor_summary.json on a full disk"
room
timeout 60 "$BIN/mapcomm-sensor" $(args full-ss as) --out "$DISK/s" --resume > "$WORK/s-resumed.log" 2>&1 ||
  { cat "$WORK/s-resumed.log"; fail "the Sensor's --resume once there is room"; }
grep -q "^mapcomm-sensor: done (resumed after the Actor's farewell)" "$WORK/s-resumed.log" || fail "the resumed Sensor does not say done"
same_results "$WORK/base-as/a" "$WORK/base-as/s" "$WORK/s-full/a" "$DISK/s" || fail "the Sensor's results after the full disk differ"

# Both under mapcomm-run, in one folder on the full disk (room for both journals, the two logs and
# one page): mapcomm-run exits 6 and names the failure; its --resume finishes the run.
full_disk $(( A_PAGES + S_PAGES + 3 ))
rc=0
timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed $SEED --session full-rr --log-level error --out "$DISK/run" > "$WORK/run.log" 2>&1 || rc=$?
cat "$WORK/run.log"
[ $rc = 6 ] || fail "mapcomm-run on a full disk: exit $rc, expected 6"
grep -q "^  actor (exit 6, the machine failed)" "$WORK/run.log" || fail "mapcomm-run does not name the Actor's failure"
grep -q "^mapcomm-run: error: the machine failed in a program .*--resume" "$WORK/run.log" || fail "mapcomm-run says nothing of the machine or --resume"
room
timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed $SEED --session full-rr --log-level error --out "$DISK/run" --resume > "$WORK/run-resumed.log" 2>&1 ||
  { cat "$WORK/run-resumed.log"; fail "mapcomm-run --resume once there is room"; }
# Each program's line is from this run's part of its log, not the failed run's error line before it.
grep -q "^  actor (exit 0): mapcomm-actor: done" "$WORK/run-resumed.log" || { cat "$WORK/run-resumed.log"; fail "the resumed Actor's line"; }
same_results "$WORK/base-as/a" "$WORK/base-as/s" "$DISK/run" "$DISK/run" || fail "mapcomm-run's results after the full disk differ"
echo "full disk: the Actor, the Sensor and mapcomm-run exit 6 naming it; --resume with room writes the uninterrupted results"
