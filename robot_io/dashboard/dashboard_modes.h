// The UR controller's robot modes and safety modes under the names the dashboard server prints
// ("Robotmode: RUNNING", "Safetymode: PROTECTIVE_STOP"), with the numbers RTDE sends for the
// same modes (robot_mode, safety_mode, safety_status), so one enum serves both interfaces.
// Names and numbers as in URCL include/ur_client_library/ur/datatypes.h (digest 2.7).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace busboy {

// RTDE robot_mode (INT32). Named Ur* to stay apart from the core's coarser RobotMode.
enum class UrRobotMode : std::int8_t {
  NoController = -1,
  Disconnected = 0,
  ConfirmSafety = 1,
  Booting = 2,
  PowerOff = 3,
  PowerOn = 4,
  Idle = 5,
  Backdrive = 6,
  Running = 7,
  UpdatingFirmware = 8,
};

// RTDE safety_mode (INT32); safety_status uses 1..13 of the same numbers (3.10 / 5.4 on).
enum class UrSafetyMode : std::int8_t {
  Normal = 1,
  Reduced = 2,
  ProtectiveStop = 3,
  Recovery = 4,
  SafeguardStop = 5,
  SystemEmergencyStop = 6,
  RobotEmergencyStop = 7,
  Violation = 8,
  Fault = 9,
  ValidateJointId = 10,
  UndefinedSafetyMode = 11,
  AutomaticModeSafeguardStop = 12,
  SystemThreePositionEnablingStop = 13,
  TpThreePositionEnablingStop = 14,
  ImmiEmergencyStop = 15,
  ImmiSafeguardStop = 16,
  ProfisafeWaitingForParameters = 17,
  ProfisafeAutomaticModeSafeguardStop = 18,
  ProfisafeSafeguardStop = 19,
  ProfisafeEmergencyStop = 20,
  SafetyApiSafeguardStop = 22,  // 21 is not defined
};

// The program state the dashboard reports with programState (RTDE runtime_state coarsened).
enum class UrProgramState { Stopped, Playing, Paused };

// "RUNNING", "PROTECTIVE_STOP", "PLAYING": the dashboard's words.
std::string_view dashboardName(UrRobotMode mode);
std::string_view dashboardName(UrSafetyMode mode);
std::string_view dashboardName(UrProgramState state);
// The inverse; nullopt for a word the controller does not use.
std::optional<UrRobotMode> robotModeFromDashboardName(std::string_view name);
std::optional<UrSafetyMode> safetyModeFromDashboardName(std::string_view name);
std::optional<UrProgramState> programStateFromDashboardName(std::string_view name);
// From RTDE's numbers; nullopt for a number outside the table.
std::optional<UrRobotMode> robotModeFromNumber(std::int32_t value);
std::optional<UrSafetyMode> safetyModeFromNumber(std::int32_t value);
// Whether the mode exists in safety_status / "Safetystatus:" (1..13), not only in safety_mode.
bool isSafetyStatus(UrSafetyMode mode);

}  // namespace busboy
