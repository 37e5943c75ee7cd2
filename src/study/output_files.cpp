// SPDX-License-Identifier: BSD-3-Clause
#include "study/output_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "study/csv_fields.h"
#include "study/output_target.h"
#include "swz/angles.h"
#include "swz/error.h"

namespace swz::study {

namespace {

/// Writes `content` into the device or FIFO at `path` (opened, never replaced), checking every write and
/// the close.
void WriteInto(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot open for writing: " + std::strerror(errno));
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      throw InputError(path + ": write failed: " + std::strerror(error));
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) throw InputError(path + ": write failed: " + std::strerror(errno));
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  if (CheckOutputTarget("", path) == OutputKind::kWriteInto) {
    WriteInto(path, content);
    return;
  }
  const fs::path target(FollowLinks(path));  // a link stays; the file it names is replaced
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw InputError(path + ": cannot create folder: " + ec.message());
  }
  const fs::path temp = target.parent_path() / ("." + target.filename().string() + ".tmp" +
                                                std::to_string(static_cast<long>(::getpid())));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write file");
    out << content;
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      throw InputError(path + ": write failed");
    }
  }
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw InputError(path + ": cannot replace file: " + ec.message());
  }
}

namespace {

/// Throws the standard output's failure, if any: `error` is errno just after the failed write.
void ThrowIfFailed(bool failed, int error) {
  if (!failed) return;
  throw InputError(std::string("standard output: write failed: ") +
                   (error != 0 ? std::strerror(error) : "I/O error"));
}

}  // namespace

void WriteStandardOutput(const std::string& text) {
  errno = 0;
  std::cout << text << std::flush;
  ThrowIfFailed(!std::cout, errno);
}

void CheckStandardOutput() {
  errno = 0;
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  ThrowIfFailed(failed, errno);
}

std::string LegLabel(int leg) {
  return leg < 0 ? std::string() : "leg" + std::to_string(leg + 1);
}

namespace {

void AppendRadius(std::ostringstream& out, const SliceRadius& r) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, ",%.6f,%.6f,%.4f,%.6f,%.6f,%s,%s,", RadToDeg(r.radius_rad),
                RadToDeg(r.upper_rad), RadToDeg(r.direction_rad), RadToDeg(r.limiting_pose.alpha_rad),
                RadToDeg(r.limiting_pose.beta_rad), LimitKindName(r.limit), LegLabel(r.limiting_leg).c_str());
  out << buffer << CsvField(r.limiting_element);
}

}  // namespace

std::string SliceTableCsv(const RunResult& run, bool with_s3,
                          const std::vector<std::vector<double>>* pose_margin_radii) {
  std::ostringstream out;
  out << "z_m,centre_reachable";
  std::vector<const char*> levels = {"s1", "s2"};
  if (with_s3) levels.push_back("s3");
  for (const char* s : levels) {
    out << ",r_" << s << "_deg,r_" << s << "_upper_deg," << s << "_direction_deg," << s << "_alpha_deg," << s
        << "_beta_deg," << s << "_limit," << s << "_leg," << s << "_element";
  }
  out << ",s2_centre_sign,s1_rays,s2_rays" << (with_s3 ? ",s3_rays" : "");
  // With --pose-margin: each level's radius with the margin (pose_margin_zone.h), after the columns of a
  // table without it.
  if (pose_margin_radii) {
    for (size_t level = 0; level < pose_margin_radii->size(); ++level)
      out << ",r_" << levels[level] << "_pose_margin_deg";
  }
  out << "\n";
  for (size_t row = 0; row < run.slices.size(); ++row) {
    const SliceResult& slice = run.slices[row];
    char z[32];
    std::snprintf(z, sizeof z, "%.6f", slice.z_m);
    out << z << "," << (slice.centre_reachable ? 1 : 0);
    AppendRadius(out, slice.s1);
    AppendRadius(out, slice.s2);
    if (with_s3) AppendRadius(out, slice.s3);
    out << "," << (slice.s2_at_centre > 0 ? 1 : (slice.s2_at_centre < 0 ? -1 : 0)) << "," << slice.s1_rays
        << "," << slice.s2_rays;
    if (with_s3) out << "," << slice.s3_rays;
    if (pose_margin_radii) {
      for (const std::vector<double>& radii : *pose_margin_radii) {
        char r[32];
        // Proven radii are rounded down, so that the digits printed are proven too.
        std::snprintf(r, sizeof r, ",%.6f", std::max(0.0, std::floor(RadToDeg(radii[row]) * 1e6) / 1e6));
        out << r;
      }
    }
    out << "\n";
  }
  return out.str();
}

const char* DisagreementCsvHeader() {
  return "z_m,alpha_deg,beta_deg,pair,fcl_signed_distance_m,fcl_interferes,triangle_interferes,contained\n";
}

std::string DisagreementCsvRow(const CrossCheckDisagreement& d) {
  char pose[128], verdicts[96];
  std::snprintf(pose, sizeof pose, "%.6f,%.9f,%.9f,", d.pose.z_m, RadToDeg(d.pose.alpha_rad),
                RadToDeg(d.pose.beta_rad));
  std::snprintf(verdicts, sizeof verdicts, ",%.12g,%d,%d,%d\n", d.fcl_signed_distance_m, d.fcl_interferes,
                d.triangle_interferes, d.contained);
  return pose + CsvField(d.pair) + verdicts;
}

std::string DisagreementsCsv(const RunResult& run) {
  std::string out = DisagreementCsvHeader();
  for (const SliceResult& slice : run.slices) {
    for (const CrossCheckDisagreement& d : slice.cross_check.disagreements) out += DisagreementCsvRow(d);
  }
  return out;
}

}  // namespace swz::study
