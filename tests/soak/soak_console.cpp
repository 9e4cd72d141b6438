#include "soak_console.h"

#include <fstream>
#include <thread>

#include <QApplication>
#include <QPushButton>

#include "plan_panel.h"
#include "sim/simulated_devices.h"
#include "status_widgets.h"
#include "twin_camera.h"

namespace busboy::soak {

const char* toString(Fault fault) {
  switch (fault) {
    case Fault::None: return "none";
    case Fault::ProtectiveStop: return "protective stop";
    case Fault::DroppedConnection: return "dropped connection";
    case Fault::CameraTimeout: return "camera timeout";
    case Fault::CorruptFrame: return "corrupt frame";
    case Fault::GripperFault: return "gripper fault";
  }
  return "?";
}

const char* expectedWords(Fault fault) {
  switch (fault) {
    case Fault::None: return "";
    case Fault::ProtectiveStop: return "protective";
    case Fault::DroppedConnection: return "connection lost";
    case Fault::CameraTimeout: return "no frame within";
    case Fault::CorruptFrame: return "bad frame";
    case Fault::GripperFault: return "gripper";
  }
  return "?";
}

bool waitFor(const std::function<bool()>& done, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

long residentKib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kib = 0;
      status >> kib;
      return kib;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

SoakConsole::SoakConsole(std::function<std::unique_ptr<Station>()> make_station,
                         const std::filesystem::path& dir, Ursim* ursim)
    : db_(dir / "runs.sqlite"), ursim_(ursim) {
  engine_ = std::make_unique<RunEngine>(EngineOptions{std::move(make_station), db_});
  // Queued to the engine object, which lives on this thread: the engine emits from its own
  // thread, and a direct connection would count there, racing with the reads here.
  QObject::connect(
      engine_.get(), &RunEngine::runStarted, engine_.get(), [this] { ++started_; },
      Qt::QueuedConnection);
  QObject::connect(
      engine_.get(), &RunEngine::runEnded, engine_.get(), [this] { ++ended_; },
      Qt::QueuedConnection);
  window_ = std::make_unique<MainWindow>(
      *engine_, WindowOptions{QString::fromStdString((dir / "busboy.ini").string()), true, {}});
  window_->show();
}

SoakConsole::~SoakConsole() {
  window_->close();
  window_.reset();
  engine_.reset();
}

RunState SoakConsole::state() const {
  const std::optional<RunSnapshot> s = engine_->snapshot();
  return s ? s->state : RunState::Idle;
}

int SoakConsole::actionsDone() const {
  const std::optional<RunSnapshot> s = engine_->snapshot();
  return s ? s->metrics.actions : 0;
}

std::string SoakConsole::inject(Fault fault) {
  Cell* cell = engine_->cellForTesting();
  if (!cell) return "no session to fault";
  switch (fault) {
    case Fault::None: return {};
    case Fault::CameraTimeout:
    case Fault::CorruptFrame: {
      auto* camera = dynamic_cast<TwinCamera*>(cell->camera());
      if (!camera) return "the run's camera is not the twin's";
      if (fault == Fault::CameraTimeout)
        camera->injectFault(DeviceStatus::Timeout);
      else
        camera->corruptNextFrames(1);
      return {};
    }
    default: break;
  }
  if (ursim_) {
    if (fault == Fault::ProtectiveStop)
      return ursim_->command("busboy protective_stop_move 1 0.1") ? "" : "ursim refused";
    if (fault == Fault::DroppedConnection) {
      ursim_->dropConnections();
      return {};
    }
    return ursim_->command("busboy gripper_fault") ? "" : "ursim refused";
  }
  if (fault == Fault::GripperFault) {
    auto* gripper = dynamic_cast<SimulatedGripper*>(cell->gripper());
    if (!gripper) return "the run's gripper is not simulated";
    gripper->injectFault("overcurrent (injected)");
    return {};
  }
  auto* arm = dynamic_cast<SimulatedArm*>(cell->arm());
  if (!arm) return "the run's arm is not simulated";
  arm->injectFault(
      fault == Fault::ProtectiveStop ? DeviceStatus::ProtectiveStop : DeviceStatus::ConnectionLost,
      0.1);
  return {};
}

bool SoakConsole::acknowledgeAndResume() {
  FaultBanner* banner = window_->banner();
  bool paused = false;
  for (int attempt = 0; attempt < 30 && !paused; ++attempt) {
    if (!waitFor([&] { return banner->acknowledgeButton()->isEnabled(); },
                 std::chrono::seconds(30)))
      return false;
    banner->acknowledgeButton()->click();
    paused = waitFor([&] { return state() == RunState::Paused; }, std::chrono::seconds(2));
  }
  if (!paused) return false;
  QPushButton* resume = window_->planPanel()->pauseButton();
  if (!waitFor([&] { return resume->isEnabled(); }, std::chrono::seconds(60))) return false;
  resume->click();
  return true;
}

}  // namespace busboy::soak
