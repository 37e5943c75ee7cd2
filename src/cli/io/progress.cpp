// SPDX-License-Identifier: BSD-3-Clause
#include "cli/io/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <utility>

namespace swz::cli {
namespace {

/// How often the terminal line is rewritten, and the least time between two lines in kLines mode (a
/// line is also written every kLinesQuietS seconds when nothing finished, so that a log shows it lives).
constexpr std::chrono::milliseconds kTick{250};
constexpr double kLinesEveryS = 1.0;
constexpr double kLinesQuietS = 10.0;
/// The terminal line appears only for work longer than this.
constexpr double kTerminalDelayS = 0.5;

}  // namespace

ProgressMode ChooseProgressMode(const Verbosity& verbosity, bool stderr_is_terminal) {
  if (verbosity.quiet) return ProgressMode::kOff;
  if (stderr_is_terminal) return ProgressMode::kTerminal;
  return verbosity.progress ? ProgressMode::kLines : ProgressMode::kOff;
}

ProgressMode ChooseProgressMode(const Verbosity& verbosity) {
  return ChooseProgressMode(verbosity, ::isatty(STDERR_FILENO) == 1);
}

std::string ProgressDuration(double seconds) {
  char text[48];
  seconds = std::max(0.0, seconds);
  if (seconds < 10) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else if (seconds < 120) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else if (seconds < 7200) {
    const long s = static_cast<long>(seconds + 0.5);
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    const long m = static_cast<long>(seconds / 60 + 0.5);
    std::snprintf(text, sizeof text, "%ld h %02ld min", m / 60, m % 60);
  }
  return text;
}

std::string ProgressText(const std::string& command, const std::string& stage, const std::string& unit,
                         long done, long total, long done_before, double elapsed_s) {
  done = std::clamp(done, 0L, std::max(total, 0L));
  const double percent = total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
  const long here = done - std::min(done, done_before);
  std::string left = "? left";
  if (done >= total) {
    left = "0 s left";
  } else if (here > 0 && elapsed_s > 0) {
    left =
        ProgressDuration(elapsed_s * static_cast<double>(total - done) / static_cast<double>(here)) + " left";
  }
  char head[96];
  // Floored to a tenth, so that 100.0 % means every item (not 99.96 % rounded up).
  std::snprintf(head, sizeof head, "%.1f %% (%ld/%ld ",
                static_cast<double>(static_cast<long>(percent * 10)) / 10, done, total);
  return command + ": " + stage + " " + head + unit + "), " + ProgressDuration(elapsed_s) + " elapsed, " +
         left;
}

Progress::Progress(ProgressMode mode, std::string command, std::FILE* out)
    : mode_(mode), command_(std::move(command)), out_(out) {
  if (mode_ != ProgressMode::kOff) printer_ = std::thread([this]() { PrinterLoop(); });
}

Progress::~Progress() {
  Finish();
  if (printer_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    printer_.join();
  }
}

void Progress::Start(const std::string& stage, long total, const std::string& unit, long done_before) {
  Finish();
  std::lock_guard<std::mutex> lock(mutex_);
  stage_ = stage;
  unit_ = unit;
  total_ = total;
  done_before_ = done_before;
  done_.store(done_before, std::memory_order_relaxed);
  start_ = std::chrono::steady_clock::now();
  running_ = true;
}

void Progress::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!running_) return;
  PrintLocked(true);
  running_ = false;
}

void Progress::Say(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == ProgressMode::kTerminal && shown_ > 0) {
    std::fprintf(out_, "\r%*s\r", static_cast<int>(shown_), "");
    shown_ = 0;
  }
  std::fputs(text.c_str(), out_);
  std::fflush(out_);
}

void Progress::PrintLocked(bool last) {
  if (mode_ == ProgressMode::kOff) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (mode_ == ProgressMode::kTerminal) {
    if (last) {
      if (shown_ > 0) std::fprintf(out_, "\r%*s\r", static_cast<int>(shown_), "");
      shown_ = 0;
    } else {
      std::string text = ProgressText(command_, stage_, unit_, done_.load(), total_, done_before_, elapsed);
      // Cut to the terminal's width: a line that wraps cannot be rewritten in place.
      struct winsize size {};
      if (::ioctl(::fileno(out_), TIOCGWINSZ, &size) == 0 && size.ws_col > 1 && text.size() >= size.ws_col) {
        text.resize(size.ws_col - 1U);
      }
      // Padded over a longer line before it.
      std::fprintf(out_, "\r%s%*s", text.c_str(),
                   static_cast<int>(shown_ > text.size() ? shown_ - text.size() : 0), "");
      shown_ = std::max(shown_, text.size());
    }
  } else {
    const std::string text =
        ProgressText(command_, stage_, unit_, done_.load(), total_, done_before_, elapsed);
    std::fprintf(out_, "%s\n", text.c_str());
  }
  std::fflush(out_);
}

void Progress::PrinterLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  long last_done = -1;
  double last_line_s = 0;
  std::chrono::steady_clock::time_point stage_seen{};
  while (!quit_) {
    wake_.wait_for(lock, kTick, [this]() { return quit_; });
    if (quit_ || !running_) continue;
    if (stage_seen != start_) {  // a new stage: its own pacing
      stage_seen = start_;
      last_done = -1;
      last_line_s = 0;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (mode_ == ProgressMode::kTerminal) {
      if (elapsed >= kTerminalDelayS) PrintLocked(false);
    } else {
      const long done = done_.load();
      const double since = elapsed - last_line_s;
      if (since >= kLinesQuietS || (since >= kLinesEveryS && done != last_done)) {
        PrintLocked(false);
        last_done = done;
        last_line_s = elapsed;
      }
    }
  }
}

}  // namespace swz::cli
