#include "rtde/rtde_data_package.h"

#include <stdexcept>

namespace busboy {
namespace {

constexpr const char* kDataPackage = "RTDE data package";

template <std::size_t N>
std::array<double, N> readDoubles(ByteReader& r, const char* field) {
  std::array<double, N> a{};
  for (double& d : a) d = r.f64(field);
  return a;
}

// Reads one field of `type`. `field` is the recipe's name, so a short package names it.
RtdeValue readValue(ByteReader& r, RtdeFieldType type, const char* field) {
  switch (type) {
    case RtdeFieldType::Bool: {
      const std::uint8_t b = r.u8(field);
      if (b > 1) r.fail(std::string(field) + ": BOOL is " + std::to_string(b) + ", not 0 or 1");
      return b == 1;
    }
    case RtdeFieldType::UInt8: return r.u8(field);
    case RtdeFieldType::Int32: return r.i32(field);
    case RtdeFieldType::UInt32: return r.u32(field);
    case RtdeFieldType::UInt64: return r.u64(field);
    case RtdeFieldType::Double: return r.f64(field);
    case RtdeFieldType::Vector3d: return readDoubles<3>(r, field);
    case RtdeFieldType::Vector6d: return readDoubles<6>(r, field);
    case RtdeFieldType::Vector6Int32: {
      std::array<std::int32_t, 6> a{};
      for (auto& v : a) v = r.i32(field);
      return a;
    }
    case RtdeFieldType::Vector6UInt32: {
      std::array<std::uint32_t, 6> a{};
      for (auto& v : a) v = r.u32(field);
      return a;
    }
  }
  throw std::logic_error("RTDE data package: no such RtdeFieldType");
}

struct Writer {
  ByteWriter& w;
  void operator()(bool v) const { w.u8(v ? 1 : 0); }
  void operator()(std::uint8_t v) const { w.u8(v); }
  void operator()(std::int32_t v) const { w.i32(v); }
  void operator()(std::uint32_t v) const { w.u32(v); }
  void operator()(std::uint64_t v) const { w.u64(v); }
  void operator()(double v) const { w.f64(v); }
  template <std::size_t N>
  void operator()(const std::array<double, N>& a) const {
    for (double d : a) w.f64(d);
  }
  void operator()(const std::array<std::int32_t, 6>& a) const {
    for (auto v : a) w.i32(v);
  }
  void operator()(const std::array<std::uint32_t, 6>& a) const {
    for (auto v : a) w.u32(v);
  }
};

}  // namespace

RtdeDataPackage::RtdeDataPackage(RtdeRecipePtr recipe) : recipe_(std::move(recipe)) {
  if (!recipe_) throw std::invalid_argument("RTDE data package: no recipe");
  values_.reserve(recipe_->size());
  for (const auto& f : recipe_->fields()) values_.push_back(rtdeDefaultValue(f.type));
}

RtdeDataPackage RtdeDataPackage::parse(std::span<const std::uint8_t> bytes, RtdeRecipePtr recipe,
                                       RtdeProtocol protocol) {
  if (!recipe) throw std::invalid_argument("RTDE data package: no recipe");
  ByteReader r = openRtdePackage(bytes, RtdePackageType::DataPackage, kDataPackage);
  if (protocol == RtdeProtocol::V2) {
    const std::uint8_t id = r.u8("recipe id");
    if (id != recipe->id()) {
      r.fail("recipe id: " + std::to_string(id) + ", expected " + std::to_string(recipe->id()));
    }
  }
  RtdeDataPackage p(std::move(recipe), Unfilled{});
  p.values_.reserve(p.recipe_->size());
  for (const auto& f : p.recipe_->fields())
    p.values_.push_back(readValue(r, f.type, f.name.c_str()));
  const auto& fields = p.recipe_->fields();
  const char* last = protocol == RtdeProtocol::V2 ? "recipe id" : "type";
  expectRtdeEnd(r, fields.empty() ? last : fields.back().name.c_str());
  return p;
}

Bytes RtdeDataPackage::serialize(RtdeProtocol protocol) const {
  ByteWriter w = beginRtdePackage(RtdePackageType::DataPackage);
  if (protocol == RtdeProtocol::V2) w.u8(recipe_->id());
  for (const RtdeValue& v : values_) std::visit(Writer{w}, v);
  return finishRtdePackage(w, kDataPackage);
}

void RtdeDataPackage::set(std::string_view name, const RtdeValue& value) {
  RtdeValue& v = values_[indexOf(name)];
  if (v.index() != value.index()) wrongType(name, v, value);
  v = value;
}

std::size_t RtdeDataPackage::indexOf(std::string_view name) const {
  if (const auto i = recipe_->find(name)) return *i;
  throw ProtocolError(std::string(kDataPackage) + ": field '" + std::string(name) +
                      "' is not in recipe " + std::to_string(recipe_->id()));
}

void RtdeDataPackage::wrongType(std::string_view name, const RtdeValue& held,
                                const RtdeValue& asked) const {
  throw ProtocolError(std::string(kDataPackage) + ": field '" + std::string(name) + "' is " +
                      std::string(rtdeTypeString(rtdeValueType(held))) + ", not " +
                      std::string(rtdeTypeString(rtdeValueType(asked))));
}

}  // namespace busboy
