// Renders a scene into a framebuffer object with no window and reads back colour and depth.
// One renderer owns one headless context; use it from one thread.
#pragma once

#include <cstddef>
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
  // What each frame reads back from the GPU. A view that shows only colour (the console's twin)
  // skips the depth readback and its copy.
  enum class Readback { ColourAndDepth, Colour };

  OffscreenRenderer(int width, int height, Readback readback = Readback::ColourAndDepth);
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;
  OffscreenRenderer(OffscreenRenderer&&) = delete;
  OffscreenRenderer& operator=(OffscreenRenderer&&) = delete;
  ~OffscreenRenderer();

  // view: the world-to-eye matrix (OpenGL eye: x right, y up, looking along -z), projection:
  // eye to clip. Both in OSG's row-vector convention.
  // cull_mask selects the node masks drawn (see cell_scene.h).
  // With Readback::Colour, the result's depth is empty.
  RenderedImage render(osg::Node* scene, const osg::Matrixd& view, const osg::Matrixd& projection,
                       unsigned cull_mask = ~0u);
  // The same frame's colour written into the caller's image: height() rows of width() RGB
  // pixels, the top row first at `rgb`, rows `row_stride` bytes apart (at least 3 * width()).
  // Allocates nothing, so a caller drawing many frames can reuse one image.
  void renderColourInto(osg::Node* scene, const osg::Matrixd& view, const osg::Matrixd& projection,
                        std::uint8_t* rgb, std::size_t row_stride, unsigned cull_mask = ~0u);
  void setClearColour(float r, float g, float b);
  int width() const { return width_; }
  int height() const { return height_; }
  const HeadlessGl& context() const { return gl_; }

 private:
  void draw(osg::Node* scene, const osg::Matrixd& view, const osg::Matrixd& projection,
            unsigned cull_mask);

  int width_;
  int height_;
  HeadlessGl gl_;
  osg::ref_ptr<osgViewer::Viewer> viewer_;
  osg::ref_ptr<osg::Image> color_;
  osg::ref_ptr<osg::Image> depth_;  // null with Readback::Colour
};

// The OpenGL projection of a pinhole camera whose principal point is in pixel-centre
// coordinates (the centre of the top-left pixel is (0, 0)), for an image read back top row first.
osg::Matrixd pinholeProjection(int width, int height, double fx, double fy, double cx, double cy,
                               double near_m, double far_m);
// Distance along the view axis (m) of a window depth, for that projection's near and far planes.
double linearDepth(float window_depth, double near_m, double far_m);

}  // namespace busboy
