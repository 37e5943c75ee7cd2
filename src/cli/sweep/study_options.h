// SPDX-License-Identifier: BSD-3-Clause
// The command line shared by the design studies, `swz sweep` and `swz optimize`: the spec, the output
// folder, threads, resume / fresh, the cap on new designs, --yes and the verbosity flags.
#pragma once

#include <string>

#include "cli/io/progress.h"

namespace CLI {
class App;
}

namespace swz::cli {

struct StudyArguments {
  std::string spec;
  std::string out_dir;
  int threads = -1;  // -1: all cores on a single rank, 1 on rank 0 of a multi-rank job
  bool resume = false;
  bool fresh = false;
  int max_new = 0;      ///< --max-designs / --max-evaluations: new designs at most (0: no limit)
  bool yes = false;     ///< --yes: load large meshes
  Verbosity verbosity;  ///< --quiet, --verbose, --progress (rank 0 alone prints)
};

/// What a command calls its spec, its folder's files, itself and its cap.
struct StudyOptionWords {
  const char* spec;          ///< e.g. "Sweep specification (JSON)"
  const char* out_files;     ///< e.g. "journal.jsonl, designs.csv, curves.csv, summary.json"
  const char* study;         ///< e.g. "sweep"
  const char* max_new_flag;  ///< e.g. "--max-designs"
};

/// Registers the options on `cmd`, filling `args` (whose out_dir is the default folder).
void AddStudyOptions(CLI::App* cmd, StudyArguments* args, const StudyOptionWords& words);

/// The checks that need no file: --out not empty, --threads, the cap not negative, --resume without
/// --fresh. @throws InputError.
void CheckStudyArguments(const StudyArguments& args, const StudyOptionWords& words);

}  // namespace swz::cli
