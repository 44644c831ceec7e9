# Shared set-up for the system tests: paths, a private folder, a DDS domain of its own.
set -euo pipefail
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
