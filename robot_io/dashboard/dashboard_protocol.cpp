#include "dashboard/dashboard_protocol.h"

#include <array>
#include <charconv>
#include <stdexcept>

namespace busboy {
namespace {

enum class ReplyKind {
  Action,
  RobotMode,
  SafetyMode,
  SafetyStatus,
  ProgramState,
  Running,
  RemoteControl,
  LoadedProgram,
  Version,
};

struct CommandSpec {
  DashboardCommand command;
  std::string_view text;
  ReplyKind kind;
  std::string_view done;    // action: the success reply (Load: the text before the program)
  std::string_view failed;  // action: the Failed reply; empty when the command has none
  int cb3;                  // first CB3 version with the command, major * 100 + minor; 0: none
  int e_series;             // first e-Series version, the same way
};

using K = ReplyKind;
using C = DashboardCommand;
// Texts: digest section 3. Versions: URCL dashboard_client_implementation_g5.cpp.
constexpr std::array<CommandSpec, 21> kCommands{{
    {C::PowerOn, "power on", K::Action, "Powering on", "", 300, 500},
    {C::PowerOff, "power off", K::Action, "Powering off", "", 300, 500},
    {C::BrakeRelease, "brake release", K::Action, "Brake releasing", "", 300, 500},
    {C::Play, "play", K::Action, "Starting program", "Failed to execute: play", 104, 500},
    {C::Pause, "pause", K::Action, "Pausing program", "Failed to execute: pause", 104, 500},
    {C::Stop, "stop", K::Action, "Stopped", "Failed to execute: stop", 104, 500},
    {C::Load, "load", K::Action, "Loading program: ", "", 104, 500},
    {C::RobotMode, "robotmode", K::RobotMode, "", "", 106, 500},
    {C::SafetyMode, "safetymode", K::SafetyMode, "", "", 300, 500},
    {C::SafetyStatus, "safetystatus", K::SafetyStatus, "", "", 0, 504},
    {C::ProgramState, "programState", K::ProgramState, "", "", 108, 500},
    {C::Running, "running", K::Running, "", "", 106, 500},
    {C::GetLoadedProgram, "get loaded program", K::LoadedProgram, "", "", 106, 500},
    {C::UnlockProtectiveStop, "unlock protective stop", K::Action, "Protective stop releasing", "",
     301, 500},
    {C::CloseSafetyPopup, "close safety popup", K::Action, "closing safety popup", "", 301, 500},
    {C::ClosePopup, "close popup", K::Action, "closing popup", "", 106, 500},
    {C::IsInRemoteControl, "is in remote control", K::RemoteControl, "", "", 0, 506},
    {C::PolyscopeVersion, "PolyscopeVersion", K::Version, "", "", 108, 500},
    {C::RestartSafety, "restart safety", K::Action, "Restarting safety", "", 307, 501},
    {C::Shutdown, "shutdown", K::Action, "Shutting down", "", 104, 500},
    {C::Quit, "quit", K::Action, "Disconnected", "", 104, 500},
}};

constexpr std::string_view kFileNotFound = "File not found: ";
constexpr std::string_view kLoadError = "Error while loading program: ";
// Third-party clients agree on these two; UR does not document them (digest 3, 9).
constexpr std::string_view kTooSoon =
    "Cannot unlock protective stop until 5s after occurrence. Always inspect cause of protective "
    "stop "
    "before unlocking";
constexpr std::string_view kLocalMode =
    "Command is not allowed due to safety reasons, please switch robot to Remote Control mode and "
    "reconnect to port 29999";
constexpr std::string_view kNoProgram = "No program loaded";
constexpr std::string_view kUnnamed = "<unnamed>";  // programState with nothing loaded: unverified

const CommandSpec& spec(DashboardCommand command) {
  for (const auto& s : kCommands) {
    if (s.command == command) return s;
  }
  throw std::logic_error("dashboard command " + std::to_string(static_cast<int>(command)) +
                         " not in the table");
}

std::string_view trimRight(std::string_view s) {
  while (!s.empty() &&
         (s.back() == '\n' || s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) {
    s.remove_suffix(1);
  }
  return s;
}

[[noreturn]] void unexpected(std::string_view command, std::string_view reply) {
  throw ProtocolError("dashboard '" + std::string(command) + "': unexpected reply '" +
                      std::string(reply) + "'");
}

std::string_view fileName(std::string_view path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string_view::npos ? path : path.substr(slash + 1);
}

// "Robotmode: RUNNING" -> "RUNNING", else unexpected().
std::string_view after(std::string_view command, std::string_view reply, std::string_view prefix) {
  const auto line = trimRight(reply);
  if (!line.starts_with(prefix)) unexpected(command, line);
  return line.substr(prefix.size());
}

bool parseBool(std::string_view command, std::string_view reply, std::string_view prefix) {
  const auto value = after(command, reply, prefix);
  if (value == "true") return true;
  if (value == "false") return false;
  unexpected(command, trimRight(reply));
}

void requireKind(const CommandSpec& s, ReplyKind kind, const char* what) {
  if (s.kind != kind) {
    throw std::invalid_argument("dashboard '" + std::string(s.text) + "' has no " + what +
                                " reply");
  }
}

std::string line(std::string_view text) { return std::string(text) + '\n'; }

}  // namespace

std::string_view toString(DashboardOutcome outcome) {
  switch (outcome) {
    case DashboardOutcome::Done: return "done";
    case DashboardOutcome::Failed: return "failed";
    case DashboardOutcome::FileNotFound: return "file not found";
    case DashboardOutcome::LoadError: return "error while loading";
    case DashboardOutcome::TooSoonAfterStop: return "too soon after the protective stop";
    case DashboardOutcome::NotInRemoteControl: return "not in remote control";
  }
  return "?";
}

std::string_view commandText(DashboardCommand command) { return spec(command).text; }
bool isAction(DashboardCommand command) { return spec(command).kind == ReplyKind::Action; }

bool supportedOn(DashboardCommand command, const PolyscopeVersion& version) {
  if (version.major >= 10) return false;
  const auto& s = spec(command);
  const int first = version.eSeries() ? s.e_series : s.cb3;
  return first != 0 && version.major * 100 + version.minor >= first;
}

// ---- client side ----------------------------------------------------------------------------

std::string formatRequest(const DashboardRequest& request) {
  const auto& s = spec(request.command);
  if (request.argument.find_first_of("\r\n") != std::string::npos) {
    throw std::invalid_argument("dashboard '" + std::string(s.text) + "': argument '" +
                                request.argument + "' holds a line break");
  }
  if (request.command == DashboardCommand::Load) {
    if (request.argument.empty()) throw std::invalid_argument("dashboard 'load': no program given");
    return line(std::string(s.text) + ' ' + request.argument);
  }
  if (!request.argument.empty()) {
    throw std::invalid_argument("dashboard '" + std::string(s.text) + "' takes no argument, got '" +
                                request.argument + "'");
  }
  return line(s.text);
}

std::string formatRequest(DashboardCommand command) {
  return formatRequest(DashboardRequest{command, {}});
}

void parseWelcome(std::string_view line_text) {
  if (trimRight(line_text) != kDashboardWelcome) unexpected("connect", trimRight(line_text));
}

DashboardActionReply parseActionReply(const DashboardRequest& request, std::string_view reply) {
  const auto& s = spec(request.command);
  requireKind(s, ReplyKind::Action, "action");
  const std::string text(trimRight(reply));
  const auto answer = [&](DashboardOutcome o) { return DashboardActionReply{o, text}; };
  if (text == kLocalMode) return answer(DashboardOutcome::NotInRemoteControl);
  if (request.command == DashboardCommand::Load) {
    // The program named in the reply must be the one asked for (its folder may be added).
    const auto names = [&](std::string_view prefix) {
      const std::string_view t(text);
      return t.starts_with(prefix) && t.size() > prefix.size() &&
             (request.argument.empty() ||
              fileName(t.substr(prefix.size())) == fileName(request.argument));
    };
    if (names(s.done)) return answer(DashboardOutcome::Done);
    if (names(kFileNotFound)) return answer(DashboardOutcome::FileNotFound);
    if (names(kLoadError)) return answer(DashboardOutcome::LoadError);
    unexpected("load " + request.argument, text);
  }
  if (text == s.done) return answer(DashboardOutcome::Done);
  if (!s.failed.empty() && text == s.failed) return answer(DashboardOutcome::Failed);
  if (request.command == DashboardCommand::UnlockProtectiveStop && text == kTooSoon) {
    return answer(DashboardOutcome::TooSoonAfterStop);
  }
  unexpected(s.text, text);
}

DashboardActionReply parseActionReply(DashboardCommand command, std::string_view reply) {
  return parseActionReply(DashboardRequest{command, {}}, reply);
}

UrRobotMode parseRobotModeReply(std::string_view reply) {
  const auto mode = robotModeFromDashboardName(after("robotmode", reply, "Robotmode: "));
  if (!mode) unexpected("robotmode", trimRight(reply));
  return *mode;
}

UrSafetyMode parseSafetyModeReply(std::string_view reply) {
  const auto mode = safetyModeFromDashboardName(after("safetymode", reply, "Safetymode: "));
  if (!mode) unexpected("safetymode", trimRight(reply));
  return *mode;
}

UrSafetyMode parseSafetyStatusReply(std::string_view reply) {
  const auto mode = safetyModeFromDashboardName(after("safetystatus", reply, "Safetystatus: "));
  if (!mode || !isSafetyStatus(*mode)) unexpected("safetystatus", trimRight(reply));
  return *mode;
}

DashboardProgramState parseProgramStateReply(std::string_view reply) {
  const auto text = trimRight(reply);
  const auto space = text.find(' ');
  const auto state = programStateFromDashboardName(text.substr(0, space));
  if (!state) unexpected("programState", text);
  DashboardProgramState result{*state, {}};
  if (space != std::string_view::npos) result.program = std::string(text.substr(space + 1));
  return result;
}

bool parseRunningReply(std::string_view reply) {
  return parseBool("running", reply, "Program running: ");
}
bool parseRemoteControlReply(std::string_view reply) {
  return parseBool("is in remote control", reply, "");
}

std::optional<std::string> parseLoadedProgramReply(std::string_view reply) {
  const auto text = trimRight(reply);
  if (text == kNoProgram) return std::nullopt;
  const auto path = after("get loaded program", text, "Loaded program: ");
  if (path.empty()) unexpected("get loaded program", text);
  return std::string(path);
}

PolyscopeVersion parsePolyscopeVersionReply(std::string_view reply) {
  const auto text = trimRight(reply);
  const auto space = text.find(' ');
  const auto paren = text.find(" (", space == std::string_view::npos ? 0 : space + 1);
  if (space == std::string_view::npos) unexpected("PolyscopeVersion", text);
  PolyscopeVersion v;
  v.text = std::string(
      text.substr(space + 1, paren == std::string_view::npos ? paren : paren - space - 1));
  // major.minor.bugfix[.build], each a number.
  std::array<int*, 4> parts{&v.major, &v.minor, &v.bugfix, &v.build};
  const char* p = v.text.data();
  const char* const end = v.text.data() + v.text.size();
  std::size_t n = 0;
  while (n < parts.size()) {
    const auto [next, ec] = std::from_chars(p, end, *parts[n]);
    if (ec != std::errc{}) break;
    ++n;
    p = next;
    if (p == end || *p != '.') break;
    ++p;
  }
  if (n < 3 || p != end) unexpected("PolyscopeVersion", text);
  return v;
}

// ---- server side ----------------------------------------------------------------------------

std::optional<DashboardRequest> parseRequest(std::string_view request_line) {
  const auto text = trimRight(request_line);
  for (const auto& s : kCommands) {
    if (s.command == DashboardCommand::Load) {
      if (text.starts_with("load ") && text.size() > 5) {
        return DashboardRequest{s.command, std::string(text.substr(5))};
      }
    } else if (text == s.text) {
      return DashboardRequest{s.command, {}};
    }
  }
  return std::nullopt;
}

std::string unknownCommandReply(std::string_view request_line) {
  return line("could not understand: '" + std::string(trimRight(request_line)) + "'");
}

std::string formatReply(const DashboardRequest& request, const DashboardView& view,
                        DashboardOutcome outcome) {
  const auto& s = spec(request.command);
  const auto refuse = [&] {
    throw std::invalid_argument("dashboard '" + std::string(s.text) + "' cannot answer " +
                                std::string(toString(outcome)));
  };
  if (s.kind != ReplyKind::Action && outcome != DashboardOutcome::Done) refuse();
  switch (s.kind) {
    case ReplyKind::Action: break;
    case ReplyKind::RobotMode:
      return line("Robotmode: " + std::string(dashboardName(view.robot_mode)));
    case ReplyKind::SafetyMode:
      return line("Safetymode: " + std::string(dashboardName(view.safety_mode)));
    case ReplyKind::SafetyStatus:
      if (!isSafetyStatus(view.safety_mode)) {
        throw std::invalid_argument("dashboard 'safetystatus' has no name for safety mode " +
                                    std::string(dashboardName(view.safety_mode)));
      }
      return line("Safetystatus: " + std::string(dashboardName(view.safety_mode)));
    case ReplyKind::ProgramState: {
      const auto name = view.loaded_program.empty() ? kUnnamed : fileName(view.loaded_program);
      return line(std::string(dashboardName(view.program_state)) + ' ' + std::string(name));
    }
    case ReplyKind::Running:
      return line(std::string("Program running: ") +
                  (view.program_state == UrProgramState::Playing ? "true" : "false"));
    case ReplyKind::RemoteControl: return line(view.remote_control ? "true" : "false");
    case ReplyKind::LoadedProgram:
      return line(view.loaded_program.empty() ? std::string(kNoProgram)
                                              : "Loaded program: " + view.loaded_program);
    case ReplyKind::Version: return line(view.polyscope_version);
  }
  switch (outcome) {
    case DashboardOutcome::Done:
      return line(request.command == DashboardCommand::Load ? std::string(s.done) + request.argument
                                                            : std::string(s.done));
    case DashboardOutcome::Failed:
      if (s.failed.empty()) refuse();
      return line(s.failed);
    case DashboardOutcome::FileNotFound:
      if (request.command != DashboardCommand::Load) refuse();
      return line(std::string(kFileNotFound) + request.argument);
    case DashboardOutcome::LoadError:
      if (request.command != DashboardCommand::Load) refuse();
      return line(std::string(kLoadError) + request.argument);
    case DashboardOutcome::TooSoonAfterStop:
      if (request.command != DashboardCommand::UnlockProtectiveStop) refuse();
      return line(kTooSoon);
    case DashboardOutcome::NotInRemoteControl: return line(kLocalMode);
  }
  refuse();
  return {};
}

}  // namespace busboy
