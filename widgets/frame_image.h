// An RGB-D frame as the images the Camera view paints: the colour as it is, or the depth through
// a colour map (near warm, far cool, no reading black).
#pragma once

#include <QImage>

#include "model/camera_frame.h"

namespace busboy {

QImage colourImage(const RgbdFrame& frame);
// Depths between near_mm and far_mm spread over the map; outside it they are clamped.
QImage depthImage(const RgbdFrame& frame, int near_mm = 600, int far_mm = 900);

}  // namespace busboy
