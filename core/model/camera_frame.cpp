#include "model/camera_frame.h"

namespace busboy {

Eigen::Isometry3d overheadCameraPose(const CellParameters& cell) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.0, cell.camera_height);
  pose.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return pose;
}

std::optional<Eigen::Vector2d> projectToPixel(const CameraIntrinsics& k,
                                              const Eigen::Isometry3d& camera_to_table,
                                              const Eigen::Vector3d& point_in_table) {
  const Eigen::Vector3d p = camera_to_table.inverse() * point_in_table;
  if (p.z() <= 0.0) return std::nullopt;
  return Eigen::Vector2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
}

}  // namespace busboy
