# Shared set-up for the system tests: paths, a private folder, a DDS domain of its own.
set -euo pipefail
BUILD=$(cd "$1" && pwd)
BIN=$BUILD/bin
TBIN=$BUILD/tests/bin
WORK=$(mktemp -d /tmp/mapcomm-system.XXXXXX)
trap '[ -n "${KEEP:-}" ] || rm -rf "$WORK"' EXIT
SCENARIO=$("$TBIN/mapcomm-write-tiny-scenario" "$WORK/tiny")
# Each test takes a domain from its process id, so tests running in parallel do not meet.
DOMAIN=$(( 30 + $$ % 190 ))
export MAPCOMM_DDS_DOMAIN=$DOMAIN
fail() { echo "FAIL: $*" >&2; exit 1; }
json() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }
