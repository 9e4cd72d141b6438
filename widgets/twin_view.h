// The Twin dock: the cell in 3D, drawn by the twin's headless renderer on its own thread
// (widgets/twin_renderer.h) and painted here, so it is the same in a window and with no display.
// The arm follows the arm's state, the tableware is the perceived table (or, in the simulated
// cell, the truth), the action on offer is drawn as a ghost gripper and arrows, and "Show plan"
// draws every remaining step, numbered. Left drag orbits, right drag pans, the wheel zooms.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QLabel>
#include <QTimer>
#include <QToolButton>
#include <QWidget>

#include "orbit_view.h"
#include "planning/clearing_planner.h"
#include "twin_renderer.h"

namespace busboy {

class TwinCanvas : public QWidget {
  Q_OBJECT

 public:
  explicit TwinCanvas(QWidget* parent = nullptr);
  void setImage(TwinImage image);
  void setLabels(std::vector<std::pair<Eigen::Vector3d, QString>> labels);
  void setMessage(QString message);
  const QImage& image() const { return image_.image; }
  OrbitView& view() { return view_; }

 signals:
  void viewChanged();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  OrbitView view_;
  TwinImage image_;
  std::vector<std::pair<Eigen::Vector3d, QString>> labels_;
  QString message_;
  std::optional<QPoint> drag_from_;
  Qt::MouseButton drag_button_ = Qt::NoButton;
};

class TwinView : public QWidget {
  Q_OBJECT

 public:
  explicit TwinView(TwinScene scene, QWidget* parent = nullptr);

  void setArm(std::optional<JointVector> joints, double gripper_width);
  // The perceived table and, where the cell is simulated, the truth (the toggle picks one).
  void setTables(std::optional<TableState> perceived, std::optional<TableState> truth);
  // The action on offer and the remaining plan (its first step is the action on offer).
  void setPlan(const Action* offered, const Plan* plan);
  void setPreset(ViewPreset preset);
  bool showingTruth() const { return truth_->isChecked(); }
  bool showingPlan() const { return show_plan_->isChecked(); }
  void setShowPlan(bool on) { show_plan_->setChecked(on); }
  TwinCanvas* canvas() const { return canvas_; }
  double framesPerSecond() const { return fps_; }
  std::uint64_t framesDrawn() const { return renderer_.framesDrawn(); }

 private:
  void tick();
  void collect();
  void refreshPlan();

  TwinRenderer renderer_;
  TwinCanvas* canvas_;
  QToolButton* truth_;
  QToolButton* show_plan_;
  QLabel* rate_;
  QTimer timer_;
  TwinRequest next_;
  bool dirty_ = true;
  bool in_flight_ = false;
  std::optional<TableState> perceived_;
  std::optional<TableState> truth_state_;
  std::optional<Action> offered_;
  std::vector<Action> plan_steps_;
  QElapsedTimer rate_clock_;
  std::uint64_t rate_frames_ = 0;
  double fps_ = 0.0;
};

}  // namespace busboy
