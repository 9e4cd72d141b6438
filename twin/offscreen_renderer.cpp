#include "offscreen_renderer.h"

#include <algorithm>
#include <cstring>

namespace busboy {

namespace {
// Checked before the context is made, so a bad size is reported as such on any machine.
int positiveSize(int n) {
  if (n <= 0)
    throw TwinError("renderer: the image size must be positive, got " + std::to_string(n));
  return n;
}
}  // namespace

OffscreenRenderer::OffscreenRenderer(int width, int height, Readback readback)
    : width_(positiveSize(width)),
      height_(positiveSize(height)),
      viewer_(new osgViewer::Viewer),
      color_(new osg::Image),
      depth_(readback == Readback::ColourAndDepth ? new osg::Image : nullptr) {
  gl_.makeCurrent();
  viewer_->setUpViewerAsEmbeddedInWindow(0, 0, width, height);
  viewer_->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
  osg::Camera* camera = viewer_->getCamera();
  camera->setRenderTargetImplementation(osg::Camera::FRAME_BUFFER_OBJECT);
  color_->allocateImage(width, height, 1, GL_RGB, GL_UNSIGNED_BYTE);
  camera->attach(osg::Camera::COLOR_BUFFER, color_.get());
  if (depth_) {
    depth_->allocateImage(width, height, 1, GL_DEPTH_COMPONENT, GL_FLOAT);
    camera->attach(osg::Camera::DEPTH_BUFFER, depth_.get());
  } else {
    camera->attach(osg::Camera::DEPTH_BUFFER, GL_DEPTH_COMPONENT24);  // depth-tested, not read
  }
  camera->setViewport(0, 0, width, height);
  camera->setClearColor(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  viewer_->setCameraManipulator(nullptr);
  viewer_->realize();
}

OffscreenRenderer::~OffscreenRenderer() {
  // GL objects are released in this renderer's context; a destructor must not throw.
  try {
    gl_.makeCurrent();
  } catch (const TwinError&) {
  }
  viewer_ = nullptr;
}

void OffscreenRenderer::draw(osg::Node* scene, const osg::Matrixd& view,
                             const osg::Matrixd& projection, unsigned cull_mask) {
  gl_.makeCurrent();
  if (viewer_->getSceneData() != scene) viewer_->setSceneData(scene);
  osg::Camera* camera = viewer_->getCamera();
  camera->setViewMatrix(view);
  camera->setProjectionMatrix(projection);
  camera->setCullMask(cull_mask);
  viewer_->frame();
}

RenderedImage OffscreenRenderer::render(osg::Node* scene, const osg::Matrixd& view,
                                        const osg::Matrixd& projection, unsigned cull_mask) {
  RenderedImage out;
  out.width = width_;
  out.height = height_;
  const std::size_t row_bytes = static_cast<std::size_t>(width_) * 3;
  out.color.resize(row_bytes * static_cast<std::size_t>(height_));
  renderColourInto(scene, view, projection, out.color.data(), row_bytes, cull_mask);
  if (!depth_) return out;
  out.depth.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  for (int r = 0; r < height_; ++r) {
    // OpenGL's rows start at the bottom; images start at the top.
    const auto* d = reinterpret_cast<const float*>(depth_->data(0, height_ - 1 - r));
    std::copy(d, d + width_, out.depth.begin() + static_cast<std::ptrdiff_t>(r) * width_);
  }
  return out;
}

void OffscreenRenderer::renderColourInto(osg::Node* scene, const osg::Matrixd& view,
                                         const osg::Matrixd& projection, std::uint8_t* rgb,
                                         std::size_t row_stride, unsigned cull_mask) {
  const std::size_t row_bytes = static_cast<std::size_t>(width_) * 3;
  if (rgb == nullptr || row_stride < row_bytes) {
    throw TwinError("renderer: the colour target needs rows of at least " +
                    std::to_string(row_bytes) + " bytes, got " + std::to_string(row_stride));
  }
  draw(scene, view, projection, cull_mask);
  for (int r = 0; r < height_; ++r) {
    // OpenGL's rows start at the bottom; images start at the top.
    std::memcpy(rgb + static_cast<std::size_t>(r) * row_stride, color_->data(0, height_ - 1 - r),
                row_bytes);
  }
}

void OffscreenRenderer::setClearColour(float r, float g, float b) {
  viewer_->getCamera()->setClearColor(osg::Vec4(r, g, b, 1.0f));
}

osg::Matrixd pinholeProjection(int width, int height, double fx, double fy, double cx, double cy,
                               double near_m, double far_m) {
  // The centre of pixel u sits at window x = u + 0.5; rows are flipped on readback.
  const double left = -(cx + 0.5) * near_m / fx;
  const double right = (width - cx - 0.5) * near_m / fx;
  const double bottom = -(height - cy - 0.5) * near_m / fy;
  const double top = (cy + 0.5) * near_m / fy;
  return osg::Matrixd::frustum(left, right, bottom, top, near_m, far_m);
}

double linearDepth(float window_depth, double near_m, double far_m) {
  const double ndc = 2.0 * static_cast<double>(window_depth) - 1.0;
  return 2.0 * near_m * far_m / (far_m + near_m - ndc * (far_m - near_m));
}

}  // namespace busboy
