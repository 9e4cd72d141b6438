// busboy-ursim: an emulated UR controller with a Robotiq 2F-85, speaking the real protocols on
// loopback, so the console and third-party clients can be tried without a robot.
#include <atomic>
#include <csignal>
#include <fstream>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/build_info.h"
#include "cli/cell_option.h"
#include "common/log.h"
#include "emulator/rtde_server.h"
#include "ursim/ursim_options.h"

namespace {

std::atomic<bool> g_stop{false};

void onSignal(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  using namespace busboy;
  const UrsimParse parse = parseUrsimOptions(std::vector<std::string>(argv + 1, argv + argc));
  if (parse.options.help) {
    std::cout << ursimHelpText();
    return 0;
  }
  if (parse.options.version) {
    std::cout << cli::versionText("busboy-ursim");
    return 0;
  }
  if (!parse.error.empty()) {
    std::cerr << "busboy-ursim: " << parse.error << "\n";
    return 2;
  }
  setLogSink([](LogLevel level, std::string_view message) {
    if (level != LogLevel::Debug) std::cerr << "busboy-ursim: " << message << "\n";
  });
  const UrsimCommandLine& o = parse.options;
  if (o.emulator.address != "127.0.0.1") {
    std::cerr << "busboy-ursim: listening on " << o.emulator.address
              << ", beyond loopback, as asked\n";
  }
  try {
    UrsimOptions emulator = o.emulator;
    if (o.cell_file) emulator.controller.arm = cli::loadToolCell(o.cell_file).file.arm;
    Ursim sim(emulator);
    if (o.ports_file) {
      const UrPorts p = sim.ports();
      const nlohmann::json ports{{"address", o.emulator.address}, {"rtde", p.rtde},
                                 {"primary", p.primary},          {"secondary", p.secondary},
                                 {"dashboard", p.dashboard},      {"gripper", p.gripper},
                                 {"modbus", sim.modbusPath()}};
      std::ofstream out(*o.ports_file + ".partial");
      out << ports.dump(2) << "\n";
      out.close();
      if (!out || std::rename((*o.ports_file + ".partial").c_str(), o.ports_file->c_str()) != 0) {
        std::cerr << "busboy-ursim: cannot write the ports file " << *o.ports_file << "\n";
        return 1;
      }
    }
    std::cout << "busboy-ursim: " << emulator.controller.arm
              << " controller listening: " << sim.describe() << std::endl;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const auto start = std::chrono::steady_clock::now();
    while (!g_stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (o.duration_s &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
              *o.duration_s) {
        break;
      }
    }
    std::cout << "busboy-ursim: stopped after serving " << sim.rtde().packagesSent()
              << " RTDE packages" << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "busboy-ursim: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
