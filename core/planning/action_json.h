// Actions as JSON, so a logged decision can be drawn again (the console's replay): every field of
// every primitive, points in the table frame (m), angles in rad, written with full precision so a
// round trip gives back the same action, bit for bit.
//
//   {"type": "grasp", "targets": ["cup-1"], "pose": {"point": [x, y, z], "theta": t}}
//   {"type": "pull", "moved", "toward", "start": [x, y, z], "theta_start", "end", "theta_end",
//    "displacement": [dx, dy]}
//   {"type": "stack", "moved", "onto", "pick": pose, "place": [x, y, z], "theta_place"}
//   {"type": "pull-grasp", "pull": {...}, "grasp": {...}}, {"type": "stack-grasp", "stack",
//   "grasp"}
#pragma once

#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

#include "planning/action.h"

namespace busboy {

class ActionJsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

nlohmann::json actionToJson(const Action& action);
// Throws ActionJsonError naming `source` and the field that is missing or wrong.
Action actionFromJson(const nlohmann::json& json, std::string_view source);

}  // namespace busboy
