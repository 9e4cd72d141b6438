#include "rtde/rtde_recipe.h"

#include <algorithm>
#include <charconv>
#include <span>
#include <stdexcept>

namespace busboy {
namespace {

using T = RtdeFieldType;

struct Known {
  std::string_view name;
  RtdeFieldType type;
};

// Named output fields (table 2.5 and the fields URCL's and ur_rtde's default recipes use).
// Register families are matched by prefix and number below instead of listing 48 of each.
constexpr Known kOutputs[] = {
    {"timestamp", T::Double},
    {"target_q", T::Vector6d},
    {"target_qd", T::Vector6d},
    {"target_qdd", T::Vector6d},
    {"target_current", T::Vector6d},
    {"target_moment", T::Vector6d},
    {"actual_q", T::Vector6d},
    {"actual_qd", T::Vector6d},
    {"actual_current", T::Vector6d},
    {"joint_control_output", T::Vector6d},
    {"actual_TCP_pose", T::Vector6d},
    {"actual_TCP_speed", T::Vector6d},
    {"actual_TCP_force", T::Vector6d},
    {"target_TCP_pose", T::Vector6d},
    {"target_TCP_speed", T::Vector6d},
    {"actual_digital_input_bits", T::UInt64},
    {"joint_temperatures", T::Vector6d},
    {"actual_execution_time", T::Double},
    {"robot_mode", T::Int32},
    {"joint_mode", T::Vector6Int32},
    {"safety_mode", T::Int32},
    {"safety_status", T::Int32},
    {"actual_tool_accelerometer", T::Vector3d},
    {"speed_scaling", T::Double},
    {"target_speed_fraction", T::Double},
    {"actual_momentum", T::Double},
    {"actual_main_voltage", T::Double},
    {"actual_robot_voltage", T::Double},
    {"actual_robot_current", T::Double},
    {"actual_joint_voltage", T::Vector6d},
    {"actual_digital_output_bits", T::UInt64},
    {"runtime_state", T::UInt32},
    {"robot_status_bits", T::UInt32},
    {"safety_status_bits", T::UInt32},
    {"analog_io_types", T::UInt32},
    {"standard_analog_input0", T::Double},
    {"standard_analog_input1", T::Double},
    {"standard_analog_output0", T::Double},
    {"standard_analog_output1", T::Double},
    {"tool_mode", T::UInt32},
    {"tool_analog_input_types", T::UInt32},
    {"tool_analog_input0", T::Double},
    {"tool_analog_input1", T::Double},
    {"tool_output_voltage", T::Int32},
    {"tool_output_current", T::Double},
    {"tool_temperature", T::Double},
    {"tcp_offset", T::Vector6d},
    {"output_bit_registers0_to_31", T::UInt32},
    {"output_bit_registers32_to_63", T::UInt32},
    // Further outputs URCL's data_package.cpp knows (newer controllers).
    {"actual_current_window", T::Vector6d},
    {"actual_current_as_torque", T::Vector6d},
    {"elbow_position", T::Vector3d},
    {"elbow_velocity", T::Vector3d},
    {"io_current", T::Double},
    {"tool_output_mode", T::UInt8},
    {"tool_digital_output0_mode", T::UInt8},
    {"tool_digital_output1_mode", T::UInt8},
    {"payload", T::Double},
    {"payload_cog", T::Vector3d},
    {"payload_inertia", T::Vector6d},
    {"script_control_line", T::UInt32},
    // In UR's own RTDE client's example recipe (record_configuration.xml), newer controllers.
    {"joint_position_deviation_ratio", T::Double},
};

// Named input fields (table 2.6).
constexpr Known kInputs[] = {
    {"speed_slider_mask", T::UInt32},
    {"speed_slider_fraction", T::Double},
    {"standard_digital_output_mask", T::UInt8},
    {"standard_digital_output", T::UInt8},
    {"configurable_digital_output_mask", T::UInt8},
    {"configurable_digital_output", T::UInt8},
    {"tool_digital_output_mask", T::UInt8},
    {"tool_digital_output", T::UInt8},
    {"standard_analog_output_mask", T::UInt8},
    {"standard_analog_output_type", T::UInt8},
    {"standard_analog_output_0", T::Double},
    {"standard_analog_output_1", T::Double},
    {"input_bit_registers0_to_31", T::UInt32},
    {"input_bit_registers32_to_63", T::UInt32},
    {"external_force_torque", T::Vector6d},
};

// `name` is `prefix` + a decimal number in [lo, hi], without leading zeros.
bool numbered(std::string_view name, std::string_view prefix, int lo, int hi) {
  if (!name.starts_with(prefix)) return false;
  const std::string_view digits = name.substr(prefix.size());
  if (digits.empty() || (digits.size() > 1 && digits[0] == '0')) return false;
  int n = -1;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  return ec == std::errc() && end == digits.data() + digits.size() && n >= lo && n <= hi;
}

std::optional<RtdeFieldType> lookup(std::span<const Known> table, std::string_view name) {
  for (const Known& k : table) {
    if (k.name == name) return k.type;
  }
  return std::nullopt;
}

std::optional<RtdeFieldType> registers(std::string_view name, std::string_view side) {
  // side is "output" or "input"; names as "output_int_register_12".
  const std::string base = std::string(side) + "_";
  if (numbered(name, base + "int_register_", 0, 47)) return T::Int32;
  if (numbered(name, base + "double_register_", 0, 47)) return T::Double;
  if (numbered(name, base + "bit_register_", 64, 127)) return T::Bool;
  return std::nullopt;
}

void checkName(const std::string& name) {
  if (name.empty()) throw std::invalid_argument("RTDE recipe: empty field name");
  if (name.find(',') != std::string::npos) {
    throw std::invalid_argument("RTDE recipe: field name '" + name + "' contains a comma");
  }
}

}  // namespace

std::string_view rtdeTypeString(RtdeFieldType type) {
  switch (type) {
    case T::Bool: return "BOOL";
    case T::UInt8: return "UINT8";
    case T::Int32: return "INT32";
    case T::UInt32: return "UINT32";
    case T::UInt64: return "UINT64";
    case T::Double: return "DOUBLE";
    case T::Vector3d: return "VECTOR3D";
    case T::Vector6d: return "VECTOR6D";
    case T::Vector6Int32: return "VECTOR6INT32";
    case T::Vector6UInt32: return "VECTOR6UINT32";
  }
  throw std::logic_error("rtdeTypeString: no such RtdeFieldType");
}

std::optional<RtdeFieldType> rtdeTypeFromString(std::string_view s) {
  for (auto t : {T::Bool, T::UInt8, T::Int32, T::UInt32, T::UInt64, T::Double, T::Vector3d,
                 T::Vector6d, T::Vector6Int32, T::Vector6UInt32}) {
    if (rtdeTypeString(t) == s) return t;
  }
  return std::nullopt;
}

std::size_t rtdeTypeSize(RtdeFieldType type) {
  switch (type) {
    case T::Bool:
    case T::UInt8: return 1;
    case T::Int32:
    case T::UInt32: return 4;
    case T::UInt64:
    case T::Double: return 8;
    case T::Vector3d: return 24;
    case T::Vector6d: return 48;
    case T::Vector6Int32:
    case T::Vector6UInt32: return 24;
  }
  throw std::logic_error("rtdeTypeSize: no such RtdeFieldType");
}

RtdeValue rtdeDefaultValue(RtdeFieldType type) {
  switch (type) {
    case T::Bool: return false;
    case T::UInt8: return std::uint8_t{0};
    case T::Int32: return std::int32_t{0};
    case T::UInt32: return std::uint32_t{0};
    case T::UInt64: return std::uint64_t{0};
    case T::Double: return 0.0;
    case T::Vector3d: return std::array<double, 3>{};
    case T::Vector6d: return std::array<double, 6>{};
    case T::Vector6Int32: return std::array<std::int32_t, 6>{};
    case T::Vector6UInt32: return std::array<std::uint32_t, 6>{};
  }
  throw std::logic_error("rtdeDefaultValue: no such RtdeFieldType");
}

RtdeFieldType rtdeValueType(const RtdeValue& v) { return static_cast<RtdeFieldType>(v.index()); }

std::optional<RtdeFieldType> rtdeOutputFieldType(std::string_view name) {
  if (auto t = lookup(kOutputs, name)) return t;
  return registers(name, "output");
}

std::optional<RtdeFieldType> rtdeInputFieldType(std::string_view name) {
  if (auto t = lookup(kInputs, name)) return t;
  return registers(name, "input");
}

RtdeRecipe::RtdeRecipe(std::uint8_t id, std::vector<std::string> names,
                       std::vector<RtdeFieldType> types)
    : id_(id) {
  if (names.size() != types.size()) {
    throw std::invalid_argument("RTDE recipe " + std::to_string(id) + ": " +
                                std::to_string(names.size()) + " names but " +
                                std::to_string(types.size()) + " types");
  }
  fields_.reserve(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    checkName(names[i]);
    if (find(names[i])) {
      throw std::invalid_argument("RTDE recipe " + std::to_string(id) + ": field '" + names[i] +
                                  "' twice");
    }
    payload_size_ += rtdeTypeSize(types[i]);
    fields_.push_back({std::move(names[i]), types[i]});
  }
}

RtdeRecipe RtdeRecipe::outputs(std::uint8_t id, std::vector<std::string> names) {
  std::vector<RtdeFieldType> types;
  for (const std::string& n : names) {
    const auto t = rtdeOutputFieldType(n);
    if (!t) throw std::invalid_argument("RTDE output recipe: unknown field '" + n + "'");
    types.push_back(*t);
  }
  return RtdeRecipe(id, std::move(names), std::move(types));
}

RtdeRecipe RtdeRecipe::inputs(std::uint8_t id, std::vector<std::string> names) {
  std::vector<RtdeFieldType> types;
  for (const std::string& n : names) {
    const auto t = rtdeInputFieldType(n);
    if (!t) throw std::invalid_argument("RTDE input recipe: unknown field '" + n + "'");
    types.push_back(*t);
  }
  return RtdeRecipe(id, std::move(names), std::move(types));
}

std::optional<std::size_t> RtdeRecipe::find(std::string_view name) const {
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    if (fields_[i].name == name) return i;
  }
  return std::nullopt;
}

std::vector<std::string> RtdeRecipe::names() const {
  std::vector<std::string> out;
  out.reserve(fields_.size());
  for (const Field& f : fields_) out.push_back(f.name);
  return out;
}

}  // namespace busboy
