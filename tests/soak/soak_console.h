// The soak's console: the real engine and window (offscreen) on a station made by a factory,
// driven as an operator would through the window, with faults injected into the devices of the
// run going on. Everything waits with a bound and keeps Qt's event loop turning.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "emulator/ursim.h"
#include "main_window.h"
#include "run_engine.h"

namespace busboy::soak {

// The faults a soak injects, one kind after another.
enum class Fault {
  None,
  ProtectiveStop,
  DroppedConnection,
  CameraTimeout,
  CorruptFrame,
  GripperFault
};
inline constexpr Fault kFaultCycle[] = {Fault::ProtectiveStop, Fault::DroppedConnection,
                                        Fault::CameraTimeout, Fault::CorruptFrame,
                                        Fault::GripperFault};
const char* toString(Fault fault);
// What the banner must say of the fault (lower case, a part of the message).
const char* expectedWords(Fault fault);

// Keeps the event loop turning until `done` holds or `limit` passes; whether it held.
bool waitFor(const std::function<bool()>& done, std::chrono::milliseconds limit);

// The process's resident set size in KiB (VmRSS of /proc/self/status).
long residentKib();

class SoakConsole {
 public:
  // `ursim`: the emulated controller behind the station, for the faults it injects (protective
  // stop, dropped connection, gripper fault); null for the simulated cell, whose own devices
  // are faulted instead.
  SoakConsole(std::function<std::unique_ptr<Station>()> make_station,
              const std::filesystem::path& dir, Ursim* ursim);
  ~SoakConsole();
  SoakConsole(const SoakConsole&) = delete;
  SoakConsole& operator=(const SoakConsole&) = delete;
  SoakConsole(SoakConsole&&) = delete;
  SoakConsole& operator=(SoakConsole&&) = delete;

  RunEngine& engine() { return *engine_; }
  MainWindow& window() { return *window_; }
  std::filesystem::path database() const { return db_; }

  RunState state() const;
  int actionsDone() const;
  // Runs started and ended so far, as the engine's signals told the GUI thread.
  int runsStarted() const { return started_; }
  int runsEnded() const { return ended_; }
  // Injects `fault` into the run going on; "" or why it could not.
  std::string inject(Fault fault);
  // Clicks Acknowledge on the banner until the run pauses (a controller unlocks a protective stop
  // only 5 s after it, so an operator may have to click again), then Resume.
  bool acknowledgeAndResume();

 private:
  std::filesystem::path db_;
  Ursim* ursim_;
  int started_ = 0;
  int ended_ = 0;
  std::unique_ptr<RunEngine> engine_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace busboy::soak
