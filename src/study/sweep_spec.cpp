// SPDX-License-Identifier: BSD-3-Clause
#include "study/sweep_spec.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/input_limits.h"
#include "study/margin_options.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/interference.h"
#include "swz/srdf_loader.h"
#include "swz/swz_run.h"
#include "swz/units.h"

namespace swz::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr long long kMaxDesigns = 1000000;

/// Reads a whole file. @throws InputError naming it.
std::string ReadFile(const std::string& path) {
  std::error_code ec;
  std::ifstream in;
  if (fs::is_regular_file(path, ec)) in.open(path, std::ios::binary);
  if (!in.is_open() || !in) throw InputError(path + ": cannot read file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Hex64(std::uint64_t h) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

/// FNV-1a, 64 bits.
std::uint64_t Fnv1a(const std::string& text, std::uint64_t h = 1469598103934665603ULL) {
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

/// Checks and reads the members of one JSON object, naming each key in errors.
class Reader {
 public:
  Reader(const std::string& file, const json& object, std::string path)
      : file_(file), object_(object), path_(std::move(path)) {
    if (!object_.is_object()) Fail(path_, "must be an object");
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& why) const {
    throw InputError(file_ + ": key '" + key + "': " + why);
  }
  std::string Key(const std::string& name) const { return path_.empty() ? name : path_ + "." + name; }
  void OnlyKeys(const std::set<std::string>& allowed) const {
    for (const auto& [name, value] : object_.items()) {
      if (!allowed.count(name)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Fail(Key(name), "unknown key (expected one of " + list + ")");
      }
    }
  }
  bool Has(const std::string& name) const { return object_.contains(name); }
  const json& Get(const std::string& name) const {
    if (!Has(name)) Fail(Key(name), "missing");
    return object_.at(name);
  }
  double Number(const std::string& name) const {
    const json& v = Get(name);
    if (!v.is_number() || !std::isfinite(v.get<double>())) Fail(Key(name), "must be a finite number");
    return v.get<double>();
  }
  double Positive(const std::string& name) const {
    const double v = Number(name);
    if (!(v > 0)) Fail(Key(name), "must be positive, got " + Get(name).dump());
    return v;
  }
  long long Integer(const std::string& name, long long lo, long long hi) const {
    const json& v = Get(name);
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
      Fail(Key(name), "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v.get<long long>();
  }
  std::string String(const std::string& name) const {
    const json& v = Get(name);
    if (!v.is_string() || v.get<std::string>().empty()) Fail(Key(name), "must be a non-empty string");
    return v.get<std::string>();
  }
  bool Bool(const std::string& name) const {
    const json& v = Get(name);
    if (!v.is_boolean()) Fail(Key(name), "must be true or false");
    return v.get<bool>();
  }

 private:
  std::string file_;
  const json& object_;
  std::string path_;
};

SweepParameter ReadParameter(const Reader& parameters, const std::string& key, bool hypercube,
                             const std::string& file) {
  const Reader p(file, parameters.Get(key), "parameters." + key);
  SweepParameter out;
  out.key = key;
  if (p.Has("value")) {
    p.OnlyKeys({"value"});
    out.min = out.max = p.Number("value");
    out.count = 1;
    return out;
  }
  p.OnlyKeys(hypercube ? std::set<std::string>{"range"} : std::set<std::string>{"range", "count"});
  const json& range = p.Get("range");
  if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number() ||
      !std::isfinite(range[0].get<double>()) || !std::isfinite(range[1].get<double>()) ||
      range[0].get<double>() > range[1].get<double>()) {
    p.Fail(p.Key("range"), "must be [min, max], finite numbers with min <= max, got " + range.dump());
  }
  out.min = range[0].get<double>();
  out.max = range[1].get<double>();
  if (!hypercube) {
    if (!p.Has("count"))
      p.Fail(p.Key("count"), "missing (a grid needs a count per range; or give top-level 'samples')");
    out.count = static_cast<int>(p.Integer("count", 1, kMaxDesigns));
    if (out.count == 1 && out.min != out.max) p.Fail(p.Key("count"), "1 needs min == max (or use 'value')");
  }
  return out;
}

std::string ResolveBeside(const std::string& spec_path, const std::string& file) {
  const fs::path p(file);
  if (p.is_absolute()) return p.lexically_normal().string();
  fs::path dir = fs::path(spec_path).parent_path();
  return (dir / p).lexically_normal().string();
}

}  // namespace

const std::vector<std::string>& SweepParameterKeys() {
  static const std::vector<std::string> keys = {"a_m",
                                                "b_m",
                                                "l_m",
                                                "r_m",
                                                "ball_max_tilt_deg",
                                                "link_section_scale",
                                                "active_lower_deg",
                                                "active_upper_deg",
                                                "passive_lower_deg",
                                                "passive_upper_deg"};
  return keys;
}

json ReadJsonFile(const std::string& path) {
  CheckFileSize(path, kJsonLimits);
  const std::string text = ReadFile(path);
  CheckJsonLimits(text, path, kJsonLimits);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number such as 1e400
    std::string what = e.what();
    for (char& c : what) c = c == '\n' ? ' ' : c;
    throw InputError(path + ": not valid JSON: " + what);
  }
}

/// The spec's "margins" (issue 32), text with units as the command line's flags, each checked as they
/// are (one line naming the spec key): {"clearance": "5mm", "joint_margin": "2deg", "pose_margin":
/// "0.5deg,2mm", "singularity_margin": "0.05"}. One entry per margin.
static void ReadSpecMargins(const std::string& path, const json& value, DesignRunOptions* design) {
  const Reader margins(path, value, "margins");
  SliceSearchOptions& slice = design->run.slice;
  using Apply = void (*)(const std::string& text, const std::string& key, DesignRunOptions* design);
  static const std::vector<std::pair<const char*, Apply>> kinds = {
      {"clearance", [](const std::string& t, const std::string& k,
                       DesignRunOptions* d) { d->run.slice.clearance_margin_m = ParseLength(t, k); }},
      {"joint_margin", [](const std::string& t, const std::string& k,
                          DesignRunOptions* d) { d->run.slice.joint_margin_rad = ParseAngle(t, k); }},
      {"pose_margin", [](const std::string& t, const std::string& k,
                         DesignRunOptions* d) { d->pose_margin = study::ParsePoseMargin(t, k); }},
      {"singularity_margin",
       [](const std::string& t, const std::string& k, DesignRunOptions* d) {
         d->run.slice.singularity_margin = ParseDimensionless(t, k);
       }},
  };
  std::set<std::string> keys;
  for (const auto& kind : kinds) keys.insert(kind.first);
  margins.OnlyKeys(keys);
  for (const auto& [key, apply] : kinds) {
    if (!margins.Has(key)) continue;
    const std::string name = std::string("margins.") + key;
    apply(margins.String(key), path + ": key '" + name + "'", design);
  }
  try {
    ValidateMargins(slice.clearance_margin_m, slice.joint_margin_rad);
  } catch (const OptionValueError& e) {
    margins.Fail(
        e.quantity() == std::string(kQuantityClearanceMargin) ? "margins.clearance" : "margins.joint_margin",
        e.problem());
  }
  try {
    ValidateSingularityMargin(slice.singularity_margin);
  } catch (const OptionValueError& e) {
    margins.Fail("margins.singularity_margin", e.problem());
  }
  if (!slice.include_s3 && (slice.clearance_margin_m > 0 || slice.joint_margin_rad > 0))
    margins.Fail("margins", "clearance and joint_margin are S3's margins: not with skip_s3");
}

SweepSpec LoadSweepSpec(const std::string& path) {
  return SweepSpecFromJson(path, ReadJsonFile(path), {});
}

SweepSpec SweepSpecFromJson(const std::string& path, const json& root,
                            const std::set<std::string>& extra_keys) {
  const Reader top(path, root, "");
  const bool ranges_only = !extra_keys.empty();  // swz optimize's spec: bounds, no samples
  std::set<std::string> allowed = {"robot",     "srdf",   "parameters", "resolution",        "branch",
                                   "collision", "method", "skip_s3",    "cylinder_height_m", "cone_axis",
                                   "no_srdf",   "margins"};
  if (!ranges_only) allowed.insert({"samples", "seed"});
  allowed.insert(extra_keys.begin(), extra_keys.end());
  top.OnlyKeys(allowed);
  SweepSpec spec;
  spec.spec_path = path;
  spec.robot_path = ResolveBeside(path, top.String("robot"));
  if (top.Has("srdf")) spec.srdf_path = ResolveBeside(path, top.String("srdf"));
  spec.no_srdf = top.Has("no_srdf") && top.Bool("no_srdf");
  if (spec.no_srdf && !spec.srdf_path.empty()) top.Fail("no_srdf", "not with 'srdf'");
  if (ranges_only) {
    // Each parameter a range (or a value), read as a Latin hypercube's; the spec's "seed" is its own.
  } else if (top.Has("samples")) {
    spec.samples = static_cast<int>(top.Integer("samples", 1, kMaxDesigns));
    spec.seed = top.Has("seed") ? static_cast<std::uint64_t>(top.Integer("seed", 0, (1LL << 53))) : 0;
  } else if (top.Has("seed")) {
    top.Fail("seed", "only with 'samples' (a Latin hypercube)");
  }
  const Reader parameters(path, top.Get("parameters"), "parameters");
  parameters.OnlyKeys(std::set<std::string>(SweepParameterKeys().begin(), SweepParameterKeys().end()));
  long long designs = 1;
  for (const std::string& key : SweepParameterKeys()) {
    if (!parameters.Has(key)) continue;
    spec.parameters.push_back(ReadParameter(parameters, key, ranges_only || spec.samples > 0, path));
    designs *= std::max(1, spec.parameters.back().count);
    if (designs > kMaxDesigns) top.Fail("parameters", "the grid has more than 10^6 designs");
  }
  if (spec.parameters.empty()) top.Fail("parameters", "names no parameter to vary");

  const Reader resolution(path, top.Get("resolution"), "resolution");
  resolution.OnlyKeys({"z_min_m", "z_max_m", "z_step_m", "angle_step_deg", "max_radius_deg", "tolerance_deg",
                       "block_heave_m", "s1_s2_to_s3", "cover_sectors"});
  RunOptions& run = spec.design.run;
  run = DesignStudyRunOptions();  // the design studies' tolerance, search cap and blocks unless asked
  run.z_min_m = resolution.Has("z_min_m") ? resolution.Number("z_min_m") : 0.0;
  spec.design.z_max_is_reach = !resolution.Has("z_max_m");
  if (!spec.design.z_max_is_reach) {
    run.z_max_m = resolution.Number("z_max_m");
    if (run.z_max_m < run.z_min_m) resolution.Fail("resolution.z_max_m", "is below z_min_m");
  }
  run.z_step_m = resolution.Positive("z_step_m");
  run.slice.angle_step_rad = DegToRad(resolution.Positive("angle_step_deg"));
  if (resolution.Has("max_radius_deg"))
    run.slice.max_radius_rad = DegToRad(resolution.Positive("max_radius_deg"));
  if (resolution.Has("tolerance_deg"))
    run.slice.tolerance_rad = DegToRad(resolution.Positive("tolerance_deg"));
  if (resolution.Has("block_heave_m")) run.block_heave_m = resolution.Number("block_heave_m");
  if (resolution.Has("s1_s2_to_s3")) run.slice.s1_s2_to_s3 = resolution.Bool("s1_s2_to_s3");
  if (resolution.Has("cover_sectors")) {
    const double sectors = resolution.Number("cover_sectors");
    if (!(sectors == std::floor(sectors) && sectors >= kMinCoverSectors && sectors <= kMaxCoverSectors)) {
      resolution.Fail("resolution.cover_sectors", "must be a whole number in [" +
                                                      std::to_string(kMinCoverSectors) + ", " +
                                                      std::to_string(kMaxCoverSectors) + "]");
    }
    run.slice.cover_sectors = static_cast<int>(sectors);
  }
  // The library's own checks of the resolution, its errors naming the spec's keys.
  try {
    ValidateSliceOptions(run.slice);
    ValidateBlockHeave(run.block_heave_m);
    if (!spec.design.z_max_is_reach) HeaveGrid(run.z_min_m, run.z_max_m, run.z_step_m);
  } catch (const OptionValueError& e) {
    static const std::vector<std::pair<const char*, const char*>> keys = {
        {kQuantityZMin, "resolution.z_min_m"},
        {kQuantityZMax, "resolution.z_max_m"},
        {kQuantityZStep, "resolution.z_step_m"},
        {kQuantityAngleStep, "resolution.angle_step_deg"},
        {kQuantityMaxRadius, "resolution.max_radius_deg"},
        {kQuantityTolerance, "resolution.tolerance_deg"},
        {kQuantityBlockHeave, "resolution.block_heave_m"},
        {kQuantityCoverSectors, "resolution.cover_sectors"}};
    for (const auto& [quantity, key] : keys) {
      if (e.quantity() == quantity) resolution.Fail(key, e.problem());
    }
    throw;
  }
  const std::string key_prefix = path + ": key '";
  if (top.Has("branch")) run.slice.mode = ParseWorkingMode(top.String("branch"), key_prefix + "branch'");
  if (top.Has("collision")) {
    run.slice.collision = ParseCollisionBackend(top.String("collision"), key_prefix + "collision'");
  }
  if (top.Has("method")) run.slice.method = ParseSearchMethod(top.String("method"), key_prefix + "method'");
  if (top.Has("skip_s3")) run.slice.include_s3 = !top.Bool("skip_s3");
  if (top.Has("cylinder_height_m")) spec.design.cylinder_height_m = top.Positive("cylinder_height_m");
  if (top.Has("margins")) ReadSpecMargins(path, top.Get("margins"), &spec.design);
  if (top.Has("cone_axis")) {
    const std::string axis = top.String("cone_axis");
    if (axis == "reaim") {
      spec.design.cone_axis = ConeAxis::kReaimAtHome;
    } else if (axis == "fixed") {
      spec.design.cone_axis = ConeAxis::kFixed;
    } else {
      top.Fail("cone_axis", "must be \"reaim\" or \"fixed\", got \"" + axis + "\"");
    }
  }
  // The fingerprint covers what the results depend on: the spec as parsed and the robot files.
  // The resolution as used (defaults included): a journal computed under other defaults is another sweep's.
  std::uint64_t h = Fnv1a(root.dump());
  {
    std::ostringstream used;
    used.precision(17);
    used << " tolerance_rad " << run.slice.tolerance_rad << " max_radius_rad " << run.slice.max_radius_rad
         << " block_heave_m " << run.block_heave_m << " s1_s2_to_s3 " << run.slice.s1_s2_to_s3;
    // Absent from fingerprints before cover_sectors existed (32 then): a journal of the same settings
    // keeps its fingerprint.
    if (run.slice.cover_sectors != kDefaultCoverSectors) used << " cover_sectors " << run.slice.cover_sectors;
    h = Fnv1a(used.str(), h);
  }
  std::error_code ec;
  if (!fs::is_regular_file(spec.robot_path, ec)) top.Fail("robot", spec.robot_path + ": cannot read file");
  if (!spec.srdf_path.empty() && !fs::is_regular_file(spec.srdf_path, ec)) {
    top.Fail("srdf", spec.srdf_path + ": cannot read file");
  }
  h = Fnv1a(ReadFile(spec.robot_path), h);
  const std::string srdf = spec.srdf_path.empty() ? DefaultSrdfPath(spec.robot_path) : spec.srdf_path;
  if (!spec.no_srdf && fs::is_regular_file(srdf, ec)) h = Fnv1a(ReadFile(srdf), h);
  spec.fingerprint = Hex64(h);
  return spec;
}

std::vector<SweepDesign> SweepDesigns(const SweepSpec& spec) {
  const size_t n_params = spec.parameters.size();
  std::vector<SweepDesign> designs;
  if (spec.samples > 0) {
    const int n = spec.samples;
    std::mt19937_64 rng(spec.seed);
    auto uniform = [&rng]() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    designs.resize(n);
    for (int k = 0; k < n; ++k) {
      designs[k].id = k;
      designs[k].values.resize(n_params);
    }
    for (size_t j = 0; j < n_params; ++j) {
      std::vector<int> strata(n);
      for (int k = 0; k < n; ++k) strata[k] = k;
      for (int k = n - 1; k > 0; --k) std::swap(strata[k], strata[rng() % static_cast<std::uint64_t>(k + 1)]);
      const SweepParameter& p = spec.parameters[j];
      for (int k = 0; k < n; ++k)
        designs[k].values[j] = p.min + (strata[k] + uniform()) / n * (p.max - p.min);
    }
    return designs;
  }
  long long total = 1;
  for (const SweepParameter& p : spec.parameters) total *= p.count;
  for (long long id = 0; id < total; ++id) {
    SweepDesign d;
    d.id = static_cast<int>(id);
    d.values.resize(n_params);
    long long rest = id;
    for (size_t j = n_params; j-- > 0;) {  // last parameter fastest
      const SweepParameter& p = spec.parameters[j];
      const long long index = rest % p.count;
      rest /= p.count;
      d.values[j] =
          p.count == 1 ? p.min : p.min + (p.max - p.min) * static_cast<double>(index) / (p.count - 1);
    }
    designs.push_back(std::move(d));
  }
  return designs;
}

DesignParameters ToDesignParameters(const SweepSpec& spec, const SweepDesign& design) {
  DesignParameters p;
  p.cone_axis = spec.design.cone_axis;
  for (size_t j = 0; j < spec.parameters.size(); ++j) {
    const std::string& key = spec.parameters[j].key;
    const double v = design.values[j];
    if (key == "a_m")
      p.platform_radius_m = v;
    else if (key == "b_m")
      p.base_radius_m = v;
    else if (key == "l_m")
      p.active_length_m = v;
    else if (key == "r_m")
      p.passive_length_m = v;
    else if (key == "ball_max_tilt_deg")
      p.ball_max_tilt_rad = DegToRad(v);
    else if (key == "link_section_scale")
      p.link_section_scale = v;
    else if (key == "active_lower_deg")
      p.active_lower_rad = DegToRad(v);
    else if (key == "active_upper_deg")
      p.active_upper_rad = DegToRad(v);
    else if (key == "passive_lower_deg")
      p.passive_lower_rad = DegToRad(v);
    else if (key == "passive_upper_deg")
      p.passive_upper_rad = DegToRad(v);
  }
  return p;
}

/// The swz run flags that give a design's rows exactly, with its URDF (the resolution but z_max, which is
/// each design's l + r or the spec's z_max_m).
nlohmann::json StudyResolutionJson(const RunOptions& run, bool z_max_is_reach) {
  return {{"z_min_m", run.z_min_m},
          {"z_max_m", z_max_is_reach ? nlohmann::json("l + r of each design") : nlohmann::json(run.z_max_m)},
          {"z_step_m", run.z_step_m},
          {"angle_step_deg", RadToDeg(run.slice.angle_step_rad)},
          {"tolerance_deg", RadToDeg(run.slice.tolerance_rad)},
          {"max_radius_deg", RadToDeg(run.slice.max_radius_rad)},
          {"block_heave_m", run.block_heave_m},
          {"s1_s2_to_s3", run.slice.s1_s2_to_s3},
          {"cover_sectors", run.slice.cover_sectors},
          {"swz_run_flags", SwzRunFlags(run)}};
}

std::string SwzRunFlags(const RunOptions& run) {
  char text[320];
  std::snprintf(
      text, sizeof text,
      "--z-min %.15gm --z-step %.15gm --angle-step %.15gdeg --tolerance %.15gdeg --max-radius %.15gdeg "
      "--block-heave %.15gm%s --cover-sectors %d",
      run.z_min_m, run.z_step_m, RadToDeg(run.slice.angle_step_rad), RadToDeg(run.slice.tolerance_rad),
      RadToDeg(run.slice.max_radius_rad), run.block_heave_m, run.slice.s1_s2_to_s3 ? " --s1-s2-to-s3" : "",
      run.slice.cover_sectors);
  return text;
}

}  // namespace swz::study
