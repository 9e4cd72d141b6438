// Renders a scene into a framebuffer object with no window and reads back colour and depth.
// One renderer owns one headless context; use it from one thread.
#pragma once

#include <cstdint>
#include <vector>

#include <osg/Image>
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/ref_ptr>
#include <osgViewer/Viewer>

#include "headless_gl.h"

namespace busboy {

struct RenderedImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> color;  // RGB, row 0 at the top
  std::vector<float> depth;  // window depth in [0, 1], 1 where nothing was drawn; row 0 at the top
};

class OffscreenRenderer {
 public:
  OffscreenRenderer(int width, int height);
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;
  OffscreenRenderer(OffscreenRenderer&&) = delete;
  OffscreenRenderer& operator=(OffscreenRenderer&&) = delete;
  ~OffscreenRenderer();

  // view: the world-to-eye matrix (OpenGL eye: x right, y up, looking along -z), projection:
  // eye to clip. Both in OSG's row-vector convention.
  // cull_mask selects the node masks drawn (see cell_scene.h).
  RenderedImage render(osg::Node* scene, const osg::Matrixd& view, const osg::Matrixd& projection,
                       unsigned cull_mask = ~0u);
  void setClearColour(float r, float g, float b);
  int width() const { return width_; }
  int height() const { return height_; }
  const HeadlessGl& context() const { return gl_; }

 private:
  int width_;
  int height_;
  HeadlessGl gl_;
  osg::ref_ptr<osgViewer::Viewer> viewer_;
  osg::ref_ptr<osg::Image> color_;
  osg::ref_ptr<osg::Image> depth_;
};

// The OpenGL projection of a pinhole camera whose principal point is in pixel-centre
// coordinates (the centre of the top-left pixel is (0, 0)), for an image read back top row first.
osg::Matrixd pinholeProjection(int width, int height, double fx, double fy, double cx, double cy,
                               double near_m, double far_m);
// Distance along the view axis (m) of a window depth, for that projection's near and far planes.
double linearDepth(float window_depth, double near_m, double far_m);

}  // namespace busboy
