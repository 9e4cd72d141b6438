// RTDE field types and recipes. A recipe is the ordered list of fields a setup (O or I) asked for
// and the controller accepted under a recipe id; a data package (U) carries exactly those fields,
// in that order, packed big-endian:
//   BOOL 1 byte (0/1)   UINT8 1   INT32 4   UINT32 4   UINT64 8   DOUBLE 8 (IEEE 754 binary64)
//   VECTOR3D 3x8   VECTOR6D 6x8   VECTOR6INT32 6x4   VECTOR6UINT32 6x4
// Units are the controller's: rad, rad/s, m, m/s, s (timestamp: seconds since controller start).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace busboy {

enum class RtdeFieldType : std::uint8_t {
  Bool,
  UInt8,
  Int32,
  UInt32,
  UInt64,
  Double,
  Vector3d,
  Vector6d,
  Vector6Int32,
  Vector6UInt32,
};

// One field's value in a data package; the alternative's index follows RtdeFieldType's order.
using RtdeValue = std::variant<bool, std::uint8_t, std::int32_t, std::uint32_t, std::uint64_t,
                               double, std::array<double, 3>, std::array<double, 6>,
                               std::array<std::int32_t, 6>, std::array<std::uint32_t, 6>>;

// "VECTOR6D", as the setup replies spell it.
std::string_view rtdeTypeString(RtdeFieldType type);
std::optional<RtdeFieldType> rtdeTypeFromString(std::string_view s);
// Bytes the type takes in a data package.
std::size_t rtdeTypeSize(RtdeFieldType type);
// The value a field of `type` holds before anything is set: zeros, false.
RtdeValue rtdeDefaultValue(RtdeFieldType type);
RtdeFieldType rtdeValueType(const RtdeValue& v);

// The canonical type of a known output or input field (the digest's tables 2.5 and 2.6, which
// follow URCL's data_package.cpp), or nullopt for a name this console does not know. Clients
// (RTDEPY) compare reply types string for string, so the emulator answers with exactly these.
std::optional<RtdeFieldType> rtdeOutputFieldType(std::string_view name);
std::optional<RtdeFieldType> rtdeInputFieldType(std::string_view name);

// An accepted recipe: immutable once made, shared by every data package parsed against it.
class RtdeRecipe {
 public:
  struct Field {
    std::string name;
    RtdeFieldType type;
  };

  // Throws std::invalid_argument naming the field when a name is empty, repeated or contains a
  // comma (it could not be sent in a setup), or when names and types differ in length.
  RtdeRecipe(std::uint8_t id, std::vector<std::string> names, std::vector<RtdeFieldType> types);
  // Types from the known-field tables; throws std::invalid_argument naming an unknown field.
  static RtdeRecipe outputs(std::uint8_t id, std::vector<std::string> names);
  static RtdeRecipe inputs(std::uint8_t id, std::vector<std::string> names);

  RtdeRecipe(const RtdeRecipe&) = default;
  RtdeRecipe(RtdeRecipe&&) = default;
  RtdeRecipe& operator=(const RtdeRecipe&) = default;
  RtdeRecipe& operator=(RtdeRecipe&&) = default;
  ~RtdeRecipe() = default;

  std::uint8_t id() const { return id_; }
  const std::vector<Field>& fields() const { return fields_; }
  std::size_t size() const { return fields_.size(); }
  // Index of the field, or nullopt.
  std::optional<std::size_t> find(std::string_view name) const;
  // Bytes of the fields in a data package (recipe id and header not counted).
  std::size_t payloadSize() const { return payload_size_; }
  std::vector<std::string> names() const;

 private:
  std::uint8_t id_;
  std::vector<Field> fields_;
  std::size_t payload_size_ = 0;
};

using RtdeRecipePtr = std::shared_ptr<const RtdeRecipe>;

}  // namespace busboy
