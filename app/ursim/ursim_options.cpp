#include "ursim/ursim_options.h"

#include <arpa/inet.h>

#include "cli/cell_option.h"
#include "cli/command_line.h"

namespace busboy {

std::string ursimHelpText() {
  return std::string(
      "Usage: busboy-ursim [options]\n"
      "\n"
      "Emulates a Universal Robots controller with a Robotiq 2F-85 on loopback, speaking the real\n"
      "protocols: RTDE (30004), primary and secondary (30001, 30002), dashboard (29999) and the\n"
      "gripper URCap's socket (63352). The arm moves by the cell's kinematics in real time; it has\n"
      "a calibration of its own, slightly off the nominal, sent in the primary interface's\n"
      "kinematics package. Stop it with Ctrl-C.\n"
      "\n"
      "Options:\n"
      "  --bind ADDR               the address to listen on (default 127.0.0.1; anything else\n"
      "                            exposes the emulator to the network)\n"
      "  --rtde-port N, --primary-port N, --secondary-port N, --dashboard-port N, --gripper-port N\n"
      "                            ports (0: a free one)\n"
      "  --free-ports              every port a free one (see --ports-file)\n"
      "  --ports-file FILE         write the bound ports as JSON\n"
      "  --arm ARM                 ur5 (default) or ur5e\n"
      "  --cell FILE               the cell file (docs/cell-file.md): the emulated arm is its\n"
      "                            robot.arm (a controller knows nothing of the table, so the\n"
      "                            rest of the file is checked and not used); not with --arm\n"
      "  --time-scale X            simulated seconds per second, 0.1 to 20 (default 1)\n"
      "  --powered                 start powered on, brakes released (default: powered off)\n"
      "  --nominal-calibration     no calibration offsets\n"
      "  --modbus-pty              also answer Modbus RTU on a pseudo-terminal (its path is printed)\n"
      "  --duration S              stop after S seconds\n"
      "Faults (times in simulated seconds since start):\n"
      "  --protective-stop-at S    --protective-stop-move N (during the Nth move)\n"
      "  --emergency-stop-at S     --drop-connection-at S     --gripper-fault-at S\n"
      "  --latency MS              added before every reply and state package\n"
      "  The dashboard port also takes 'busboy help' and the commands it lists, at any time.\n"
      "  -h, --help                this help\n"
      "  --version                 the version, the git revision and the resources' folder\n"
      "Exit status: 0, 1 when a port cannot be bound or the cell file is refused, 2 for bad options.\n");
}

namespace {

cli::Reading<std::uint16_t> port(const std::string& text) {
  const auto n = cli::wholeNumber(0, 65535, "a port from 0 to 65535")(text);
  if (!n.value) return cli::Reading<std::uint16_t>::refused(n.problem);
  return cli::Reading<std::uint16_t>::accepted(static_cast<std::uint16_t>(*n.value));
}

cli::Reading<std::string> ipv4(const std::string& text) {
  in_addr a{};
  if (inet_pton(AF_INET, text.c_str(), &a) != 1) {
    return cli::Reading<std::string>::refused(
        cli::expected("a dotted IPv4 address such as 127.0.0.1", text));
  }
  return cli::Reading<std::string>::accepted(text);
}

}  // namespace

UrsimParse parseUrsimOptions(const std::vector<std::string>& args) {
  UrsimParse out;
  UrsimCommandLine& o = out.options;
  UrsimOptions& e = o.emulator;
  cli::CommandLine line(o.help, o.version);
  bool free_ports = false, nominal = false;
  std::optional<double> duration, pstop_at, estop_at, drop_at, gripper_at;
  std::optional<int> pstop_move;
  std::optional<int> latency;
  line.option("--bind", e.address, ipv4);
  line.option("--rtde-port", e.ports.rtde, port);
  line.option("--primary-port", e.ports.primary, port);
  line.option("--secondary-port", e.ports.secondary, port);
  line.option("--dashboard-port", e.ports.dashboard, port);
  line.option("--gripper-port", e.ports.gripper, port);
  line.flag("--free-ports", free_ports);
  line.option("--ports-file", o.ports_file);
  line.option("--cell", o.cell_file);
  line.option("--arm", e.controller.arm, cli::oneOf({"ur5", "ur5e"}));
  line.option("--time-scale", e.controller.time_scale,
              cli::number(0.1, 20.0, "a time scale from 0.1 to 20"));
  line.flag("--powered", e.controller.powered);
  line.flag("--nominal-calibration", nominal);
  line.flag("--modbus-pty", e.modbus_pty);
  line.option("--duration", duration, cli::number(0.1, 1e6, "seconds"));
  line.option("--protective-stop-at", pstop_at, cli::number(0.0, 1e6, "seconds"));
  line.option("--protective-stop-move", pstop_move, cli::count(1));
  line.option("--emergency-stop-at", estop_at, cli::number(0.0, 1e6, "seconds"));
  line.option("--drop-connection-at", drop_at, cli::number(0.0, 1e6, "seconds"));
  line.option("--gripper-fault-at", gripper_at, cli::number(0.0, 1e6, "seconds"));
  line.option("--latency", latency, cli::wholeNumber(0, 10000, "milliseconds from 0 to 10000"));
  out.error = line.parse(args);
  if (!out.error.empty() || o.help || o.version) return out;
  out.error = cli::armBesideCell(line.given("--arm"), line.given("--cell"));
  if (!out.error.empty()) return out;
  if (free_ports) e.ports = UrPorts{0, 0, 0, 0, 0};
  e.controller.perturb_calibration = !nominal;
  o.duration_s = duration;
  e.faults.protective_stop_at = pstop_at;
  e.faults.protective_stop_move = pstop_move.value_or(0);
  e.faults.emergency_stop_at = estop_at;
  e.faults.drop_connection_at = drop_at;
  e.faults.gripper_fault_at = gripper_at;
  e.faults.latency = std::chrono::milliseconds(latency.value_or(0));
  return out;
}

}  // namespace busboy
