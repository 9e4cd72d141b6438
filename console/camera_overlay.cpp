#include "camera_overlay.h"

#include <algorithm>
#include <cmath>

#include "common/format.h"
#include "model/stack_geometry.h"

namespace busboy {
namespace {

constexpr double kJawOpening = 0.085;  // m: the 2F-85's stroke, where the jaws are drawn
constexpr double kPadLength = 0.022;   // m: the finger pad, drawn across the closing line

struct Projector {
  const RgbdFrame& frame;
  // Points behind the camera cannot occur for a table under an overhead camera; they are put at
  // the image's corner rather than dropped so that a shape keeps its points.
  Eigen::Vector2d operator()(double x, double y, double z) const {
    return projectToPixel(frame.intrinsics, frame.camera_to_table, Eigen::Vector3d(x, y, z))
        .value_or(Eigen::Vector2d::Zero());
  }
  Eigen::Vector2d operator()(const Vec3& p) const { return (*this)(p.x, p.y, p.z); }
};

OverlayRole roleOf(Kind kind) {
  return kind == Kind::Cup    ? OverlayRole::Cup
         : kind == Kind::Bowl ? OverlayRole::Bowl
                              : OverlayRole::Utensil;
}

OverlayShape shape(OverlayShape::Type type, OverlayRole role, std::vector<Eigen::Vector2d> points,
                   double radius = 0.0, std::string text = {}) {
  return OverlayShape{type, role, std::move(points), radius, std::move(text)};
}

// The id the run knows an item by: the tracked item at the same place and of the same kind.
std::string trackedId(const Item& detected, const TableState* tracked) {
  if (!tracked) return detected.id;
  std::string best = detected.id;
  double best_d = 0.005;  // m: the tracked state is the detection renamed, so positions agree
  for (const Stack& s : tracked->stacks()) {
    for (const Item& it : s.items) {
      const double d = std::hypot(it.x - detected.x, it.y - detected.y);
      if (it.kind == detected.kind && it.model == detected.model && d <= best_d) {
        best_d = d;
        best = it.id;
      }
    }
  }
  return best;
}

void addItem(CameraOverlay& out, const Projector& px, const Item& it, double lip,
             const DetectedItem* found, const std::string& id, std::size_t level,
             const TablewareDimensions& dims) {
  const OverlayRole role = roleOf(it.kind);
  const double confidence = found ? found->confidence : 0.0;
  const Eigen::Vector2d centre = px(it.x, it.y, lip);
  double pick = 0.0;
  Eigen::Vector2d label_at;
  if (isDish(it.kind)) {
    const double r =
        found && found->radius > 0.0 ? found->radius : dishDimensions(it, dims).rim_radius;
    pick = (px(it.x + r, it.y, lip) - centre).norm();
    out.shapes.push_back(shape(OverlayShape::Type::Circle, role, {centre}, pick));
    out.shapes.push_back(shape(OverlayShape::Type::Cross, role, {centre}, 6.0));
    label_at = px(it.x - 0.6 * r, it.y + 0.6 * r - 0.012 * static_cast<double>(level), lip);
  } else {
    const Vec2 a = stableDirection(it.theta);
    const Vec2 n{-a.y, a.x};
    const double h = 0.5 * dims.utensil.length;
    const double w = 0.5 * dims.utensil.width;
    std::vector<Eigen::Vector2d> box;
    for (const auto& [sa, sn] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
      box.push_back(
          px(it.x + sa * h * a.x + sn * w * n.x, it.y + sa * h * a.y + sn * w * n.y, lip));
    }
    out.shapes.push_back(shape(OverlayShape::Type::Polygon, role, std::move(box)));
    out.shapes.push_back(
        shape(OverlayShape::Type::Line, role,
              {px(it.x - h * a.x, it.y - h * a.y, lip), px(it.x + h * a.x, it.y + h * a.y, lip)}));
    if (found && found->grasp_point) {
      const Eigen::Vector3d& g = *found->grasp_point;
      out.shapes.push_back(shape(OverlayShape::Type::Diamond, OverlayRole::GraspPoint,
                                 {px(g.x(), g.y(), g.z())}, 5.0));
    }
    pick = (px(it.x + h * a.x, it.y + h * a.y, lip) - centre).norm() * 0.6;
    label_at = px(it.x + 0.02 * n.x, it.y + 0.02 * n.y, lip);
  }
  const std::string kind = catalogueName(it, dims);
  out.shapes.push_back(shape(OverlayShape::Type::Label, role, {label_at}, 0.0,
                             id + " " + kind + " " +
                                 std::to_string(static_cast<int>(std::lround(100.0 * confidence))) +
                                 "%"));
  out.items.push_back(OverlayItem{id, kind, Eigen::Vector3d(it.x, it.y, lip), confidence, centre,
                                  std::max(pick, 6.0)});
}

// Two finger pads either side of the grasp point, across the closing direction.
void addJaws(CameraOverlay& out, const Projector& px, const GraspPose& g) {
  const Vec2 c = stableDirection(g.theta);
  const Vec2 across{-c.y, c.x};
  for (const double side : {-1.0, 1.0}) {
    const double ox = g.point.x + side * 0.5 * kJawOpening * c.x;
    const double oy = g.point.y + side * 0.5 * kJawOpening * c.y;
    out.shapes.push_back(
        shape(OverlayShape::Type::Line, OverlayRole::Offered,
              {px(ox - 0.5 * kPadLength * across.x, oy - 0.5 * kPadLength * across.y, g.point.z),
               px(ox + 0.5 * kPadLength * across.x, oy + 0.5 * kPadLength * across.y, g.point.z)}));
  }
  out.shapes.push_back(shape(OverlayShape::Type::Cross, OverlayRole::Offered, {px(g.point)}, 4.0));
}

void addAction(CameraOverlay& out, const Projector& px, const Action& action) {
  const Pull* pull = pullOf(action);
  const StackMove* stack = stackMoveOf(action);
  if (pull) {
    out.shapes.push_back(
        shape(OverlayShape::Type::Arrow, OverlayRole::Offered, {px(pull->start), px(pull->end)}));
    out.shapes.push_back(
        shape(OverlayShape::Type::Label, OverlayRole::Offered, {px(pull->end)}, 0.0, "pull"));
  }
  if (stack) {
    addJaws(out, px, stack->pick);
    out.shapes.push_back(shape(OverlayShape::Type::Arrow, OverlayRole::Offered,
                               {px(stack->pick.point), px(stack->place)}));
    out.shapes.push_back(
        shape(OverlayShape::Type::Circle, OverlayRole::Offered, {px(stack->place)}, 8.0));
    out.shapes.push_back(shape(OverlayShape::Type::Label, OverlayRole::Offered, {px(stack->place)},
                               0.0, "stack onto " + stack->onto));
  }
  if (const Grasp* g = finalGrasp(action)) {
    addJaws(out, px, g->pose);
    std::string targets;
    for (const std::string& t : g->targets) targets += (targets.empty() ? "" : " + ") + t;
    out.shapes.push_back(shape(OverlayShape::Type::Label, OverlayRole::Offered, {px(g->pose.point)},
                               0.0, "grasp " + targets));
  }
}

}  // namespace

CameraOverlay cameraOverlay(const RgbdFrame& frame, const Detection& detection,
                            const TableState* tracked, const Action* offered,
                            const TablewareDimensions& dims) {
  CameraOverlay out;
  const Projector px{frame};
  for (const Stack& stack : detection.state.stacks()) {
    const std::vector<double> lips = lipHeights(stack, dims);
    for (std::size_t level = 0; level < stack.items.size(); ++level) {
      const Item& it = stack.items[level];
      const auto found = std::find_if(detection.items.begin(), detection.items.end(),
                                      [&](const DetectedItem& f) { return f.item.id == it.id; });
      addItem(out, px, it, lips[level], found != detection.items.end() ? &*found : nullptr,
              trackedId(it, tracked), level, dims);
    }
  }
  for (const UnexplainedBlob& blob : detection.unexplained) {
    const Eigen::Vector2d c = px(blob.centre.x(), blob.centre.y(), blob.top);
    const double r = std::max(
        8.0,
        (px(blob.centre.x() + std::sqrt(blob.area / M_PI), blob.centre.y(), blob.top) - c).norm());
    out.shapes.push_back(shape(OverlayShape::Type::Circle, OverlayRole::Unexplained, {c}, r));
    out.shapes.push_back(shape(OverlayShape::Type::Label, OverlayRole::Unexplained,
                               {c + Eigen::Vector2d(r, 0.0)}, 0.0, "unexplained"));
  }
  if (offered) addAction(out, px, *offered);
  return out;
}

const OverlayItem* itemAt(const CameraOverlay& overlay, const Eigen::Vector2d& pixel) {
  const OverlayItem* best = nullptr;
  double best_d = 0.0;
  for (const OverlayItem& it : overlay.items) {
    const double d = (it.pixel - pixel).norm();
    if (d <= it.pick_radius && (!best || d < best_d)) {
      best = &it;
      best_d = d;
    }
  }
  return best;
}

std::string describe(const OverlayItem& item) {
  return item.id + " (" + item.kind + ") at (" + formatFixed(item.position.x(), 3) + ", " +
         formatFixed(item.position.y(), 3) + ", " + formatFixed(item.position.z(), 3) +
         ") m, confidence " +
         std::to_string(static_cast<int>(std::lround(100.0 * item.confidence))) + "%";
}

}  // namespace busboy
