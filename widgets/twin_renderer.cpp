#include "twin_renderer.h"

#include <chrono>
#include <memory>

#include "cell_scene.h"
#include "execution/cell_motion.h"
#include "offscreen_renderer.h"

namespace busboy {
namespace {

// Eigen's column-vector matrix as OSG's row-vector one: the transpose.
osg::Matrixd toOsgMatrix(const Eigen::Matrix4d& m) {
  return osg::Matrixd(m(0, 0), m(1, 0), m(2, 0), m(3, 0), m(0, 1), m(1, 1), m(2, 1), m(3, 1),
                      m(0, 2), m(1, 2), m(2, 2), m(3, 2), m(0, 3), m(1, 3), m(2, 3), m(3, 3));
}

}  // namespace

TwinRenderer::TwinRenderer(TwinScene scene, QObject* parent)
    : QObject(parent), scene_(std::move(scene)) {
  thread_ = std::thread([this] { loop(); });
}

TwinRenderer::~TwinRenderer() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void TwinRenderer::request(TwinRequest r) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(r);
  }
  wake_.notify_all();
}

std::optional<TwinImage> TwinRenderer::take() {
  std::lock_guard lock(mutex_);
  return std::exchange(done_, std::nullopt);
}

std::optional<std::string> TwinRenderer::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void TwinRenderer::loop() {
  // Everything GL lives and dies on this thread.
  std::unique_ptr<CellScene> scene;
  std::unique_ptr<OffscreenRenderer> renderer;
  std::optional<JointVector> home;
  std::uint64_t table_version = ~0ull;
  std::uint64_t plan_version = ~0ull;
  const CellParameters& cell = scene_.cell;
  for (;;) {
    TwinRequest r;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || pending_.has_value(); });
      if (stopping_) return;
      r = std::move(*pending_);
      pending_.reset();
      if (error_) continue;
    }
    const auto started = std::chrono::steady_clock::now();
    try {
      if (!scene) {
        UrdfRobot robot = loadCellRobot("ur5", scene_.urdf, scene_.mesh_paths);
        home = CellMotion(robot.model, cell).home();
        scene = std::make_unique<CellScene>(std::move(robot), cell,
                                            resourceDirectory() / "meshes" / "tableware");
      }
      if (!renderer || renderer->width() != r.width || renderer->height() != r.height) {
        renderer.reset();
        renderer = std::make_unique<OffscreenRenderer>(r.width, r.height,
                                                       OffscreenRenderer::Readback::Colour);
        renderer->setClearColour(0.16f, 0.17f, 0.2f);
      }
      scene->setArm(r.joints.value_or(*home), r.gripper_width);
      if (r.table_version != table_version) {
        scene->setTable(r.table);
        table_version = r.table_version;
      }
      if (r.plan_version != plan_version) {
        scene->clearPlan();
        for (const Action& a : r.plan) scene->addPlan(a);
        plan_version = r.plan_version;
      }
      QImage image(r.width, r.height, QImage::Format_RGB888);
      renderer->renderColourInto(scene->root(), toOsgMatrix(r.view.viewMatrix()),
                                 toOsgMatrix(r.view.projectionMatrix(r.width, r.height)),
                                 image.bits(), static_cast<std::size_t>(image.bytesPerLine()));
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
              .count();
      {
        std::lock_guard lock(mutex_);
        done_ = TwinImage{std::move(image), r.view, ms};
      }
      ++frames_;
      emit rendered();
    } catch (const std::exception& e) {
      {
        std::lock_guard lock(mutex_);
        error_ = e.what();
      }
      emit failed();
    }
  }
}

}  // namespace busboy
