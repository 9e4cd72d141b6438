#include "kinematics/urdf_robot.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>

#include "common/format.h"

namespace busboy {
namespace {

constexpr std::array<const char*, kArmJoints> kJointNames{
    "shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
    "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
constexpr double kFormTolerance = 1e-9;

// urdfdom reports through console_bridge, which prints; collect the text for the exception
// instead, since libraries here never print.
class CollectingHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .toRotationMatrix();
  return t;
}

struct DhPart {
  double d;
  double a;
  double alpha;
};

// Reads a joint origin of the form xyz="a 0 d" rpy="alpha 0 0".
DhPart dhFromOrigin(const urdf::Pose& pose, const std::string& where) {
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;
  pose.rotation.getRPY(roll, pitch, yaw);
  if (std::abs(pose.position.y) > kFormTolerance || std::abs(pitch) > kFormTolerance ||
      std::abs(yaw) > kFormTolerance) {
    throw UrdfError(where + ": origin xyz=\"" + formatFixed(pose.position.x, 6) + " " +
                    formatFixed(pose.position.y, 6) + " " + formatFixed(pose.position.z, 6) +
                    "\" rpy=\"" + formatFixed(roll, 6) + " " + formatFixed(pitch, 6) + " " +
                    formatFixed(yaw, 6) +
                    "\" is not of the UR form xyz=\"a 0 d\" rpy=\"alpha 0 0\"");
  }
  return {pose.position.z, pose.position.x, roll};
}

urdf::JointConstSharedPtr requireJoint(const urdf::ModelInterface& m, const std::string& name,
                                       const std::string& file) {
  auto joint = m.getJoint(name);
  if (!joint) throw UrdfError(file + ": joint '" + name + "' is missing");
  return joint;
}

// The fixed joint whose child is `child`, checked to come from `parent`.
urdf::JointConstSharedPtr fixedJointBetween(const urdf::ModelInterface& m, const std::string& parent,
                                            const std::string& child, const std::string& file) {
  auto link = m.getLink(child);
  if (!link) throw UrdfError(file + ": link '" + child + "' is missing");
  auto joint = link->parent_joint;
  if (!joint || joint->type != urdf::Joint::FIXED || joint->parent_link_name != parent) {
    throw UrdfError(file + ": link '" + child + "' must hang on '" + parent + "' by a fixed joint");
  }
  return joint;
}

}  // namespace

std::filesystem::path resolveMeshPath(const std::string& reference, const std::filesystem::path& urdf_dir,
                                      const std::vector<std::filesystem::path>& search_path) {
  std::vector<std::filesystem::path> candidates;
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  if (reference.rfind(kPackage, 0) == 0) {
    const std::string rest = reference.substr(kPackage.size());
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
    for (const auto& root : search_path) {
      candidates.push_back(root / inside);
      candidates.push_back(root / package / inside);
    }
  } else {
    const std::filesystem::path p = reference.rfind(kFile, 0) == 0 ? reference.substr(kFile.size()) : reference;
    if (p.is_absolute()) {
      candidates.push_back(p);
    } else {
      candidates.push_back(urdf_dir / p);
      for (const auto& root : search_path) candidates.push_back(root / p);
    }
  }
  std::string searched;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(c, ec)) return c;
    searched += (searched.empty() ? "" : ", ") + c.string();
  }
  throw UrdfError("mesh '" + reference + "' not found (looked for " +
                  (searched.empty() ? std::string("nothing: the search path is empty") : searched) + ")");
}

UrdfRobot loadUrdfRobot(const std::filesystem::path& urdf_path,
                        const std::vector<std::filesystem::path>& mesh_search_path) {
  const std::string file = urdf_path.string();
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) throw UrdfError(file + ": cannot open the URDF for reading");
  std::ostringstream text;
  text << in.rdbuf();

  urdf::ModelInterfaceSharedPtr model;
  {
    static std::mutex parser_mutex;  // console_bridge's handler is process-wide
    const std::lock_guard lock(parser_mutex);
    CollectingHandler handler;
    // Restored however parseURDF leaves, so console_bridge never keeps a dead handler.
    struct Restore {
      ~Restore() { console_bridge::restorePreviousOutputHandler(); }
    };
    console_bridge::useOutputHandler(&handler);
    {
      const Restore restore;
      model = urdf::parseURDF(text.str());
    }
    if (!model) {
      throw UrdfError(file + ": not a valid URDF" + (handler.messages.empty() ? "" : ": " + handler.messages));
    }
  }

  UrParameters params;
  params.name = model->getName();
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    const auto joint = requireJoint(*model, kJointNames[i], file);
    const std::string where = file + ": joint '" + kJointNames[i] + "'";
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
      throw UrdfError(where + ": must be revolute");
    }
    if (std::abs(joint->axis.x) > kFormTolerance || std::abs(joint->axis.y) > kFormTolerance ||
        std::abs(joint->axis.z - 1.0) > kFormTolerance) {
      throw UrdfError(where + ": axis must be \"0 0 1\"");
    }
    if (i > 0) {
      if (joint->parent_link_name != requireJoint(*model, kJointNames[i - 1], file)->child_link_name) {
        throw UrdfError(where + ": does not follow '" + kJointNames[i - 1] + "'");
      }
      const DhPart dh = dhFromOrigin(joint->parent_to_joint_origin_transform, where);
      params.d[i - 1] = dh.d;
      params.a[i - 1] = dh.a;
      params.alpha[i - 1] = dh.alpha;
    } else {
      const urdf::Pose& o = joint->parent_to_joint_origin_transform;
      double r = 0.0, p = 0.0, y = 0.0;
      o.rotation.getRPY(r, p, y);
      if (std::hypot(o.position.x, o.position.y, o.position.z) > kFormTolerance ||
          std::abs(r) + std::abs(p) + std::abs(y) > kFormTolerance) {
        throw UrdfError(where + ": origin must be the identity (the base frame is the DH base)");
      }
    }
    const bool continuous = joint->type == urdf::Joint::CONTINUOUS || !joint->limits;
    params.lower[i] = continuous ? -2.0 * 3.141592653589793 : joint->limits->lower;
    params.upper[i] = continuous ? 2.0 * 3.141592653589793 : joint->limits->upper;
    params.max_speed[i] = joint->limits && joint->limits->velocity > 0.0 ? joint->limits->velocity : 3.141592653589793;
  }
  const std::string wrist3 = requireJoint(*model, kJointNames[5], file)->child_link_name;
  const auto flange = fixedJointBetween(*model, wrist3, "flange", file);
  const DhPart last = dhFromOrigin(flange->parent_to_joint_origin_transform, file + ": joint '" + flange->name + "'");
  params.d[5] = last.d;
  params.a[5] = last.a;
  params.alpha[5] = last.alpha;
  const auto tcp = fixedJointBetween(*model, "flange", "tcp", file);
  const urdf::Pose& t = tcp->parent_to_joint_origin_transform;
  double tr = 0.0, tp = 0.0, ty = 0.0;
  t.rotation.getRPY(tr, tp, ty);
  if (std::abs(t.position.x) + std::abs(t.position.y) + std::abs(tr) + std::abs(tp) + std::abs(ty) > kFormTolerance) {
    throw UrdfError(file + ": joint '" + tcp->name + "': the tool centre point must lie on the flange's z axis");
  }
  // The base's pose in the root frame: compose the joints above base_link.
  const std::string base_name = requireJoint(*model, kJointNames[0], file)->parent_link_name;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  for (auto link = model->getLink(base_name); link && link->parent_joint; link = model->getLink(link->parent_joint->parent_link_name)) {
    if (link->parent_joint->type != urdf::Joint::FIXED) {
      throw UrdfError(file + ": joint '" + link->parent_joint->name + "' above the base must be fixed");
    }
    base = toEigen(link->parent_joint->parent_to_joint_origin_transform) * base;
  }

  UrdfRobot robot{RobotModel(params, base, t.position.z), {}, model->getRoot()->name, {}};
  // The joint tree, parents first (breadth-first from the root).
  std::vector<urdf::LinkConstSharedPtr> frontier{model->getRoot()};
  for (std::size_t k = 0; k < frontier.size(); ++k) {
    for (const auto& child : frontier[k]->child_links) {
      const auto& j = child->parent_joint;
      UrdfJoint joint;
      joint.name = j->name;
      joint.type = j->type == urdf::Joint::PRISMATIC ? UrdfJoint::Type::Prismatic
                   : (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS)
                       ? UrdfJoint::Type::Revolute
                       : UrdfJoint::Type::Fixed;
      joint.parent = j->parent_link_name;
      joint.child = j->child_link_name;
      joint.origin = toEigen(j->parent_to_joint_origin_transform);
      joint.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      robot.joints.push_back(std::move(joint));
      frontier.push_back(child);
    }
  }
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  const std::filesystem::path dir = urdf_path.parent_path();
  for (const auto& link : links) {
    for (const auto& visual : link->visual_array) {
      if (!visual || !visual->geometry || visual->geometry->type != urdf::Geometry::MESH) continue;
      const auto& mesh = dynamic_cast<const urdf::Mesh&>(*visual->geometry);
      LinkVisual v;
      v.link = link->name;
      try {
        v.mesh = resolveMeshPath(mesh.filename, dir, mesh_search_path);
      } catch (const UrdfError& e) {
        throw UrdfError(file + ": link '" + link->name + "': " + e.what());
      }
      v.origin = toEigen(visual->origin);
      v.scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      if (visual->material) {
        const auto& c = visual->material->color;
        v.rgba = {c.r, c.g, c.b, c.a};
      }
      robot.visuals.push_back(std::move(v));
    }
  }
  return robot;
}

std::map<std::string, Eigen::Isometry3d> linkPoses(const UrdfRobot& robot,
                                                   const std::map<std::string, double>& joint_values) {
  std::map<std::string, Eigen::Isometry3d> poses{{robot.root, Eigen::Isometry3d::Identity()}};
  for (const UrdfJoint& j : robot.joints) {
    const auto value = joint_values.find(j.name);
    const double v = value == joint_values.end() ? 0.0 : value->second;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.type == UrdfJoint::Type::Revolute) motion.linear() = Eigen::AngleAxisd(v, j.axis.normalized()).toRotationMatrix();
    if (j.type == UrdfJoint::Type::Prismatic) motion.translation() = v * j.axis.normalized();
    poses[j.child] = poses.at(j.parent) * j.origin * motion;
  }
  return poses;
}

std::map<std::string, double> armJointValues(const JointVector& q) {
  std::map<std::string, double> values;
  for (std::size_t i = 0; i < kArmJoints; ++i) values[kJointNames[i]] = q[i];
  return values;
}

std::filesystem::path resourceDirectory() {
  if (const char* env = std::getenv("BUSBOY_RESOURCES"); env && *env) return env;
  return BUSBOY_SOURCE_RESOURCES;
}

std::filesystem::path cellUrdfPath(const std::string& arm) {
  return resourceDirectory() / "urdf" / (arm + "_cell.urdf");
}

UrdfRobot loadCellRobot(const std::string& arm, const std::filesystem::path& urdf,
                        const std::vector<std::filesystem::path>& mesh_paths) {
  std::vector<std::filesystem::path> search = mesh_paths;
  search.push_back(resourceDirectory());
  return loadUrdfRobot(urdf.empty() ? cellUrdfPath(arm) : urdf, search);
}

}  // namespace busboy
