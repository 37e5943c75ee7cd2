// SPDX-License-Identifier: BSD-3-Clause
#include "cli/run/run_outputs.h"

#include <filesystem>

#include "cli/run/run_state.h"
#include "swz/error.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies

std::vector<NamedFile> RunFolderFiles(const std::string& out_dir) {
  namespace fs = std::filesystem;
  const fs::path out(out_dir);
  std::vector<NamedFile> files;
  for (const char* name : {"summary.json", kPartialSummaryFile, kPartialStateFile, kPartialTableFile,
                           "cross_check_disagreements.csv", ".swz.lock"}) {
    files.push_back({(out / name).string(), "a file the run writes in " + out_dir});
  }
  return files;
}

void CheckRunOutputs(const RunArguments& args, const std::vector<NamedFile>& inputs) {
  std::error_code ec;
  if (std::filesystem::exists(args.out_dir, ec) && !std::filesystem::is_directory(args.out_dir, ec))
    throw InputError("--out: " + args.out_dir + " is a file, not a folder");
  if (args.csv == "-") return;
  const std::string option = args.csv.empty() ? "--out" : "--csv";
  const std::string table =
      args.csv.empty() ? (std::filesystem::path(args.out_dir) / "slices.csv").string() : args.csv;
  CheckOutputTarget(option, table);
  RefuseSameFile(option, table, inputs);
  RefuseSameFile(option, table, RunFolderFiles(args.out_dir));
}

}  // namespace swz::cli
