# The live view (mapcomm-run --view PORT): a bad or busy port stops the run before it starts;
# during a two-process Mars run, headless Chromium renders the page (screenshot) and the page's
# step counter advances, as does /status.json. Skips (77) only if chromium is not installed.
# KEEP_SCREENSHOT=FILE keeps the screenshot (docs/images).
source "$(dirname "$0")/common.sh"
SOURCE=$(cd "$(dirname "$0")/../.." && pwd)
MARS=$SOURCE/scenarios/mars/scenario.yaml
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
[ -n "$CHROMIUM" ] || skip "chromium is not installed (scripts/install-deps installs it)"

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
browser() {  # browser ARGS... URL: one headless Chromium with a fresh profile
  local profile
  profile=$(mktemp -d "$WORK/chromium.XXXXXX")
  timeout 60 "$CHROMIUM" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync --user-data-dir="$profile" \
    --window-size=1100,720 --virtual-time-budget=2000 "$@" 2> "$profile.log"
}
status_step() { curl -sf "http://127.0.0.1:$PORT/status.json" | python3 -c 'import json,sys; print(json.load(sys.stdin)["step"])'; }
dom_step() {  # the page's step counter ("N / max") after its script has run
  browser --dump-dom "http://127.0.0.1:$PORT/" | sed -n 's/.*id="step">\([0-9][0-9]*\) \/.*/\1/p' | head -n 1
}

# Bad input: out of range, and in use. Neither run starts (no Sensor log, no results).
set +e
out=$("$BIN/mapcomm-run" "$MARS" --framework as --out "$WORK/bad" --view 70000 2>&1); rc=$?
set -e
[ "$rc" = 2 ] || fail "--view 70000: exit $rc, expected 2"
grep -q -- "--view" <<< "$out" || fail "--view 70000: the message does not name --view: $out"
BUSY=$(free_port)
python3 -c 'import socket, sys, time; s = socket.socket(); s.bind(("127.0.0.1", int(sys.argv[1]))); s.listen(1); time.sleep(60)' "$BUSY" &
HOLDER=$!
for _ in $(seq 50); do ss -ltn | grep -q ":$BUSY " && break; sleep 0.1; done
set +e
out=$("$BIN/mapcomm-run" "$MARS" --framework as --out "$WORK/busy" --view "$BUSY" 2>&1); rc=$?
set -e
kill "$HOLDER"; wait "$HOLDER" 2>/dev/null || true
[ "$rc" = 2 ] || fail "--view on a busy port: exit $rc, expected 2"
grep -q -- "--view $BUSY" <<< "$out" || fail "busy port: the message does not name --view: $out"
[ ! -e "$WORK/busy/sensor.log" ] && [ ! -e "$WORK/busy/summary.json" ] || fail "busy port: the run started anyway"
echo "bad ports refused: $out"

# A run slowed to 400 ms per step (75 s at most), so that the browser sees it while it runs, even
# on a busy machine; it is stopped (SIGTERM) once the browser has looked.
PORT=$(free_port)
"$BIN/mapcomm-run" "$MARS" --framework as --seed 1 --out "$WORK/live" --view "$PORT" --view-step-ms 400 > "$WORK/run.log" 2>&1 &
RUN=$!
for _ in $(seq 300); do status_step > /dev/null 2>&1 && break; sleep 0.1; done
first_status=$(status_step) || fail "no /status.json on port $PORT"
sleep 1
second_status=$(status_step) || fail "/status.json went away during the run"
[ "$second_status" -gt "$first_status" ] || fail "status.json's step did not advance ($first_status, then $second_status)"
curl -sf -o "$WORK/map.png" "http://127.0.0.1:$PORT/map.png" || fail "no /map.png"
[ "$(head -c 8 "$WORK/map.png" | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] || fail "/map.png is not a PNG"

browser --screenshot="$WORK/screenshot.png" "http://127.0.0.1:$PORT/" > /dev/null
[ -s "$WORK/screenshot.png" ] || fail "chromium wrote no screenshot"
[ "$(stat -c %s "$WORK/screenshot.png")" -gt 20000 ] || fail "the screenshot is almost empty ($(stat -c %s "$WORK/screenshot.png") bytes)"
first_dom=$(dom_step)
second_dom=$(dom_step)
echo "status.json step $first_status then $second_status; the page's counter $first_dom then $second_dom"
[ -n "$first_dom" ] && [ -n "$second_dom" ] || fail "the page shows no step counter (did its script run?)"
[ "$second_dom" -gt "$first_dom" ] || fail "the page's step counter did not advance ($first_dom, then $second_dom)"
[ -n "${KEEP_SCREENSHOT:-}" ] && cp "$WORK/screenshot.png" "$KEEP_SCREENSHOT"

kill -TERM "$RUN"
set +e
wait "$RUN"; rc=$?
set -e
[ "$rc" = 0 ] || [ "$rc" = 130 ] || fail "the run with --view ended with exit $rc: $(cat "$WORK/run.log")"
for f in summary.json report.html run.json final_map.png; do [ -s "$WORK/live/$f" ] || fail "$f missing after the run"; done
echo "PASS: live view rendered in chromium, counter advanced"
