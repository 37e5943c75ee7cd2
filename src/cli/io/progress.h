// SPDX-License-Identifier: BSD-3-Clause
// Progress of long work (swz run, swz boundary, swz sweep) on standard error, never on standard output:
// the workers count the items they finish (lock-free), one printer thread rewrites a single line a few
// times a second (fraction done, items done / total, elapsed, time left from the rate so far). Shown on a
// terminal by default; on a pipe or file only with --progress (then one line per second, each ended by a
// newline, so that a log or a script can read them); never with --quiet.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace swz::cli {

/// What a command says on standard error besides its errors: --quiet, --verbose, --progress.
struct Verbosity {
  bool quiet = false;     ///< Nothing but errors (and the table, when it goes to standard output).
  bool verbose = false;   ///< Stage timings and details too, on standard error.
  bool progress = false;  ///< The progress line even when standard error is not a terminal.
};

/// How progress is shown.
enum class ProgressMode {
  kOff,       ///< Nothing (--quiet, or standard error not a terminal without --progress).
  kTerminal,  ///< One line rewritten in place (carriage return), cleared when a stage ends.
  kLines,     ///< A line a second, each ended by a newline, and the stage's last one (--progress).
};

/// kOff with --quiet; kLines with --progress on a non-terminal; kTerminal on a terminal; else kOff.
ProgressMode ChooseProgressMode(const Verbosity& verbosity, bool stderr_is_terminal);
/// ChooseProgressMode for the process's standard error (isatty).
ProgressMode ChooseProgressMode(const Verbosity& verbosity);

/// "0.4 s", "12 s", "4 min 05 s", "3 h 02 min".
std::string ProgressDuration(double seconds);

/// One progress line, without line end: "swz run: slices 42.0 % (1240/2951 slices), 12 s elapsed, 17 s
/// left". `done_before` items were done before the stage's clock started (a resumed run's): the rate,
/// hence the time left, counts only the others; "? left" until one of those is done.
std::string ProgressText(const std::string& command, const std::string& stage, const std::string& unit,
                         long done, long total, long done_before, double elapsed_s);

/// A progress line for one stage at a time. Add is thread-safe and lock-free (call it from the workers);
/// the other members are for the thread that owns the reporter.
class Progress {
 public:
  /// `command` heads every line ("swz run"); `out` is standard error but for tests.
  Progress(ProgressMode mode, std::string command, std::FILE* out = stderr);
  ~Progress();  ///< Ends the stage in progress (Finish).
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Starts a stage of `total` items ("slices", "designs"), `done_before` of them already done; ends the
  /// previous stage (Finish) first. Restarts the clock.
  void Start(const std::string& stage, long total, const std::string& unit, long done_before = 0);
  /// `n` more items done (any thread).
  void Add(long n = 1) { done_.fetch_add(n, std::memory_order_relaxed); }
  /// The items done, as a total (any thread).
  void Set(long done) { done_.store(done, std::memory_order_relaxed); }
  /// Ends the stage: kLines prints its last line (100 % when every item is done), kTerminal clears the
  /// line. Nothing when no stage is in progress.
  void Finish();
  /// Writes `text` (whole lines) to the reporter's stream without garbling the line in progress.
  void Say(const std::string& text);
  bool enabled() const { return mode_ != ProgressMode::kOff; }

 private:
  void PrinterLoop();
  void PrintLocked(bool last);  // with mutex_ held

  const ProgressMode mode_;
  const std::string command_;
  std::FILE* const out_;
  std::atomic<long> done_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool running_ = false;  ///< A stage is in progress.
  bool quit_ = false;
  std::string stage_, unit_;
  long total_ = 0, done_before_ = 0;
  std::chrono::steady_clock::time_point start_;
  size_t shown_ = 0;  ///< Characters of the line on the terminal now (0: none).
  std::thread printer_;
};

}  // namespace swz::cli
