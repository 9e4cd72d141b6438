#include "dashboard/dashboard_modes.h"

#include <array>
#include <utility>

namespace busboy {
namespace {

constexpr std::array<std::pair<UrRobotMode, std::string_view>, 10> kRobotModes{{
    {UrRobotMode::NoController, "NO_CONTROLLER"},
    {UrRobotMode::Disconnected, "DISCONNECTED"},
    {UrRobotMode::ConfirmSafety, "CONFIRM_SAFETY"},
    {UrRobotMode::Booting, "BOOTING"},
    {UrRobotMode::PowerOff, "POWER_OFF"},
    {UrRobotMode::PowerOn, "POWER_ON"},
    {UrRobotMode::Idle, "IDLE"},
    {UrRobotMode::Backdrive, "BACKDRIVE"},
    {UrRobotMode::Running, "RUNNING"},
    {UrRobotMode::UpdatingFirmware, "UPDATING_FIRMWARE"},
}};

constexpr std::array<std::pair<UrSafetyMode, std::string_view>, 21> kSafetyModes{{
    {UrSafetyMode::Normal, "NORMAL"},
    {UrSafetyMode::Reduced, "REDUCED"},
    {UrSafetyMode::ProtectiveStop, "PROTECTIVE_STOP"},
    {UrSafetyMode::Recovery, "RECOVERY"},
    {UrSafetyMode::SafeguardStop, "SAFEGUARD_STOP"},
    {UrSafetyMode::SystemEmergencyStop, "SYSTEM_EMERGENCY_STOP"},
    {UrSafetyMode::RobotEmergencyStop, "ROBOT_EMERGENCY_STOP"},
    {UrSafetyMode::Violation, "VIOLATION"},
    {UrSafetyMode::Fault, "FAULT"},
    {UrSafetyMode::ValidateJointId, "VALIDATE_JOINT_ID"},
    {UrSafetyMode::UndefinedSafetyMode, "UNDEFINED_SAFETY_MODE"},
    {UrSafetyMode::AutomaticModeSafeguardStop, "AUTOMATIC_MODE_SAFEGUARD_STOP"},
    {UrSafetyMode::SystemThreePositionEnablingStop, "SYSTEM_THREE_POSITION_ENABLING_STOP"},
    {UrSafetyMode::TpThreePositionEnablingStop, "TP_THREE_POSITION_ENABLING_STOP"},
    {UrSafetyMode::ImmiEmergencyStop, "IMMI_EMERGENCY_STOP"},
    {UrSafetyMode::ImmiSafeguardStop, "IMMI_SAFEGUARD_STOP"},
    {UrSafetyMode::ProfisafeWaitingForParameters, "PROFISAFE_WAITING_FOR_PARAMETERS"},
    {UrSafetyMode::ProfisafeAutomaticModeSafeguardStop, "PROFISAFE_AUTOMATIC_MODE_SAFEGUARD_STOP"},
    {UrSafetyMode::ProfisafeSafeguardStop, "PROFISAFE_SAFEGUARD_STOP"},
    {UrSafetyMode::ProfisafeEmergencyStop, "PROFISAFE_EMERGENCY_STOP"},
    {UrSafetyMode::SafetyApiSafeguardStop, "SAFETY_API_SAFEGUARD_STOP"},
}};

constexpr std::array<std::pair<UrProgramState, std::string_view>, 3> kProgramStates{{
    {UrProgramState::Stopped, "STOPPED"},
    {UrProgramState::Playing, "PLAYING"},
    {UrProgramState::Paused, "PAUSED"},
}};

template <typename Table, typename Enum>
std::string_view nameIn(const Table& table, Enum value) {
  for (const auto& [v, name] : table) {
    if (v == value) return name;
  }
  return "?";  // unreachable for a value of the enum
}

template <typename Table>
auto valueIn(const Table& table, std::string_view name)
    -> std::optional<typename Table::value_type::first_type> {
  for (const auto& [v, n] : table) {
    if (n == name) return v;
  }
  return std::nullopt;
}

template <typename Table>
auto numberIn(const Table& table, std::int32_t number)
    -> std::optional<typename Table::value_type::first_type> {
  for (const auto& [v, n] : table) {
    if (static_cast<std::int32_t>(v) == number) return v;
  }
  return std::nullopt;
}

}  // namespace

std::string_view dashboardName(UrRobotMode mode) { return nameIn(kRobotModes, mode); }
std::string_view dashboardName(UrSafetyMode mode) { return nameIn(kSafetyModes, mode); }
std::string_view dashboardName(UrProgramState state) { return nameIn(kProgramStates, state); }

std::optional<UrRobotMode> robotModeFromDashboardName(std::string_view name) {
  return valueIn(kRobotModes, name);
}
std::optional<UrSafetyMode> safetyModeFromDashboardName(std::string_view name) {
  return valueIn(kSafetyModes, name);
}
std::optional<UrProgramState> programStateFromDashboardName(std::string_view name) {
  return valueIn(kProgramStates, name);
}
std::optional<UrRobotMode> robotModeFromNumber(std::int32_t value) {
  return numberIn(kRobotModes, value);
}
std::optional<UrSafetyMode> safetyModeFromNumber(std::int32_t value) {
  return numberIn(kSafetyModes, value);
}

bool isSafetyStatus(UrSafetyMode mode) {
  return static_cast<int>(mode) <= static_cast<int>(UrSafetyMode::SystemThreePositionEnablingStop);
}

}  // namespace busboy
