# Bad DDS-Security files are refused before any DDS entity exists, with exit 2 and the file named:
# a missing file, an expired certificate, permissions that name another subject, a folder that
# does not exist; by mapcomm-actor, mapcomm-sensor and mapcomm-run.
source "$(dirname "$0")/common.sh"
SOURCE=$(cd "$(dirname "$0")/../.." && pwd)
"$SOURCE/scripts/make-security" "$WORK/good" > /dev/null || fail "make-security"
variant() { rm -rf "$WORK/$1"; cp -a "$WORK/good" "$WORK/$1"; }
expect_refused() {  # program folder file-in-message words-in-message
  local program=$1 dir=$2 file=$3 words=$4 rc
  set +e
  case $program in
    mapcomm-run) timeout 60 "$BIN/mapcomm-run" "$SCENARIO" --out "$WORK/out" --security "$dir" > "$WORK/log" 2>&1 ;;
    *) timeout 60 "$BIN/$program" --scenario "$SCENARIO" --out "$WORK/out" --handshake-timeout 2 --security "$dir" > "$WORK/log" 2>&1 ;;
  esac
  rc=$?
  set -e
  [ $rc = 2 ] || { cat "$WORK/log"; fail "$program --security $dir: exit $rc, expected 2"; }
  grep -qF -- "$file" "$WORK/log" || { cat "$WORK/log"; fail "$program: the message does not name $file"; }
  grep -qF -- "$words" "$WORK/log" || { cat "$WORK/log"; fail "$program: the message does not say '$words'"; }
  echo "$program: $(grep -m1 -F -- "$file" "$WORK/log")"
}
variant missing; rm "$WORK/missing/sensor.key"
expect_refused mapcomm-sensor "$WORK/missing" "$WORK/missing/sensor.key" "missing"
expect_refused mapcomm-run "$WORK/missing" "$WORK/missing/sensor.key" "missing"
variant expired; rm "$WORK/expired/actor.pem" "$WORK/expired/actor.key"
"$SOURCE/scripts/make-security" "$WORK/expired" --not-before 20200101000000Z --not-after 20210101000000Z > /dev/null
expect_refused mapcomm-actor "$WORK/expired" "$WORK/expired/actor.pem" "has expired"
expect_refused mapcomm-run "$WORK/expired" "$WORK/expired/actor.pem" "has expired"
variant swapped; cp "$WORK/good/permissions-sensor.p7s" "$WORK/swapped/permissions-actor.p7s"
expect_refused mapcomm-actor "$WORK/swapped" "$WORK/swapped/permissions-actor.p7s" "no grant names the subject"
expect_refused mapcomm-actor "$WORK/nowhere" "$WORK/nowhere" "not a folder"
# The environment variable names the folder as well as the flag does.
set +e
MAPCOMM_DDS_SECURITY="$WORK/missing" timeout 60 "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --out "$WORK/out" > "$WORK/log" 2>&1
rc=$?
set -e
[ $rc = 2 ] && grep -qF "$WORK/missing/sensor.key" "$WORK/log" || { cat "$WORK/log"; fail "MAPCOMM_DDS_SECURITY: exit $rc"; }
# make-security itself: errors name the file and exit 1.
variant foreign; cp "$WORK/good/actor.pem" "$WORK/foreign/sensor.pem"
set +e; "$SOURCE/scripts/make-security" "$WORK/foreign" > "$WORK/log" 2>&1; rc=$?; set -e
[ $rc = 1 ] && grep -qF "$WORK/foreign/sensor.key is not the key of $WORK/foreign/sensor.pem" "$WORK/log" ||
  { cat "$WORK/log"; fail "make-security on a mixed folder: exit $rc"; }
# make-security is idempotent: a second run keeps every file as it is.
before=$(cd "$WORK/good" && sha256sum -- *)
"$SOURCE/scripts/make-security" "$WORK/good" > /dev/null || fail "make-security on a complete folder"
[ "$(cd "$WORK/good" && sha256sum -- *)" = "$before" ] || fail "make-security changed a complete folder"
# A document signed by another CA is an error, not silently kept.
variant resigned
"$SOURCE/scripts/make-security" "$WORK/other" > /dev/null
cp "$WORK/other/governance.p7s" "$WORK/resigned/governance.p7s"
set +e; "$SOURCE/scripts/make-security" "$WORK/resigned" > "$WORK/log" 2>&1; rc=$?; set -e
[ $rc = 1 ] && grep -qF "$WORK/resigned/governance.p7s is not signed by" "$WORK/log" ||
  { cat "$WORK/log"; fail "make-security kept a governance of another CA: exit $rc"; }
echo "bad files refused with exit 2, each naming its file; make-security idempotent"
