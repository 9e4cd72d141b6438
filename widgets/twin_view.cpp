#include "twin_view.h"

#include <algorithm>
#include <cmath>

#include <QHBoxLayout>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>
#include <QWheelEvent>

namespace busboy {
namespace {

constexpr int kMaxRenderSide = 1600;  // px: bigger views are drawn at this and scaled

// Where a step's number goes: its final grasp, else the stack's target, else the pull's end.
Eigen::Vector3d labelPoint(const Action& a) {
  if (const Grasp* g = finalGrasp(a))
    return Eigen::Vector3d(g->pose.point.x, g->pose.point.y, g->pose.point.z + 0.05);
  if (const auto* s = std::get_if<StackMove>(&a))
    return Eigen::Vector3d(s->place.x, s->place.y, s->place.z + 0.05);
  if (const auto* p = std::get_if<Pull>(&a))
    return Eigen::Vector3d(p->end.x, p->end.y, p->end.z + 0.05);
  return Eigen::Vector3d::Zero();
}

}  // namespace

TwinCanvas::TwinCanvas(QWidget* parent) : QWidget(parent) {
  setMinimumSize(240, 160);
  setToolTip(tr("Left drag: orbit; right drag: pan; wheel: zoom"));
}

void TwinCanvas::setImage(TwinImage image) {
  image_ = std::move(image);
  message_.clear();
  update();
}

void TwinCanvas::setLabels(std::vector<std::pair<Eigen::Vector3d, QString>> labels) {
  labels_ = std::move(labels);
  update();
}

void TwinCanvas::setMessage(QString message) {
  message_ = std::move(message);
  update();
}

void TwinCanvas::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(41, 43, 51));
  if (!image_.image.isNull()) {
    painter.setRenderHint(QPainter::SmoothPixmapTransform, true);
    painter.drawImage(rect(), image_.image);
    painter.setRenderHint(QPainter::Antialiasing, true);
    const double sx = static_cast<double>(width()) / image_.image.width();
    const double sy = static_cast<double>(height()) / image_.image.height();
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    for (const auto& [point, text] : labels_) {
      const auto px = image_.view.project(point, image_.image.width(), image_.image.height());
      if (!px) continue;
      const QPointF at((px->x() + 0.5) * sx, (px->y() + 0.5) * sy);
      painter.setPen(Qt::NoPen);
      painter.setBrush(QColor(200, 0, 200, 220));
      painter.drawEllipse(at, 10.0, 10.0);
      painter.setPen(Qt::white);
      painter.drawText(QRectF(at - QPointF(10, 10), QSizeF(20, 20)), Qt::AlignCenter, text);
    }
  }
  if (!message_.isEmpty()) {
    painter.setPen(QColor(230, 230, 230));
    painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                     message_);
  }
}

void TwinCanvas::wheelEvent(QWheelEvent* event) {
  view_.zoom(event->angleDelta().y() / 120.0);
  emit viewChanged();
}

void TwinCanvas::mousePressEvent(QMouseEvent* event) {
  drag_from_ = event->pos();
  drag_button_ = event->button();
}

void TwinCanvas::mouseMoveEvent(QMouseEvent* event) {
  if (!drag_from_) return;
  const QPoint d = event->pos() - *drag_from_;
  drag_from_ = event->pos();
  if (drag_button_ == Qt::LeftButton) {
    view_.orbit(d.x(), d.y());
  } else {
    view_.pan(d.x(), d.y(), height());
  }
  emit viewChanged();
}

void TwinCanvas::mouseReleaseEvent(QMouseEvent*) { drag_from_.reset(); }

TwinView::TwinView(TwinScene scene, QWidget* parent)
    : QWidget(parent), renderer_(std::move(scene)), canvas_(new TwinCanvas(this)) {
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 2, 4, 2);
  const auto preset_button = [&](const QString& text, const QString& tip, ViewPreset preset) {
    auto* b = new QToolButton(this);
    b->setText(text);
    b->setToolTip(tip);
    connect(b, &QToolButton::clicked, this, [this, preset] { setPreset(preset); });
    bar->addWidget(b);
  };
  preset_button(tr("Camera"), tr("Look from the overhead camera's place"), ViewPreset::Camera);
  preset_button(tr("Overview"), tr("The table, the arm and the bin from the front left"),
                ViewPreset::Overview);
  preset_button(tr("Side"), tr("The cell from the side, level with the arm"), ViewPreset::Side);
  bar->addSpacing(8);
  truth_ = new QToolButton(this);
  truth_->setText(tr("Truth"));
  truth_->setCheckable(true);
  truth_->setEnabled(false);
  truth_->setToolTip(tr("Simulated cell: show the true table instead of the perceived one"));
  show_plan_ = new QToolButton(this);
  show_plan_->setText(tr("Show plan"));
  show_plan_->setCheckable(true);
  show_plan_->setToolTip(
      tr("Draw every remaining step of the plan, numbered, not only the action on offer"));
  bar->addWidget(truth_);
  bar->addWidget(show_plan_);
  bar->addStretch(1);
  rate_ = new QLabel(this);
  rate_->setToolTip(tr("Frames the twin drew in the last second"));
  bar->addWidget(rate_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(bar);
  layout->addWidget(canvas_, 1);
  canvas_->setMessage(tr("Starting the twin's renderer..."));
  connect(canvas_, &TwinCanvas::viewChanged, this, [this] { dirty_ = true; });
  connect(truth_, &QToolButton::toggled, this, [this] { setTables(perceived_, truth_state_); });
  connect(show_plan_, &QToolButton::toggled, this, [this] { refreshPlan(); });
  connect(
      &renderer_, &TwinRenderer::rendered, this, [this] { collect(); }, Qt::QueuedConnection);
  connect(
      &renderer_, &TwinRenderer::failed, this,
      [this] {
        canvas_->setMessage(
            tr("The twin cannot be drawn: %1")
                .arg(QString::fromStdString(renderer_.error().value_or("unknown"))));
      },
      Qt::QueuedConnection);
  connect(&timer_, &QTimer::timeout, this, [this] { tick(); });
  timer_.start(16);
  rate_clock_.start();
}

void TwinView::setPreset(ViewPreset preset) {
  canvas_->view().setPreset(preset);
  dirty_ = true;
}

void TwinView::setArm(std::optional<JointVector> joints, double gripper_width) {
  if (joints == next_.joints && gripper_width == next_.gripper_width) return;
  next_.joints = joints;
  next_.gripper_width = gripper_width;
  dirty_ = true;
}

void TwinView::setTables(std::optional<TableState> perceived, std::optional<TableState> truth) {
  truth_->setEnabled(truth.has_value());
  perceived_ = std::move(perceived);
  truth_state_ = std::move(truth);
  const std::optional<TableState>& shown =
      truth_->isChecked() && truth_state_ ? truth_state_ : perceived_;
  TableState table = shown.value_or(TableState(TableSize{}));
  if (table == next_.table && next_.table_version > 0) return;
  next_.table = std::move(table);
  ++next_.table_version;
  dirty_ = true;
}

void TwinView::setPlan(const Action* offered, const Plan* plan) {
  std::optional<Action> o = offered ? std::optional<Action>(*offered) : std::nullopt;
  std::vector<Action> steps;
  if (plan) {
    for (const PlanStep& s : plan->steps) steps.push_back(s.action);
  }
  if (o == offered_ && steps == plan_steps_) return;
  offered_ = std::move(o);
  plan_steps_ = std::move(steps);
  refreshPlan();
}

void TwinView::refreshPlan() {
  std::vector<Action> drawn;
  std::vector<std::pair<Eigen::Vector3d, QString>> labels;
  if (show_plan_->isChecked() && !plan_steps_.empty()) {
    drawn = plan_steps_;
    for (std::size_t i = 0; i < drawn.size(); ++i)
      labels.emplace_back(labelPoint(drawn[i]), QString::number(i + 1));
  } else if (offered_) {
    drawn.push_back(*offered_);
  }
  next_.plan = std::move(drawn);
  ++next_.plan_version;
  canvas_->setLabels(std::move(labels));
  dirty_ = true;
}

void TwinView::tick() {
  if (rate_clock_.elapsed() >= 1000) {
    const std::uint64_t frames = renderer_.framesDrawn();
    fps_ = 1000.0 * static_cast<double>(frames - rate_frames_) /
           static_cast<double>(rate_clock_.restart());
    rate_frames_ = frames;
    // Frames are drawn when something moved: a still cell shows no rate.
    rate_->setText(fps_ >= 0.5 ? tr("%1 fps").arg(fps_, 0, 'f', 0) : tr("still"));
  }
  if (in_flight_ || !isVisible()) return;
  const double ratio = devicePixelRatioF();
  const double scale =
      std::min(1.0, kMaxRenderSide / (ratio * std::max(canvas_->width(), canvas_->height())));
  const int width = std::max(16, static_cast<int>(std::lround(canvas_->width() * ratio * scale)));
  const int height = std::max(16, static_cast<int>(std::lround(canvas_->height() * ratio * scale)));
  if (!dirty_ && width == next_.width && height == next_.height) return;
  next_.width = width;
  next_.height = height;
  next_.view = canvas_->view();
  renderer_.request(next_);
  dirty_ = false;
  in_flight_ = true;
}

void TwinView::collect() {
  in_flight_ = false;
  if (std::optional<TwinImage> image = renderer_.take()) canvas_->setImage(std::move(*image));
}

}  // namespace busboy
