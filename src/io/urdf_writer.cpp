// SPDX-License-Identifier: BSD-3-Clause
#include "swz/urdf_writer.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "swz/error.h"

namespace swz {
namespace {
namespace fs = std::filesystem;

/// `text` for a double-quoted XML attribute (a file name may hold any of & < > ").
std::string XmlAttribute(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Num(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

/// xyz and rpy of a transform, URDF's convention R = Rz(yaw) Ry(pitch) Rx(roll).
std::string Origin(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.linear();
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  double roll = 0, yaw = 0;
  if (std::hypot(R(0, 0), R(1, 0)) > 1e-12) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: yaw 0
    roll = std::atan2(-R(1, 2), R(1, 1));
  }
  const Eigen::Vector3d t = X.translation();
  return "<origin xyz=\"" + Num(t.x()) + " " + Num(t.y()) + " " + Num(t.z()) + "\" rpy=\"" + Num(roll) + " " +
         Num(pitch) + " " + Num(yaw) + "\"/>";
}

std::string Vec(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

/// Writes a binary STL of the mesh's triangles (shape frame); returns false when the file fails.
bool WriteStl(const TriangleMesh& mesh, const fs::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  char header[80] = "swz: a mesh of a robot model (shape frame, metres)";
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const auto c = mesh.Corners(t);
    const Eigen::Vector3d n = (c[1] - c[0]).cross(c[2] - c[0]).normalized() * mesh.orientation;
    float values[12];
    for (int k = 0; k < 3; ++k) values[k] = static_cast<float>(n[k]);
    for (int v = 0; v < 3; ++v) {
      for (int k = 0; k < 3; ++k) values[3 + 3 * v + k] = static_cast<float>(c[v][k]);
    }
    out.write(reinterpret_cast<const char*>(values), sizeof values);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), sizeof attributes);
  }
  return static_cast<bool>(out);
}

class Writer {
 public:
  Writer(const RobotModel& model, const fs::path& urdf_path) : model_(model), urdf_path_(urdf_path) {}

  std::string Urdf() {
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<!-- Written by swz (WriteRobotUrdf) from the robot model "
        << (model_.source_path.empty() ? model_.name : model_.source_path) << " -->\n";
    out << "<robot name=\"" << model_.name << "\">\n";
    const BodyModel& base = model_.body(BodyId::kBase);
    Link(out, base, base.name, Eigen::Isometry3d::Identity());
    SubLinks(out, base, {});
    for (int i = 0; i < 3; ++i) {
      const LegModel& leg = model_.legs[i];
      const BodyModel& active = model_.body(ActiveBody(i));
      const BodyModel& passive = model_.body(PassiveBody(i));
      Revolute(out, leg.active, base.name, active.name);
      Link(out, active, active.name, Eigen::Isometry3d::Identity());
      SubLinks(out, active, {});
      Revolute(out, leg.passive, active.name, passive.name);
      Link(out, passive, passive.name, Eigen::Isometry3d::Identity());
      Fixed(out, passive.name + "_to_" + leg.ball_link, passive.name, leg.ball_link, leg.X_PassiveBall);
      Link(out, passive, leg.ball_link, leg.X_PassiveBall);
      SubLinks(out, passive, {leg.ball_link});
    }
    const BodyModel& platform = model_.body(BodyId::kPlatform);
    out << "  <joint name=\"" << model_.platform_joint << "\" type=\"floating\">\n    <parent link=\""
        << base.name << "\"/>\n    <child link=\"" << platform.name << "\"/>\n    "
        << Origin(model_.X_B_PlatformJointOrigin) << "\n  </joint>\n";
    Link(out, platform, platform.name, Eigen::Isometry3d::Identity());
    std::vector<std::string> sockets;
    for (const LegModel& leg : model_.legs) {
      const std::string joint = SocketJointName(leg);
      Fixed(out, joint, platform.name, leg.socket_link, leg.X_PlatformSocket);
      Link(out, platform, leg.socket_link, leg.X_PlatformSocket);
      sockets.push_back(leg.socket_link);
    }
    SubLinks(out, platform, sockets);
    out << "</robot>\n";
    return out.str();
  }

  std::string Srdf() const {
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<!-- Written by swz (WriteRobotUrdf): collision list and ball cones "
           "-->\n";
    out << "<robot name=\"" << model_.name << "\">\n";
    for (const DisabledCollision& d : model_.disabled_collisions) {
      out << "  <disable_collisions link1=\"" << d.link1 << "\" link2=\"" << d.link2 << "\" reason=\""
          << (d.reason.empty() ? "Never" : d.reason) << "\"/>\n";
    }
    for (const LegModel& leg : model_.legs) {
      if (!std::isfinite(leg.ball_max_tilt_rad)) continue;
      out << "  <joint_property joint_name=\"" << SocketJointName(leg)
          << "\" property_name=\"ball_max_tilt\" value=\"" << Num(leg.ball_max_tilt_rad) << "\"/>\n";
    }
    out << "</robot>\n";
    return out.str();
  }

  const std::map<fs::path, const TriangleMesh*>& meshes() const { return meshes_; }

 private:
  static std::string SocketJointName(const LegModel& leg) { return leg.socket_link + "_joint"; }

  /// The link `link` of `body`, whose frame is X_Body_Link in the body frame: its shapes.
  void Link(std::ostringstream& out, const BodyModel& body, const std::string& link,
            const Eigen::Isometry3d& X_Body_Link) {
    out << "  <link name=\"" << link << "\">\n";
    for (const CollisionShape& s : body.shapes) {
      if (s.link_name != link) continue;
      const std::string origin = Origin(X_Body_Link.inverse() * s.X_BodyShape);
      std::string geometry;
      switch (s.type) {
        case CollisionShape::Type::kBox: geometry = "<box size=\"" + Vec(s.box_size_m) + "\"/>"; break;
        case CollisionShape::Type::kCylinder:
          geometry = "<cylinder radius=\"" + Num(s.radius_m) + "\" length=\"" + Num(s.length_m) + "\"/>";
          break;
        case CollisionShape::Type::kSphere: geometry = "<sphere radius=\"" + Num(s.radius_m) + "\"/>"; break;
        case CollisionShape::Type::kMesh: {
          // meshes/<URDF stem>/: two designs in one folder never share (or overwrite) a mesh.
          const fs::path file = fs::path("meshes") / urdf_path_.stem() /
                                (link + "_" + std::to_string(s.index_in_link) + ".stl");
          meshes_[urdf_path_.parent_path() / file] = s.mesh.get();
          geometry = "<mesh filename=\"" + XmlAttribute(file.generic_string()) + "\"/>";
          break;
        }
      }
      for (const char* tag : {"visual", "collision"}) {
        out << "    <" << tag << ">\n      " << origin << "\n      <geometry>" << geometry
            << "</geometry>\n    </" << tag << ">\n";
      }
    }
    out << "  </link>\n";
  }

  void Revolute(std::ostringstream& out, const RevoluteJointModel& j, const std::string& parent,
                const std::string& child) const {
    out << "  <joint name=\"" << j.name << "\" type=\"" << (j.has_limits ? "revolute" : "continuous")
        << "\">\n    <parent link=\"" << parent << "\"/>\n    <child link=\"" << child << "\"/>\n    "
        << Origin(j.X_ParentJoint) << "\n    <axis xyz=\"" << Vec(j.axis_J) << "\"/>\n";
    if (j.has_limits) {
      out << "    <limit lower=\"" << Num(j.lower_rad) << "\" upper=\"" << Num(j.upper_rad)
          << "\" effort=\"0\" velocity=\"0\"/>\n";
    }
    out << "  </joint>\n";
  }

  static void Fixed(std::ostringstream& out, const std::string& name, const std::string& parent,
                    const std::string& child, const Eigen::Isometry3d& X) {
    out << "  <joint name=\"" << name << "\" type=\"fixed\">\n    <parent link=\"" << parent
        << "\"/>\n    <child link=\"" << child << "\"/>\n    " << Origin(X) << "\n  </joint>\n";
  }

  /// The body's other fixed links (not its own link, not `placed`), at the body frame.
  void SubLinks(std::ostringstream& out, const BodyModel& body, const std::vector<std::string>& placed) {
    for (const std::string& link : body.link_names) {
      bool skip = link == body.name;
      for (const std::string& p : placed) skip |= link == p;
      if (skip) continue;
      Fixed(out, body.name + "_to_" + link, body.name, link, Eigen::Isometry3d::Identity());
      Link(out, body, link, Eigen::Isometry3d::Identity());
    }
  }

  const RobotModel& model_;
  fs::path urdf_path_;
  std::map<fs::path, const TriangleMesh*> meshes_;
};

void WriteText(const fs::path& path, const std::string& text) {
  const fs::path temp = path.string() + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw InputError(path.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) throw InputError(path.string() + ": cannot write (" + ec.message() + ")");
}

}  // namespace

std::vector<std::string> WriteRobotUrdf(const RobotModel& model, const std::string& urdf_path) {
  const fs::path urdf(urdf_path);
  Writer writer(model, urdf);
  const std::string urdf_text = writer.Urdf();
  std::error_code ec;
  if (urdf.has_parent_path()) fs::create_directories(urdf.parent_path(), ec);
  std::vector<std::string> written;
  for (const auto& [path, mesh] : writer.meshes()) {
    fs::create_directories(path.parent_path(), ec);
    if (mesh == nullptr || !WriteStl(*mesh, path))
      throw InputError(path.string() + ": cannot write the mesh");
    written.push_back(path.string());
  }
  const fs::path srdf = fs::path(urdf).replace_extension(".srdf");
  WriteText(srdf, writer.Srdf());
  WriteText(urdf, urdf_text);
  written.insert(written.begin(), {urdf.string(), srdf.string()});
  return written;
}

}  // namespace swz
