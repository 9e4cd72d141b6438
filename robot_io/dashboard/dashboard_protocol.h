// The dashboard server (port 29999) as text: each command one line ending '\n', each reply one
// line. One table of commands (dashboard_protocol.cpp) serves both ends: the client formats a
// request and parses its reply into a typed result; the emulator parses a request line and
// formats the reply for its state. Reply texts are the digest's (section 3: URCL's regexes,
// ur_rtde's exact compares, UR's CB3 article); a reply that is none of the command's known
// answers is refused with a ProtocolError naming the command and the reply. No sockets here.
//
// Lines: formatted requests and replies carry their '\n' (the server must send a reply in one
// write with a single '\n', ur_rtde strips exactly one byte); parsers accept a line with or
// without its terminator and right-trim it as URCL does.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "byte_io.h"
#include "dashboard/dashboard_modes.h"

namespace busboy {

// The longest dashboard line either end accepts, in bytes: no command or reply is near it, so a
// peer sending more without a '\n' is not speaking the protocol.
inline constexpr std::size_t kDashboardMaxLine = 4096;

enum class DashboardCommand {
  PowerOn,               // "power on"
  PowerOff,              // "power off"
  BrakeRelease,          // "brake release"
  Play,                  // "play"
  Pause,                 // "pause"
  Stop,                  // "stop"
  Load,                  // "load <program.urp>"
  RobotMode,             // "robotmode"
  SafetyMode,            // "safetymode" (CB3 and e-Series)
  SafetyStatus,          // "safetystatus" (e-Series 5.4 on)
  ProgramState,          // "programState"
  Running,               // "running"
  GetLoadedProgram,      // "get loaded program"
  UnlockProtectiveStop,  // "unlock protective stop"
  CloseSafetyPopup,      // "close safety popup"
  ClosePopup,            // "close popup"
  IsInRemoteControl,     // "is in remote control" (e-Series 5.6 on)
  PolyscopeVersion,      // "PolyscopeVersion"
  RestartSafety,         // "restart safety"
  Shutdown,              // "shutdown"
  Quit,                  // "quit"
};

struct DashboardRequest {
  DashboardCommand command = DashboardCommand::RobotMode;
  std::string argument;  // the program for Load ("/programs/busboy.urp"), empty otherwise
};

// Which of its known answers an action command (power, play, load, unlock, ...) got.
enum class DashboardOutcome {
  Done,                // the command's success reply ("Starting program")
  Failed,              // "Failed to execute: play" (play, pause, stop)
  FileNotFound,        // "File not found: <program>" (load)
  LoadError,           // "Error while loading program: <program>" (load)
  TooSoonAfterStop,    // unlock within 5 s of the protective stop
  NotInRemoteControl,  // e-Series in Local mode refuses control commands
};
std::string_view toString(DashboardOutcome outcome);

struct DashboardActionReply {
  DashboardOutcome outcome = DashboardOutcome::Done;
  std::string reply;  // the line as received, trimmed, for the log
  bool done() const { return outcome == DashboardOutcome::Done; }
};

struct DashboardProgramState {
  UrProgramState state = UrProgramState::Stopped;
  std::string program;  // the loaded program's file name as the controller prints it
};

// "URSoftware 5.19.0.1210631 (Oct 23 2024)" -> 5, 19, 0, 1210631.
struct PolyscopeVersion {
  int major = 0;
  int minor = 0;
  int bugfix = 0;
  int build = 0;
  std::string text;  // "5.19.0.1210631"
  bool eSeries() const { return major >= 5; }
};

// The first line the server sends on accept.
inline constexpr std::string_view kDashboardWelcome =
    "Connected: Universal Robots Dashboard Server";

// "power on", "load" (without its argument).
std::string_view commandText(DashboardCommand command);
// Whether the reply is a DashboardActionReply (else one of the typed query replies below).
bool isAction(DashboardCommand command);
// Whether a controller of this version knows the command (URCL's command table; CB3 before
// 5, e-Series from 5; PolyScope X, 10 on, has no dashboard server).
bool supportedOn(DashboardCommand command, const PolyscopeVersion& version);

// ---- client side ----------------------------------------------------------------------------

// The request line with its '\n'. Throws std::invalid_argument for Load without a program, an
// argument to any other command, or an argument holding a line break.
std::string formatRequest(const DashboardRequest& request);
std::string formatRequest(DashboardCommand command);

// Throws ProtocolError for anything but the welcome line.
void parseWelcome(std::string_view line);
// The reply to an action command: one of its known answers, else ProtocolError. For Load the
// program in the reply may carry the controller's folder ("Loading program: /programs/x.urp"
// for "load x.urp"); its file name must match. Throws std::invalid_argument for a query.
DashboardActionReply parseActionReply(const DashboardRequest& request, std::string_view reply);
DashboardActionReply parseActionReply(DashboardCommand command, std::string_view reply);
// "Robotmode: RUNNING"
UrRobotMode parseRobotModeReply(std::string_view reply);
// "Safetymode: PROTECTIVE_STOP" (safetymode, CB3 and e-Series)
UrSafetyMode parseSafetyModeReply(std::string_view reply);
// "Safetystatus: PROTECTIVE_STOP" (safetystatus, e-Series; values 1..13 only)
UrSafetyMode parseSafetyStatusReply(std::string_view reply);
// "PLAYING busboy.urp"; the program may be missing ("STOPPED").
DashboardProgramState parseProgramStateReply(std::string_view reply);
// "Program running: true" / "Program running: false"
bool parseRunningReply(std::string_view reply);
// "true" / "false"
bool parseRemoteControlReply(std::string_view reply);
// "Loaded program: <path>"; nullopt for "No program loaded".
std::optional<std::string> parseLoadedProgramReply(std::string_view reply);
// "URSoftware 5.19.0.1210631 (Oct 23 2024)": the text between the first space and " (".
PolyscopeVersion parsePolyscopeVersionReply(std::string_view reply);

// ---- server side (the emulator) -------------------------------------------------------------

// What the server reports to the query commands.
struct DashboardView {
  UrRobotMode robot_mode = UrRobotMode::PowerOff;
  UrSafetyMode safety_mode = UrSafetyMode::Normal;
  UrProgramState program_state = UrProgramState::Stopped;
  std::string loaded_program;  // path as loaded, empty for none
  bool remote_control = true;
  std::string polyscope_version = "URSoftware 5.19.0.1210631 (Oct 23 2024)";  // the whole reply
};

// The command on a line (with or without '\n'); nullopt for a line the server does not know.
std::optional<DashboardRequest> parseRequest(std::string_view line);
// The reply to a line parseRequest refused: "could not understand: '<line>'" (as third-party
// fakes answer; the real text is unverified).
std::string unknownCommandReply(std::string_view line);
// The reply line with its '\n'. `outcome` chooses an action command's answer (Done for the
// query commands; any other outcome a command cannot have is std::invalid_argument, as is a
// safety status outside 1..13 for SafetyStatus).
std::string formatReply(const DashboardRequest& request, const DashboardView& view,
                        DashboardOutcome outcome = DashboardOutcome::Done);

}  // namespace busboy
