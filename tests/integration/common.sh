# Shared set-up for the system tests: paths, a private folder, a DDS domain of its own, the skip
# helpers (tests/support/skip.sh).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../support/skip.sh"
BUILD=$(cd "$1" && pwd)
BIN=$BUILD/bin
TBIN=$BUILD/tests/bin
WORK=$(mktemp -d /tmp/mapcomm-system.XXXXXX)
trap '[ -n "${KEEP:-}" ] || rm -rf "$WORK"' EXIT
SCENARIO=$("$TBIN/mapcomm-write-tiny-scenario" "$WORK/tiny")
# Each test claims a DDS domain of its own (the lock files mapcomm-run uses too), so tests running
# in parallel never share one; the lock is released when the test's shell exits.
for i in $(seq 0 218); do
  DOMAIN=$(( 1 + ($$ + i) % 219 ))
  exec {DOMAIN_LOCK}> "/tmp/mapcomm-domain-$DOMAIN.lock"
  flock -n $DOMAIN_LOCK && break
  exec {DOMAIN_LOCK}>&-
done
export MAPCOMM_DDS_DOMAIN=$DOMAIN
fail() { echo "FAIL: $*" >&2; exit 1; }
json() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }
# capture_run NAME SEED [mapcomm-run flags...]: an AS run of $SCENARIO into $WORK/NAME while dumpcap
# captures this test's DDS ports on lo into $WORK/NAME.pcap (needs root and dumpcap).
capture_run() {
  local name=$1 seed=$2 first=$(( 7400 + 250 * DOMAIN ))
  shift 2
  dumpcap -q -i lo -f "udp portrange $first-$(( first + 249 ))" -P -w "$WORK/$name.pcap" > "$WORK/$name.dumpcap.log" 2>&1 &
  local pid=$!
  for _ in $(seq 50); do [ -s "$WORK/$name.pcap" ] && break; sleep 0.1; done
  [ -s "$WORK/$name.pcap" ] || { cat "$WORK/$name.dumpcap.log"; fail "dumpcap did not start"; }
  timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework as --seed "$seed" --out "$WORK/$name" "$@" > "$WORK/$name.log" ||
    { kill -INT $pid; cat "$WORK/$name.log"; fail "$name run"; }
  sleep 0.5
  kill -INT $pid
  wait $pid || true
}
