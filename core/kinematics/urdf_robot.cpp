#include "kinematics/urdf_robot.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <string_view>

#include "common/format.h"
#include "kinematics/dh_from_chain.h"
#include "model/cell_parameters.h"

namespace busboy {
namespace {

constexpr std::array<const char*, kArmJoints> kJointNames{
    "shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
    "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
constexpr double kFormTolerance = 1e-9;
// How near a chain's derived DH parameters must come to a UR's (m, rad). The official description
// rounds pi/2 to 1.570796327 (2e-10 off); a calibrated one is centimetres and degrees off.
constexpr double kUrFormTolerance = 1e-8;

// urdfdom reports through console_bridge, which prints; collect the text for the exception
// instead, since libraries here never print.
class CollectingHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .toRotationMatrix();
  return t;
}

urdf::JointConstSharedPtr requireJoint(const urdf::ModelInterface& m, const std::string& name,
                                       const std::string& file) {
  auto joint = m.getJoint(name);
  if (!joint) {
    throw UrdfError(
        file + ": joint '" + name + "' is missing (a UR's arm joints are shoulder_pan_joint, " +
        "shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint and wrist_3_joint)");
  }
  return joint;
}

// The fixed joint whose child is `child`, checked to come from `parent`.
urdf::JointConstSharedPtr fixedJointBetween(const urdf::ModelInterface& m,
                                            const std::string& parent, const std::string& child,
                                            const std::string& file) {
  auto link = m.getLink(child);
  if (!link) throw UrdfError(file + ": link '" + child + "' is missing");
  auto joint = link->parent_joint;
  if (!joint || joint->type != urdf::Joint::FIXED || joint->parent_link_name != parent) {
    throw UrdfError(file + ": link '" + child + "' must hang on '" + parent + "' by a fixed joint");
  }
  return joint;
}

std::string typeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "of unknown type";
  }
}

// urdfdom takes joints that close a loop (a link the child of itself or of its own descendant):
// the loop's links then hang on no path from the root, or on two, and walking the tree would never
// end. Such a model is refused before anything walks it, its links' ties cut so that the loop of
// shared pointers is freed with it.
void checkTree(urdf::ModelInterface& m, const std::string& file) {
  const std::string root = m.getRoot()->name;
  std::string problem;
  std::set<std::string> reached{root};
  std::vector<urdf::LinkConstSharedPtr> frontier{m.getRoot()};
  for (std::size_t k = 0; k < frontier.size() && problem.empty(); ++k) {
    for (const auto& child : frontier[k]->child_links) {
      if (!child->parent_joint || child->parent_joint->parent_link_name != frontier[k]->name ||
          !reached.insert(child->name).second) {
        problem = "link '" + child->name +
                  "' is the child of more than one joint (the joints close a loop)";
        break;
      }
      frontier.push_back(child);
    }
  }
  for (auto it = m.links_.begin(); it != m.links_.end() && problem.empty(); ++it) {
    if (reached.count(it->first) == 0) {
      problem = "link '" + it->first + "' hangs on no path from the root '" + root +
                "' (its joints close a loop)";
    }
  }
  if (problem.empty()) return;
  for (auto& [name, link] : m.links_) {
    link->child_links.clear();
    link->child_joints.clear();
  }
  throw UrdfError(file + ": " + problem);
}

// The offset of the first byte of `text` that is not UTF-8, or npos. XML is UTF-8 unless it says
// otherwise, and TinyXML (under urdfdom) takes a lead byte's length on trust: a sequence cut short
// by the end of the text has it read past the end.
std::size_t invalidUtf8At(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t n = c < 0x80           ? 1
                          : (c >> 5) == 0x6  ? 2
                          : (c >> 4) == 0xE  ? 3
                          : (c >> 3) == 0x1E ? 4
                                             : 0;
    if (n == 0 || i + n > text.size()) return i;
    for (std::size_t k = 1; k < n; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return i;
    }
    i += n;
  }
  return std::string_view::npos;
}

// The joint tree, parents first (breadth-first from the root).
std::vector<UrdfJoint> jointTree(const urdf::ModelInterface& m) {
  std::vector<UrdfJoint> joints;
  std::vector<urdf::LinkConstSharedPtr> frontier{m.getRoot()};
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
      joints.push_back(std::move(joint));
      frontier.push_back(child);
    }
  }
  return joints;
}

std::map<std::string, Eigen::Isometry3d> posesOf(
    const std::string& root, const std::vector<UrdfJoint>& joints,
    const std::map<std::string, double>& joint_values) {
  std::map<std::string, Eigen::Isometry3d> poses{{root, Eigen::Isometry3d::Identity()}};
  for (const UrdfJoint& j : joints) {
    const auto value = joint_values.find(j.name);
    const double v = value == joint_values.end() ? 0.0 : value->second;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.type == UrdfJoint::Type::Revolute)
      motion.linear() = Eigen::AngleAxisd(v, j.axis.normalized()).toRotationMatrix();
    if (j.type == UrdfJoint::Type::Prismatic) motion.translation() = v * j.axis.normalized();
    poses[j.child] = poses.at(j.parent) * j.origin * motion;
  }
  return poses;
}

// Whether `link` hangs on `ancestor` (through fixed joints only, if `fixed_only`).
bool hangsBelow(const urdf::ModelInterface& m, const std::string& ancestor, const std::string& link,
                bool fixed_only = true) {
  for (auto l = m.getLink(link); l; l = m.getLink(l->parent_joint->parent_link_name)) {
    if (l->name == ancestor) return true;
    if (!l->parent_joint || (fixed_only && l->parent_joint->type != urdf::Joint::FIXED))
      return false;
  }
  return false;
}

// The frame the RobotModel's flange is (DH frame 6, z out of the flange): the project's own
// "flange", or the official description's "tool0" (whose "flange" has its x axis out of the
// flange).
struct FlangeChoice {
  std::string link;
  bool own_form = false;  // the project's form, which names its tool centre point "tcp" on "flange"
};

FlangeChoice chooseFlange(const urdf::ModelInterface& m,
                          const std::map<std::string, Eigen::Isometry3d>& zero,
                          const std::string& wrist3, const AxisLine& axis6,
                          const std::string& file) {
  constexpr double kAlong = 1e-3;  // rad; nearer misfits are reported by the UR form check
  auto why_not = [&](const std::string& name) -> std::string {
    if (!m.getLink(name)) return "link '" + name + "' is missing";
    // Moving joints between are reported by checkChain.
    if (!hangsBelow(m, wrist3, name, false))
      return "link '" + name + "' does not hang on '" + wrist3 + "'";
    const double c = zero.at(name).linear().col(2).dot(axis6.direction);
    if (c < std::cos(kAlong)) {
      return "link '" + name + "' has its z axis at " +
             formatFixed(std::acos(std::clamp(c, -1.0, 1.0)), 6) +
             " rad to the axis of 'wrist_3_joint'";
    }
    return {};
  };
  const std::string flange = why_not("flange");
  if (flange.empty()) return {"flange", true};
  const std::string tool0 = why_not("tool0");
  if (tool0.empty()) return {"tool0", false};
  if (!m.getLink("tool0")) throw UrdfError(file + ": " + flange);
  throw UrdfError(
      file + ": no flange frame (a link on '" + wrist3 +
      "' with its z axis along the axis of 'wrist_3_joint', named 'flange' or 'tool0'): " + flange +
      "; " + tool0);
}

// The joints from the root to the flange: the six arm joints in order, every other one fixed.
void checkChain(const urdf::ModelInterface& m, const std::string& flange, const std::string& file) {
  std::vector<urdf::JointConstSharedPtr> path;
  for (auto link = m.getLink(flange); link && link->parent_joint;
       link = m.getLink(link->parent_joint->parent_link_name)) {
    path.push_back(link->parent_joint);
  }
  std::reverse(path.begin(), path.end());
  const std::string chain = "the chain from '" + m.getRoot()->name + "' to '" + flange + "'";
  std::size_t next = 0;
  for (const auto& j : path) {
    const auto it = std::find_if(kJointNames.begin(), kJointNames.end(),
                                 [&](const char* n) { return j->name == n; });
    if (it == kJointNames.end()) {
      if (j->type != urdf::Joint::FIXED) {
        throw UrdfError(file + ": joint '" + j->name + "': a " + typeName(j->type) + " joint on " +
                        chain + ", where a UR moves by its six arm joints alone");
      }
      continue;
    }
    if (static_cast<std::size_t>(it - kJointNames.begin()) != next) {
      throw UrdfError(file + ": joint '" + kJointNames[next] + "' is not on " + chain +
                      " before '" + j->name + "'");
    }
    ++next;
  }
  if (next != kArmJoints)
    throw UrdfError(file + ": joint '" + kJointNames[next] + "' is not on " + chain);
}

// The tool centre point's distance along the flange's z: the project's form names it by a link
// "tcp" on "flange"; the official description has none unless added, and the cell's gripper
// (CellParameters::tcp_offset) is assumed.
double toolOffsetOf(const urdf::ModelInterface& m,
                    const std::map<std::string, Eigen::Isometry3d>& zero,
                    const FlangeChoice& flange, const std::string& file) {
  Eigen::Isometry3d t;
  std::string where;
  if (flange.own_form) {
    const auto tcp = fixedJointBetween(m, "flange", "tcp", file);
    t = toEigen(tcp->parent_to_joint_origin_transform);
    where = "joint '" + tcp->name + "'";
  } else if (m.getLink("tcp")) {
    if (!hangsBelow(m, flange.link, "tcp")) {
      throw UrdfError(file + ": link 'tcp' must hang on '" + flange.link + "' by fixed joints");
    }
    t = zero.at(flange.link).inverse() * zero.at("tcp");
    where = "link 'tcp'";
  } else {
    return defaultCell().tcp_offset;
  }
  if (std::abs(t.translation().x()) + std::abs(t.translation().y()) +
          Eigen::AngleAxisd(t.linear()).angle() >
      kFormTolerance) {
    throw UrdfError(file + ": " + where +
                    ": the tool centre point must lie on the flange's z axis");
  }
  return t.translation().z();
}

}  // namespace

std::filesystem::path resolveMeshPath(const std::string& reference,
                                      const std::filesystem::path& urdf_dir,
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
    // A URDF inside its own package (ur_description/urdf/ur5.urdf) finds the package's meshes.
    for (auto dir = urdf_dir; !dir.empty() && dir != dir.root_path(); dir = dir.parent_path()) {
      if (dir.filename() == package) candidates.push_back(dir / inside);
    }
  } else {
    const std::filesystem::path p =
        reference.rfind(kFile, 0) == 0 ? reference.substr(kFile.size()) : reference;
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
                  (searched.empty() ? std::string("nothing: the search path is empty") : searched) +
                  ")");
}

UrdfRobot loadUrdfRobot(const std::filesystem::path& urdf_path,
                        const std::vector<std::filesystem::path>& mesh_search_path) {
  const std::string file = urdf_path.string();
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) throw UrdfError(file + ": cannot open the URDF for reading");
  std::ostringstream text;
  text << in.rdbuf();

  if (const std::size_t at = invalidUtf8At(text.view()); at != std::string_view::npos) {
    throw UrdfError(file + ": not a valid URDF: byte " + std::to_string(at) + " is not UTF-8");
  }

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
      throw UrdfError(file + ": not a valid URDF" +
                      (handler.messages.empty() ? "" : ": " + handler.messages));
    }
  }
  checkTree(*model, file);

  UrParameters params;
  params.name = model->getName();
  std::array<urdf::JointConstSharedPtr, kArmJoints> arm;
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    const auto joint = requireJoint(*model, kJointNames[i], file);
    arm[i] = joint;
    const std::string where = file + ": joint '" + kJointNames[i] + "'";
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
      throw UrdfError(where + ": must be revolute, as a UR's arm joints are, not " +
                      typeName(joint->type));
    }
    const urdf::Vector3& axis = joint->axis;
    if (std::hypot(axis.x, axis.y, axis.z) < 1e-9)
      throw UrdfError(where + ": axis \"0 0 0\" has no direction");
    const bool continuous = joint->type == urdf::Joint::CONTINUOUS || !joint->limits;
    params.lower[i] = continuous ? -2.0 * 3.141592653589793 : joint->limits->lower;
    params.upper[i] = continuous ? 2.0 * 3.141592653589793 : joint->limits->upper;
    params.max_speed[i] = joint->limits && joint->limits->velocity > 0.0 ? joint->limits->velocity
                                                                         : 3.141592653589793;
  }

  // The chain at its zero pose: the six axis lines and the flange frame, in the root's frame; the
  // DH parameters and the base follow from their geometry, whatever convention the origins use.
  const std::string root = model->getRoot()->name;
  std::vector<UrdfJoint> joints = jointTree(*model);
  const auto zero = posesOf(root, joints, {});
  std::array<AxisLine, kArmJoints> axes;
  std::array<std::string, kArmJoints> names;
  for (std::size_t i = 0; i < kArmJoints; ++i) {
    names[i] = kJointNames[i];
    const Eigen::Isometry3d frame =
        zero.at(arm[i]->parent_link_name) * toEigen(arm[i]->parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(arm[i]->axis.x, arm[i]->axis.y, arm[i]->axis.z);
    axes[i] = AxisLine{frame.translation(), frame.linear() * axis.normalized()};
  }
  const FlangeChoice flange =
      chooseFlange(*model, zero, arm[kArmJoints - 1]->child_link_name, axes[kArmJoints - 1], file);
  checkChain(*model, flange.link, file);
  const DhChain chain =
      dhFromAxes(axes, zero.at(arm[0]->parent_link_name).translation(), zero.at(flange.link));
  if (const auto problems = urFormDeviations(chain, names, flange.link, kUrFormTolerance);
      !problems.empty()) {
    std::string why;
    for (const std::string& p : problems) why += (why.empty() ? "" : "; ") + p;
    throw UrdfError(
        file + ": the chain from '" + root + "' to '" + flange.link +
        "' is not of the UR form (its joint origins and axes must place the six axes as a UR's): " +
        why);
  }
  params.d = chain.d;
  params.a = chain.a;
  params.alpha = chain.alpha;
  const double tool_offset = toolOffsetOf(*model, zero, flange, file);

  UrdfRobot robot{RobotModel(params, chain.base, tool_offset), {}, root, std::move(joints)};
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

std::map<std::string, Eigen::Isometry3d> linkPoses(
    const UrdfRobot& robot, const std::map<std::string, double>& joint_values) {
  return posesOf(robot.root, robot.joints, joint_values);
}

std::map<std::string, double> armJointValues(const JointVector& q) {
  std::map<std::string, double> values;
  for (std::size_t i = 0; i < kArmJoints; ++i) values[kJointNames[i]] = q[i];
  return values;
}

std::filesystem::path resourceDirectory() {
  if (const char* env = std::getenv("BUSBOY_RESOURCES"); env && *env) return env;
  // Read once: the program does not move while it runs.
  static const std::filesystem::path installed = [] {
    std::error_code error;
    const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error || program.parent_path().filename() != "bin") return std::filesystem::path();
    const std::filesystem::path share = program.parent_path().parent_path() / "share" / "busboy";
    return std::filesystem::is_directory(share / "urdf", error) ? share : std::filesystem::path();
  }();
  return installed.empty() ? std::filesystem::path(BUSBOY_SOURCE_RESOURCES) : installed;
}

std::filesystem::path cellUrdfPath(const std::string& arm) {
  return resourceDirectory() / "urdf" / (arm + "_cell.urdf");
}

}  // namespace busboy
