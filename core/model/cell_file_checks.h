// The semantic checks of a cell file (model/cell_file.h), each naming the JSON field path and the
// value it refuses. Shared by the reader and the writer; not for other callers.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "model/cell_file.h"

namespace busboy::cell_file_detail {

// How far R^T R may differ from the identity (largest entry), or a quaternion's norm from 1.
inline constexpr double kRotationTolerance = 1e-6;

struct Problem {
  std::string field;  // the JSON path, e.g. "camera.intrinsics.fx"
  std::string what;   // the value and what is wrong with it, e.g. "-3 must be positive"
};

// "a.b" from "a" and "b"; "b" when `path` is empty.
std::string join(const std::string& path, const std::string& key);
// A number as short as it reads back the same (0.1, -3, 645.7), or with `significant` digits.
std::string number(double value, int significant = 0);
// What keeps `r` from being a rotation, e.g. "is not a rotation (det -1)"; nullopt when it is one.
std::optional<std::string> rotationProblem(const Eigen::Matrix3d& r);
// The first thing wrong with `file`, in the order of the file's fields.
std::optional<Problem> firstProblem(const CellFile& file);

}  // namespace busboy::cell_file_detail
