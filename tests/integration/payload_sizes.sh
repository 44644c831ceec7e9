# Every abstraction's serialized payload is ceil(n / 8) bytes plus the fixed 16-byte header
# (4 encapsulation + 4 session + 4 step + 4 sequence length), n = k * n_m + n_a (FI: k * n_m).
source "$(dirname "$0")/common.sh"
for f in as fi; do
  timeout 120 "$BIN/mapcomm-run" "$SCENARIO" --framework $f --seed 2 --out "$WORK/$f" > /dev/null || fail "run $f"
  index=4; [ $f = fi ] && index=0
  awk -F, -v index_bits=$index 'NR > 1 && $8 != -1 {
      n = $9 * 12 + index_bits
      if ($10 != n) { print "step " $1 ": bits " $10 " != " n; bad = 1 }
      if ($12 != int((n + 7) / 8)) { print "step " $1 ": packed " $12 " != ceil(" n "/8)"; bad = 1 }
      if ($11 != $12 + 16) { print "step " $1 ": cdr_bytes " $11 " != packed_bytes + 16"; bad = 1 }
      count++ }
    END { if (count == 0) { print "no message"; bad = 1 } exit bad }' "$WORK/$f/steps.csv" || fail "$f sizes"
  total=$(awk -F, 'NR > 1 && $8 != -1 { s += $11 } END { print s }' "$WORK/$f/steps.csv")
  [ "$total" = "$(json "$WORK/$f/summary.json" cdr_bytes_total)" ] || fail "$f: cdr_bytes_total"
  echo "$f: sizes consistent, $total cdr bytes"
done
