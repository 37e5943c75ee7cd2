// SPDX-License-Identifier: BSD-3-Clause
// swz pack: packing efficiency of each mesh collision element (Patel et al. 2017, Sec. 3.3.1): the mesh's
// volume over its tight bounding cuboid's and cylinder's, both along the link axis. Table on standard
// output; --json FILE for the same as JSON.
#include <cstdio>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/io/data_folders.h"
#include "study/output_files.h"
#include "study/output_target.h"
#include "swz/angles.h"
#include "swz/error.h"
#include "swz/packing.h"
#include "swz/urdf_loader.h"

namespace swz::cli {

using namespace swz::study;  // the library stage of the design studies
namespace {

struct PackArguments {
  bool yes = false;  ///< --yes: load large meshes
  std::string robot = kDefaultRobot;
  std::string json;
};

nlohmann::json PackingJson(const RobotModel& model, const std::vector<MeshPacking>& rows) {
  nlohmann::json items = nlohmann::json::array();
  for (const MeshPacking& p : rows) {
    items.push_back({{"link", p.link_name},
                     {"collision_index", p.index_in_link},
                     {"mesh", p.mesh_path},
                     {"axis_rule", p.axis_rule},
                     {"axis_body", {p.axis_Body.x(), p.axis_Body.y(), p.axis_Body.z()}},
                     {"volume_m3", p.volume_m3},
                     {"length_m", p.bounds.length_m},
                     {"cuboid_width_m", p.bounds.cuboid_width_m},
                     {"cuboid_depth_m", p.bounds.cuboid_depth_m},
                     {"cuboid_volume_m3", p.bounds.cuboid_volume_m3()},
                     {"cylinder_radius_m", p.bounds.cylinder_radius_m},
                     {"cylinder_volume_m3", p.bounds.cylinder_volume_m3()},
                     {"cuboid_efficiency", p.cuboid_efficiency()},
                     {"cylinder_efficiency", p.cylinder_efficiency()}});
  }
  return {{"robot", model.source_path}, {"meshes", items}};
}

int RunPack(const PackArguments& args) {
  const RobotModel model =
      LoadRobotModel(FindDataFile(args.robot), {args.yes, false, MeshReaderIsolation::kChildProcess});
  if (!args.json.empty()) {
    CheckOutputTarget("--json", args.json);
    RefuseSameFile("--json", args.json, RobotFiles(model));
  }
  const std::vector<MeshPacking> rows = MeshPackingOf(model);  // throws on an open mesh
  if (rows.empty()) throw InputError(args.robot + ": no <collision> element is a mesh; nothing to pack");
  if (!args.json.empty()) WriteFileAtomically(args.json, PackingJson(model, rows).dump(2) + "\n");
  std::printf("# %s: packing efficiency = mesh volume / bounding volume, both along the link axis\n",
              model.source_path.c_str());
  std::printf("%-22s %3s %-28s %12s %9s %17s %8s %12s %8s  %s\n", "link", "#", "mesh", "volume_cm3",
              "length_m", "cuboid_m", "cuboid", "cylinder_r_m", "cylinder", "axis");
  for (const MeshPacking& p : rows) {
    const std::string name = p.mesh_path.substr(p.mesh_path.find_last_of('/') + 1);
    char cuboid[64];
    std::snprintf(cuboid, sizeof cuboid, "%.4f x %.4f", p.bounds.cuboid_width_m, p.bounds.cuboid_depth_m);
    std::printf("%-22s %3d %-28s %12.3f %9.4f %17s %8.3f %12.4f %8.3f  %s\n", p.link_name.c_str(),
                p.index_in_link, name.c_str(), 1e6 * p.volume_m3, p.bounds.length_m, cuboid,
                p.cuboid_efficiency(), p.bounds.cylinder_radius_m, p.cylinder_efficiency(),
                p.axis_rule.c_str());
  }
  if (!args.json.empty()) std::printf("# JSON: %s\n", args.json.c_str());
  return 0;
}

}  // namespace

std::function<int()> AddPackCommand(CLI::App& app) {
  auto args = std::make_shared<PackArguments>();
  CLI::App* cmd = app.add_subcommand(
      "pack",
      "Packing efficiency of each mesh collision element: its volume over its tight bounding cuboid's and "
      "cylinder's along the link axis (Patel et al. 2017, Sec. 3.3.1).");
  cmd->add_option("robot", args->robot, "Robot URDF file")->capture_default_str();
  cmd->add_flag("--yes", args->yes, "Load meshes estimated above 2 million triangles (about 2 GB)");
  cmd->add_option("--json", args->json, "Also write the table as JSON to this file");
  return [args]() { return RunPack(*args); };
}

}  // namespace swz::cli
