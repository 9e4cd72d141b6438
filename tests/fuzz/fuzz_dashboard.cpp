// Fuzz target: the dashboard server's replies (port 29999, dashboard/dashboard_protocol.h) as
// DashboardClient parses them: the first byte picks the command whose reply the rest is (and the
// welcome line), and the whole line also goes through the emulator's request parser, which reads
// lines from clients. The line is given as received, line breaks and all.
// A bug: anything but ProtocolError escaping a reply parser, an exception from parseRequest, or a
// sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "dashboard/dashboard_protocol.h"

namespace {

using namespace busboy;

void parseReply(DashboardCommand command, std::string_view line) {
  switch (command) {
    case DashboardCommand::RobotMode: (void)parseRobotModeReply(line); break;
    case DashboardCommand::SafetyMode: (void)parseSafetyModeReply(line); break;
    case DashboardCommand::SafetyStatus: (void)parseSafetyStatusReply(line); break;
    case DashboardCommand::ProgramState: (void)parseProgramStateReply(line); break;
    case DashboardCommand::Running: (void)parseRunningReply(line); break;
    case DashboardCommand::IsInRemoteControl: (void)parseRemoteControlReply(line); break;
    case DashboardCommand::GetLoadedProgram: (void)parseLoadedProgramReply(line); break;
    case DashboardCommand::PolyscopeVersion: {
      const PolyscopeVersion v = parsePolyscopeVersionReply(line);
      (void)supportedOn(DashboardCommand::SafetyStatus, v);
      break;
    }
    default: {
      DashboardRequest request{command, {}};
      if (command == DashboardCommand::Load) request.argument = "/programs/busboy.urp";
      (void)parseActionReply(request, line).done();
      break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto command =
      static_cast<DashboardCommand>(data[0] % (static_cast<int>(DashboardCommand::Quit) + 1));
  const std::string_view line(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    parseWelcome(line);
  } catch (const ProtocolError&) {
  }
  try {
    parseReply(command, line);
  } catch (const ProtocolError&) {
  }
  // As the emulator's DashboardServer answers a line.
  if (const auto request = parseRequest(line))
    (void)formatReply(*request, DashboardView{});
  else
    (void)unknownCommandReply(line);
  return 0;
}
