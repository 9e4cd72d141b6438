// The colours of the views' overlays, one place for the Camera and Twin views.
#pragma once

#include <QColor>

#include "camera_overlay.h"

namespace busboy {

inline QColor overlayColour(OverlayRole role) {
  switch (role) {
    case OverlayRole::Cup: return QColor(0, 200, 255);
    case OverlayRole::Bowl: return QColor(255, 200, 0);
    case OverlayRole::Utensil: return QColor(80, 255, 80);
    case OverlayRole::GraspPoint: return QColor(255, 40, 40);
    case OverlayRole::Unexplained: return QColor(255, 40, 40);
    case OverlayRole::Offered: return QColor(255, 0, 255);
  }
  return Qt::white;
}

}  // namespace busboy
