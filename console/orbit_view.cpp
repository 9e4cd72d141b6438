#include "orbit_view.h"

#include <algorithm>
#include <cmath>

namespace busboy {
namespace {

constexpr double kMinPitch = -0.2;    // rad: a little under the table plane
constexpr double kMaxPitch = 1.5690;  // rad: just short of straight down, so the up vector holds
constexpr double kMinDistance = 0.25;
constexpr double kMaxDistance = 8.0;
constexpr double kOrbitPerPixel = 0.008;  // rad

}  // namespace

std::optional<ViewPreset> parseViewPreset(std::string_view text) {
  if (text == "camera") return ViewPreset::Camera;
  if (text == "overview") return ViewPreset::Overview;
  if (text == "side") return ViewPreset::Side;
  return std::nullopt;
}

OrbitView::OrbitView(ViewPreset preset) { setPreset(preset); }

void OrbitView::setPreset(ViewPreset preset) {
  switch (preset) {
    case ViewPreset::Camera:  // the D455's place and field of view: 0.83 m over the centre, image
                              // up = +y
      target_ = Eigen::Vector3d::Zero();
      yaw_ = -M_PI / 2.0;
      pitch_ = kMaxPitch;
      distance_ = overheadCameraPose().translation().z();
      fov_y_ = 2.0 * std::atan(0.5 * CameraIntrinsics{}.height / CameraIntrinsics{}.fy);
      break;
    case ViewPreset::Overview:  // from the front left, above: the table, the arm and the bin
      target_ = Eigen::Vector3d(0.0, -0.18, 0.12);
      yaw_ = -2.1;
      pitch_ = 0.62;
      distance_ = 1.85;
      fov_y_ = 45.0 * M_PI / 180.0;
      break;
    case ViewPreset::Side:  // from +x, level with the arm
      target_ = Eigen::Vector3d(0.0, -0.25, 0.3);
      yaw_ = 0.0;
      pitch_ = 0.12;
      distance_ = 2.2;
      fov_y_ = 45.0 * M_PI / 180.0;
      break;
  }
}

void OrbitView::orbit(double dx_px, double dy_px) {
  yaw_ = std::remainder(yaw_ - dx_px * kOrbitPerPixel, 2.0 * M_PI);
  pitch_ = std::clamp(pitch_ + dy_px * kOrbitPerPixel, kMinPitch, kMaxPitch);
}

void OrbitView::pan(double dx_px, double dy_px, int height_px) {
  const double metres_per_px = 2.0 * distance_ * std::tan(0.5 * fov_y_) / std::max(1, height_px);
  const Eigen::Vector3d forward = (target_ - eye()).normalized();
  const Eigen::Vector3d right = forward.cross(up()).normalized();
  const Eigen::Vector3d screen_up = right.cross(forward);
  target_ += metres_per_px * (-dx_px * right + dy_px * screen_up);
}

void OrbitView::zoom(double steps) {
  distance_ = std::clamp(distance_ * std::pow(0.88, steps), kMinDistance, kMaxDistance);
}

Eigen::Vector3d OrbitView::eye() const {
  return target_ + distance_ * Eigen::Vector3d(std::cos(pitch_) * std::cos(yaw_),
                                               std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_));
}

Eigen::Vector3d OrbitView::up() const { return Eigen::Vector3d::UnitZ(); }

Eigen::Matrix4d OrbitView::viewMatrix() const {
  const Eigen::Vector3d e = eye();
  const Eigen::Vector3d f = (target_ - e).normalized();
  const Eigen::Vector3d s = f.cross(up()).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4d OrbitView::projectionMatrix(int width, int height, double near_m,
                                            double far_m) const {
  const double aspect = static_cast<double>(std::max(1, width)) / std::max(1, height);
  const double t = 1.0 / std::tan(0.5 * fov_y_);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (far_m + near_m) / (near_m - far_m);
  p(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  p(3, 2) = -1.0;
  return p;
}

std::optional<Eigen::Vector2d> OrbitView::project(const Eigen::Vector3d& point, int width,
                                                  int height) const {
  const Eigen::Vector4d clip = projectionMatrix(width, height) * viewMatrix() * point.homogeneous();
  if (clip.w() <= 1e-9) return std::nullopt;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return Eigen::Vector2d(0.5 * (ndc.x() + 1.0) * width - 0.5, 0.5 * (1.0 - ndc.y()) * height - 0.5);
}

}  // namespace busboy
