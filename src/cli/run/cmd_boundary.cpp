// SPDX-License-Identifier: BSD-3-Clause
// swz boundary: the safe region of each slice per direction (slice_boundary.h), not only its centred
// disk: OUT/boundary.csv (one row per slice and direction) and OUT/boundary_slices.csv (per slice: the
// polygon's centred disk, its farthest vertex and its area against that disk). Then the SWZ in 3-D: the
// convex solids fitted under the slices and proven for every heave (convex_solids.h, heave_proofs.h) in
// OUT/boundary_summary.json, and the closed volume mesh OUT/swz_volume.glb and .ply (region_mesh.h).
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/command_line.h"
#include "cli/io/data_folders.h"
#include "cli/io/margin_flags.h"
#include "cli/io/progress.h"
#include "cli/io/robot_input.h"
#include "cli/io/run_folder.h"
#include "cli/io/solids_json.h"
#include "cli/io/stop_signals.h"
#include "cli/run/long_run_guard.h"
#include "cli/run/run_arguments.h"
#include "study/checksum.h"
#include "study/csv_fields.h"
#include "study/margin_options.h"
#include "study/output_files.h"
#include "study/output_lock.h"
#include "swz/angles.h"
#include "swz/certified_shapes.h"
#include "swz/convex_solids.h"
#include "swz/error.h"
#include "swz/heave_proofs.h"
#include "swz/interference.h"
#include "swz/pose_margin_zone.h"
#include "swz/pose_margins.h"
#include "swz/region_mesh.h"
#include "swz/region_shapes.h"
#include "swz/robot_loader.h"
#include "swz/slice_boundary.h"
#include "swz/swz_run.h"
#include "swz/thread_limits.h"
#include "swz/units.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

struct BoundaryArguments {
  bool yes = false;
  bool no_srdf = false;  ///< --no-srdf: no SRDF, on purpose
  std::string robot = kDefaultRobot;
  std::string srdf;
  std::string z_min = "0.3", z_max = "1.3", z_step = "50mm";
  std::string angle_step = "0.125deg", tolerance = "0.01deg";
  std::string branch = "out", collision = "fcl";
  int directions = kDefaultBoundaryDirections;
  int threads = 0;
  bool ignore_joint_limits = false;
  std::string clearance = "0", joint_margin = "0";  ///< --clearance, --joint-margin
  std::string pose_margin = "0";                    ///< --pose-margin: the solids eroded by it
  std::string singularity_margin = "0";             ///< --singularity-margin
  std::string out_dir = "results";
  double max_estimate_s = 3600;  ///< --max-estimate: the long-run guard's limit
  Verbosity verbosity;           ///< --quiet, --verbose, --progress
};

/// The levels of a boundary, with their column prefixes.
std::vector<std::pair<const char*, const std::vector<SliceRadius>*>> Levels(const SliceBoundary& b) {
  return {{"s1", &b.s1}, {"s2", &b.s2}, {"s3", &b.s3}};
}

/// One level's polygon in figures: its centred disk (inradius), farthest vertex and its direction (rad),
/// and its area over the disk's.
struct LevelFigures {
  double disk_rad = 0, max_rad = 0, max_direction_rad = 0, area_over_disk = 0;
};
LevelFigures Figures(const std::vector<SliceRadius>& level, const std::vector<double>& direction_rad) {
  LevelFigures f;
  f.disk_rad = StarPolygonInradiusRad(level);
  for (size_t k = 0; k < level.size(); ++k) {
    if (k == 0 || level[k].radius_rad > f.max_rad)
      f.max_rad = level[k].radius_rad, f.max_direction_rad = direction_rad[k];
  }
  f.area_over_disk = f.disk_rad > 0 ? StarPolygonAreaRad2(level) / (kPi * f.disk_rad * f.disk_rad) : 0;
  return f;
}

/// Everything reported of one slice, each computed once: its boundary, its levels' figures and the convex
/// shapes inside its S3 region.
struct SliceReport {
  const SliceBoundary* boundary;
  std::array<LevelFigures, 3> levels;  // s1, s2, s3
  RegionShapes shapes;
};
SliceReport Report(const SliceBoundary& b) {
  SliceReport r{&b, {}, FitRegionShapes(b.s3)};
  const auto levels = Levels(b);
  for (size_t i = 0; i < levels.size(); ++i) r.levels[i] = Figures(*levels[i].second, b.direction_rad);
  return r;
}

/// A shape's area over the S3 disk's (0 without a disk).
double OverDisk(double area_rad2, const SliceReport& r) {
  const double disk = r.levels[2].disk_rad;
  return disk > 0 ? area_rad2 / (kPi * disk * disk) : 0.0;
}

std::string BoundaryCsv(const std::vector<SliceReport>& reports) {
  std::ostringstream out;
  out << "z_m,direction_deg";
  for (const char* s : {"s1", "s2", "s3"}) {
    out << ",r_" << s << "_deg,r_" << s << "_upper_deg," << s << "_limit," << s << "_leg," << s << "_element";
  }
  // The convex polygon inside the SWZ (S3's region scaled hull, region_shapes.h), on the same directions.
  out << ",r_s3_convex_deg\n";
  char cell[96];
  for (const SliceReport& report : reports) {
    const SliceBoundary& b = *report.boundary;
    const std::vector<SliceRadius>& hull = report.shapes.hull;
    for (size_t k = 0; k < b.direction_rad.size(); ++k) {
      // The witness (r_upper along the direction) in full (%.17g: it reads back as the same doubles), so
      // that the printed pose is the one that fails: rounded to 6 decimals, an S2 witness next to a
      // tangency held (S2 -1.3e-8 m^6 of the centre's sign at z = 0.9 m, issue 38).
      std::snprintf(cell, sizeof cell, "%.6f,%.17g", b.z_m, RadToDeg(b.direction_rad[k]));
      out << cell;
      for (const auto& [name, level] : Levels(b)) {
        const SliceRadius& r = (*level)[k];
        std::snprintf(cell, sizeof cell, ",%.6f,%.17g,", RadToDeg(r.radius_rad), RadToDeg(r.upper_rad));
        out << cell << LimitKindName(r.limit) << "," << LegLabel(r.limiting_leg) << ","
            << CsvField(r.limiting_element);
      }
      std::snprintf(cell, sizeof cell, ",%.6f", hull.empty() ? 0.0 : RadToDeg(hull[k].radius_rad));
      out << cell << "\n";
    }
  }
  return out.str();
}

/// Per slice and level the figures; then the convex shapes inside the SWZ.
std::string BoundarySlicesCsv(const std::vector<SliceReport>& reports) {
  std::ostringstream out;
  out << "z_m,centre_reachable";
  for (const char* s : {"s1", "s2", "s3"}) {
    out << "," << s << "_disk_deg," << s << "_max_deg," << s << "_max_direction_deg," << s
        << "_area_over_disk";
  }
  // Convex shapes inside the SWZ (S3's region), for planners: the largest centred ellipse and the largest
  // disk anywhere (region_shapes.h).
  out << ",s3_convex,s3_hull_scale,s3_hull_area_over_disk,s3_ellipse_a_deg,s3_ellipse_b_deg,s3_ellipse_angle_"
         "deg,s3_ellipse_area_over_disk,"
         "s3_offcentre_alpha_deg,s3_offcentre_beta_deg,s3_offcentre_radius_deg\n";
  char cell[192];
  for (const SliceReport& report : reports) {
    const SliceBoundary& b = *report.boundary;
    std::snprintf(cell, sizeof cell, "%.6f,%d", b.z_m, b.centre_reachable ? 1 : 0);
    out << cell;
    for (const LevelFigures& f : report.levels) {
      std::snprintf(cell, sizeof cell, ",%.6f,%.6f,%.4f,%.4f", RadToDeg(f.disk_rad), RadToDeg(f.max_rad),
                    RadToDeg(f.max_direction_rad), f.area_over_disk);
      out << cell;
    }
    const RegionShapes& shapes = report.shapes;
    const CentredEllipse& e = shapes.ellipse;
    const OffCentreDisk& d = shapes.disk;
    std::snprintf(cell, sizeof cell, ",%d,%.6f,%.4f,%.6f,%.6f,%.4f,%.4f,%.6f,%.6f,%.6f",
                  StarPolygonIsConvex(b.s3) ? 1 : 0, shapes.hull_scale,
                  OverDisk(StarPolygonAreaRad2(shapes.hull), report), RadToDeg(e.a_rad), RadToDeg(e.b_rad),
                  RadToDeg(e.angle_rad), OverDisk(e.AreaRad2(), report), RadToDeg(d.alpha_rad),
                  RadToDeg(d.beta_rad), RadToDeg(d.radius_rad));
    out << cell << "\n";
  }
  return out.str();
}

/// The region's volume (rad^2 m) with each direction's radius linear in z between slices: the area is then
/// quadratic in z, so Simpson's rule with the polygon of averaged radii is exact on each interval.
double RegionVolumeRad2M(const std::vector<double>& z_m,
                         const std::vector<std::vector<SliceRadius>>& regions) {
  double v = 0;
  for (size_t i = 0; i + 1 < z_m.size(); ++i) {
    std::vector<SliceRadius> mid = regions[i];
    for (size_t k = 0; k < mid.size(); ++k) {
      mid[k].radius_rad = 0.5 * (regions[i][k].radius_rad + regions[i + 1][k].radius_rad);
    }
    v += (StarPolygonAreaRad2(regions[i]) + 4 * StarPolygonAreaRad2(mid) +
          StarPolygonAreaRad2(regions[i + 1])) *
         (z_m[i + 1] - z_m[i]) / 6;
  }
  return v;
}

/// The proven centred cylinder's volume (rad^2 m), 0 when there is none.
double CentredVolume(const std::vector<CertifiedSolid>& solids) {
  for (const CertifiedSolid& c : solids) {
    if (c.solid.kind == SolidKind::kCentredCylinder) return c.solid.VolumeRad2M();
  }
  return 0;
}

nlohmann::json SummaryJson(const RobotModel& model, const SliceSearchOptions& options,
                           const BoundaryArguments& args, const std::vector<double>& z_m,
                           const std::vector<std::vector<SliceRadius>>& regions,
                           const std::vector<CertifiedSolid>& solids, const RegionMesh& mesh,
                           double mesh_volume_rad2_m, double wall_s, double fit_s, double solids_s,
                           long long evaluations, const std::vector<std::string>& files,
                           const nlohmann::json& tables_fnv1a64) {
  const double centred = CentredVolume(solids);
  const SingularityReference singularity_reference = options.singularity_margin > 0
                                                         ? SingularityMarginReference(model, options.mode)
                                                         : SingularityReference{};
  nlohmann::json list = nlohmann::json::array();
  const CertifiedSolid* best = nullptr;
  for (const CertifiedSolid& c : solids) {
    nlohmann::json j = SolidJson(c.solid);
    j["kind"] = SolidKindName(c.solid.kind);
    j["proven_scale"] = c.scale;
    j["volume_over_centred_cylinder"] = centred > 0 ? c.solid.VolumeRad2M() / centred : 0.0;
    j["fitted"] = SolidJson(c.fitted);
    j["pose_evaluations"] = c.pose_evaluations;
    list.push_back(j);
    if (best == nullptr || c.solid.VolumeRad2M() > best->solid.VolumeRad2M()) best = &c;
  }
  nlohmann::json volume = {{"slices_integral_deg2_m", Rad2ToDeg2(RegionVolumeRad2M(z_m, regions))}};
  if (!mesh.triangles.empty()) {
    volume["mesh_volume_deg2_m"] = Rad2ToDeg2(mesh_volume_rad2_m);
    volume["mesh_z_min_m"] = z_m[static_cast<size_t>(mesh.first_slice)];
    volume["mesh_z_max_m"] = z_m[static_cast<size_t>(mesh.last_slice)];
    volume["mesh_files"] = {"swz_volume.glb", "swz_volume.ply"};
    volume["mesh_frame"] = "Y-up: x = alpha (rad), y = z (m), z = -beta (rad)";
  }
  const PoseMargin pose_margin = ParsePoseMargin(args.pose_margin);
  // The pose margin erodes the proven solids only: the tables and the mesh are the zone without it.
  nlohmann::json margins = MarginsJson(options.clearance_margin_m, options.joint_margin_rad,
                                       options.singularity_margin, &singularity_reference, pose_margin);
  if (pose_margin.any()) margins["pose_margin_applies_to"] = {"solids"};
  nlohmann::json summary = {
      {"robot", model.name},
      {"srdf", model.srdf_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(model.srdf_path)},
      {"urdf_fnv1a64", FileFingerprint(model.source_path)},
      {"srdf_fnv1a64", FileFingerprint(model.srdf_path)},
      {"meshes_fnv1a64", MeshesFingerprint(model)},
      {"working_mode", WorkingModeName(options.mode)},
      {"joint_limits", options.joint_limits},
      {"margins", margins},
      {"z_min_m", z_m.front()},
      {"z_max_m", z_m.back()},
      {"slices", z_m.size()},
      {"directions", args.directions},
      {"tolerance_deg", RadToDeg(options.tolerance_rad)},
      {"slices_wall_s", wall_s},
      {"slices_pose_evaluations", evaluations},
      {"solids_fit_wall_s", fit_s},
      {"solids_proof_wall_s", solids_s},
      {"solids", list},
      {"best_solid", best != nullptr ? nlohmann::json(SolidKindName(best->solid.kind)) : nlohmann::json()},
      {"region", volume},
      {"swz_version", SwzVersionText()},
      {"command_line", CommandLine()},
      {"files", files},
      {"tables_fnv1a64", tables_fnv1a64}};
  // Not rounded as summary.json is: swz path reads the solids back as proven (solids_json.h).
  return summary;
}

/// The solids on the terminal: proven size and volume against the centred cylinder.
std::string SolidsText(const std::vector<CertifiedSolid>& solids, double fit_s, double proof_s) {
  std::ostringstream out;
  char line[320];
  std::snprintf(
      line, sizeof line,
      "  convex solids inside the SWZ, proven for every z of their range (fitted in %.2f s, proven in "
      "%.2f s):\n"
      "    %-18s %8s %8s %14s %11s  %s\n",
      fit_s, proof_s, "solid", "z_min_m", "z_max_m", "volume_deg2_m", "/ centred", "cross-section (deg)");
  out << line;
  const double centred = CentredVolume(solids);
  for (const CertifiedSolid& c : solids) {
    const ConvexSolid& s = c.solid;
    std::string shape;
    char buffer[160];
    switch (s.kind) {
      case SolidKind::kCentredCylinder:
        std::snprintf(buffer, sizeof buffer, "disk r %.4f", RadToDeg(s.radius_rad));
        break;
      case SolidKind::kTiltedCylinder:
        std::snprintf(buffer, sizeof buffer, "disk r %.4f, axis (%.3f, %.3f) -> (%.3f, %.3f)",
                      RadToDeg(s.radius_rad), RadToDeg(s.axis_lo_rad.x()), RadToDeg(s.axis_lo_rad.y()),
                      RadToDeg(s.axis_hi_rad.x()), RadToDeg(s.axis_hi_rad.y()));
        break;
      case SolidKind::kEllipticCylinder:
        std::snprintf(buffer, sizeof buffer, "ellipse %.4f x %.4f at %.2f", RadToDeg(s.ellipse.a_rad),
                      RadToDeg(s.ellipse.b_rad), RadToDeg(s.ellipse.angle_rad));
        break;
      case SolidKind::kConvexPrism:
        std::snprintf(buffer, sizeof buffer, "convex polygon of %zu vertices, area %.2f deg^2",
                      s.polygon.size(), Rad2ToDeg2(s.AreaRad2()));
        break;
    }
    shape = buffer;
    std::snprintf(line, sizeof line, "    %-18s %8.4f %8.4f %14.6g %11.4f  %s (proven scale %.6f)\n",
                  SolidKindName(s.kind), s.z_min_m, s.z_max_m, Rad2ToDeg2(s.VolumeRad2M()),
                  centred > 0 ? s.VolumeRad2M() / centred : 0.0, shape.c_str(), c.scale);
    out << line;
  }
  return out.str();
}

/// The boundaries of every slice of `grid`, behind the long-run guard: the first, middle and last slices
/// are computed first and timed (and kept), the rest is estimated from them and refused above
/// --max-estimate unless --yes (without --yes the timing stops as soon as the time it took already puts
/// the estimate above the limit); `started` is called once the guard has let the run go on. A stop
/// (`stop`: Ctrl-C, SIGTERM) throws SearchStopped.
std::vector<SliceBoundary> SearchBoundariesGuarded(const RobotModel& model, const SliceSearchOptions& options,
                                                   const PlatformSpeedTable* speeds,
                                                   const std::vector<double>& grid, int directions,
                                                   int threads, const BoundaryArguments& args,
                                                   const std::atomic<bool>* stop, Progress* progress,
                                                   const std::function<void()>& started) {
  std::vector<size_t> sample = {0, grid.size() / 2, grid.size() - 1};
  sample.erase(std::unique(sample.begin(), sample.end()), sample.end());
  std::vector<double> sample_z, rest_z;
  for (const size_t k : sample) sample_z.push_back(grid[k]);
  for (size_t k = 0; k < grid.size(); ++k) {
    if (std::find(sample.begin(), sample.end(), k) == sample.end()) rest_z.push_back(grid[k]);
  }
  // More threads than cores do not run faster.
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int cores = std::max(1, std::min(threads, hardware));
  const int remaining = static_cast<int>(rest_z.size());
  const auto estimate_s = [&](double sample_s) {
    const double per_slice_s =
        sample_s * std::min(cores, static_cast<int>(sample.size())) / static_cast<double>(sample.size());
    return per_slice_s * remaining / cores;
  };
  // The sample stops on `stop`, or once its time so far makes the estimate exceed the limit (the estimate
  // grows with the sample's wall time: a lower bound of it, whatever the sample's end).
  std::atomic<bool> sample_stop{false};
  bool cut = false;
  std::mutex mutex;
  std::condition_variable done;
  bool finished = false;
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&start]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::thread watcher([&]() {
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished) {
      done.wait_for(lock, std::chrono::milliseconds(10), [&finished]() { return finished; });
      if (stop != nullptr && stop->load()) sample_stop = true;
      if (!args.yes && !cut && estimate_s(seconds()) > args.max_estimate_s) {
        cut = true;
        sample_stop = true;
      }
    }
  });
  const auto join = [&]() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      finished = true;
    }
    done.notify_all();
    watcher.join();
  };
  progress->Start("estimate", static_cast<long>(sample.size()), "slices");
  std::vector<SliceBoundary> sampled;
  std::atomic<int> sampled_count{0};
  double sample_s = 0;
  try {
    sampled = SearchSliceBoundaries(model, options, speeds, sample_z, directions, threads, &sample_stop,
                                    [&](size_t) {
                                      ++sampled_count;
                                      progress->Add();
                                    });
    sample_s = seconds();
    join();
  } catch (const SearchStopped&) {
    sample_s = seconds();
    join();
    if (!cut || (stop != nullptr && stop->load())) throw;
  } catch (...) {
    join();
    throw;
  }
  progress->Finish();
  LongRunEstimate estimate{estimate_s(sample_s), remaining, cores, static_cast<int>(sample.size())};
  if (cut && sampled.empty()) {
    estimate.cut_short = true;
    estimate.sampled = sampled_count;
    estimate.sample_slices = static_cast<int>(sample.size());
    estimate.timed_s = sample_s;
  }
  if (args.verbosity.verbose) {
    char line[240];
    std::snprintf(line, sizeof line,
                  "swz boundary: estimate: %d of %zu sample slices in %.2f s%s: %s for %d more "
                  "slices on %d threads\n",
                  estimate.sampled, sample.size(), sample_s, estimate.cut_short ? " (stopped early)" : "",
                  Duration(estimate.seconds).c_str(), remaining, cores);
    progress->Say(line);
  }
  CheckLongRun("boundary", estimate, args.max_estimate_s, args.yes);
  started();
  progress->Start("slices", static_cast<long>(grid.size()), "slices", static_cast<long>(sample.size()));
  std::vector<SliceBoundary> rest = SearchSliceBoundaries(model, options, speeds, rest_z, directions, threads,
                                                          stop, [progress](size_t) { progress->Add(); });
  progress->Finish();
  std::vector<SliceBoundary> slices;
  for (size_t k = 0, s = 0, r = 0; k < grid.size(); ++k) {
    const bool in_sample = s < sample.size() && sample[s] == k;
    slices.push_back(std::move(in_sample ? sampled[s++] : rest[r++]));
  }
  return slices;
}

/// Everything after the argument checks; a stop signal throws SearchStopped.
int ComputeBoundary(const BoundaryArguments& args, const RobotModel& model, const SliceSearchOptions& options,
                    const std::vector<double>& grid, const std::atomic<bool>* stop, Progress* progress,
                    std::optional<OutputFolderLock>* lock) {
  const bool quiet = args.verbosity.quiet, verbose = args.verbosity.verbose;
  const int threads = std::min(static_cast<int>(grid.size()), ResolveThreadCount(args.threads));
  // Slices on worker threads, each with its own evaluator; every slice is computed alone, so the table
  // is the same for any thread count.
  const PlatformSpeedTable speeds(model);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<SliceBoundary> slices = SearchBoundariesGuarded(
      model, options, &speeds, grid, args.directions, threads, args, stop, progress, [&]() {
        // One run per output folder, as for swz run (output_lock.h): taken once the long-run guard
        // passed, so that a refused estimate writes nothing.
        lock->emplace(args.out_dir, "swz boundary", &std::cerr);
        (*lock)->WriteHolder();
        if (!quiet) {
          std::ostringstream head;
          head << "swz boundary: " << model.name << ", " << grid.size() << " slices x " << args.directions
               << " directions on " << threads << " thread" << (threads == 1 ? "" : "s") << "\n  "
               << SrdfUsed(model) << "\n";
          std::cout << head.str() << std::flush;
        }
      });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  long long evaluations = 0;
  for (const SliceBoundary& b : slices) evaluations += b.pose_evaluations;

  std::vector<SliceReport> reports;
  for (const SliceBoundary& b : slices) reports.push_back(Report(b));
  const std::string boundary = args.out_dir + "/boundary.csv",
                    per_slice = args.out_dir + "/boundary_slices.csv";
  std::ostringstream text;  // the terminal's report, printed once every file is written
  char line[256];
  std::snprintf(line, sizeof line, "  %.2f s, %lld pose evaluations\n", wall_s, evaluations);
  text << line;
  text << "      z_m   S2 disk   S2 max  S2 area/disk   S3 disk   S3 max  S3 area/disk  S3 hull area/disk"
          "   S3 ellipse a x b   S3 off-centre disk at (alpha, beta)   (deg)\n";
  for (const SliceReport& r : reports) {
    if (!r.boundary->centre_reachable) continue;
    const LevelFigures &s2 = r.levels[1], &s3 = r.levels[2];
    const CentredEllipse& e = r.shapes.ellipse;
    const OffCentreDisk& d = r.shapes.disk;
    std::snprintf(
        line, sizeof line,
        "  %7.4f  %8.4f %8.4f  %12.3f  %8.4f %8.4f  %12.3f  %17.3f  %7.3f x %7.3f  %8.4f at (%.3f, %.3f)\n",
        r.boundary->z_m, RadToDeg(s2.disk_rad), RadToDeg(s2.max_rad), s2.area_over_disk,
        RadToDeg(s3.disk_rad), RadToDeg(s3.max_rad), s3.area_over_disk,
        OverDisk(StarPolygonAreaRad2(r.shapes.hull), r), RadToDeg(e.a_rad), RadToDeg(e.b_rad),
        RadToDeg(d.radius_rad), RadToDeg(d.alpha_rad), RadToDeg(d.beta_rad));
    text << line;
  }
  text << "  boundary: " << boundary << "\n  per slice: " << per_slice << "\n";

  // The SWZ in 3-D: the convex solids inside it, proven between the slices, and its closed mesh.
  std::vector<std::vector<SliceRadius>> regions;
  for (const SliceBoundary& b : slices) regions.push_back(b.s3);
  const auto solids_start = std::chrono::steady_clock::now();
  const std::vector<ConvexSolid> fitted_solids = FitConvexSolids(grid, regions);
  const double fit_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - solids_start).count();
  std::vector<CertifiedSolid> solids;
  progress->Start("solids", static_cast<long>(fitted_solids.size()), "solids");
  // With --pose-margin each proven solid is eroded by it (ErodeSolid: every pose within the margin of
  // one of the result's lies in the proven solid); a solid the margin leaves nothing of is dropped.
  const PoseMargin pose_margin = ParsePoseMargin(args.pose_margin);
  for (const ConvexSolid& fitted : fitted_solids) {
    CertifiedSolid proven =
        CertifySolid(model, options, &speeds, ConstraintLevel::kS3, grid, fitted, threads, stop);
    progress->Add();
    if (pose_margin.any()) {
      const std::optional<ConvexSolid> eroded = ErodeSolid(proven.solid, pose_margin);
      if (!eroded) continue;
      proven.solid = *eroded;
    }
    solids.push_back(std::move(proven));
  }
  progress->Finish();
  const double solids_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - solids_start).count() - fit_s;
  if (verbose) {
    std::snprintf(line, sizeof line,
                  "swz boundary: slices: %zu in %.2f s; solids: %zu fitted in %.2f s, proven in %.2f s\n",
                  slices.size(), wall_s, fitted_solids.size(), fit_s, solids_s);
    progress->Say(line);
  }
  const RegionMesh mesh = BuildRegionMesh(grid, regions);
  const double mesh_volume_rad2_m = RegionMeshVolumeRad2M(mesh);
  const std::string volume_glb = args.out_dir + "/swz_volume.glb",
                    volume_ply = args.out_dir + "/swz_volume.ply",
                    summary = args.out_dir + "/boundary_summary.json";
  // Every file once everything is computed: a stop before here leaves the folder as it was.
  const std::string boundary_csv = BoundaryCsv(reports), per_slice_csv = BoundarySlicesCsv(reports);
  // The earlier boundary's files (its summary's list), removed once this one's summary is written.
  const std::vector<std::string> former = RunFilesIn(args.out_dir, "boundary_summary.json", kBoundaryFiles);
  WriteFileAtomically(boundary, boundary_csv);
  WriteFileAtomically(per_slice, per_slice_csv);
  std::vector<std::string> files = {"boundary.csv", "boundary_slices.csv", "boundary_summary.json"};
  if (!mesh.triangles.empty()) {
    WriteRegionMesh(mesh, volume_glb);
    WriteRegionMesh(mesh, volume_ply);
    files.insert(files.end(), {"swz_volume.glb", "swz_volume.ply"});
  }
  // No two slices with a region: no mesh, and none left from an earlier run to be taken for this one's.
  RemoveFiles(args.out_dir, former, files);
  nlohmann::json tables = {{"boundary.csv", Fnv1a64Hex(boundary_csv)},
                           {"boundary_slices.csv", Fnv1a64Hex(per_slice_csv)}};
  if (!mesh.triangles.empty()) tables["swz_volume.ply"] = FileFingerprint(volume_ply);
  WriteFileAtomically(
      summary, SummaryJson(model, options, args, grid, regions, solids, mesh, mesh_volume_rad2_m, wall_s,
                           fit_s, solids_s, evaluations, files, tables)
                       .dump(2) +
                   "\n");
  if (quiet) return 0;
  text << SolidsText(solids, fit_s, solids_s);
  if (!mesh.triangles.empty()) {
    std::snprintf(line, sizeof line, "  SWZ volume: %.6g deg^2 m (slices %.4f..%.4f m), closed mesh: ",
                  Rad2ToDeg2(mesh_volume_rad2_m), grid[static_cast<size_t>(mesh.first_slice)],
                  grid[static_cast<size_t>(mesh.last_slice)]);
    text << line << volume_glb << ", " << volume_ply << "\n";
  }
  text << "  summary: " << summary << "\n";
  std::cout << text.str();
  return 0;
}

int RunBoundary(const BoundaryArguments& args) {
  const RobotModel model = LoadCommandRobot(FindDataFile(args.robot), args.srdf, args.no_srdf, args.yes);
  SliceSearchOptions options;
  options.mode = ParseWorkingMode(args.branch, "--branch");
  options.collision = ParseCollisionBackend(args.collision, "--collision");
  options.joint_limits = !args.ignore_joint_limits;
  options.angle_step_rad = ParseAngle(args.angle_step, "--angle-step");
  options.tolerance_rad = ParseAngle(args.tolerance, "--tolerance");
  const MarginValues margins = ParseMargins(args.clearance, args.joint_margin, options.joint_limits, model);
  options.clearance_margin_m = margins.clearance_m;
  options.joint_margin_rad = margins.joint_margin_rad;
  ParsePoseMargin(args.pose_margin);  // refused here, before anything is written
  options.singularity_margin = ParseSingularityMargin(args.singularity_margin);
  CheckCollisionGeometry(model);
  std::vector<double> grid;
  WithRunFlags([&]() {
    ValidateSliceOptions(options);
    const double z_min_m = ParseLength(args.z_min, "--z-min"), z_max_m = ParseLength(args.z_max, "--z-max");
    CheckHeaveRange(model, z_min_m, z_max_m);
    grid = HeaveGrid(z_min_m, z_max_m, ParseLength(args.z_step, "--z-step"));
  });
  if (args.directions < kMinBoundaryDirections || args.directions > kMaxBoundaryDirections) {
    throw InputError("--directions: must be in " + std::to_string(kMinBoundaryDirections) + ".." +
                     std::to_string(kMaxBoundaryDirections) + ", got " + std::to_string(args.directions));
  }
  CheckThreadCount(args.threads, "--threads");
  if (args.out_dir.empty()) throw InputError("--out: folder name is empty");
  if (!(args.max_estimate_s >= 0))
    throw InputError("--max-estimate: must be a non-negative number of seconds");
  // One run per folder: a boundary joins the folder's `swz run` only when it is of the same robot, SRDF
  // and branch (run_folder.h).
  RunOrigin folder_run;
  if (ReadRunOrigin(args.out_dir, &folder_run)) {
    const std::string mismatch = OriginMismatch(folder_run, OriginOf(model, WorkingModeName(options.mode)));
    if (!mismatch.empty()) {
      throw InputError("--out: " + args.out_dir + "/summary.json is a run this boundary would mix with (" +
                       mismatch + "); choose another folder");
    }
  }
  std::optional<OutputFolderLock> lock;
  // Ctrl-C or SIGTERM: the slices and proofs in hand stop at their next pose. swz boundary has no resume:
  // its files are written only once every slice is done and the solids proven, so a stop writes nothing
  // and says so (exit 128 + the signal's number: 130, 143).
  StopSignals signals;
  Progress progress(ChooseProgressMode(args.verbosity), "swz boundary");
  try {
    return ComputeBoundary(args, model, options, grid, &signals.flag(), &progress, &lock);
  } catch (const SearchStopped&) {
    progress.Finish();
    const int signal_number = signals.signal_number();
    std::cerr << "swz: boundary interrupted by " << (signal_number == SIGTERM ? "SIGTERM" : "SIGINT")
              << ": nothing written (swz boundary writes its files only once every slice is done and the "
                 "solids proven, and has no resume); "
              << (std::filesystem::is_directory(args.out_dir) ? args.out_dir + "'s files are as they were"
                                                              : args.out_dir + " was not made")
              << "\n";
    return 128 + (signal_number == 0 ? SIGINT : signal_number);
  }
}

}  // namespace

std::function<int()> AddBoundaryCommand(CLI::App& app) {
  auto args = std::make_shared<BoundaryArguments>();
  CLI::App* cmd = app.add_subcommand(
      "boundary",
      "The safe region of each slice per direction, proven whole (a star polygon per level): "
      "OUT/boundary.csv and OUT/boundary_slices.csv. Ctrl-C stops it (exit 130, SIGTERM 143) writing "
      "nothing: it has no resume.");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_flag(
      "--yes", args->yes,
      "Load meshes estimated above 2 million triangles (about 2 GB); run a boundary estimated above an "
      "hour (without it the timing stops, exit 2, as soon as the estimate is sure to)");
  AddSrdfOptions(cmd, &args->srdf, &args->no_srdf);
  cmd->add_option("--z-min", args->z_min, "Lowest slice (m unless suffixed)")->capture_default_str();
  cmd->add_option("--z-max", args->z_max, "Highest slice")->capture_default_str();
  cmd->add_option("--z-step", args->z_step, "Heave step")->capture_default_str();
  cmd->add_option("--directions", args->directions, "Directions per slice")->capture_default_str();
  cmd->add_option("--angle-step", args->angle_step,
                  "Angle step (deg unless suffixed): caps how far one pose's proven safe radius reaches (64 "
                  "steps); a finer step is slower, not more accurate (that is --tolerance)")
      ->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance,
                  "Accuracy: each vertex is proven and its witness (a failing pose) lies at most this much "
                  "beyond it")
      ->capture_default_str();
  cmd->add_option("--branch", args->branch, "Working mode")->capture_default_str();
  cmd->add_option("--collision", args->collision, "Interference test: fcl, triangle or both")
      ->capture_default_str();
  cmd->add_flag("--ignore-joint-limits", args->ignore_joint_limits, "S3: interference only");
  AddMarginOptions(cmd, &args->clearance, &args->joint_margin);
  cmd->add_option("--pose-margin", args->pose_margin,
                  "The controller's tracking error ANGLE,LENGTH (e.g. 0.5deg,2mm): the proven convex solids "
                  "eroded by it, so that every pose within it of a pose of a solid is safe (the boundary's "
                  "tables are not eroded; 0: none)")
      ->capture_default_str();
  AddSingularityMarginOption(cmd, &args->singularity_margin);
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--out", args->out_dir, "Output folder")->capture_default_str();
  AddVerbosityFlags(cmd, &args->verbosity);
  cmd->add_option("--max-estimate", args->max_estimate_s, "Longest estimated run allowed without --yes, s")
      ->group("");
  return [args]() { return RunBoundary(*args); };
}

}  // namespace swz::cli
