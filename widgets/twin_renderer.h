// The Twin view's renderer: its own thread with its own headless GL context (twin/
// offscreen_renderer.h) and its own cell scene, drawing the latest request only (older ones are
// dropped, so a slow frame never queues up work). Works with no display at all; the GUI thread
// only paints the finished image.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QImage>
#include <QObject>

#include "model/joints.h"
#include "model/table_state.h"
#include "orbit_view.h"
#include "planning/action.h"

namespace busboy {

struct TwinScene {
  std::filesystem::path urdf;                     // empty: the project's UR5 cell
  std::vector<std::filesystem::path> mesh_paths;  // searched before the project's resources
  CellParameters cell = defaultCell();  // the cell drawn: its table, bin and tableware catalogue
};

struct TwinRequest {
  int width = 640;
  int height = 480;
  OrbitView view;
  std::optional<JointVector> joints;  // nullopt: the home pose
  double gripper_width = 0.085;       // m
  TableState table{TableSize{}};
  std::uint64_t table_version = 0;  // the scene's tableware is rebuilt only when this changes
  std::vector<Action> plan;         // drawn as ghosts and arrows; [0] is the action on offer
  std::uint64_t plan_version = 0;
};

struct TwinImage {
  QImage image;
  OrbitView view;  // the view it was drawn with (for the labels painted over it)
  double render_ms = 0.0;
};

class TwinRenderer : public QObject {
  Q_OBJECT

 public:
  explicit TwinRenderer(TwinScene scene, QObject* parent = nullptr);
  TwinRenderer(const TwinRenderer&) = delete;
  TwinRenderer& operator=(const TwinRenderer&) = delete;
  TwinRenderer(TwinRenderer&&) = delete;
  TwinRenderer& operator=(TwinRenderer&&) = delete;
  ~TwinRenderer() override;

  // Replaces any request not yet drawn.
  void request(TwinRequest request);
  std::optional<TwinImage> take();
  // Why nothing can be drawn (no GL, a missing mesh), once it is known.
  std::optional<std::string> error() const;
  std::uint64_t framesDrawn() const { return frames_.load(); }

 signals:
  void rendered();
  void failed();

 private:
  void loop();

  TwinScene scene_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<TwinRequest> pending_;
  std::optional<TwinImage> done_;
  std::optional<std::string> error_;
  bool stopping_ = false;
  std::atomic<std::uint64_t> frames_{0};
  std::thread thread_;
};

}  // namespace busboy
