# The two executables in two network namespaces joined by a veth pair that this test creates
# and removes, with the two-host profile (the one docker-compose.yml uses) and initial peers:
# the data really crosses the veth, and the result (steps and final estimate) equals the
# in-process one.
# Skipped (exit 77) with the reason when the machine does not allow it; under CI=true that fails.
source "$(dirname "$0")/common.sh"
SOURCE=$(cd "$(dirname "$0")/../.." && pwd)
[ "$(id -u)" = 0 ] || skip_without_rights "needs root to create network namespaces"
command -v ip > /dev/null || skip_without_rights "needs 'ip' (iproute2)"
A=mapcomm-a-$$; S=mapcomm-s-$$; VA=mcva$$; VS=mcvs$$
cleanup() { ip netns del $A 2>/dev/null || true; ip netns del $S 2>/dev/null || true; ip link del $VA 2>/dev/null || true; rm -rf "$WORK"; }
trap cleanup EXIT
if ! ip netns add $A 2>/dev/null || ! ip netns add $S 2>/dev/null; then skip_without_rights "cannot create network namespaces here"; fi
ip link add $VA type veth peer name $VS
ip link set $VA netns $A; ip link set $VS netns $S
NET=10.$(( 100 + $$ % 100 )).$(( $$ % 250 ))
ip -n $A addr add $NET.1/24 dev $VA; ip -n $S addr add $NET.2/24 dev $VS
for ns in $A $S; do ip -n $ns link set lo up; done
ip -n $A link set $VA up; ip -n $S link set $VS up
PROFILE=$SOURCE/config/dds/two-host.xml
timeout 120 ip netns exec $S "$BIN/mapcomm-sensor" --scenario "$SCENARIO" --framework as --seed 6 --out "$WORK/s" \
  --profile "$PROFILE" --peers $NET.1 > "$WORK/sensor.log" 2>&1 &
sensor=$!
timeout 120 ip netns exec $A "$BIN/mapcomm-actor" --scenario "$SCENARIO" --framework as --seed 6 --out "$WORK/a" \
  --profile "$PROFILE" --peers $NET.2 > "$WORK/actor.log" 2>&1 || { cat "$WORK/actor.log" "$WORK/sensor.log"; fail "actor"; }
wait $sensor || { cat "$WORK/sensor.log"; fail "sensor"; }
rx=$(ip -n $A -s link show $VA | awk '/RX:/ { getline; print $1 }')
"$BIN/mapcomm-simulate" "$SCENARIO" --framework as --seed 6 --out "$WORK/ref" > /dev/null
diff <(cut -d, -f1-12 "$WORK/a/steps.csv") <(cut -d, -f1-12 "$WORK/ref/steps.csv") || fail "steps differ from loopback"
cmp "$WORK/a/estimate.csv" "$WORK/ref/estimate.csv" || fail "the final estimate differs from the in-process one"
[ "$(json "$WORK/a/summary.json" messages)" -gt 0 ] || fail "no abstraction crossed the veth"
[ "$(json "$WORK/a/summary.json" sensor_timeouts)" = 0 ] || fail "timeouts across the veth"
echo "same result across the veth ($(json "$WORK/a/summary.json" messages) abstractions, $rx bytes received by the Actor's side)"
