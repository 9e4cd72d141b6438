// The Camera dock: the latest frame (colour, or depth through a colour map), the detections and
// the action on offer drawn over it (console/camera_overlay.h), zoom with the wheel, pan by
// dragging, fit with a double click; hovering an item shows its id, kind, position and
// confidence; the frame's age is shown. It only paints what it is given.
#pragma once

#include <memory>
#include <optional>

#include <QImage>
#include <QLabel>
#include <QTimer>
#include <QToolButton>
#include <QWidget>

#include "camera_overlay.h"
#include "run/cell.h"

namespace busboy {

class CameraCanvas : public QWidget {
  Q_OBJECT

 public:
  explicit CameraCanvas(QWidget* parent = nullptr);
  void setImage(QImage image);
  void setOverlay(CameraOverlay overlay);
  void fit();
  // Fits this part of the image (pixels) to the view, and keeps it fitted as the view resizes
  // until the operator zooms or pans.
  void fitTo(const QRectF& image_rect);
  const QImage& image() const { return image_; }
  const CameraOverlay& overlay() const { return overlay_; }
  // The hover text at a widget position, empty over nothing (tests and the tooltip).
  QString hoverText(const QPointF& at) const;
  // Where an image pixel is drawn in the widget, and back.
  QPointF toWidget(const Eigen::Vector2d& image) const;
  QPointF toImage(const QPointF& widget) const;

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void applyFit();

  double scale() const;  // widget px per image px

  QImage image_;
  CameraOverlay overlay_;
  QRectF fit_rect_;    // empty: the whole image
  double zoom_ = 1.0;  // over the fitted scale
  QPointF pan_;        // widget px
  std::optional<QPointF> drag_from_;
  QString hover_;
  QPointF hover_at_;
};

class CameraView : public QWidget {
  Q_OBJECT

 public:
  explicit CameraView(QWidget* parent = nullptr);
  // The catalogue the overlay draws dishes of (rims where the detector gave no radius).
  void setTableware(const TablewareDimensions& dims) { tableware_ = dims; }
  // The sighting on show and the action on offer in it (null: none).
  void display(std::shared_ptr<const Sighting> sighting, const Action* offered);
  bool showingDepth() const { return depth_->isChecked(); }
  void setShowDepth(bool depth);
  CameraCanvas* canvas() const { return canvas_; }
  const std::shared_ptr<const Sighting>& sighting() const { return sighting_; }
  QString ageText() const { return age_->text(); }

 private:
  void refreshImage();
  void refreshAge();

  CameraCanvas* canvas_;
  TablewareDimensions tableware_ = defaultCell().tableware;
  QToolButton* depth_;
  QLabel* age_;
  QLabel* summary_;
  QTimer age_timer_;
  std::shared_ptr<const Sighting> sighting_;
};

}  // namespace busboy
