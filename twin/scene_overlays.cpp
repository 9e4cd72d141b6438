// The overlays of a planned action in the cell scene: ghost grippers, pull arrows, drop markers.
#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Material>
#include <osg/ShapeDrawable>

#include <map>
#include <set>

#include "cell_scene.h"
#include "headless_gl.h"

namespace busboy {
namespace {

void translucent(osg::Node& node, const osg::Vec4& rgba) {
  osg::StateSet* state = node.getOrCreateStateSet();
  osg::ref_ptr<osg::Material> material = new osg::Material;
  material->setDiffuse(osg::Material::FRONT_AND_BACK, rgba);
  material->setAmbient(osg::Material::FRONT_AND_BACK, rgba * 0.5f);
  material->setAlpha(osg::Material::FRONT_AND_BACK, rgba.a());
  state->setAttributeAndModes(material, osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
  state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA),
                              osg::StateAttribute::ON);
  state->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false),
                              osg::StateAttribute::ON);
  state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
}

osg::Quat fromZ(const osg::Vec3& direction) {
  osg::Quat q;
  q.makeRotate(osg::Vec3(0.0f, 0.0f, 1.0f), direction);
  return q;
}

osg::ref_ptr<osg::Node> arrow(const Vec3& from, const Vec3& to) {
  const osg::Vec3 a(static_cast<float>(from.x), static_cast<float>(from.y),
                    static_cast<float>(from.z + 0.02));
  const osg::Vec3 b(static_cast<float>(to.x), static_cast<float>(to.y),
                    static_cast<float>(to.z + 0.02));
  osg::Vec3 d = b - a;
  const float length = d.length();
  d.normalize();
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  const float head = std::min(0.03f, 0.5f * length);
  auto* shaft = new osg::Cylinder(a + d * (0.5f * (length - head)), 0.005f, length - head);
  shaft->setRotation(fromZ(d));
  auto* tip = new osg::Cone(b - d * head, 0.014f, head);
  tip->setRotation(fromZ(d));
  geode->addDrawable(new osg::ShapeDrawable(shaft));
  geode->addDrawable(new osg::ShapeDrawable(tip));
  translucent(*geode, osg::Vec4(1.0f, 0.45f, 0.05f, 0.85f));
  return geode;
}

osg::ref_ptr<osg::Node> dropMarker(const Vec3& at) {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(new osg::ShapeDrawable(new osg::Cylinder(
      osg::Vec3(static_cast<float>(at.x), static_cast<float>(at.y), static_cast<float>(at.z)),
      0.03f, 0.004f)));
  translucent(*geode, osg::Vec4(0.1f, 0.8f, 0.3f, 0.6f));
  return geode;
}

}  // namespace

osg::ref_ptr<osg::Node> CellScene::makeGhostGripper() {
  osg::ref_ptr<osg::Group> ghost = new osg::Group;
  // Everything hanging below the flange, posed as the URDF says with the fingers open.
  std::map<std::string, double> open;
  const double half = 0.5 * cell_.gripper.max_opening;
  std::set<std::string> below_flange{"flange"};
  for (const UrdfJoint& j : robot_.joints) {
    if (!below_flange.contains(j.parent)) continue;
    below_flange.insert(j.child);
    if (j.type == UrdfJoint::Type::Prismatic) open[j.name] = half;
  }
  const auto poses = linkPoses(robot_, open);
  const Eigen::Isometry3d flange_inverse = poses.at("flange").inverse();
  for (const LinkVisual& v : robot_.visuals) {
    if (!below_flange.contains(v.link)) continue;
    const Eigen::Isometry3d offset = flange_inverse * poses.at(v.link) * v.origin;
    osg::ref_ptr<osg::MatrixTransform> part = new osg::MatrixTransform(
        osg::Matrixd::scale(v.scale.x(), v.scale.y(), v.scale.z()) * toOsg(offset));
    part->addChild(meshes_.load(v.mesh));
    ghost->addChild(part);
  }
  translucent(*ghost, osg::Vec4(0.3f, 0.9f, 0.4f, 0.35f));
  return ghost;
}

void CellScene::showPlan(const Action& action) {
  clearPlan();
  addPlan(action);
}

void CellScene::addPlan(const Action& action) {
  const Eigen::Isometry3d tool_to_flange = robot_.model.flangeToTool().inverse();
  const auto ghost_at = [&](const GraspPose& g) {
    const Eigen::Isometry3d tool =
        topDownToolPose(Eigen::Vector3d(g.point.x, g.point.y, g.point.z), g.theta);
    osg::ref_ptr<osg::MatrixTransform> placed =
        new osg::MatrixTransform(toOsg(tool * tool_to_flange));
    placed->addChild(ghost_gripper_);
    overlays_->addChild(placed);
  };
  if (const Grasp* g = finalGrasp(action)) ghost_at(g->pose);
  const Pull* pull = pullOf(action);
  const StackMove* stack = stackMoveOf(action);
  if (pull) overlays_->addChild(arrow(pull->start, pull->end));
  if (stack) {
    ghost_at(stack->pick);
    overlays_->addChild(arrow(stack->pick.point, stack->place));
    overlays_->addChild(dropMarker(stack->place));
  }
}

void CellScene::clearPlan() { overlays_->removeChildren(0, overlays_->getNumChildren()); }

}  // namespace busboy
