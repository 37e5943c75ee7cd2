# Shared by the command-line tests (source it): $swz from the first argument, a temporary folder $tmp
# removed on exit, and pass / fail counters. End a test with `report NAME`.
set -u
swz="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { passes=$((passes + 1)); }
report() {
  echo "$1: $passes passed, $failures failed"
  [ "$failures" -eq 0 ]
}
