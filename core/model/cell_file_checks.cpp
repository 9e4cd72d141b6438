#include "model/cell_file_checks.h"

#include <array>
#include <charconv>
#include <cmath>
#include <set>
#include <utility>

#include "model/tableware.h"

namespace busboy::cell_file_detail {

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string number(double value, int significant) {
  std::array<char, 64> buffer{};
  char* const first = buffer.data();
  char* const last = first + buffer.size();
  const auto [end, ec] =
      significant > 0 ? std::to_chars(first, last, value, std::chars_format::general, significant)
                      : std::to_chars(first, last, value);
  return ec == std::errc() ? std::string(buffer.data(), end) : std::string("?");
}

std::optional<std::string> rotationProblem(const Eigen::Matrix3d& r) {
  if (!r.allFinite()) return "is not a rotation (not finite)";
  const double off = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off > kRotationTolerance) {
    return "is not a rotation (its rows are not orthonormal: R^T R differs from I by " +
           number(off, 3) + ")";
  }
  if (r.determinant() < 0.0) return "is not a rotation (det -1: a reflection)";
  return std::nullopt;
}

namespace {

std::string vector(const Eigen::Vector3d& v) {
  return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]";
}

// Collects the first problem; later checks are skipped once there is one.
class Checks {
 public:
  void fail(const std::string& field, const std::string& what) {
    if (!problem_) problem_ = Problem{field, what};
  }
  void positive(const std::string& field, double v) {
    if (!(v > 0.0 && std::isfinite(v))) fail(field, number(v) + " must be positive");
  }
  void notNegative(const std::string& field, double v) {
    if (!(v >= 0.0 && std::isfinite(v))) fail(field, number(v) + " must not be negative");
  }
  void rotation(const std::string& field, const Eigen::Isometry3d& pose) {
    if (!pose.translation().allFinite())
      fail(field + ".translation", vector(pose.translation()) + " is not finite");
    if (const auto p = rotationProblem(pose.linear()))
      fail(field + ".rotation", "the matrix " + *p);
  }
  void dish(const std::string& at, const DishDimensions& d) {
    positive(at + ".rim_radius", d.rim_radius);
    positive(at + ".base_radius", d.base_radius);
    positive(at + ".height", d.height);
    positive(at + ".wall", d.wall);
    if (problem_) return;
    if (!(d.base_radius < d.rim_radius)) {
      fail(at + ".base_radius", number(d.base_radius) + " must be smaller than the rim_radius " +
                                    number(d.rim_radius) + " (dishes taper towards the base)");
    }
    if (!(d.wall < d.base_radius)) {
      fail(at + ".wall",
           number(d.wall) + " must be smaller than the base_radius " + number(d.base_radius));
    }
  }
  const std::optional<Problem>& problem() const { return problem_; }

 private:
  std::optional<Problem> problem_;
};

void checkCamera(const CellFile& f, Checks& c) {
  const CameraIntrinsics& k = f.intrinsics;
  if (k.width <= 0)
    c.fail("camera.intrinsics.width", std::to_string(k.width) + " must be positive");
  if (k.height <= 0)
    c.fail("camera.intrinsics.height", std::to_string(k.height) + " must be positive");
  c.positive("camera.intrinsics.fx", k.fx);
  c.positive("camera.intrinsics.fy", k.fy);
  if (!(k.cx >= 0.0 && k.cx < k.width)) {
    c.fail("camera.intrinsics.cx",
           number(k.cx) + " is outside the image (0 to " + std::to_string(k.width) + ")");
  }
  if (!(k.cy >= 0.0 && k.cy < k.height)) {
    c.fail("camera.intrinsics.cy",
           number(k.cy) + " is outside the image (0 to " + std::to_string(k.height) + ")");
  }
  c.rotation("camera.camera_to_table", f.camera_to_table);
  if (c.problem()) return;
  const Eigen::Vector3d t = f.camera_to_table.translation();
  if (!(t.z() > 0.0)) {
    c.fail("camera.camera_to_table.translation",
           vector(t) +
               " is not above the table (z must be positive): the camera cannot see the table");
    return;
  }
  const auto centre = projectToPixel(k, f.camera_to_table, Eigen::Vector3d::Zero());
  const std::string image = std::to_string(k.width) + "x" + std::to_string(k.height);
  if (!centre) {
    c.fail("camera.camera_to_table",
           "the table's centre is behind the camera (it looks away from the table): "
           "the camera cannot see the table");
  } else if (!(centre->x() >= 0.0 && centre->x() < k.width && centre->y() >= 0.0 &&
               centre->y() < k.height)) {
    c.fail("camera.camera_to_table", "the table's centre projects to pixel (" +
                                         number(std::round(centre->x())) + ", " +
                                         number(std::round(centre->y())) + "), outside the " +
                                         image + " image: the camera cannot see the table");
  }
  if (f.camera_reprojection_error_px) {
    c.notNegative("camera.calibration.reprojection_error_px", *f.camera_reprojection_error_px);
  }
}

void checkRobot(const CellFile& f, Checks& c) {
  if (f.arm != "ur5" && f.arm != "ur5e")
    c.fail("robot.arm", "\"" + f.arm + "\" is not an arm busboy knows (ur5 or ur5e)");
  c.rotation("robot.base_in_table", f.base_in_table);
  const Eigen::Vector3d b = f.base_in_table.translation();
  const TableSize& table = f.cell.table;
  if (table.x > 0.0 && table.y > 0.0 && std::abs(b.x()) < table.x / 2 &&
      std::abs(b.y()) < table.y / 2) {
    c.fail("robot.base_in_table.translation",
           vector(b) + " is on the table (|x| < " + number(table.x / 2) + " and |y| < " +
               number(table.y / 2) + "); the base stands off the table");
  }
  c.positive("robot.tcp_offset", f.cell.tcp_offset);
  if (f.base_fit_residual_m) c.notNegative("robot.calibration.residual_m", *f.base_fit_residual_m);
}

void checkBin(const CellParameters& cell, Checks& c) {
  const BinGeometry& bin = cell.bin;
  c.positive("bin.opening[0]", bin.opening_x);
  c.positive("bin.opening[1]", bin.opening_y);
  c.positive("bin.rim_z", bin.rim_z);
  if (c.problem()) return;
  const bool apart_x = std::abs(bin.centre.x) - bin.opening_x / 2 >= cell.table.x / 2;
  const bool apart_y = std::abs(bin.centre.y) - bin.opening_y / 2 >= cell.table.y / 2;
  if (!apart_x && !apart_y) {
    c.fail("bin.centre", "[" + number(bin.centre.x) + ", " + number(bin.centre.y) +
                             "] puts the bin's " + number(bin.opening_x) + " x " +
                             number(bin.opening_y) +
                             " m opening over the table; the bin stands beside the table");
  }
}

void checkCatalogue(const TablewareDimensions& w, Checks& c) {
  if (w.cups.empty()) c.fail("tableware.cups", "must list at least one cup");
  if (w.bowls.empty()) c.fail("tableware.bowls", "must list at least one bowl");
  if (w.cups.size() > kMaxDishModels)
    c.fail("tableware.cups", "lists " + std::to_string(w.cups.size()) + " models; at most " +
                                 std::to_string(kMaxDishModels));
  if (w.bowls.size() > kMaxDishModels)
    c.fail("tableware.bowls", "lists " + std::to_string(w.bowls.size()) + " models; at most " +
                                  std::to_string(kMaxDishModels));
  std::set<std::string> names;
  for (const auto& [field, models] :
       {std::pair{"tableware.cups", &w.cups}, std::pair{"tableware.bowls", &w.bowls}}) {
    for (std::size_t i = 0; i < models->size(); ++i) {
      const std::string at = std::string(field) + "[" + std::to_string(i) + "]";
      const DishDimensions& d = (*models)[i];
      c.dish(at, d);
      if (d.name.empty()) c.fail(at + ".name", "must not be empty");
      if (!names.insert(d.name).second)
        c.fail(at + ".name", "\"" + d.name + "\" names two dish models; names are unique");
    }
  }
  for (std::size_t i = 0; i < w.nesting.size(); ++i) {
    const std::string at = "tableware.nesting[" + std::to_string(i) + "]";
    const NestingRise& n = w.nesting[i];
    const std::optional<DishModel> above = findDishModel(n.above, w);
    const std::optional<DishModel> below = findDishModel(n.below, w);
    if (!above) c.fail(at + ".above", "\"" + n.above + "\" is not a cup or bowl of the catalogue");
    if (!below) c.fail(at + ".below", "\"" + n.below + "\" is not a cup or bowl of the catalogue");
    if (!above || !below) continue;
    const double height = dishDimensions(*below, w).height;
    if (!(n.rise >= 0.0 && n.rise <= height)) {
      c.fail(at + ".rise", number(n.rise) + " must be from 0 to the height of the " + n.below +
                               ", " + number(height));
    }
  }
}

}  // namespace

std::optional<Problem> firstProblem(const CellFile& f) {
  Checks c;
  checkCamera(f, c);
  c.positive("table.size[0]", f.cell.table.x);
  c.positive("table.size[1]", f.cell.table.y);
  checkRobot(f, c);
  checkBin(f.cell, c);
  const GripperDimensions& g = f.cell.gripper;
  c.positive("gripper.max_opening", g.max_opening);
  c.positive("gripper.jaw_height", g.jaw_height);
  c.positive("gripper.rim_grasp_depth", g.rim_grasp_depth);
  const TablewareDimensions& w = f.cell.tableware;
  checkCatalogue(w, c);
  c.positive("tableware.utensils[0].length", w.utensil.length);
  c.positive("tableware.utensils[0].width", w.utensil.width);
  c.positive("tableware.utensils[0].highest_point", w.utensil.highest_point);
  c.positive("tableware.utensils[0].thickness", w.utensil.thickness);
  c.positive("tableware.same_kind_nesting_rise", w.same_kind_nesting_rise);
  c.positive("tableware.floor_thickness", w.floor_thickness);
  return c.problem();
}

}  // namespace busboy::cell_file_detail
