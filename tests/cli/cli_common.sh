# SPDX-License-Identifier: BSD-3-Clause
# Shared by the command-line tests (source it): $swz from the first argument, then tests/cli/test_lib.sh (a
# temporary folder $tmp removed on exit; fail / pass / check counters). End a test with `report NAME`.
set -u
swz="$1"
# 1 in the checked build (tests/CMakeLists.txt sets SWZ_CHECKED_BUILD when SWZ_SANITIZE or Debug): the tests
# that say so take a coarser grid there (docs/reliability.md, "The checked build's samples").
checked_build="${SWZ_CHECKED_BUILD:-0}"
source "$(dirname "${BASH_SOURCE[0]}")/test_lib.sh"
report() {
  echo "$1: $passes passed, $failures failed"
  [ "$failures" -eq 0 ]
}
