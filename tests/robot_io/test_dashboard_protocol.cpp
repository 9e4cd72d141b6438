// The dashboard server's lines (digest section 3): every command's text, every reply parsed from
// literal text including the failure replies, unexpected replies refused with the command and
// the reply named, and the emulator's side (request parsed, reply formatted) against the same
// literal texts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "dashboard/dashboard_protocol.h"
#include "refusal.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;
using C = DashboardCommand;

TEST(DashboardProtocol, EveryCommandHasItsText) {
  const std::vector<std::pair<C, std::string>> expected{
      {C::PowerOn, "power on\n"},
      {C::PowerOff, "power off\n"},
      {C::BrakeRelease, "brake release\n"},
      {C::Play, "play\n"},
      {C::Pause, "pause\n"},
      {C::Stop, "stop\n"},
      {C::RobotMode, "robotmode\n"},
      {C::SafetyMode, "safetymode\n"},
      {C::SafetyStatus, "safetystatus\n"},
      {C::ProgramState, "programState\n"},
      {C::Running, "running\n"},
      {C::GetLoadedProgram, "get loaded program\n"},
      {C::UnlockProtectiveStop, "unlock protective stop\n"},
      {C::CloseSafetyPopup, "close safety popup\n"},
      {C::ClosePopup, "close popup\n"},
      {C::IsInRemoteControl, "is in remote control\n"},
      {C::PolyscopeVersion, "PolyscopeVersion\n"},
      {C::RestartSafety, "restart safety\n"},
      {C::Shutdown, "shutdown\n"},
      {C::Quit, "quit\n"},
  };
  for (const auto& [command, text] : expected) {
    EXPECT_EQ(formatRequest(command), text);
    // The server reads back the command it was sent.
    const auto parsed = parseRequest(text);
    ASSERT_TRUE(parsed.has_value()) << text;
    EXPECT_EQ(parsed->command, command);
    EXPECT_TRUE(parsed->argument.empty());
  }
  EXPECT_EQ(formatRequest({C::Load, "/programs/busboy.urp"}), "load /programs/busboy.urp\n");
}

TEST(DashboardProtocol, BadRequestsAreRefusedBeforeSending) {
  EXPECT_THROW(formatRequest(C::Load), std::invalid_argument);
  EXPECT_THROW(formatRequest({C::Play, "x.urp"}), std::invalid_argument);
  try {
    formatRequest({C::Load, "a.urp\nplay"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("dashboard 'load': argument 'a.urp\nplay' holds a line break"));
  }
}

TEST(DashboardProtocol, ActionSuccessReplies) {
  const std::vector<std::pair<C, std::string>> replies{
      {C::PowerOn, "Powering on"},
      {C::PowerOff, "Powering off"},
      {C::BrakeRelease, "Brake releasing"},
      {C::Play, "Starting program"},
      {C::Pause, "Pausing program"},
      {C::Stop, "Stopped"},
      {C::UnlockProtectiveStop, "Protective stop releasing"},
      {C::CloseSafetyPopup, "closing safety popup"},
      {C::ClosePopup, "closing popup"},
      {C::RestartSafety, "Restarting safety"},
      {C::Shutdown, "Shutting down"},
      {C::Quit, "Disconnected"},
  };
  for (const auto& [command, text] : replies) {
    EXPECT_TRUE(isAction(command));
    const auto reply = parseActionReply(command, text + "\n");
    EXPECT_TRUE(reply.done()) << text;
    EXPECT_EQ(reply.reply, text);
    // The emulator says the same.
    EXPECT_EQ(formatReply({command, {}}, DashboardView{}), text + "\n");
  }
}

TEST(DashboardProtocol, ActionFailureReplies) {
  EXPECT_EQ(parseActionReply(C::Play, "Failed to execute: play\n").outcome,
            DashboardOutcome::Failed);
  EXPECT_EQ(parseActionReply(C::Pause, "Failed to execute: pause").outcome,
            DashboardOutcome::Failed);
  EXPECT_EQ(parseActionReply(C::Stop, "Failed to execute: stop\n").outcome,
            DashboardOutcome::Failed);
  const auto too_soon = parseActionReply(C::UnlockProtectiveStop,
                                         "Cannot unlock protective stop until 5s after occurrence. "
                                         "Always inspect cause of protective stop before "
                                         "unlocking\n");
  EXPECT_EQ(too_soon.outcome, DashboardOutcome::TooSoonAfterStop);
  EXPECT_FALSE(too_soon.done());
  const std::string local =
      "Command is not allowed due to safety reasons, please switch robot to Remote Control mode "
      "and reconnect to "
      "port 29999\n";
  EXPECT_EQ(parseActionReply(C::PowerOn, local).outcome, DashboardOutcome::NotInRemoteControl);
  EXPECT_EQ(parseActionReply(C::UnlockProtectiveStop, local).outcome,
            DashboardOutcome::NotInRemoteControl);
  // One command's failure text is not another's.
  EXPECT_THAT(test::refusalOf([] { parseActionReply(C::Play, "Failed to execute: stop"); }),
              HasSubstr("dashboard 'play': unexpected reply 'Failed to execute: stop'"));
}

TEST(DashboardProtocol, LoadReplies) {
  const DashboardRequest load{C::Load, "busboy.urp"};
  EXPECT_TRUE(parseActionReply(load, "Loading program: busboy.urp\n").done());
  // The controller may print the folder it loaded from.
  EXPECT_TRUE(parseActionReply(load, "Loading program: /programs/busboy.urp").done());
  EXPECT_EQ(parseActionReply(load, "File not found: busboy.urp\n").outcome,
            DashboardOutcome::FileNotFound);
  EXPECT_EQ(parseActionReply(load, "Error while loading program: busboy.urp\n").outcome,
            DashboardOutcome::LoadError);
  EXPECT_THAT(
      test::refusalOf([&] { parseActionReply(load, "Loading program: other.urp"); }),
      HasSubstr("dashboard 'load busboy.urp': unexpected reply 'Loading program: other.urp'"));
  EXPECT_EQ(formatReply(load, {}), "Loading program: busboy.urp\n");
  EXPECT_EQ(formatReply(load, {}, DashboardOutcome::FileNotFound), "File not found: busboy.urp\n");
  EXPECT_EQ(formatReply(load, {}, DashboardOutcome::LoadError),
            "Error while loading program: busboy.urp\n");
  const auto parsed = parseRequest("load /programs/busboy.urp\n");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->command, C::Load);
  EXPECT_EQ(parsed->argument, "/programs/busboy.urp");
}

TEST(DashboardProtocol, UnexpectedActionRepliesNameCommandAndReply) {
  EXPECT_THAT(test::refusalOf([] { parseActionReply(C::PowerOn, "Powering off\n"); }),
              HasSubstr("dashboard 'power on': unexpected reply 'Powering off'"));
  // ur_rtde compares exactly: no other case.
  EXPECT_THAT(test::refusalOf([] { parseActionReply(C::Stop, "stopped"); }),
              HasSubstr("dashboard 'stop': unexpected reply 'stopped'"));
  EXPECT_THAT(test::refusalOf([] { parseActionReply(C::UnlockProtectiveStop, ""); }),
              HasSubstr("dashboard 'unlock protective stop': unexpected reply ''"));
  EXPECT_THROW(parseActionReply(C::RobotMode, "Robotmode: IDLE"), std::invalid_argument);
}

TEST(DashboardProtocol, RobotModeReplies) {
  const std::vector<std::pair<std::string, UrRobotMode>> modes{
      {"NO_CONTROLLER", UrRobotMode::NoController},
      {"DISCONNECTED", UrRobotMode::Disconnected},
      {"CONFIRM_SAFETY", UrRobotMode::ConfirmSafety},
      {"BOOTING", UrRobotMode::Booting},
      {"POWER_OFF", UrRobotMode::PowerOff},
      {"POWER_ON", UrRobotMode::PowerOn},
      {"IDLE", UrRobotMode::Idle},
      {"BACKDRIVE", UrRobotMode::Backdrive},
      {"RUNNING", UrRobotMode::Running},
      {"UPDATING_FIRMWARE", UrRobotMode::UpdatingFirmware},
  };
  for (const auto& [name, mode] : modes) {
    EXPECT_EQ(parseRobotModeReply("Robotmode: " + name + "\n"), mode);
    DashboardView view;
    view.robot_mode = mode;
    EXPECT_EQ(formatReply({C::RobotMode, {}}, view), "Robotmode: " + name + "\n");
  }
  EXPECT_EQ(robotModeFromNumber(7), UrRobotMode::Running);
  EXPECT_EQ(robotModeFromNumber(-1), UrRobotMode::NoController);
  EXPECT_FALSE(robotModeFromNumber(9));
  EXPECT_THAT(test::refusalOf([] { parseRobotModeReply("Robotmode: FLYING"); }),
              HasSubstr("dashboard 'robotmode': unexpected reply 'Robotmode: FLYING'"));
  EXPECT_THAT(test::refusalOf([] { parseRobotModeReply("RUNNING"); }),
              HasSubstr("dashboard 'robotmode': unexpected reply 'RUNNING'"));
}

TEST(DashboardProtocol, SafetyModeAndStatusReplies) {
  EXPECT_EQ(parseSafetyModeReply("Safetymode: NORMAL\n"), UrSafetyMode::Normal);
  EXPECT_EQ(parseSafetyModeReply("Safetymode: PROTECTIVE_STOP\n"), UrSafetyMode::ProtectiveStop);
  EXPECT_EQ(parseSafetyModeReply("Safetymode: SAFETY_API_SAFEGUARD_STOP"),
            UrSafetyMode::SafetyApiSafeguardStop);
  EXPECT_EQ(parseSafetyStatusReply("Safetystatus: ROBOT_EMERGENCY_STOP\n"),
            UrSafetyMode::RobotEmergencyStop);
  EXPECT_EQ(parseSafetyStatusReply("Safetystatus: SYSTEM_THREE_POSITION_ENABLING_STOP"),
            UrSafetyMode::SystemThreePositionEnablingStop);
  // safety_status stops at 13; the modes above are safety_mode only.
  EXPECT_THAT(
      test::refusalOf([] { parseSafetyStatusReply("Safetystatus: IMMI_EMERGENCY_STOP"); }),
      HasSubstr("dashboard 'safetystatus': unexpected reply 'Safetystatus: IMMI_EMERGENCY_STOP'"));
  EXPECT_THAT(test::refusalOf([] { parseSafetyModeReply("Safetystatus: NORMAL"); }),
              HasSubstr("dashboard 'safetymode': unexpected reply 'Safetystatus: NORMAL'"));
  EXPECT_EQ(safetyModeFromNumber(3), UrSafetyMode::ProtectiveStop);
  EXPECT_FALSE(safetyModeFromNumber(21));
  DashboardView view;
  view.safety_mode = UrSafetyMode::ProtectiveStop;
  EXPECT_EQ(formatReply({C::SafetyMode, {}}, view), "Safetymode: PROTECTIVE_STOP\n");
  EXPECT_EQ(formatReply({C::SafetyStatus, {}}, view), "Safetystatus: PROTECTIVE_STOP\n");
  view.safety_mode = UrSafetyMode::ImmiSafeguardStop;
  EXPECT_THROW(formatReply({C::SafetyStatus, {}}, view), std::invalid_argument);
}

TEST(DashboardProtocol, ProgramStateRunningAndLoadedProgram) {
  const auto playing = parseProgramStateReply("PLAYING busboy.urp\n");
  EXPECT_EQ(playing.state, UrProgramState::Playing);
  EXPECT_EQ(playing.program, "busboy.urp");
  EXPECT_EQ(parseProgramStateReply("PAUSED busboy.urp").state, UrProgramState::Paused);
  const auto stopped = parseProgramStateReply("STOPPED\n");
  EXPECT_EQ(stopped.state, UrProgramState::Stopped);
  EXPECT_EQ(stopped.program, "");
  EXPECT_THAT(test::refusalOf([] { parseProgramStateReply("RUNNING busboy.urp"); }),
              HasSubstr("dashboard 'programState': unexpected reply 'RUNNING busboy.urp'"));

  EXPECT_TRUE(parseRunningReply("Program running: true\n"));
  EXPECT_FALSE(parseRunningReply("Program running: false\n"));
  EXPECT_THAT(test::refusalOf([] { parseRunningReply("Program running: yes"); }),
              HasSubstr("dashboard 'running': unexpected reply 'Program running: yes'"));

  EXPECT_EQ(parseLoadedProgramReply("Loaded program: /programs/busboy.urp\n"),
            "/programs/busboy.urp");
  EXPECT_EQ(parseLoadedProgramReply("No program loaded\n"), std::nullopt);
  EXPECT_THAT(test::refusalOf([] { parseLoadedProgramReply("Loaded program: "); }),
              HasSubstr("dashboard 'get loaded program': unexpected reply 'Loaded program:'"));

  DashboardView view;
  view.program_state = UrProgramState::Playing;
  view.loaded_program = "/programs/busboy.urp";
  // programState names the file, as URCL's load check expects ("STOPPED <basename>").
  EXPECT_EQ(formatReply({C::ProgramState, {}}, view), "PLAYING busboy.urp\n");
  EXPECT_EQ(formatReply({C::Running, {}}, view), "Program running: true\n");
  EXPECT_EQ(formatReply({C::GetLoadedProgram, {}}, view), "Loaded program: /programs/busboy.urp\n");
  view = {};
  EXPECT_EQ(formatReply({C::Running, {}}, view), "Program running: false\n");
  EXPECT_EQ(formatReply({C::GetLoadedProgram, {}}, view), "No program loaded\n");
}

TEST(DashboardProtocol, RemoteControlReplies) {
  EXPECT_TRUE(parseRemoteControlReply("true\n"));
  EXPECT_FALSE(parseRemoteControlReply("false"));
  EXPECT_THAT(test::refusalOf([] { parseRemoteControlReply("True"); }),
              HasSubstr("dashboard 'is in remote control': unexpected reply 'True'"));
  DashboardView view;
  view.remote_control = false;
  EXPECT_EQ(formatReply({C::IsInRemoteControl, {}}, view), "false\n");
}

TEST(DashboardProtocol, PolyscopeVersionAndSupport) {
  const auto e = parsePolyscopeVersionReply("URSoftware 5.19.0.1210631 (Oct 23 2024)\n");
  EXPECT_EQ(e.text, "5.19.0.1210631");
  EXPECT_EQ(e.major, 5);
  EXPECT_EQ(e.minor, 19);
  EXPECT_EQ(e.bugfix, 0);
  EXPECT_EQ(e.build, 1210631);
  EXPECT_TRUE(e.eSeries());
  const auto cb3 = parsePolyscopeVersionReply("URSoftware 3.15.7.106331 (Sep 07 2021)");
  EXPECT_EQ(cb3.major, 3);
  EXPECT_EQ(cb3.minor, 15);
  EXPECT_FALSE(cb3.eSeries());
  EXPECT_THAT(
      test::refusalOf([] { parsePolyscopeVersionReply("URSoftware five (Oct 23 2024)"); }),
      HasSubstr("dashboard 'PolyscopeVersion': unexpected reply 'URSoftware five (Oct 23 2024)'"));

  // CB3 has no safetystatus and no remote control; e-Series 5.4 / 5.6 bring them.
  EXPECT_FALSE(supportedOn(C::SafetyStatus, cb3));
  EXPECT_FALSE(supportedOn(C::IsInRemoteControl, cb3));
  EXPECT_TRUE(supportedOn(C::SafetyMode, cb3));
  EXPECT_TRUE(supportedOn(C::UnlockProtectiveStop, cb3));
  EXPECT_TRUE(supportedOn(C::SafetyStatus, e));
  EXPECT_TRUE(supportedOn(C::IsInRemoteControl, e));
  EXPECT_FALSE(
      supportedOn(C::UnlockProtectiveStop, parsePolyscopeVersionReply("URSoftware 3.0.15547 (x)")));
  EXPECT_FALSE(
      supportedOn(C::IsInRemoteControl, parsePolyscopeVersionReply("URSoftware 5.5.1.0 (x)")));
  EXPECT_FALSE(
      supportedOn(C::Play, parsePolyscopeVersionReply("URSoftware 10.7.0 (x)")));  // PolyScope X

  EXPECT_EQ(formatReply({C::PolyscopeVersion, {}}, DashboardView{}),
            "URSoftware 5.19.0.1210631 (Oct 23 2024)\n");
}

TEST(DashboardProtocol, ServerSideLines) {
  EXPECT_NO_THROW(parseWelcome("Connected: Universal Robots Dashboard Server\n"));
  EXPECT_THAT(test::refusalOf([] { parseWelcome("Hello"); }),
              HasSubstr("dashboard 'connect': unexpected reply 'Hello'"));
  EXPECT_FALSE(parseRequest("fly\n"));
  EXPECT_FALSE(parseRequest("load\n"));
  EXPECT_FALSE(parseRequest("Play\n"));  // the server's words are case sensitive
  EXPECT_EQ(unknownCommandReply("fly\n"), "could not understand: 'fly'\n");
  const std::string local =
      "Command is not allowed due to safety reasons, please switch robot to Remote Control mode "
      "and reconnect to "
      "port 29999\n";
  EXPECT_EQ(formatReply({C::Play, {}}, {}, DashboardOutcome::NotInRemoteControl), local);
  EXPECT_EQ(formatReply({C::Play, {}}, {}, DashboardOutcome::Failed), "Failed to execute: play\n");
  EXPECT_EQ(formatReply({C::UnlockProtectiveStop, {}}, {}, DashboardOutcome::TooSoonAfterStop),
            "Cannot unlock protective stop until 5s after occurrence. Always inspect cause of "
            "protective stop "
            "before unlocking\n");
  // An answer a command cannot give is the emulator's mistake.
  EXPECT_THROW(formatReply({C::PowerOn, {}}, {}, DashboardOutcome::Failed), std::invalid_argument);
  EXPECT_THROW(formatReply({C::RobotMode, {}}, {}, DashboardOutcome::Failed),
               std::invalid_argument);
  EXPECT_THROW(formatReply({C::Play, {}}, {}, DashboardOutcome::FileNotFound),
               std::invalid_argument);
  // Every reply the emulator formats, the client parses back.
  for (auto outcome :
       {DashboardOutcome::Done, DashboardOutcome::Failed, DashboardOutcome::NotInRemoteControl}) {
    EXPECT_EQ(parseActionReply(C::Stop, formatReply({C::Stop, {}}, {}, outcome)).outcome, outcome);
  }
}

}  // namespace
}  // namespace busboy
