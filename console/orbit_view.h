// The Twin view's virtual camera: an orbit about a target point in the table frame (z up), moved
// by the mouse (orbit, pan, zoom) or set to a preset (the overhead camera's view, an overview, a
// side view). Qt-free and OSG-free: the widget turns the matrices into its renderer's.
#pragma once

#include <optional>
#include <string_view>

#include <Eigen/Geometry>

#include "model/camera_frame.h"

namespace busboy {

enum class ViewPreset { Camera, Overview, Side };
// "camera", "overview", "side"; nullopt for anything else.
std::optional<ViewPreset> parseViewPreset(std::string_view text);

class OrbitView {
 public:
  explicit OrbitView(ViewPreset preset = ViewPreset::Overview);

  void setPreset(ViewPreset preset);
  // Mouse drags in pixels of a view `height_px` high; a wheel in steps (positive: closer).
  void orbit(double dx_px, double dy_px);
  void pan(double dx_px, double dy_px, int height_px);
  void zoom(double steps);

  Eigen::Vector3d eye() const;  // table frame, m
  const Eigen::Vector3d& target() const { return target_; }
  double distance() const { return distance_; }
  double yaw() const { return yaw_; }      // rad, of the eye about z from the x axis
  double pitch() const { return pitch_; }  // rad, of the eye above the table plane
  double fovY() const { return fov_y_; }   // rad

  // World (table frame) to OpenGL eye (x right, y up, looking along -z), column-vector convention.
  Eigen::Matrix4d viewMatrix() const;
  // Eye to clip for an image `width` x `height`, near and far planes in m.
  Eigen::Matrix4d projectionMatrix(int width, int height, double near_m = 0.05,
                                   double far_m = 20.0) const;
  // Pixel (x right, y down, top-left pixel's centre at (0, 0)) of a table-frame point, or nullopt
  // behind the eye.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& point, int width, int height) const;

 private:
  Eigen::Vector3d up() const;

  Eigen::Vector3d target_;
  double yaw_ = 0.0;
  double pitch_ = 0.0;
  double distance_ = 1.0;
  double fov_y_ = 0.0;
};

}  // namespace busboy
