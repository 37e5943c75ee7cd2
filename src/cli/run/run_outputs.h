// SPDX-License-Identifier: BSD-3-Clause
// The files `swz run` writes, checked before it computes (output_target.h): the table (--csv, or
// OUT/slices.csv) must not be a folder, one of the robot's files, or another file the run writes in OUT.
#pragma once

#include <string>
#include <vector>

#include "cli/run/run_arguments.h"
#include "study/output_target.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies

/// Every file a run writes in `out_dir` besides its table, finished or partial.
std::vector<NamedFile> RunFolderFiles(const std::string& out_dir);

/// Refuses (InputError naming --out or --csv and the path) an OUT that is not a folder, and a table path
/// that is a folder, one of `inputs` or one of RunFolderFiles. "-" (standard output) is always allowed.
void CheckRunOutputs(const RunArguments& args, const std::vector<NamedFile>& inputs);

}  // namespace swz::cli
