# The lean protocol under random loss: in a private network namespace whose loopback drops 20 %
# and then 50 % of all UDP datagrams at random (nftables), the two programs end with exactly the
# loss-free result (steps, templates, bits, cost, final estimate), because the Actor resends its
# plan, the Sensor resends its stored abstraction, and the mirror counts only acknowledged ones.
# Skipped (exit 77) with the reason when the machine does not allow it; under CI=true that fails.
source "$(dirname "$0")/common.sh"
[ "$(id -u)" = 0 ] || skip_without_rights "needs root for a private network namespace"
for tool in unshare nft ip; do command -v $tool > /dev/null || skip_without_rights "needs $tool"; done
"$BIN/mapcomm-simulate" "$SCENARIO" --framework as --seed 3 --out "$WORK/ref" > /dev/null
# Discovery on a lossy link: the default profile announces a participant once (and every 10 s);
# at 50 % loss that can miss the 30 s handshake. This test is about the run, so it announces more
# often (config/dds/README.md, "Lossy links"); everything else is the default profile.
SOURCE=$(cd "$(dirname "$0")/../.." && pwd)
sed -e 's|<count>1</count>|<count>20</count>|' -e 's|<sec>10</sec>|<sec>1</sec>|' \
  "$SOURCE/config/dds/loopback.xml" > "$WORK/lossy.xml"
grep -q '<count>20</count>' "$WORK/lossy.xml" || fail "could not derive the lossy-link profile"
export MAPCOMM_DDS_PROFILE=$WORK/lossy.xml
for loss in 20 50; do
  # Inside the namespace: loopback up, then drop LOSS % of UDP datagrams on input, at random.
  timeout 240 unshare -n bash -c "
    ip link set lo up
    nft add table inet lossy && nft add chain inet lossy input '{ type filter hook input priority 0; }' &&
    nft add rule inet lossy input meta l4proto udp numgen random mod 100 lt $loss counter drop
    '$BIN/mapcomm-run' '$SCENARIO' --framework as --seed 3 --out '$WORK/loss$loss' --timeout 200 --handshake-timeout 120 --set channel.timeout=10
    rc=\$?
    nft list table inet lossy > '$WORK/loss$loss.nft'
    exit \$rc" > "$WORK/run$loss.log" 2>&1 || { cat "$WORK/run$loss.log"; fail "run at $loss % loss"; }
  dropped=$(grep -o 'packets [0-9]*' "$WORK/loss$loss.nft" | awk '{ print $2 }')
  [ "${dropped:-0}" -gt 0 ] || fail "nothing was dropped at $loss %"
  diff <(cut -d, -f1-12 "$WORK/loss$loss/steps.csv") <(cut -d, -f1-12 "$WORK/ref/steps.csv") || fail "steps differ at $loss % loss"
  cmp "$WORK/loss$loss/estimate.csv" "$WORK/ref/estimate.csv" || fail "final estimate differs at $loss % loss"
  [ "$(json "$WORK/loss$loss/summary.json" accumulated_cost)" = "$(json "$WORK/ref/summary.json" accumulated_cost)" ] || fail "cost at $loss %"
  [ "$(json "$WORK/loss$loss/summary.json" sensor_timeouts)" = 0 ] || fail "timeouts at $loss %"
  echo "$loss % loss: $dropped datagrams dropped, $(json "$WORK/loss$loss/summary.json" plan_resends) plans resent; same result as loss-free"
done
