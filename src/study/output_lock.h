// SPDX-License-Identifier: BSD-3-Clause
// One run per output folder: `swz run` and `swz sweep` hold an advisory lock (flock) on the folder itself
// for the whole run, and once they start writing, DIR/.swz.lock names the holder (pid, host, command,
// start time). A second run into the same folder is refused with one line naming the holder. The kernel
// drops the lock when the holder exits however it ends, so a .swz.lock left by a killed run is stale: it is
// taken over, said in one line. Locking the folder, not a file in it, lets a run that is refused after
// locking leave the folder exactly as it was. docs/reliability.md describes it. Where the file system
// cannot lock folders (some network file systems) the run goes on unlocked, said in one line.
#pragma once

#include <ostream>
#include <string>

namespace swz::study {

class OutputFolderLock {
 public:
  /// Creates DIR when missing and locks it for `command` (e.g. "swz run"). A stale .swz.lock taken over,
  /// or a file system that cannot lock, is said in one line on `notes`.
  /// @throws InputError (one line) when another process holds DIR, or DIR cannot be created.
  OutputFolderLock(const std::string& dir, const std::string& command, std::ostream* notes);
  /// Removes the .swz.lock this run wrote and releases the lock; removes DIR too when this lock created it
  /// and it is still empty.
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;

  /// Writes DIR/.swz.lock naming this process: call when the run starts writing its files.
  /// @throws InputError when it cannot be written.
  void WriteHolder();

  /// The holder line of a stale .swz.lock found when the lock was taken ("" when none).
  const std::string& stale_holder() const { return stale_holder_; }

 private:
  std::string dir_, holder_path_, command_;
  bool created_dir_ = false;
  bool wrote_holder_ = false;
  int fd_ = -1;
  std::string stale_holder_;
};

}  // namespace swz::study
