#include "camera_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <QHBoxLayout>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <QVBoxLayout>
#include <QWheelEvent>

#include "frame_image.h"
#include "overlay_colours.h"

namespace busboy {

CameraCanvas::CameraCanvas(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setMinimumSize(240, 160);
  setToolTip(tr(
      "Wheel: zoom; drag: pan; double click: fit. Hover an item for its id, kind, position and confidence."));
}

void CameraCanvas::setImage(QImage image) {
  const bool new_size = image.size() != image_.size();
  image_ = std::move(image);
  if (new_size) applyFit();
  update();
}

void CameraCanvas::setOverlay(CameraOverlay overlay) {
  overlay_ = std::move(overlay);
  update();
}

void CameraCanvas::fit() {
  fit_rect_ = QRectF();
  applyFit();
}

void CameraCanvas::fitTo(const QRectF& image_rect) {
  fit_rect_ = image_rect;
  applyFit();
}

void CameraCanvas::applyFit() {
  zoom_ = 1.0;
  pan_ = QPointF();
  if (!fit_rect_.isEmpty() && !image_.isNull()) {
    const double s = scale();
    zoom_ =
        std::clamp(std::min(width() / (s * fit_rect_.width()), height() / (s * fit_rect_.height())),
                   1.0, 16.0);
    const QPointF centre =
        toWidget(Eigen::Vector2d(fit_rect_.center().x(), fit_rect_.center().y()));
    pan_ = QPointF(0.5 * width(), 0.5 * height()) - centre;
  }
  update();
}

void CameraCanvas::resizeEvent(QResizeEvent*) { applyFit(); }

double CameraCanvas::scale() const {
  if (image_.isNull()) return 1.0;
  return zoom_ * std::min(static_cast<double>(width()) / image_.width(),
                          static_cast<double>(height()) / image_.height());
}

QPointF CameraCanvas::toWidget(const Eigen::Vector2d& p) const {
  const double s = scale();
  const QPointF origin(0.5 * (width() - s * image_.width()),
                       0.5 * (height() - s * image_.height()));
  return origin + pan_ + QPointF((p.x() + 0.5) * s, (p.y() + 0.5) * s);
}

QPointF CameraCanvas::toImage(const QPointF& w) const {
  const double s = scale();
  const QPointF origin(0.5 * (width() - s * image_.width()),
                       0.5 * (height() - s * image_.height()));
  const QPointF q = (w - origin - pan_) / s;
  return q - QPointF(0.5, 0.5);
}

QString CameraCanvas::hoverText(const QPointF& at) const {
  const QPointF p = toImage(at);
  const OverlayItem* item = itemAt(overlay_, Eigen::Vector2d(p.x(), p.y()));
  return item ? QString::fromStdString(describe(*item)) : QString();
}

void CameraCanvas::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(24, 24, 28));
  if (image_.isNull()) {
    painter.setPen(QColor(200, 200, 200));
    painter.drawText(rect(), Qt::AlignCenter, tr("No frame yet: load a table or start a run"));
    return;
  }
  const double s = scale();
  painter.setRenderHint(QPainter::SmoothPixmapTransform, s < 1.0);
  const QPointF top_left = toWidget(Eigen::Vector2d(-0.5, -0.5));
  painter.drawImage(QRectF(top_left, QSizeF(s * image_.width(), s * image_.height())), image_);
  painter.setRenderHint(QPainter::Antialiasing, true);
  QFont font = painter.font();
  font.setPointSizeF(std::clamp(8.0 * std::sqrt(zoom_), 7.0, 14.0));
  painter.setFont(font);
  for (const OverlayShape& shape : overlay_.shapes) {
    const QColor colour = overlayColour(shape.role);
    const bool offered = shape.role == OverlayRole::Offered;
    painter.setPen(QPen(colour, offered ? 3.0 : 1.6));
    painter.setBrush(Qt::NoBrush);
    std::vector<QPointF> pts;
    for (const Eigen::Vector2d& p : shape.points) pts.push_back(toWidget(p));
    const double r = shape.radius * (shape.type == OverlayShape::Type::Circle ? s : 1.0);
    switch (shape.type) {
      case OverlayShape::Type::Circle: painter.drawEllipse(pts[0], r, r); break;
      case OverlayShape::Type::Polygon:
        painter.drawPolygon(pts.data(), static_cast<int>(pts.size()));
        break;
      case OverlayShape::Type::Line: painter.drawLine(pts[0], pts[1]); break;
      case OverlayShape::Type::Arrow: {
        painter.drawLine(pts[0], pts[1]);
        const QPointF d = pts[1] - pts[0];
        const double len = std::hypot(d.x(), d.y());
        if (len > 1e-6) {
          const QPointF u = d / len;
          const QPointF n(-u.y(), u.x());
          const QPointF head[] = {pts[1], pts[1] - 12.0 * u + 6.0 * n, pts[1] - 12.0 * u - 6.0 * n};
          painter.setBrush(colour);
          painter.drawPolygon(head, 3);
        }
        break;
      }
      case OverlayShape::Type::Cross:
        painter.drawLine(pts[0] - QPointF(r, 0), pts[0] + QPointF(r, 0));
        painter.drawLine(pts[0] - QPointF(0, r), pts[0] + QPointF(0, r));
        break;
      case OverlayShape::Type::Diamond: {
        const QPointF d[] = {pts[0] + QPointF(0, -r), pts[0] + QPointF(r, 0),
                             pts[0] + QPointF(0, r), pts[0] + QPointF(-r, 0)};
        painter.drawPolygon(d, 4);
        break;
      }
      case OverlayShape::Type::Label: {
        // Dark outline under the text so it reads on white table and on dishes alike.
        QPainterPath path;
        path.addText(pts[0], painter.font(), QString::fromStdString(shape.text));
        painter.setPen(QPen(QColor(0, 0, 0, 200), 3.0));
        painter.drawPath(path);
        painter.fillPath(path, colour);
        break;
      }
    }
  }
  if (!hover_.isEmpty()) {
    const QRectF box = painter.boundingRect(QRectF(hover_at_ + QPointF(14, 14), QSizeF(400, 40)),
                                            Qt::AlignLeft | Qt::TextWordWrap, hover_);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0, 0, 0, 190));
    painter.drawRect(box.adjusted(-4, -2, 4, 2));
    painter.setPen(Qt::white);
    painter.drawText(box, Qt::AlignLeft | Qt::TextWordWrap, hover_);
  }
}

void CameraCanvas::wheelEvent(QWheelEvent* event) {
  fit_rect_ = QRectF();
  const QPointF at = event->position();
  const QPointF before = toImage(at);
  zoom_ = std::clamp(zoom_ * std::pow(1.15, event->angleDelta().y() / 120.0), 1.0, 16.0);
  // Keep the image point under the cursor where it was.
  const QPointF after = toWidget(Eigen::Vector2d(before.x(), before.y()));
  pan_ += at - after;
  if (zoom_ == 1.0) pan_ = QPointF();
  update();
}

void CameraCanvas::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) drag_from_ = event->pos();
}

void CameraCanvas::mouseMoveEvent(QMouseEvent* event) {
  if (drag_from_) {
    fit_rect_ = QRectF();
    pan_ += event->pos() - *drag_from_;
    drag_from_ = event->pos();
  }
  hover_ = hoverText(event->pos());
  hover_at_ = event->pos();
  update();
}

void CameraCanvas::mouseReleaseEvent(QMouseEvent*) { drag_from_.reset(); }

void CameraCanvas::mouseDoubleClickEvent(QMouseEvent*) { fit(); }

namespace {

// The table's outline in the image, a little margin around it.
QRectF tableInImage(const RgbdFrame& frame, const TableSize& table) {
  QRectF r;
  for (const double sx : {-0.5, 0.5}) {
    for (const double sy : {-0.5, 0.5}) {
      const auto p = projectToPixel(frame.intrinsics, frame.camera_to_table,
                                    Eigen::Vector3d(sx * table.x, sy * table.y, 0.0));
      if (!p) return {};
      const QRectF corner(QPointF(p->x(), p->y()), QSizeF(1, 1));
      r = r.isNull() ? corner : r.united(corner);
    }
  }
  return r.adjusted(-0.06 * r.width(), -0.06 * r.height(), 0.06 * r.width(), 0.06 * r.height());
}

}  // namespace

CameraView::CameraView(QWidget* parent) : QWidget(parent), canvas_(new CameraCanvas(this)) {
  depth_ = new QToolButton(this);
  depth_->setText(tr("Depth"));
  depth_->setCheckable(true);
  depth_->setToolTip(tr(
      "Show the depth stream through a colour map (near red, far blue, no reading black) instead of colour"));
  auto* fit = new QToolButton(this);
  fit->setText(tr("Fit"));
  fit->setToolTip(tr("Fit the whole frame in the view (double click: the same)"));
  auto* table = new QToolButton(this);
  table->setText(tr("Table"));
  table->setToolTip(tr("Fit the table in the view"));
  age_ = new QLabel(tr("no frame"), this);
  age_->setToolTip(tr("How long ago the camera took the frame on show"));
  summary_ = new QLabel(this);
  summary_->setToolTip(tr("What perception found in the frame"));
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 2, 4, 2);
  bar->addWidget(depth_);
  bar->addWidget(fit);
  bar->addWidget(table);
  bar->addSpacing(8);
  bar->addWidget(summary_, 1);
  bar->addSpacing(8);
  bar->addWidget(age_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(bar);
  layout->addWidget(canvas_, 1);
  connect(depth_, &QToolButton::toggled, this, [this] { refreshImage(); });
  connect(fit, &QToolButton::clicked, canvas_, &CameraCanvas::fit);
  connect(table, &QToolButton::clicked, this, [this] {
    if (sighting_ && sighting_->frame)
      canvas_->fitTo(tableInImage(*sighting_->frame, sighting_->table.table()));
  });
  connect(&age_timer_, &QTimer::timeout, this, [this] { refreshAge(); });
  age_timer_.start(250);
}

void CameraView::setShowDepth(bool depth) { depth_->setChecked(depth); }

void CameraView::display(std::shared_ptr<const Sighting> sighting, const Action* offered) {
  const bool first = !sighting_ || !sighting_->frame;
  const bool new_frame = !sighting_ || !sighting || sighting_->frame != sighting->frame;
  sighting_ = std::move(sighting);
  if (new_frame) refreshImage();
  // The first frame opens on the table, where everything happens.
  if (first && sighting_ && sighting_->frame)
    canvas_->fitTo(tableInImage(*sighting_->frame, sighting_->table.table()));
  if (sighting_ && sighting_->frame && sighting_->detection) {
    const TableState* tracked = sighting_->tracked ? &sighting_->tracked->state : nullptr;
    canvas_->setOverlay(
        cameraOverlay(*sighting_->frame, *sighting_->detection, tracked, offered, tableware_));
    const Detection& d = *sighting_->detection;
    summary_->setText(tr("%1 items detected%2")
                          .arg(d.items.size())
                          .arg(d.unexplained.empty()
                                   ? QString()
                                   : tr(", %1 unexplained").arg(d.unexplained.size())));
  } else {
    canvas_->setOverlay({});
    summary_->setText(
        sighting_ ? tr("%1 items (no camera: the truth is seen)").arg(sighting_->table.itemCount())
                  : QString());
  }
  refreshAge();
}

void CameraView::refreshImage() {
  if (!sighting_ || !sighting_->frame) {
    canvas_->setImage({});
    return;
  }
  canvas_->setImage(depth_->isChecked() ? depthImage(*sighting_->frame)
                                        : colourImage(*sighting_->frame));
}

void CameraView::refreshAge() {
  if (!sighting_ || !sighting_->frame) {
    age_->setText(tr("no frame"));
    return;
  }
  const auto at = sighting_->frame->captured_at;
  if (at == std::chrono::steady_clock::time_point{}) {
    age_->setText(tr("frame from disk"));
    return;
  }
  const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - at).count();
  age_->setText(tr("frame %1 s old").arg(age, 0, 'f', 1));
}

}  // namespace busboy
