# mapcomm-replay: a two-process run's folder becomes a GIF (and an MP4 when ffmpeg is there)
# with at least one frame per 10 steps; a folder with a missing or foreign file is refused
# with a message naming that file.
source "$(dirname "$0")/common.sh"
"$BIN/mapcomm-run" "$SCENARIO" --framework as --seed 3 --out "$WORK/run" > "$WORK/run.log" 2>&1 || fail "run: $(cat "$WORK/run.log")"
steps=$(json "$WORK/run/summary.json" steps)

"$BIN/mapcomm-replay" "$WORK/run" --out "$WORK/replay.gif" --every 10 --fps 5 > "$WORK/replay.log" || fail "replay: $(cat "$WORK/replay.log")"
grep -q "mapcomm-replay: step $steps/$steps" "$WORK/replay.log" || fail "no progress up to step $steps: $(cat "$WORK/replay.log")"
[ "$(head -c 6 "$WORK/replay.gif")" = GIF89a ] || fail "replay.gif is not a GIF89a file"
# Image descriptors (0x2c after a graphics control block's terminator) count the frames.
frames=$(python3 -c '
import sys
data = open(sys.argv[1], "rb").read()
print(data.count(b"\x00\x2c\x00\x00\x00\x00"))' "$WORK/replay.gif")
needed=$(( (steps + 9) / 10 + 5 ))  # one per 10 steps, and the last one held for a second (5 frames)
[ "$frames" -ge "$needed" ] || fail "$frames frames for $steps steps, expected at least $needed"
echo "GIF: $frames frames for $steps steps"

if command -v ffprobe > /dev/null; then
  "$BIN/mapcomm-replay" "$WORK/run" --out "$WORK/replay.mp4" > /dev/null || fail "mp4 replay failed"
  counted=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$WORK/replay.mp4")
  [ "$counted" -ge $(( steps / 2 )) ] || fail "mp4: $counted frames for $steps steps"
  echo "MP4: $counted frames"
fi

expect_refusal() {  # expect_refusal WHAT FOLDER FILE-NAMED
  set +e
  out=$("$BIN/mapcomm-replay" "$2" --out "$WORK/bad.gif" 2>&1); rc=$?
  set -e
  [ "$rc" = 2 ] || fail "$1: exit $rc, expected 2"
  grep -q "$3" <<< "$out" || fail "$1: the message does not name $3: $out"
  echo "$1 refused: $out"
}
cp -r "$WORK/run" "$WORK/no-source" && rm "$WORK/no-source/run.json"
expect_refusal "no run.json" "$WORK/no-source" "run.json"
cp -r "$WORK/run" "$WORK/no-steps" && rm "$WORK/no-steps/steps.csv"
expect_refusal "no steps.csv" "$WORK/no-steps" "steps.csv"
cp -r "$WORK/run" "$WORK/no-summary" && rm "$WORK/no-summary/summary.json"
expect_refusal "no summary.json" "$WORK/no-summary" "summary.json"
cp -r "$WORK/run" "$WORK/old" && sed -i 's|"mapcomm-run/1"|"mapcomm-run/0"|' "$WORK/old/run.json"
expect_refusal "another version's run.json" "$WORK/old" "run.json"
cp -r "$WORK/run" "$WORK/edited" && sed -i '4s/^2,[0-9]*,/2,999,/' "$WORK/edited/steps.csv"
expect_refusal "steps that the re-simulation does not reproduce" "$WORK/edited" "steps.csv"
echo "PASS: replay written and bad folders refused"
