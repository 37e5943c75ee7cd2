// SPDX-License-Identifier: BSD-3-Clause
// swz's robots as ROS tools read them (Debian's ROS packages): resource_retriever (what RViz uses to load
// meshes) resolves every mesh URI of every shipped URDF to the file swz loads, and kdl_parser +
// orocos-kdl build each URDF's tree, in which the joint vector `swz pose` exports (urdf_joint_positions)
// closes every loop: each leg's ball frame lands on its platform socket, to 1e-12 m.
#include <gtest/gtest.h>

#include <resource_retriever/retriever.h>
#include <tinyxml2.h>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "results/pose_report.h"
#include "swz/angles.h"
#include "swz/pose_margins.h"
#include "swz/robot_loader.h"
#include "test_robots.h"

namespace swz {
namespace {

const std::vector<std::string> kShippedRobots = {"robots/3rrs_iztech.urdf", "robots/3rrs_iztech_mesh.urdf"};

/// Every <mesh filename=...> of a URDF.
std::vector<std::string> MeshUris(const std::string& urdf_path) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(urdf_path.c_str()), tinyxml2::XML_SUCCESS) << urdf_path;
  std::vector<std::string> uris;
  std::vector<const tinyxml2::XMLElement*> stack = {doc.RootElement()};
  while (!stack.empty()) {
    const tinyxml2::XMLElement* e = stack.back();
    stack.pop_back();
    if (e == nullptr) continue;
    if (std::string(e->Name()) == "mesh" && e->Attribute("filename"))
      uris.push_back(e->Attribute("filename"));
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      stack.push_back(c);
  }
  return uris;
}

std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(RosConsumers, ResourceRetrieverResolvesEveryMeshUriToTheFileSwzLoads) {
  // ROS finds package://swz/... through ROS_PACKAGE_PATH: the repository (or an installed share/swz)
  // is the package, named in package.xml.
  ::setenv("ROS_PACKAGE_PATH", test::SourcePath("").c_str(), 1);
  resource_retriever::Retriever retriever;
  int resolved = 0;
  for (const std::string& robot : kShippedRobots) {
    const RobotModel model = LoadRobot(test::SourcePath(robot));
    std::map<std::string, std::string> path_of_uri;  // as swz resolved them
    for (const BodyModel& body : model.bodies) {
      for (const CollisionShape& shape : body.shapes) {
        if (shape.type == CollisionShape::Type::kMesh) path_of_uri[shape.mesh_uri] = shape.mesh_path;
      }
    }
    for (const std::string& uri : MeshUris(test::SourcePath(robot))) {
      SCOPED_TRACE(robot + ": " + uri);
      EXPECT_EQ(uri.rfind("package://swz/meshes/", 0), 0u) << "a ROS-resolvable URI";
      resource_retriever::MemoryResource resource;
      ASSERT_NO_THROW(resource = retriever.get(uri));
      const std::string bytes(reinterpret_cast<const char*>(resource.data.get()), resource.size);
      const auto swz_path = path_of_uri.find(uri);
      if (swz_path != path_of_uri.end()) EXPECT_EQ(bytes, FileBytes(swz_path->second));  // collision meshes
      EXPECT_EQ(bytes, FileBytes(test::SourcePath("meshes/" + uri.substr(uri.rfind('/') + 1))));
      ++resolved;
    }
  }
  EXPECT_GT(resolved, 20);
}

/// The frame of `segment` in the tree's root frame at joint values q.
KDL::Frame Fk(const KDL::Tree& tree, const KDL::JntArray& q, const std::string& segment) {
  KDL::TreeFkSolverPos_recursive solver(tree);
  KDL::Frame frame;
  EXPECT_GE(solver.JntToCart(q, frame, segment), 0) << segment;
  return frame;
}

TEST(RosConsumers, KdlTreeClosesEveryLoopAtTheExportedJointVector) {
  for (const std::string& robot : kShippedRobots) {
    SCOPED_TRACE(robot);
    const RobotModel model = LoadRobot(test::SourcePath(robot));
    KDL::Tree tree;
    ASSERT_TRUE(kdl_parser::treeFromFile(test::SourcePath(robot), tree));
    std::map<std::string, unsigned> q_index;  // joint name -> index in the JntArray
    for (const auto& [name, element] : tree.getSegments()) {
      const KDL::Joint& joint = element.segment.getJoint();
      if (joint.getType() != KDL::Joint::None) q_index[joint.getName()] = element.q_nr;
    }
    EXPECT_EQ(q_index.size(), 6u) << "three active and three passive revolute joints";
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0, 1);
    int closed = 0;
    for (const WorkingMode& mode : test::AllWorkingModes()) {
      PoseCheckOptions options;
      options.mode = mode;
      for (int k = 0; k < 20; ++k) {
        const double tilt = DegToRad(25) * std::sqrt(unit(rng)), w = 2 * kPi * unit(rng);
        const PlatformPose x{tilt * std::cos(w), tilt * std::sin(w), 0.4 + 0.9 * unit(rng)};
        const PoseSolution s = SolvePose(model, x, mode);
        if (!s.reachable) continue;
        const nlohmann::json exported = PoseReport(model, x, options)["urdf_joint_positions"];
        KDL::JntArray q(tree.getNrOfJoints());
        for (const nlohmann::json& joint : exported["revolute"]) {
          q(q_index.at(joint["name"].get<std::string>())) = joint["position_rad"].get<double>();
        }
        // kdl_parser makes the floating joint fixed at its <origin>; a URDF consumer applies the
        // floating value q after it: X_B_P = X_origin * X(q).
        const nlohmann::json& floating = exported["floating"];
        const auto& t = floating["xyz_m"];
        const auto& r = floating["quaternion_xyzw"];
        const KDL::Frame X_origin_P(KDL::Rotation::Quaternion(r[0], r[1], r[2], r[3]),
                                    KDL::Vector(t[0], t[1], t[2]));
        const std::string platform = model.body(BodyId::kPlatform).name;
        const KDL::Frame X_B_origin = Fk(tree, q, platform);
        for (const LegModel& leg : model.legs) {
          const KDL::Frame ball = Fk(tree, q, leg.ball_link);
          const KDL::Frame socket =
              X_B_origin * X_origin_P * X_B_origin.Inverse() * Fk(tree, q, leg.socket_link);
          EXPECT_LT((ball.p - socket.p).Norm(), 1e-12) << leg.ball_link << " vs " << leg.socket_link;
        }
        ++closed;
      }
    }
    EXPECT_GT(closed, 100);
  }
}

TEST(RosConsumers, SrdfHomeIsTheAssembledRobot) {
  // The SRDF's group_state "home" (what MoveIt shows first) is swz pose's joint vector at the floating
  // joint's origin, level, branch out, and all zero; in KDL it closes every loop with the platform at that
  // origin.
  for (const std::string& robot : kShippedRobots) {
    SCOPED_TRACE(robot);
    const RobotModel model = LoadRobot(test::SourcePath(robot));
    tinyxml2::XMLDocument srdf;
    ASSERT_EQ(srdf.LoadFile(model.srdf_path.c_str()), tinyxml2::XML_SUCCESS);
    std::map<std::string, double> home;
    for (const tinyxml2::XMLElement* state = srdf.RootElement()->FirstChildElement("group_state"); state;
         state = state->NextSiblingElement("group_state")) {
      if (std::string(state->Attribute("name")) != "home") continue;
      for (const tinyxml2::XMLElement* j = state->FirstChildElement("joint"); j;
           j = j->NextSiblingElement("joint")) {
        home[j->Attribute("name")] = j->DoubleAttribute("value");
      }
    }
    ASSERT_EQ(home.size(), 6u);
    // The shipped URDFs turn their revolute origins by the home angles: home is the all-zero vector, what
    // a URDF viewer shows first.
    for (const auto& [name, value] : home) EXPECT_EQ(value, 0.0) << name;
    const double z_home = model.X_B_PlatformJointOrigin.translation().z();
    const PoseSolution s = SolvePose(model, {0, 0, z_home}, {Branch::kOut, Branch::kOut, Branch::kOut});
    ASSERT_TRUE(s.reachable);
    const nlohmann::json exported =
        PoseReport(model, {0, 0, z_home}, PoseCheckOptions{})["urdf_joint_positions"];
    for (const nlohmann::json& joint : exported["revolute"]) {
      EXPECT_NEAR(home.at(joint["name"].get<std::string>()), joint["position_rad"].get<double>(), 1e-12)
          << joint["name"];
    }
    const auto& t = exported["floating"]["xyz_m"];
    EXPECT_LT(std::hypot(t[0].get<double>(), t[1].get<double>(), t[2].get<double>()), 1e-12)
        << "at home the platform is at the floating joint's origin";
    KDL::Tree tree;
    ASSERT_TRUE(kdl_parser::treeFromFile(test::SourcePath(robot), tree));
    KDL::JntArray q(tree.getNrOfJoints());
    for (const auto& [name, element] : tree.getSegments()) {
      const KDL::Joint& joint = element.segment.getJoint();
      if (joint.getType() != KDL::Joint::None) q(element.q_nr) = home.at(joint.getName());
    }
    for (const LegModel& leg : model.legs) {
      EXPECT_LT((Fk(tree, q, leg.ball_link).p - Fk(tree, q, leg.socket_link).p).Norm(), 1e-12)
          << leg.ball_link;
    }
  }
}

}  // namespace
}  // namespace swz
