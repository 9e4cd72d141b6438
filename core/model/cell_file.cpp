#include "model/cell_file.h"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "model/cell_file_checks.h"

namespace busboy {
namespace {

using cell_file_detail::join;
using cell_file_detail::Problem;
using nlohmann::json;

class CellReader {
 public:
  explicit CellReader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw CellFileError(std::string(source_) + ": " + field + ": " + what);
  }

  // The object under `key`; nullptr when it is absent and not required.
  const json* object(const json& parent, const std::string& key, const std::string& path,
                     bool required) const {
    const std::string field = join(path, key);
    if (!parent.contains(key)) {
      if (required) fail(field, "missing (an object)");
      return nullptr;
    }
    const json& v = parent.at(key);
    if (!v.is_object()) fail(field, "expected an object, got " + v.dump());
    return &v;
  }

  // Refuses fields this version does not know, so that a misspelt one is not silently defaulted.
  void onlyFields(const json& object, const std::string& path,
                  std::initializer_list<std::string_view> known) const {
    const std::set<std::string_view> names(known);
    for (const auto& item : object.items()) {
      if (names.contains(item.key())) continue;
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      fail(join(path, item.key()), "unknown field (known: " + list + ")");
    }
  }

  // A finite number; `fallback` when absent, or a failure when there is none.
  double number(const json& object, const std::string& key, const std::string& path,
                std::optional<double> fallback) const {
    const std::string field = join(path, key);
    if (!object.contains(key)) {
      if (!fallback) fail(field, "missing (a number)");
      return *fallback;
    }
    const json& v = object.at(key);
    if (!v.is_number()) fail(field, "expected a number, got " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(field, "expected a finite number, got " + v.dump());
    return d;
  }

  int pixels(const json& object, const std::string& key, const std::string& path) const {
    const std::string field = join(path, key);
    if (!object.contains(key)) fail(field, "missing (a whole number of pixels)");
    const json& v = object.at(key);
    if (!v.is_number_integer()) fail(field, "expected a whole number of pixels, got " + v.dump());
    if (v.is_number_unsigned()
            ? v.get<std::uint64_t>() > 100000
            : (v.get<std::int64_t>() < -100000 || v.get<std::int64_t>() > 100000)) {
      fail(field, v.dump() + " is not a plausible image size (at most 100000 pixels)");
    }
    return v.get<int>();
  }

  std::string text(const json& object, const std::string& key, const std::string& path) const {
    const std::string field = join(path, key);
    if (!object.contains(key)) fail(field, "missing (a string)");
    const json& v = object.at(key);
    if (!v.is_string()) fail(field, "expected a string, got " + v.dump());
    return v.get<std::string>();
  }

  // An array of n finite numbers.
  std::vector<double> numbers(const json& v, std::size_t n, const std::string& field,
                              const std::string& what) const {
    bool valid = v.is_array() && v.size() == n;
    for (std::size_t i = 0; valid && i < n; ++i)
      valid = v[i].is_number() && std::isfinite(v[i].get<double>());
    if (!valid) fail(field, "expected " + what + ", got " + v.dump());
    std::vector<double> out;
    for (const json& x : v) out.push_back(x.get<double>());
    return out;
  }

  Vec2 pair(const json& object, const std::string& key, const std::string& path,
            Vec2 fallback) const {
    if (!object.contains(key)) return fallback;
    const std::vector<double> v = numbers(object.at(key), 2, join(path, key), "[x, y] in metres");
    return Vec2{v[0], v[1]};
  }

  Eigen::Isometry3d pose(const json& parent, const std::string& key,
                         const std::string& path) const {
    const json& p = *object(parent, key, path, true);
    const std::string at = join(path, key);
    onlyFields(p, at, {"translation", "rotation", "quaternion"});
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (!p.contains("translation")) fail(join(at, "translation"), "missing ([x, y, z] in metres)");
    const std::vector<double> t =
        numbers(p.at("translation"), 3, join(at, "translation"), "[x, y, z] in metres");
    pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
    const bool matrix = p.contains("rotation");
    if (matrix == p.contains("quaternion")) {
      fail(at, matrix
                   ? "give \"rotation\" or \"quaternion\", not both"
                   : "missing \"rotation\" (a 3x3 matrix, rows) or \"quaternion\" ([w, x, y, z])");
    }
    if (matrix) {
      const std::string field = join(at, "rotation");
      const json& r = p.at("rotation");
      if (!r.is_array() || r.size() != 3)
        fail(field, "expected a 3x3 matrix as three rows, got " + r.dump());
      for (std::size_t i = 0; i < 3; ++i) {
        const std::vector<double> row =
            numbers(r[i], 3, field, "a 3x3 matrix as three rows of three numbers");
        for (std::size_t j = 0; j < 3; ++j)
          pose.linear()(Eigen::Index(i), Eigen::Index(j)) = row[j];
      }
      if (const auto problem = cell_file_detail::rotationProblem(pose.linear()))
        fail(field, r.dump() + " " + *problem);
    } else {
      const std::string field = join(at, "quaternion");
      const std::vector<double> q = numbers(p.at("quaternion"), 4, field, "[w, x, y, z]");
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (std::abs(norm - 1.0) > cell_file_detail::kRotationTolerance) {
        fail(field, p.at("quaternion").dump() + " is not a unit quaternion (its norm is " +
                        cell_file_detail::number(norm, 6) + ")");
      }
      pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    }
    return pose;
  }

 private:
  std::string_view source_;
};

// A model the defaults hold at the same place takes their values for the fields it leaves out
// (so a cell file may change one size of the design's cup); a further model gives every field.
std::vector<DishDimensions> readDishes(const json& list, const std::string& field,
                                       const CellReader& r, const char* kind,
                                       const std::vector<DishDimensions>& defaults) {
  if (!list.is_array() || list.empty())
    r.fail(field, "expected a list of one or more models, got " + list.dump());
  std::vector<DishDimensions> models;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    if (!list[i].is_object()) r.fail(at, "expected an object, got " + list[i].dump());
    const json& e = list[i];
    r.onlyFields(e, at, {"name", "rim_radius", "base_radius", "height", "wall"});
    const DishDimensions* d = i < defaults.size() ? &defaults[i] : nullptr;
    const auto value = [&](const char* key, double DishDimensions::*member) {
      return r.number(e, key, at, d ? std::optional<double>((*d).*member) : std::nullopt);
    };
    // Unnamed models are named after their kind, as version 1 files (one model each) leave them.
    const std::string fallback = d ? d->name : std::string(kind) + "-" + std::to_string(i + 1);
    models.push_back(DishDimensions{value("rim_radius", &DishDimensions::rim_radius),
                                    value("base_radius", &DishDimensions::base_radius),
                                    value("height", &DishDimensions::height),
                                    value("wall", &DishDimensions::wall),
                                    e.contains("name") ? r.text(e, "name", at) : fallback});
  }
  return models;
}

std::vector<NestingRise> readNesting(const json& list, const CellReader& r) {
  if (!list.is_array()) r.fail("tableware.nesting", "expected a list, got " + list.dump());
  std::vector<NestingRise> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "tableware.nesting[" + std::to_string(i) + "]";
    if (!list[i].is_object()) r.fail(at, "expected an object, got " + list[i].dump());
    r.onlyFields(list[i], at, {"above", "below", "rise"});
    out.push_back(NestingRise{r.text(list[i], "above", at), r.text(list[i], "below", at),
                              r.number(list[i], "rise", at, std::nullopt)});
  }
  return out;
}

TablewareDimensions readTableware(const json& t, const CellReader& r, TablewareDimensions w) {
  r.onlyFields(
      t, "tableware",
      {"cups", "bowls", "utensils", "same_kind_nesting_rise", "floor_thickness", "nesting"});
  if (t.contains("cups")) w.cups = readDishes(t.at("cups"), "tableware.cups", r, "cup", w.cups);
  if (t.contains("bowls"))
    w.bowls = readDishes(t.at("bowls"), "tableware.bowls", r, "bowl", w.bowls);
  if (t.contains("nesting")) w.nesting = readNesting(t.at("nesting"), r);
  if (t.contains("utensils")) {
    const json& list = t.at("utensils");
    if (!list.is_array() || list.size() != 1) {
      r.fail("tableware.utensils",
             "takes a list of exactly one kind (forks and spoons share it), got " + list.dump());
    }
    const std::string at = "tableware.utensils[0]";
    if (!list[0].is_object()) r.fail(at, "expected an object, got " + list[0].dump());
    const json& e = list[0];
    r.onlyFields(e, at, {"name", "length", "width", "highest_point", "thickness"});
    if (e.contains("name")) (void)r.text(e, "name", at);
    UtensilDimensions& u = w.utensil;
    u = UtensilDimensions{r.number(e, "length", at, u.length), r.number(e, "width", at, u.width),
                          r.number(e, "highest_point", at, u.highest_point),
                          r.number(e, "thickness", at, u.thickness)};
  }
  w.same_kind_nesting_rise =
      r.number(t, "same_kind_nesting_rise", "tableware", w.same_kind_nesting_rise);
  w.floor_thickness = r.number(t, "floor_thickness", "tableware", w.floor_thickness);
  return w;
}

void readCamera(const json& doc, const CellReader& r, CellFile& f) {
  const json& camera = *r.object(doc, "camera", "", true);
  r.onlyFields(camera, "camera", {"intrinsics", "camera_to_table", "calibration"});
  const json& k = *r.object(camera, "intrinsics", "camera", true);
  const std::string at = "camera.intrinsics";
  r.onlyFields(k, at, {"width", "height", "fx", "fy", "cx", "cy"});
  f.intrinsics = CameraIntrinsics{r.pixels(k, "width", at),
                                  r.pixels(k, "height", at),
                                  r.number(k, "fx", at, std::nullopt),
                                  r.number(k, "fy", at, std::nullopt),
                                  r.number(k, "cx", at, std::nullopt),
                                  r.number(k, "cy", at, std::nullopt)};
  f.camera_to_table = r.pose(camera, "camera_to_table", "camera");
  if (const json* c = r.object(camera, "calibration", "camera", false)) {
    r.onlyFields(*c, "camera.calibration", {"reprojection_error_px"});
    f.camera_reprojection_error_px =
        r.number(*c, "reprojection_error_px", "camera.calibration", std::nullopt);
  }
}

void readRobot(const json& doc, const CellReader& r, CellFile& f) {
  const json& robot = *r.object(doc, "robot", "", true);
  r.onlyFields(robot, "robot", {"arm", "base_in_table", "tcp_offset", "calibration"});
  f.arm = r.text(robot, "arm", "robot");
  f.base_in_table = r.pose(robot, "base_in_table", "robot");
  f.cell.tcp_offset = r.number(robot, "tcp_offset", "robot", f.cell.tcp_offset);
  if (const json* c = r.object(robot, "calibration", "robot", false)) {
    r.onlyFields(*c, "robot.calibration", {"residual_m"});
    f.base_fit_residual_m = r.number(*c, "residual_m", "robot.calibration", std::nullopt);
  }
}

}  // namespace

CellFile defaultCellFile() {
  CellFile f;
  f.cell = defaultCell();
  f.intrinsics = CameraIntrinsics{};
  f.camera_to_table = overheadCameraPose(f.cell);
  f.base_in_table = Eigen::Isometry3d::Identity();
  f.base_in_table.translation() = Eigen::Vector3d(f.cell.robot_base.x, f.cell.robot_base.y, 0.0);
  f.arm = "ur5";
  return f;
}

CellFile parseCellFile(std::string_view text, std::string_view source) {
  const CellReader r(source);
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw CellFileError(std::string(source) + ": malformed JSON at byte " + std::to_string(e.byte) +
                        ": " + e.what());
  } catch (const json::out_of_range& e) {  // a number beyond a double's range, 1e400
    throw CellFileError(std::string(source) + ": malformed JSON: " + e.what());
  }
  if (!doc.is_object())
    r.fail("(document)", std::string("expected a JSON object, got ") + doc.type_name());
  const std::string format = r.text(doc, "format", "");
  if (format != kCellFormat) r.fail("format", "expected \"busboy-cell\", got \"" + format + "\"");
  if (!doc.contains("version") || !doc.at("version").is_number_integer()) {
    r.fail("version", "missing or not a whole number (this build reads versions 1 to " +
                          std::to_string(kCellVersion) + ")");
  }
  const json& version = doc.at("version");
  // Version 2 lets the catalogue list several cups and bowls and their nesting; a version 1 file
  // (one of each) reads the same.
  if (!(version.is_number_unsigned() && version.get<std::uint64_t>() >= 1 &&
        version.get<std::uint64_t>() <= std::uint64_t(kCellVersion))) {
    const bool newer =
        version.is_number_unsigned() && version.get<std::uint64_t>() > std::uint64_t(kCellVersion);
    const std::string versions = "1 to " + std::to_string(kCellVersion);
    r.fail("version",
           version.dump() +
               (newer ? " is newer than this build reads (" + versions + "); use a newer busboy"
                      : " is not a version this build reads (" + versions + ")"));
  }
  r.onlyFields(doc, "",
               {"format", "version", "camera", "robot", "table", "bin", "gripper", "tableware"});

  CellFile f = defaultCellFile();
  readCamera(doc, r, f);
  readRobot(doc, r, f);
  if (const json* t = r.object(doc, "table", "", false)) {
    r.onlyFields(*t, "table", {"size"});
    const Vec2 size = r.pair(*t, "size", "table", Vec2{f.cell.table.x, f.cell.table.y});
    f.cell.table = TableSize{size.x, size.y};
  }
  if (const json* b = r.object(doc, "bin", "", false)) {
    r.onlyFields(*b, "bin", {"centre", "opening", "rim_z"});
    BinGeometry& bin = f.cell.bin;
    bin.centre = r.pair(*b, "centre", "bin", bin.centre);
    const Vec2 opening = r.pair(*b, "opening", "bin", Vec2{bin.opening_x, bin.opening_y});
    bin.opening_x = opening.x;
    bin.opening_y = opening.y;
    bin.rim_z = r.number(*b, "rim_z", "bin", bin.rim_z);
  }
  if (const json* g = r.object(doc, "gripper", "", false)) {
    r.onlyFields(*g, "gripper", {"max_opening", "jaw_height", "rim_grasp_depth"});
    GripperDimensions& gripper = f.cell.gripper;
    gripper.max_opening = r.number(*g, "max_opening", "gripper", gripper.max_opening);
    gripper.jaw_height = r.number(*g, "jaw_height", "gripper", gripper.jaw_height);
    gripper.rim_grasp_depth = r.number(*g, "rim_grasp_depth", "gripper", gripper.rim_grasp_depth);
  }
  if (const json* t = r.object(doc, "tableware", "", false))
    f.cell.tableware = readTableware(*t, r, f.cell.tableware);
  // The sizes the planner reads follow the poses.
  f.cell.camera_height = f.camera_to_table.translation().z();
  f.cell.robot_base = Vec2{f.base_in_table.translation().x(), f.base_in_table.translation().y()};
  validateCellFile(f, source);
  return f;
}

CellFile readCellFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CellFileError(path.string() + ": cannot open the cell file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw CellFileError(path.string() + ": read error");
  return parseCellFile(text.str(), path.string());
}

void validateCellFile(const CellFile& file, std::string_view source) {
  if (const std::optional<Problem> p = cell_file_detail::firstProblem(file)) {
    throw CellFileError(std::string(source) + ": " + p->field + ": " + p->what);
  }
}

namespace {

json poseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d t = pose.translation();
  json rows = json::array();
  for (Eigen::Index i = 0; i < 3; ++i)
    rows.push_back({pose.linear()(i, 0), pose.linear()(i, 1), pose.linear()(i, 2)});
  return json{{"translation", {t.x(), t.y(), t.z()}}, {"rotation", rows}};
}

json dishesJson(const std::vector<DishDimensions>& models) {
  json list = json::array();
  for (const DishDimensions& d : models) {
    list.push_back(json{{"name", d.name},
                        {"rim_radius", d.rim_radius},
                        {"base_radius", d.base_radius},
                        {"height", d.height},
                        {"wall", d.wall}});
  }
  return list;
}

}  // namespace

nlohmann::json cellFileToJson(const CellFile& f) {
  const CellParameters& c = f.cell;
  const CameraIntrinsics& k = f.intrinsics;
  json camera{{"intrinsics",
               {{"width", k.width},
                {"height", k.height},
                {"fx", k.fx},
                {"fy", k.fy},
                {"cx", k.cx},
                {"cy", k.cy}}},
              {"camera_to_table", poseJson(f.camera_to_table)}};
  if (f.camera_reprojection_error_px)
    camera["calibration"] = {{"reprojection_error_px", *f.camera_reprojection_error_px}};
  json robot{
      {"arm", f.arm}, {"base_in_table", poseJson(f.base_in_table)}, {"tcp_offset", c.tcp_offset}};
  if (f.base_fit_residual_m) robot["calibration"] = {{"residual_m", *f.base_fit_residual_m}};
  const UtensilDimensions& u = c.tableware.utensil;
  json doc = json::object();
  doc["format"] = kCellFormat;
  doc["version"] = kCellVersion;
  doc["camera"] = std::move(camera);
  doc["robot"] = std::move(robot);
  doc["table"] = {{"size", {c.table.x, c.table.y}}};
  doc["bin"] = {{"centre", {c.bin.centre.x, c.bin.centre.y}},
                {"opening", {c.bin.opening_x, c.bin.opening_y}},
                {"rim_z", c.bin.rim_z}};
  doc["gripper"] = {{"max_opening", c.gripper.max_opening},
                    {"jaw_height", c.gripper.jaw_height},
                    {"rim_grasp_depth", c.gripper.rim_grasp_depth}};
  json nesting = json::array();
  for (const NestingRise& n : c.tableware.nesting)
    nesting.push_back({{"above", n.above}, {"below", n.below}, {"rise", n.rise}});
  doc["tableware"] = {{"cups", dishesJson(c.tableware.cups)},
                      {"bowls", dishesJson(c.tableware.bowls)},
                      {"nesting", std::move(nesting)},
                      {"utensils", json::array({json{{"name", "utensil"},
                                                     {"length", u.length},
                                                     {"width", u.width},
                                                     {"highest_point", u.highest_point},
                                                     {"thickness", u.thickness}}})},
                      {"same_kind_nesting_rise", c.tableware.same_kind_nesting_rise},
                      {"floor_thickness", c.tableware.floor_thickness}};
  return doc;
}

void writeCellFile(const std::filesystem::path& path, const CellFile& file) {
  validateCellFile(file, path.string());
  if (const auto failed = writeFileAtomically(path, cellFileToJson(file).dump(2) + "\n")) {
    throw CellFileError(path.string() + ": " + *failed);
  }
}

}  // namespace busboy
