#include "cell_scene.h"

#include <osg/LightModel>
#include <osg/Material>

#include "dish_mesh.h"
#include "headless_gl.h"
#include "model/stack_geometry.h"
#include "utensil_shapes.h"

#include <algorithm>

namespace busboy {
namespace {

// Dark tableware on the white table, as in the paper's experiments; every model of cup (of bowl)
// in the cups' (the bowls') colour.
const std::map<std::string, osg::Vec4> kTablewareColours{
    {"cup", {0.10f, 0.16f, 0.38f, 1.0f}},
    {"bowl", {0.34f, 0.13f, 0.10f, 1.0f}},
    {"fork", {0.16f, 0.16f, 0.17f, 1.0f}},
    {"spoon", {0.20f, 0.19f, 0.16f, 1.0f}},
};
const std::vector<std::string> kUtensilMeshes{"fork", "spoon"};

void setColour(osg::Node& node, const osg::Vec4& rgba) {
  osg::ref_ptr<osg::Material> material = new osg::Material;
  material->setDiffuse(osg::Material::FRONT_AND_BACK, rgba);
  material->setAmbient(osg::Material::FRONT_AND_BACK, rgba * 0.35f);
  node.getOrCreateStateSet()->setAttributeAndModes(material, osg::StateAttribute::ON);
}

// A dish's mesh is its model's, under a prefix no utensil mesh has.
std::string dishMeshName(const DishDimensions& dish) { return "dish:" + dish.name; }

std::string meshName(const Item& item, const TablewareDimensions& dims) {
  if (item.kind == Kind::Utensil) return item.variant == UtensilVariant::Spoon ? "spoon" : "fork";
  return dishMeshName(dishDimensions(item, dims));
}

}  // namespace

osg::Matrixd toOsg(const Eigen::Isometry3d& pose) {
  // OSG's row-vector matrices hold the column-vector matrix's elements in column-major order.
  const Eigen::Matrix4d m = pose.matrix();
  return osg::Matrixd(m.data());
}

Eigen::Isometry3d fromOsg(const osg::Matrixd& matrix) {
  Eigen::Matrix4d m;
  std::copy(matrix.ptr(), matrix.ptr() + 16, m.data());
  return Eigen::Isometry3d(m);
}

CellScene::CellScene(UrdfRobot robot, const CellParameters& cell,
                     const std::filesystem::path& tableware_dir)
    : robot_(std::move(robot)),
      cell_(cell),
      root_(new osg::Group),
      tableware_(new osg::Group),
      overlays_(new osg::Group) {
  osg::ref_ptr<osg::LightModel> light_model = new osg::LightModel;
  light_model->setTwoSided(true);
  root_->getOrCreateStateSet()->setAttributeAndModes(light_model, osg::StateAttribute::ON);
  // A transform for every link of the tree, so frames without meshes (flange, tcp) are posed too.
  std::vector<std::string> names{robot_.root};
  for (const UrdfJoint& j : robot_.joints) names.push_back(j.child);
  for (const std::string& name : names) {
    osg::ref_ptr<osg::MatrixTransform> link = new osg::MatrixTransform;
    link->setName(name);
    root_->addChild(link);
    links_[name] = link;
  }
  for (const LinkVisual& visual : robot_.visuals) {
    auto& link = links_[visual.link];
    if (!link) throw TwinError("visual of '" + visual.link + "', a link outside the joint tree");
    osg::ref_ptr<osg::MatrixTransform> offset = new osg::MatrixTransform(
        osg::Matrixd::scale(visual.scale.x(), visual.scale.y(), visual.scale.z()) *
        toOsg(visual.origin));
    if (visual.scale != Eigen::Vector3d::Ones()) {
      offset->getOrCreateStateSet()->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
    }
    offset->addChild(meshes_.load(visual.mesh));
    setColour(*offset,
              osg::Vec4(static_cast<float>(visual.rgba[0]), static_cast<float>(visual.rgba[1]),
                        static_cast<float>(visual.rgba[2]), static_cast<float>(visual.rgba[3])));
    link->addChild(offset);
  }
  for (const DishModel model : allDishModels(cell_.tableware)) {
    const DishDimensions& dish = dishDimensions(model, cell_.tableware);
    osg::ref_ptr<osg::Group> coloured = new osg::Group;
    coloured->addChild(meshes_.loadText(dishMeshName(dish),
                                        dishObj(dish, cell_.tableware.floor_thickness), "obj"));
    setColour(*coloured, kTablewareColours.at(std::string(toString(model.kind))));
    coloured->setNodeMask(kCellMask);
    tableware_meshes_[dishMeshName(dish)] = coloured;
  }
  for (const std::string& name : kUtensilMeshes) {
    osg::ref_ptr<osg::Group> coloured = new osg::Group;
    coloured->addChild(meshes_.load(tableware_dir / (name + ".obj")));
    setColour(*coloured, kTablewareColours.at(name));
    tableware_meshes_[name] = coloured;
  }
  // The utensils' other shapes, in their plain mesh's colour; utensils are the cell's metal.
  for (const std::string& name : utensilMeshNames()) {
    if (!tableware_meshes_.contains(name)) {
      osg::ref_ptr<osg::Group> coloured = new osg::Group;
      coloured->addChild(meshes_.load(tableware_dir / (name + ".obj")));
      setColour(*coloured, kTablewareColours.at(name.substr(0, name.find('_'))));
      tableware_meshes_[name] = coloured;
    }
    tableware_meshes_[name]->setNodeMask(kCellMask | kMetalMask);
  }
  root_->addChild(tableware_);
  for (unsigned i = 0; i < root_->getNumChildren(); ++i) root_->getChild(i)->setNodeMask(kCellMask);
  tableware_->setNodeMask(kCellMask | kMetalMask);
  overlays_->setNodeMask(kOverlayMask);
  root_->addChild(overlays_);
  ghost_gripper_ = makeGhostGripper();
  setArm(JointVector{}, cell_.gripper.max_opening);
}

void CellScene::setArm(const JointVector& q, double gripper_width) {
  arm_ = q;
  auto values = armJointValues(q);
  const double half = 0.5 * std::clamp(gripper_width, 0.0, cell_.gripper.max_opening);
  values["left_finger_joint"] = half;
  values["right_finger_joint"] = half;
  const auto poses = linkPoses(robot_, values);
  for (auto& [name, transform] : links_) {
    if (const auto it = poses.find(name); it != poses.end())
      transform->setMatrix(toOsg(it->second));
  }
}

std::vector<PlacedItem> placeItems(const TableState& state, const TablewareDimensions& dims) {
  std::vector<PlacedItem> items;
  for (const Stack& stack : state.stacks()) {
    const std::vector<double> z = baseHeights(stack, dims);
    for (std::size_t level = 0; level < stack.size(); ++level) {
      const Item& item = stack.items[level];
      PlacedItem placed{item.id, meshName(item, dims), Eigen::Isometry3d::Identity()};
      placed.pose.translation() = Eigen::Vector3d(item.x, item.y, z[level]);
      placed.pose.linear() =
          Eigen::AngleAxisd(item.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      items.push_back(std::move(placed));
    }
  }
  return items;
}

void CellScene::setTable(const TableState& state) { setItems(placeItems(state, cell_.tableware)); }

void CellScene::setItems(const std::vector<PlacedItem>& items) {
  items_ = items;
  tableware_->removeChildren(0, tableware_->getNumChildren());
  for (const PlacedItem& item : items_) {
    const bool utensil = item.mesh == "fork" || item.mesh == "spoon";
    const UtensilShape shape =
        utensil ? utensilShape(item.mesh, item.id, utensil_shape_seed_) : UtensilShape{item.mesh};
    const auto mesh = tableware_meshes_.find(shape.mesh);
    if (mesh == tableware_meshes_.end())
      throw TwinError("no tableware mesh '" + shape.mesh + "' for '" + item.id + "'");
    // A utensil's length is its mesh stretched along its axis (x).
    const double stretch = utensil ? shape.length / kUtensilMeshLength : 1.0;
    osg::ref_ptr<osg::MatrixTransform> placed =
        new osg::MatrixTransform(osg::Matrixd::scale(stretch, 1.0, 1.0) * toOsg(item.pose));
    if (stretch != 1.0)
      placed->getOrCreateStateSet()->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
    placed->setName(item.id);
    placed->addChild(mesh->second);
    if (std::find(highlighted_.begin(), highlighted_.end(), item.id) != highlighted_.end()) {
      // The highlight overrides the mesh's own colour.
      osg::ref_ptr<osg::Material> glow = new osg::Material;
      glow->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.95f, 0.75f, 0.10f, 1.0f));
      glow->setEmission(osg::Material::FRONT_AND_BACK, osg::Vec4(0.35f, 0.25f, 0.0f, 1.0f));
      placed->getOrCreateStateSet()->setAttributeAndModes(
          glow, osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
    }
    tableware_->addChild(placed);
  }
}

void CellScene::setUtensilShapeSeed(std::uint64_t seed) {
  utensil_shape_seed_ = seed;
  setItems(std::vector<PlacedItem>(items_));
}

void CellScene::setTableDecal(osg::ref_ptr<osg::Node> node) {
  if (table_decal_) root_->removeChild(table_decal_);
  table_decal_ = std::move(node);
  if (!table_decal_) return;
  table_decal_->setNodeMask(kCellMask);
  root_->addChild(table_decal_);
}

void CellScene::highlight(const std::vector<std::string>& ids) {
  highlighted_ = ids;
  setItems(std::vector<PlacedItem>(items_));
}

Eigen::Isometry3d CellScene::linkPose(const std::string& link) const {
  const auto it = links_.find(link);
  if (it == links_.end()) throw TwinError("the scene has no link '" + link + "'");
  return fromOsg(it->second->getMatrix());
}

}  // namespace busboy
