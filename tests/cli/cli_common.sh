# SPDX-License-Identifier: BSD-3-Clause
# Shared by the command-line tests (source it): $swz from the first argument, then tests/cli/test_lib.sh (a
# temporary folder $tmp removed on exit; fail / pass / check counters). End a test with `report NAME`.
set -u
swz="$1"
source "$(dirname "${BASH_SOURCE[0]}")/test_lib.sh"
report() {
  echo "$1: $passes passed, $failures failed"
  [ "$failures" -eq 0 ]
}
