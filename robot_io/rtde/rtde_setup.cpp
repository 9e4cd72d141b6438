#include "rtde/rtde_setup.h"

#include <cmath>
#include <memory>

namespace busboy {
namespace {

using PT = RtdePackageType;

constexpr const char* kSetupOutputs = "RTDE setup outputs";
constexpr const char* kSetupInputs = "RTDE setup inputs";
constexpr const char* kSetupOutputsReply = "RTDE setup outputs reply";
constexpr const char* kSetupInputsReply = "RTDE setup inputs reply";

void writeNames(ByteWriter& w, const std::vector<std::string>& names, const char* what) {
  if (names.empty()) throw ProtocolError(std::string(what) + ": names: none");
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty() || names[i].find(',') != std::string::npos) {
      throw ProtocolError(std::string(what) + ": names: '" + names[i] + "' (number " +
                          std::to_string(i + 1) + ") is empty or holds a comma");
    }
    if (i > 0) w.u8(',');
    w.text(names[i]);
  }
}

// Splits the rest of the package at commas; an empty list or an empty element is corrupt.
std::vector<std::string> readList(ByteReader& r, const char* field) {
  const std::size_t start = r.offset();
  const std::string all = r.rest(field);
  if (all.empty()) r.fail(std::string(field) + ": none");
  std::vector<std::string> out;
  std::size_t from = 0;
  while (true) {
    const std::size_t comma = all.find(',', from);
    std::string item =
        all.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    if (item.empty()) {
      r.fail(std::string(field) + ": item " + std::to_string(out.size() + 1) + " of '" + all +
             "' (from byte " + std::to_string(start) + ") is empty");
    }
    out.push_back(std::move(item));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  return out;
}

RtdeSetupReply parseReply(std::span<const std::uint8_t> bytes, PT type, RtdeProtocol protocol,
                          const char* what) {
  ByteReader r = openRtdePackage(bytes, type, what);
  RtdeSetupReply reply;
  if (protocol == RtdeProtocol::V2) reply.recipe_id = r.u8("recipe id");
  const std::vector<std::string> items = readList(r, "types");
  for (const std::string& s : items) {
    if (s == "NOT_FOUND") {
      reply.types.push_back(RtdeSetupSlot::notFound());
    } else if (s == "IN_USE") {
      reply.types.push_back(RtdeSetupSlot::inUse());
    } else if (const auto t = rtdeTypeFromString(s)) {
      reply.types.push_back(RtdeSetupSlot::of(*t));
    } else {
      r.fail("types: '" + s + "' is no RTDE type");
    }
  }
  return reply;
}

Bytes writeReply(const RtdeSetupReply& reply, PT type, RtdeProtocol protocol, const char* what) {
  ByteWriter w = beginRtdePackage(type);
  if (protocol == RtdeProtocol::V2) w.u8(reply.recipe_id);
  if (reply.types.empty()) throw ProtocolError(std::string(what) + ": types: none");
  for (std::size_t i = 0; i < reply.types.size(); ++i) {
    if (i > 0) w.u8(',');
    w.text(reply.types[i].text());
  }
  return finishRtdePackage(w, what);
}

}  // namespace

Bytes RtdeSetupOutputs::serialize(RtdeProtocol protocol) const {
  ByteWriter w = beginRtdePackage(PT::SetupOutputs);
  if (protocol == RtdeProtocol::V2) w.f64(frequency);
  writeNames(w, names, kSetupOutputs);
  return finishRtdePackage(w, kSetupOutputs);
}

RtdeSetupOutputs RtdeSetupOutputs::parse(std::span<const std::uint8_t> bytes,
                                         RtdeProtocol protocol) {
  ByteReader r = openRtdePackage(bytes, PT::SetupOutputs, kSetupOutputs);
  RtdeSetupOutputs p;
  if (protocol == RtdeProtocol::V2) {
    p.frequency = r.f64("frequency");
    if (!std::isfinite(p.frequency) || p.frequency <= 0.0) {
      r.fail("frequency: " + std::to_string(p.frequency) + " Hz is not a rate");
    }
  }
  p.names = readList(r, "names");
  return p;
}

Bytes RtdeSetupInputs::serialize() const {
  ByteWriter w = beginRtdePackage(PT::SetupInputs);
  writeNames(w, names, kSetupInputs);
  return finishRtdePackage(w, kSetupInputs);
}

RtdeSetupInputs RtdeSetupInputs::parse(std::span<const std::uint8_t> bytes) {
  ByteReader r = openRtdePackage(bytes, PT::SetupInputs, kSetupInputs);
  RtdeSetupInputs p;
  p.names = readList(r, "names");
  return p;
}

std::string_view RtdeSetupSlot::text() const {
  switch (status) {
    case Status::Ok: return rtdeTypeString(type);
    case Status::NotFound: return "NOT_FOUND";
    case Status::InUse: return "IN_USE";
  }
  return "?";
}

bool RtdeSetupReply::accepted(RtdeProtocol protocol) const {
  if (protocol == RtdeProtocol::V2 && recipe_id == 0) return false;
  for (const RtdeSetupSlot& s : types) {
    if (s.status != RtdeSetupSlot::Status::Ok) return false;
  }
  return !types.empty();
}

RtdeRecipePtr RtdeSetupReply::recipeFor(const std::vector<std::string>& names) const {
  const std::string what = "RTDE setup reply for recipe " + std::to_string(recipe_id);
  if (names.size() != types.size()) {
    throw ProtocolError(what + ": " + std::to_string(types.size()) + " types for " +
                        std::to_string(names.size()) + " names");
  }
  std::vector<RtdeFieldType> t;
  t.reserve(types.size());
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (types[i].status != RtdeSetupSlot::Status::Ok) {
      throw ProtocolError(what + ": field '" + names[i] + "' is " + std::string(types[i].text()));
    }
    t.push_back(types[i].type);
  }
  try {
    return std::make_shared<const RtdeRecipe>(recipe_id, names, std::move(t));
  } catch (const std::invalid_argument& e) {
    throw ProtocolError(what + ": " + e.what());
  }
}

Bytes RtdeSetupOutputsReply::serialize(RtdeProtocol protocol) const {
  return writeReply(*this, PT::SetupOutputs, protocol, kSetupOutputsReply);
}

RtdeSetupOutputsReply RtdeSetupOutputsReply::parse(std::span<const std::uint8_t> bytes,
                                                   RtdeProtocol protocol) {
  return {parseReply(bytes, PT::SetupOutputs, protocol, kSetupOutputsReply)};
}

Bytes RtdeSetupInputsReply::serialize(RtdeProtocol protocol) const {
  return writeReply(*this, PT::SetupInputs, protocol, kSetupInputsReply);
}

RtdeSetupInputsReply RtdeSetupInputsReply::parse(std::span<const std::uint8_t> bytes,
                                                 RtdeProtocol protocol) {
  return {parseReply(bytes, PT::SetupInputs, protocol, kSetupInputsReply)};
}

}  // namespace busboy
