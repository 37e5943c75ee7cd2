// SPDX-License-Identifier: BSD-3-Clause
#include "cli/io/stop_signals.h"

#include <csignal>

namespace swz::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler may only touch lock-free atomics");
struct sigaction g_previous_int, g_previous_term;

extern "C" void OnStopSignal(int signal_number) {
  g_signal.store(signal_number);
  g_stop.store(true);
}

}  // namespace

StopSignals::StopSignals() {
  g_stop.store(false);
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

const std::atomic<bool>& StopSignals::flag() const {
  return g_stop;
}
int StopSignals::signal_number() const {
  return g_signal.load();
}

void StopSignals::Request(int signal_number) {
  g_signal.store(signal_number);
  g_stop.store(true);
}

}  // namespace swz::cli
