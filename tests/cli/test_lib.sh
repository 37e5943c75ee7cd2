# SPDX-License-Identifier: BSD-3-Clause
# Shared by the command-line test scripts (source it): a temporary folder removed on exit, and counters.
#   fail WHAT / pass          count one check
#   check WHAT CONDITION      evaluates CONDITION (a shell expression) and counts it
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { passes=$((passes + 1)); }
check() { if eval "$2"; then pass; else fail "$1"; fi; }
