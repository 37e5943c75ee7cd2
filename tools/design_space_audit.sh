#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The long version of ctest DesignSpace.* (tests/search/design_space_test.cpp, issue 38): many random
# designs of robots/sweep_lhs200.json's ranges (and each range's ends, and a = 0.25 m) in random working
# modes, a block of slices each, searched alone and together: every bracket within the tolerance or a
# documented cap, every witness failing under the pointwise oracle, sampled disks holding, every row
# read back by the resume check. Prints the summary line (worst bracket) that docs/reliability.md quotes.
# Usage: tools/design_space_audit.sh [BUILD_DIR] [RANDOM_DESIGNS] [SLICES] [SEED]
#   (run from the repository root; defaults: build 200 8 2017)
set -euo pipefail
build=${1:-build}
export SWZ_DESIGN_SPACE_RANDOM=${2:-200} SWZ_DESIGN_SPACE_SLICES=${3:-8} SWZ_DESIGN_SPACE_SEED=${4:-2017}
start=$(date +%s)
"$build/tests/swz_tests" --gtest_filter='DesignSpace.*' --gtest_brief=1
echo "design_space_audit: $SWZ_DESIGN_SPACE_RANDOM random designs, $SWZ_DESIGN_SPACE_SLICES slices each," \
  "seed $SWZ_DESIGN_SPACE_SEED: $(($(date +%s) - start)) s"
