// RTDE data package (U), both directions: robot to client carries the output recipe's fields,
// client to robot the fields of one input recipe.
//   protocol 2: size u16 | 'U' | uint8 recipe id | fields in recipe order, packed big-endian
//   protocol 1: size u16 | 'U' | fields (no recipe id)
// Field sizes and units are in rtde_recipe.h. Example: recipe 1 = timestamp,actual_q gives
//   00 3C 55 01 + 8 bytes timestamp + 48 bytes actual_q (60 bytes).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "byte_io.h"
#include "rtde/rtde_package.h"
#include "rtde/rtde_recipe.h"

namespace busboy {

class RtdeDataPackage {
 public:
  // Every field at its type's default (zeros, false); `recipe` must not be null.
  explicit RtdeDataPackage(RtdeRecipePtr recipe);

  RtdeDataPackage(const RtdeDataPackage&) = default;
  RtdeDataPackage(RtdeDataPackage&&) = default;
  RtdeDataPackage& operator=(const RtdeDataPackage&) = default;
  RtdeDataPackage& operator=(RtdeDataPackage&&) = default;
  ~RtdeDataPackage() = default;

  // Parses a whole U package against `recipe`: a different recipe id, or a payload longer or
  // shorter than the recipe's fields, is a ProtocolError naming the field where it went wrong.
  static RtdeDataPackage parse(std::span<const std::uint8_t> bytes, RtdeRecipePtr recipe,
                               RtdeProtocol protocol = RtdeProtocol::V2);
  Bytes serialize(RtdeProtocol protocol = RtdeProtocol::V2) const;

  const RtdeRecipe& recipe() const { return *recipe_; }
  const std::vector<RtdeValue>& values() const { return values_; }

  // The field's value; throws ProtocolError naming the field when the recipe lacks it or it holds
  // another type than T (T is one of RtdeValue's alternatives).
  template <class T>
  const T& get(std::string_view name) const {
    const RtdeValue& v = values_[indexOf(name)];
    if (const T* p = std::get_if<T>(&v)) return *p;
    wrongType(name, v, RtdeValue(T{}));
  }
  bool getBool(std::string_view name) const { return get<bool>(name); }
  std::uint8_t getUInt8(std::string_view name) const { return get<std::uint8_t>(name); }
  std::int32_t getInt32(std::string_view name) const { return get<std::int32_t>(name); }
  std::uint32_t getUInt32(std::string_view name) const { return get<std::uint32_t>(name); }
  std::uint64_t getUInt64(std::string_view name) const { return get<std::uint64_t>(name); }
  double getDouble(std::string_view name) const { return get<double>(name); }
  const std::array<double, 3>& getVector3d(std::string_view name) const {
    return get<std::array<double, 3>>(name);
  }
  const std::array<double, 6>& getVector6d(std::string_view name) const {
    return get<std::array<double, 6>>(name);
  }

  // Sets a field (for input packages); the same checks as get.
  void set(std::string_view name, const RtdeValue& value);

 private:
  struct Unfilled {};
  // For parse, which fills the values itself.
  RtdeDataPackage(RtdeRecipePtr recipe, Unfilled) : recipe_(std::move(recipe)) {}
  std::size_t indexOf(std::string_view name) const;
  [[noreturn]] void wrongType(std::string_view name, const RtdeValue& held,
                              const RtdeValue& asked) const;

  RtdeRecipePtr recipe_;
  std::vector<RtdeValue> values_;
};

}  // namespace busboy
