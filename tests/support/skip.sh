# The shell tests' skip helpers (sourced by tests/integration/common.sh and the other shell tests).
# skip REASON: this test cannot run on this machine: says why and exits 77 (ctest: skipped).
# skip_without_rights REASON: the same for a test that needs root, network namespaces or capture
#   rights, which CI has. Under CI=true it fails instead (exit 1): a CI that lost those rights must
#   be noticed, not pass with the test silently skipped.
skip() { echo "SKIP: $*"; exit 77; }
skip_without_rights() {
  if [ "${CI:-}" = true ]; then
    echo "FAIL: CI=true, and this test would be skipped: $*" >&2
    exit 1
  fi
  skip "$*"
}
