#include "cli/run_arguments.h"

#include <utility>
#include <vector>

#include "swz/error.h"

namespace swz::cli {
namespace {

/// The stored text options: JSON key and member.
std::vector<std::pair<const char*, std::string RunArguments::*>> TextFields() {
  return {{"robot", &RunArguments::robot},
          {"z_min", &RunArguments::z_min},
          {"z_max", &RunArguments::z_max},
          {"z_step", &RunArguments::z_step},
          {"angle_step", &RunArguments::angle_step},
          {"max_radius", &RunArguments::max_radius},
          {"branch", &RunArguments::branch},
          {"out", &RunArguments::out_dir},
          {"csv", &RunArguments::csv},
          {"srdf", &RunArguments::srdf},
          {"collision", &RunArguments::collision},
          {"method", &RunArguments::method},
          {"cylinder_height", &RunArguments::cylinder_height},
          {"cylinder_radius", &RunArguments::cylinder_radius}};
}

}  // namespace

nlohmann::json RunArgumentsJson(const RunArguments& args) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, member] : TextFields()) j[key] = args.*member;
  j["skip_s3"] = args.skip_s3;
  j["ignore_joint_limits"] = args.ignore_joint_limits;
  return j;
}

RunArguments RunArgumentsFromJson(const nlohmann::json& j, const RunArguments& base,
                                  const std::string& source) {
  RunArguments args = base;
  if (!j.is_object()) throw InputError(source + ": \"arguments\" is not an object");
  for (const auto& [key, member] : TextFields()) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_string())
      throw InputError(source + ": arguments." + key + " missing or not text");
    args.*member = it->get<std::string>();
  }
  for (const auto& [key, member] : {std::pair<const char*, bool RunArguments::*>{"skip_s3", &RunArguments::skip_s3},
                                    {"ignore_joint_limits", &RunArguments::ignore_joint_limits}}) {
    const auto flag = j.find(key);
    if (flag == j.end() || !flag->is_boolean())
      throw InputError(source + ": arguments." + key + " missing or not true/false");
    args.*member = flag->get<bool>();
  }
  return args;
}

}  // namespace swz::cli
