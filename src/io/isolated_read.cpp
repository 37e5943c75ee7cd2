// SPDX-License-Identifier: BSD-3-Clause
#include "io/isolated_read.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <string>

#include "swz/error.h"

namespace swz {
namespace {

static_assert(sizeof(std::array<Eigen::Vector3d, 3>) == 9 * sizeof(double),
              "a triangle is sent as 9 doubles");

/// What the child sends first.
enum class ChildStatus : std::uint8_t { kTriangles = 1, kInputError = 2, kOtherError = 3 };

/// The most triangles a child may announce (a corrupted count is refused, not allocated).
constexpr std::uint64_t kMaxSentTriangles = std::uint64_t{1} << 32;

/// Writes all of `data` to `fd` (child side). False when the pipe is gone.
bool WriteAll(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// The child's whole life: read, send, leave without unwinding into the parent's code.
[[noreturn]] void RunChild(int fd, const std::function<TriangleSoup()>& read) {
#ifdef __linux__
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // dies with swz
#endif
  ::setenv("LIBC_FATAL_STDERR_", "1", 1);  // glibc's fatal messages to stderr (the scratch file), not the tty
  ChildStatus status = ChildStatus::kOtherError;
  std::string message;
  TriangleSoup soup;
  try {
    soup = read();
    status = ChildStatus::kTriangles;
  } catch (const InputError& e) {
    status = ChildStatus::kInputError;
    message = e.what();
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
    message = "unknown exception";
  }
  bool ok = WriteAll(fd, &status, sizeof status);
  if (status == ChildStatus::kTriangles) {
    const std::uint64_t n = soup.size();
    ok = ok && WriteAll(fd, &n, sizeof n) && WriteAll(fd, soup.data(), soup.size() * sizeof soup[0]);
  } else {
    const std::uint64_t n = message.size();
    ok = ok && WriteAll(fd, &n, sizeof n) && WriteAll(fd, message.data(), message.size());
  }
  ::close(fd);
  ::_exit(ok ? 0 : 3);
}

/// Reads from the child's pipe until `size` bytes or the end, waiting at most until `deadline`.
/// Returns the bytes read; sets *timed_out when the deadline came first.
std::size_t ReadUntil(int fd, void* data, std::size_t size, std::chrono::steady_clock::time_point deadline,
                      bool* timed_out) {
  char* p = static_cast<char*>(data);
  std::size_t done = 0;
  while (done < size) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      *timed_out = true;
      return done;
    }
    pollfd waiting{fd, POLLIN, 0};
    const int ready = ::poll(&waiting, 1, static_cast<int>(std::min<long long>(left.count(), 1 << 30)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;  // the deadline is checked above
    if (ready < 0) return done;
    const ssize_t n = ::read(fd, p + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return done;  // the end: the child closed the pipe or died
    done += static_cast<std::size_t>(n);
  }
  return done;
}

/// What the child wrote to its standard error, for the message: the first line naming an error (a
/// sanitizer's report, glibc's "free(): invalid pointer"), else the last line; "" when nothing.
std::string ChildStderrLine(std::FILE* err) {
  if (err == nullptr) return "";
  std::rewind(err);
  std::string text(1 << 16, '\0');
  text.resize(std::fread(text.data(), 1, text.size(), err));
  std::string first_error, last;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) continue;
    last = line;
    if (first_error.empty() &&
        (line.find("ERROR") != std::string::npos || line.find("error") != std::string::npos ||
         line.find("(): ") != std::string::npos)) {
      first_error = line;
    }
  }
  std::string line = first_error.empty() ? last : first_error;
  if (line.size() > 200) line.replace(200, std::string::npos, "...");
  return line;
}

std::string SignalName(int signal) {
  const char* abbreviation = sigabbrev_np(signal);
  return abbreviation ? std::string("SIG") + abbreviation : "signal " + std::to_string(signal);
}

}  // namespace

double MeshReadDeadline_s(std::uintmax_t bytes) {
  if (const char* text = std::getenv("SWZ_MESH_READ_TIMEOUT_S")) {
    char* end = nullptr;
    const double seconds = std::strtod(text, &end);
    if (end != text && *end == '\0' && std::isfinite(seconds) && seconds > 0) return seconds;
    throw InputError(std::string("SWZ_MESH_READ_TIMEOUT_S=\"") + text +
                     "\" is not a positive number of seconds");
  }
  return 20 + 2 * static_cast<double>(bytes) / 1e6;
}

TriangleSoup ReadTrianglesInChild(const std::string& path, const std::function<TriangleSoup()>& read,
                                  double deadline_s) {
  static std::mutex one_fork_at_a_time;
  const std::lock_guard<std::mutex> lock(one_fork_at_a_time);
  const auto refuse = [&path](const std::string& why) -> InputError {
    return InputError(path + ": cannot read mesh (" + why + ")");
  };
  int fds[2];
  if (::pipe(fds) != 0) throw refuse(std::string("no pipe for the mesh reader: ") + std::strerror(errno));
  // The child's standard error goes to a scratch file, so that what a dying reader prints (glibc's
  // "free(): invalid pointer", a sanitizer's report) ends up in the one-line message, not on swz's.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> child_stderr(std::tmpfile(), &std::fclose);
  const pid_t child = ::fork();
  if (child < 0) {
    const int error = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw refuse(std::string("cannot start the mesh reader: ") + std::strerror(error));
  }
  if (child == 0) {
    ::close(fds[0]);
    if (child_stderr) ::dup2(::fileno(child_stderr.get()), STDERR_FILENO);
    RunChild(fds[1], read);
  }
  ::close(fds[1]);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                             std::chrono::duration<double>(deadline_s));
  bool timed_out = false;
  ChildStatus status{};
  std::uint64_t count = 0;
  TriangleSoup soup;
  std::string message;
  bool complete = ReadUntil(fds[0], &status, sizeof status, deadline, &timed_out) == sizeof status &&
                  ReadUntil(fds[0], &count, sizeof count, deadline, &timed_out) == sizeof count;
  if (complete && status == ChildStatus::kTriangles && count <= kMaxSentTriangles) {
    soup.resize(count);
    const std::size_t bytes = soup.size() * sizeof soup[0];
    complete = ReadUntil(fds[0], soup.data(), bytes, deadline, &timed_out) == bytes;
  } else if (complete && status != ChildStatus::kTriangles && count <= (std::uint64_t{1} << 20)) {
    message.resize(count);
    complete = ReadUntil(fds[0], message.data(), message.size(), deadline, &timed_out) == message.size();
  } else {
    complete = false;
  }
  if (timed_out) ::kill(child, SIGKILL);
  ::close(fds[0]);
  int wait_status = 0;
  while (::waitpid(child, &wait_status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", deadline_s);
    throw refuse(std::string("the mesh reader did not finish in ") + seconds +
                 " s; SWZ_MESH_READ_TIMEOUT_S sets the limit");
  }
  const std::string said = ChildStderrLine(child_stderr.get());
  const std::string detail = said.empty() ? "" : ": " + said;
  if (WIFSIGNALED(wait_status)) {
    throw refuse("the mesh reader crashed: " + SignalName(WTERMSIG(wait_status)) + detail);
  }
  if (!WIFEXITED(wait_status) || WEXITSTATUS(wait_status) != 0 || !complete) {
    throw refuse("the mesh reader failed" +
                 (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) != 0
                      ? " with exit code " + std::to_string(WEXITSTATUS(wait_status))
                      : std::string()) +
                 detail);
  }
  if (status == ChildStatus::kInputError) throw InputError(message);
  if (status == ChildStatus::kOtherError) throw refuse(message);
  return soup;
}

}  // namespace swz
