// RTDE recipe setup packages (O for outputs, I for inputs) and their replies. Layouts:
//   setup outputs, protocol 2   size u16 | 'O' | float64 frequency (Hz) | names, comma-separated
//   setup outputs, protocol 1   size u16 | 'O' | names                  (no frequency)
//   setup inputs                size u16 | 'I' | names, comma-separated
//   reply, protocol 2           size u16 | 'O' or 'I' | uint8 recipe id | types, comma-separated
//   reply, protocol 1           size u16 | 'O' or 'I' | types           (no recipe id)
// Names and types have no terminator. A reply lists one type per requested name, in request
// order; NOT_FOUND takes the slot of a name the controller does not know (output setups, recipe
// id 0), IN_USE the slot of an input another client or a fieldbus owns (input setups, id 0).
// Both markers are recognised in both replies, since a controller may send either.
// Examples: 00 1D 4F 40 7F 40 00 00 00 00 00 "actual_q,actual_qd" (500 Hz),
//           00 13 4F 01 "DOUBLE,VECTOR6D", 00 2A 49 "speed_slider_mask,speed_slider_fraction".
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "byte_io.h"
#include "rtde/rtde_package.h"
#include "rtde/rtde_recipe.h"

namespace busboy {

struct RtdeSetupOutputs {
  double frequency = 125.0;  // Hz; 125 on CB3, up to 500 on e-Series; not sent in protocol 1
  std::vector<std::string> names;
  // Throws ProtocolError when there are no names or a name is empty or holds a comma.
  Bytes serialize(RtdeProtocol protocol = RtdeProtocol::V2) const;
  // Also refuses a frequency that is not a finite positive number, and empty names.
  static RtdeSetupOutputs parse(std::span<const std::uint8_t> bytes,
                                RtdeProtocol protocol = RtdeProtocol::V2);
};

struct RtdeSetupInputs {
  std::vector<std::string> names;
  Bytes serialize() const;
  static RtdeSetupInputs parse(std::span<const std::uint8_t> bytes);
};

// One slot of a setup reply: a field type, or the reason the controller refused the name.
struct RtdeSetupSlot {
  enum class Status : std::uint8_t { Ok, NotFound, InUse };
  Status status = Status::Ok;
  RtdeFieldType type = RtdeFieldType::Bool;  // meaningful only when status is Ok

  static RtdeSetupSlot of(RtdeFieldType t) { return {Status::Ok, t}; }
  static RtdeSetupSlot notFound() { return {Status::NotFound, RtdeFieldType::Bool}; }
  static RtdeSetupSlot inUse() { return {Status::InUse, RtdeFieldType::Bool}; }
  // "VECTOR6D", "NOT_FOUND" or "IN_USE", as sent.
  std::string_view text() const;
  bool operator==(const RtdeSetupSlot&) const = default;
};

struct RtdeSetupReply {
  std::uint8_t recipe_id = 0;  // 0 when refused; not sent in protocol 1
  std::vector<RtdeSetupSlot> types;

  // Recipe id not 0 (protocol 2) and every slot a type.
  bool accepted(RtdeProtocol protocol = RtdeProtocol::V2) const;
  // The recipe this reply grants for the requested names. Throws ProtocolError naming the field
  // that came back NOT_FOUND or IN_USE, or when the counts differ.
  RtdeRecipePtr recipeFor(const std::vector<std::string>& names) const;
};

struct RtdeSetupOutputsReply : RtdeSetupReply {
  Bytes serialize(RtdeProtocol protocol = RtdeProtocol::V2) const;
  static RtdeSetupOutputsReply parse(std::span<const std::uint8_t> bytes,
                                     RtdeProtocol protocol = RtdeProtocol::V2);
};

struct RtdeSetupInputsReply : RtdeSetupReply {
  Bytes serialize(RtdeProtocol protocol = RtdeProtocol::V2) const;
  static RtdeSetupInputsReply parse(std::span<const std::uint8_t> bytes,
                                    RtdeProtocol protocol = RtdeProtocol::V2);
};

}  // namespace busboy
