// SPDX-License-Identifier: BSD-3-Clause
#include "cli/io/output_files.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "swz/angles.h"
#include "swz/error.h"

namespace swz::cli {

void WriteFileAtomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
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
    out.flush();
    if (!out) {
      out.close();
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

std::string LegLabel(int leg) {
  return leg < 0 ? std::string() : "leg" + std::to_string(leg + 1);
}

namespace {

void AppendRadius(std::ostringstream& out, const SliceRadius& r) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, ",%.6f,%.6f,%.4f,%.6f,%.6f,%s,%s,", RadToDeg(r.radius_rad),
                RadToDeg(r.upper_rad), RadToDeg(r.direction_rad), RadToDeg(r.limiting_pose.alpha_rad),
                RadToDeg(r.limiting_pose.beta_rad), LimitKindName(r.limit), LegLabel(r.limiting_leg).c_str());
  out << buffer << r.limiting_element;
}

}  // namespace

std::string SliceTableCsv(const RunResult& run, bool with_s3) {
  std::ostringstream out;
  out << "z_m,centre_reachable";
  std::vector<const char*> levels = {"s1", "s2"};
  if (with_s3) levels.push_back("s3");
  for (const char* s : levels) {
    out << ",r_" << s << "_deg,r_" << s << "_upper_deg," << s << "_direction_deg," << s << "_alpha_deg," << s
        << "_beta_deg," << s << "_limit," << s << "_leg," << s << "_element";
  }
  out << ",s2_centre_sign,s1_rays,s2_rays" << (with_s3 ? ",s3_rays" : "") << "\n";
  for (const SliceResult& slice : run.slices) {
    char z[32];
    std::snprintf(z, sizeof z, "%.6f", slice.z_m);
    out << z << "," << (slice.centre_reachable ? 1 : 0);
    AppendRadius(out, slice.s1);
    AppendRadius(out, slice.s2);
    if (with_s3) AppendRadius(out, slice.s3);
    out << "," << (slice.s2_at_centre > 0 ? 1 : (slice.s2_at_centre < 0 ? -1 : 0)) << "," << slice.s1_rays
        << "," << slice.s2_rays;
    if (with_s3) out << "," << slice.s3_rays;
    out << "\n";
  }
  return out.str();
}

const char* DisagreementCsvHeader() {
  return "z_m,alpha_deg,beta_deg,pair,fcl_signed_distance_m,fcl_interferes,triangle_interferes,contained\n";
}

std::string DisagreementCsvRow(const CrossCheckDisagreement& d) {
  char line[256];
  std::snprintf(line, sizeof line, "%.6f,%.9f,%.9f,%s,%.12g,%d,%d,%d\n", d.pose.z_m,
                RadToDeg(d.pose.alpha_rad), RadToDeg(d.pose.beta_rad), d.pair.c_str(),
                d.fcl_signed_distance_m, d.fcl_interferes, d.triangle_interferes, d.contained);
  return line;
}

std::string DisagreementsCsv(const RunResult& run) {
  std::string out = DisagreementCsvHeader();
  for (const SliceResult& slice : run.slices) {
    for (const CrossCheckDisagreement& d : slice.cross_check.disagreements) out += DisagreementCsvRow(d);
  }
  return out;
}

}  // namespace swz::cli
