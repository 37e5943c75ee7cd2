// SPDX-License-Identifier: BSD-3-Clause
#include "cli/run/run_state.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "cli/io/json_text.h"
#include "io/input_limits.h"
#include "swz/error.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

using nlohmann::json;

/// A record that parses as JSON but is not a slice; the reader turns it into an InputError with the line.
struct BadRecord : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// x as [alpha, beta, z] (rad, rad, m).
void PoseText(const PlatformPose& x, JsonText* t) {
  t->BeginArray().Number(x.alpha_rad).Number(x.beta_rad).Number(x.z_m).EndArray();
}

/// r as the member `key` of the slice record, its members sorted (RadiusFrom reads it back).
void RadiusText(const char* key, const SliceRadius& r, JsonText* t) {
  t->Key(key).BeginObject();
  t->Key("direction_rad").Number(r.direction_rad);
  t->Key("element").String(r.limiting_element);
  t->Key("leg").Integer(r.limiting_leg);
  t->Key("limit").String(LimitKindName(r.limit));
  t->Key("pose");
  PoseText(r.limiting_pose, t);
  t->Key("radius_rad").Number(r.radius_rad);
  t->Key("upper_rad").Number(r.upper_rad);
  t->EndObject();
}

/// j[key] as a finite number (null, a NaN written as null, or a string is refused).
double Number(const json& j, const char* key) {
  const json& v = j.at(key);
  if (!v.is_number()) throw BadRecord(std::string(key) + " is not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw BadRecord(std::string(key) + " is not finite");
  return x;
}

/// j[key] as an integer in [lo, hi]. A JSON float (even 2.0), or an integer out of range, is refused:
/// json::get<int> would cast it, which is undefined for a float out of int's range.
long long Integer(const json& j, const char* key, long long lo, long long hi) {
  const json& v = j.at(key);
  if (!v.is_number_integer()) throw BadRecord(std::string(key) + " is not an integer");
  const bool in_range = v.is_number_unsigned()
                            ? v.get<unsigned long long>() <= static_cast<unsigned long long>(hi)
                            : v.get<long long>() >= lo && v.get<long long>() <= hi;
  if (!in_range) throw BadRecord(std::string(key) + " is out of range");
  return v.get<long long>();
}

/// A count: 0 .. 2^62.
long long Count(const json& j, const char* key) {
  return Integer(j, key, 0, 1LL << 62);
}
/// A ray count: 0 .. INT_MAX.
int Rays(const json& j, const char* key) {
  return static_cast<int>(Integer(j, key, 0, 2147483647));
}

PlatformPose PoseFrom(const json& j) {
  if (!j.is_array() || j.size() != 3) throw BadRecord("pose is not [alpha, beta, z]");
  PlatformPose x;
  double* fields[] = {&x.alpha_rad, &x.beta_rad, &x.z_m};
  for (size_t k = 0; k < 3; ++k) {
    if (!j[k].is_number() || !std::isfinite(j[k].get<double>())) {
      throw BadRecord("pose value is not a finite number");
    }
    *fields[k] = j[k].get<double>();
  }
  return x;
}

LimitKind LimitFrom(const std::string& name) {
  for (const LimitKind kind : kAllLimitKinds) {
    if (name == LimitKindName(kind)) return kind;
  }
  throw BadRecord("unknown limit '" + name + "'");
}

SliceRadius RadiusFrom(const json& j) {
  SliceRadius r;
  r.radius_rad = Number(j, "radius_rad");
  r.upper_rad = Number(j, "upper_rad");
  r.direction_rad = Number(j, "direction_rad");
  r.limiting_pose = PoseFrom(j.at("pose"));
  r.limit = LimitFrom(j.at("limit").get<std::string>());
  r.limiting_leg = static_cast<int>(Integer(j, "leg", -1, 2));
  r.limiting_element = j.at("element").get<std::string>();
  if (r.radius_rad < 0) throw BadRecord("radius_rad is negative");
  if (r.upper_rad < r.radius_rad) throw BadRecord("upper_rad is below radius_rad");
  return r;
}

SliceResult SliceFrom(const json& j) {
  SliceResult s;
  s.z_m = Number(j, "z_m");
  s.centre_reachable = j.at("centre_reachable").get<bool>();
  s.s2_at_centre = Number(j, "s2_at_centre");
  s.s1 = RadiusFrom(j.at("s1"));
  s.s2 = RadiusFrom(j.at("s2"));
  s.s3 = RadiusFrom(j.at("s3"));
  s.s1_rays = Rays(j, "s1_rays");
  s.s2_rays = Rays(j, "s2_rays");
  s.s3_rays = Rays(j, "s3_rays");
  s.pose_evaluations = Count(j, "pose_evaluations");
  const json& c = j.at("cross_check");
  s.cross_check.poses = Count(c, "poses");
  s.cross_check.pair_checks = Count(c, "pair_checks");
  s.cross_check.agreements = Count(c, "agreements");
  for (const json& d : c.at("disagreements")) {
    CrossCheckDisagreement x;
    x.pose = PoseFrom(d.at("pose"));
    x.pair = d.at("pair").get<std::string>();
    x.fcl_signed_distance_m = Number(d, "fcl_signed_distance_m");
    x.fcl_interferes = d.at("fcl_interferes").get<bool>();
    x.triangle_interferes = d.at("triangle_interferes").get<bool>();
    x.contained = d.at("contained").get<bool>();
    s.cross_check.disagreements.push_back(x);
  }
  return s;
}

/// The invariants every finished slice satisfies (slice_search.h): the levels nest, r_s3 <= r_s2 <= r_s1,
/// and an uncapped radius's witness lies within the run's bracket.
void CheckInvariants(const SliceResult& s, double max_bracket_rad) {
  if (!(s.s2.radius_rad <= s.s1.radius_rad && s.s3.radius_rad <= s.s2.radius_rad)) {
    throw BadRecord("radii not nested (r_s3 <= r_s2 <= r_s1 fails)");
  }
  const char* names[] = {"s1", "s2", "s3"};
  const SliceRadius* radii[] = {&s.s1, &s.s2, &s.s3};
  for (int k = 0; k < 3; ++k) {
    const SliceRadius& r = *radii[k];
    if (!IsCappedLimit(r.limit) && r.upper_rad - r.radius_rad > max_bracket_rad + 1e-12) {
      throw BadRecord(std::string(names[k]) + " bracket upper_rad - radius_rad exceeds the run's");
    }
  }
}

}  // namespace

std::string RunIdentity(const nlohmann::json& resume_info) {
  return Fnv1a64Hex(resume_info.dump(-1, ' ', false, json::error_handler_t::replace));
}

std::string SliceStateLine(size_t index, const SliceResult& s, const std::string& run_id) {
  // The members in sorted order, as nlohmann-json writes an object (the check signs the text itself).
  JsonText t;
  t.BeginObject();
  t.Key("centre_reachable").Bool(s.centre_reachable);
  t.Key("cross_check").BeginObject();
  t.Key("agreements").Integer(s.cross_check.agreements);
  t.Key("disagreements").BeginArray();
  for (const CrossCheckDisagreement& d : s.cross_check.disagreements) {
    t.BeginObject();
    t.Key("contained").Bool(d.contained);
    t.Key("fcl_interferes").Bool(d.fcl_interferes);
    t.Key("fcl_signed_distance_m").Number(d.fcl_signed_distance_m);
    t.Key("pair").String(d.pair);
    t.Key("pose");
    PoseText(d.pose, &t);
    t.Key("triangle_interferes").Bool(d.triangle_interferes);
    t.EndObject();
  }
  t.EndArray();
  t.Key("pair_checks").Integer(s.cross_check.pair_checks);
  t.Key("poses").Integer(s.cross_check.poses);
  t.EndObject();
  t.Key("index").Unsigned(index);
  t.Key("pose_evaluations").Integer(s.pose_evaluations);
  RadiusText("s1", s.s1, &t);
  t.Key("s1_rays").Integer(s.s1_rays);
  RadiusText("s2", s.s2, &t);
  t.Key("s2_at_centre").Number(s.s2_at_centre);
  t.Key("s2_rays").Integer(s.s2_rays);
  RadiusText("s3", s.s3, &t);
  t.Key("s3_rays").Integer(s.s3_rays);
  t.Key("z_m").Number(s.z_m);
  t.EndObject();
  return SignedLine(t.Take(), run_id);
}

std::map<size_t, SliceResult> ParseSliceStates(std::istream& in, const std::string& source,
                                               const SliceStateRules& rules) {
  const std::vector<double>& grid = rules.grid;
  std::map<size_t, SliceResult> slices;
  std::string line, next;
  bool have = static_cast<bool>(std::getline(in, line));
  for (int number = 1; have; ++number) {
    const bool last = !std::getline(in, next);
    const std::string where = source + ":" + std::to_string(number);
    if (!line.empty()) {
      json j;
      try {
        CheckJsonLimits(line, where, kJsonLimits);
        j = json::parse(line);
      } catch (const json::exception&) {
        if (last) break;  // cut short by a kill while it was written
        throw InputError(where + ": not a JSON slice record");
      }
      try {
        const LineCheck verdict = VerifyAndStripCheck(line, &j, rules.run_id);
        if (verdict == LineCheck::kMissing) throw InputError(where + ": no checksum (\"check\")");
        if (verdict == LineCheck::kMismatch) {
          throw InputError(where +
                           ": checksum mismatch: the line was edited or corrupted, or is another run's");
        }
        const json& index_json = j.at("index");
        if (!index_json.is_number_unsigned()) throw InputError(where + ": index is not a slice number");
        const size_t index = index_json.get<size_t>();
        if (index >= grid.size())
          throw InputError(where + ": slice " + std::to_string(index) + " is off the grid");
        SliceResult slice = SliceFrom(j);
        CheckInvariants(slice, rules.max_bracket_rad);
        if (slice.z_m != grid[index]) {
          throw InputError(where + ": z_m " + std::to_string(slice.z_m) + " is not the grid's slice " +
                           std::to_string(index));
        }
        if (!slices.emplace(index, std::move(slice)).second) {
          throw InputError(where + ": slice " + std::to_string(index) + " appears twice");
        }
      } catch (const InputError&) {
        throw;
      } catch (const std::exception& e) {  // json::exception (missing key, wrong type) or BadRecord
        throw InputError(where + ": bad slice record (" + std::string(e.what()) + ")");
      }
    }
    line = next;
    have = !last;
  }
  return slices;
}

}  // namespace swz::cli
