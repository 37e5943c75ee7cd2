// SPDX-License-Identifier: BSD-3-Clause
#include "study/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "study/output_files.h"
#include "swz/error.h"

namespace swz::study {
namespace {

/// The first line of DIR/.swz.lock ("" when there is none).
std::string ReadHolder(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (in) std::getline(in, line);
  if (line.size() > 512) line.resize(512);
  return line;
}

std::string HolderLine(const std::string& command) {
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  host[sizeof host - 1] = '\0';
  char started[32] = "";
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  if (::gmtime_r(&now, &utc) != nullptr) std::strftime(started, sizeof started, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return "pid " + std::to_string(::getpid()) + " on host " + host + ", " + command + " since " + started;
}

}  // namespace

OutputFolderLock::OutputFolderLock(const std::string& dir, const std::string& command, std::ostream* notes)
    : dir_(dir), holder_path_((std::filesystem::path(dir) / ".swz.lock").string()), command_(command) {
  std::error_code ec;
  created_dir_ = std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the output folder: " + ec.message());
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw InputError(dir + ": cannot open the output folder: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    if (error == EWOULDBLOCK) {
      ::close(fd_);
      fd_ = -1;
      const std::string holder = ReadHolder(holder_path_);
      throw InputError(
          dir + ": the output folder is in use by another run (" +
          (holder.empty() ? std::string("it has not written ") + holder_path_ + " yet" : holder) +
          "); wait for it to finish or choose another output folder");
    }
    if (notes != nullptr) {
      *notes << "swz: " << dir << ": cannot lock the output folder (" << std::strerror(error)
             << "); running without the one-run-per-folder check\n";
    }
  }
  stale_holder_ = ReadHolder(holder_path_);
  if (!stale_holder_.empty() && notes != nullptr) {
    *notes << "swz: " << dir << ": taking over the lock of a run that ended without releasing it ("
           << stale_holder_ << ")\n";
  }
}

void OutputFolderLock::WriteHolder() {
  WriteFileAtomically(holder_path_, HolderLine(command_) + "\n");
  wrote_holder_ = true;
}

OutputFolderLock::~OutputFolderLock() {
  std::error_code ec;
  if (wrote_holder_) std::filesystem::remove(holder_path_, ec);
  if (fd_ >= 0) ::close(fd_);
  if (created_dir_ && std::filesystem::is_empty(dir_, ec)) std::filesystem::remove(dir_, ec);
}

}  // namespace swz::study
