// SPDX-License-Identifier: BSD-3-Clause
#include "cli/sweep/study_options.h"

#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>

#include "cli/commands.h"
#include "cli/sweep/sweep_mpi.h"
#include "swz/error.h"
#include "swz/thread_limits.h"

namespace swz::cli {

void AddStudyOptions(CLI::App* cmd, StudyArguments* args, const StudyOptionWords& words) {
  cmd->add_option("spec", args->spec, words.spec)->required();
  cmd->add_option("--out", args->out_dir, std::string("Output folder (") + words.out_files + ")")
      ->capture_default_str();
  cmd->add_option(
      "--threads", args->threads,
      "Designs computed at once on rank 0, each on one thread (0: all cores) [default: all cores; 1 "
      "under mpirun with several ranks]");
  cmd->add_flag("--resume", args->resume,
                std::string("Continue the ") + words.study +
                    " in --out (an error when it has no journal); the default resumes a matching journal "
                    "anyway");
  cmd->add_flag("--fresh", args->fresh, "Discard the journal in --out and start over");
  cmd->add_flag("--yes", args->yes, "Load meshes estimated above 2 million triangles (about 2 GB)");
  cmd->add_option(words.max_new_flag, args->max_new,
                  "Compute at most this many new designs, then stop (exit 3; rerun to resume)")
      ->capture_default_str();
  AddVerbosityFlags(cmd, &args->verbosity);
}

void CheckStudyArguments(const StudyArguments& args, const StudyOptionWords& words) {
  if (args.out_dir.empty()) throw InputError("--out: folder name is empty");
  if (args.threads != -1) CheckThreadCount(args.threads, "--threads");
  if (args.max_new < 0)
    throw InputError(std::string(words.max_new_flag) + ": must be 0 (no limit) or positive");
  if (args.resume && args.fresh) throw InputError("--resume and --fresh exclude each other");
}

namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};

extern "C" void OnStudyInterrupt(int signal_number) {
  g_signal = signal_number;
  g_interrupted = true;
  std::signal(signal_number, SIG_DFL);  // a second Ctrl-C (or SIGTERM) stops at once
}

}  // namespace

const std::atomic<bool>* StudyStopSignals::Flag() {
  return &g_interrupted;
}

void StudyStopSignals::Install() {
  sigint_ignored_ = std::signal(SIGINT, OnStudyInterrupt) == SIG_IGN;
  if (sigint_ignored_) std::signal(SIGINT, SIG_IGN);
  sigterm_ignored_ = std::signal(SIGTERM, OnStudyInterrupt) == SIG_IGN;
  if (sigterm_ignored_) std::signal(SIGTERM, SIG_IGN);
}

void StudyStopSignals::Restore() {
  std::signal(SIGINT, sigint_ignored_ ? SIG_IGN : SIG_DFL);
  std::signal(SIGTERM, sigterm_ignored_ ? SIG_IGN : SIG_DFL);
}

bool StudyStopSignals::Interrupted() {
  return g_interrupted;
}

int StudyStopSignals::StoppedExitCode() {
  return g_interrupted ? 128 + g_signal : 3;
}

study::StudyRunOptions StudyRunOptionsOf(const StudyArguments& args, const char* command, int threads,
                                         study::StudyProgress* progress, MpiSession* mpi) {
  study::StudyRunOptions options;
  options.out_dir = args.out_dir;
  options.command = command;
  options.spec_argument = args.spec;
  options.threads = threads;
  options.mode = args.fresh ? study::JournalMode::kFresh
                            : (args.resume ? study::JournalMode::kResume : study::JournalMode::kAuto);
  options.max_new = args.max_new;
  options.stop = StudyStopSignals::Flag();
  options.progress = progress;
  options.notes = &std::cerr;
  options.remote = [mpi](const study::PayloadFn* payload) { return mpi->remote(payload); };
  options.ranks = mpi->size();
  return options;
}

}  // namespace swz::cli
