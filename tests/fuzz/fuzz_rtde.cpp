// Fuzz target: the RTDE byte stream (port 30004, robot_io/rtde/) as RtdeClient receives it: the
// first byte picks the protocol version (bit 0: 1 or 2), the rest is fed to RtdeStreamReader in
// two reads, and every whole package is parsed as what its type letter says, the handshake's
// replies, text messages and data packages against the UR arm's output recipe, or the recipe a
// setup-outputs reply in the stream granted. The packages a client sends are parsed too, as
// busboy's controller emulator parses them (request, setups, start, pause, input data).
// A bug: anything but ProtocolError escaping a parser or the reader, or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "rtde/rtde_control.h"
#include "rtde/rtde_data_package.h"
#include "rtde/rtde_setup.h"
#include "rtde/rtde_stream_reader.h"
#include "rtde/rtde_text_message.h"
#include "ur/ur_connection.h"

namespace {

using namespace busboy;

void parseOne(const Bytes& p, RtdeProtocol protocol, RtdeRecipePtr& output,
              const RtdeRecipePtr& input) {
  switch (static_cast<RtdePackageType>(p[2])) {
    case RtdePackageType::RequestProtocolVersion:
      if (p.size() == 4)
        (void)RtdeRequestProtocolVersionReply::parse(p);
      else
        (void)RtdeRequestProtocolVersion::parse(p);
      break;
    case RtdePackageType::GetUrControlVersion:
      if (p.size() == 3)
        (void)RtdeGetUrControlVersion::parse(p);
      else
        (void)RtdeGetUrControlVersionReply::parse(p);
      break;
    case RtdePackageType::TextMessage: (void)RtdeTextMessage::parse(p, protocol); break;
    case RtdePackageType::SetupOutputs:
      try {
        output = RtdeSetupOutputsReply::parse(p, protocol).recipeFor(urArmOutputs());
      } catch (const ProtocolError&) {
        (void)RtdeSetupOutputs::parse(p, protocol);
      }
      break;
    case RtdePackageType::SetupInputs:
      try {
        (void)RtdeSetupInputsReply::parse(p, protocol).recipeFor(urArmInputs());
      } catch (const ProtocolError&) {
        (void)RtdeSetupInputs::parse(p);
      }
      break;
    case RtdePackageType::DataPackage:
      try {
        const RtdeDataPackage data = RtdeDataPackage::parse(p, output, protocol);
        (void)data.getDouble("timestamp");
        (void)data.getVector6d("actual_q");
        (void)data.getInt32("robot_mode");
      } catch (const ProtocolError&) {
        (void)RtdeDataPackage::parse(p, input, protocol).getDouble("speed_slider_fraction");
      }
      break;
    case RtdePackageType::Start:
      if (p.size() == 3)
        (void)RtdeStart::parse(p);
      else
        (void)RtdeStartReply::parse(p);
      break;
    case RtdePackageType::Pause:
      if (p.size() == 3)
        (void)RtdePause::parse(p);
      else
        (void)RtdePauseReply::parse(p);
      break;
    default: break;  // the client ignores packages of other types
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const RtdeProtocol protocol = (data[0] & 1) != 0 ? RtdeProtocol::V1 : RtdeProtocol::V2;
  const std::span<const std::uint8_t> stream(data + 1, size - 1);
  RtdeRecipePtr output = std::make_shared<const RtdeRecipe>(RtdeRecipe::outputs(1, urArmOutputs()));
  const RtdeRecipePtr input =
      std::make_shared<const RtdeRecipe>(RtdeRecipe::inputs(1, urArmInputs()));
  RtdeStreamReader reader;
  const std::size_t half = stream.size() / 2;
  try {
    for (const std::span<const std::uint8_t> read : {stream.first(half), stream.subspan(half)}) {
      reader.feed(read);
      while (const std::optional<Bytes> p = reader.next()) {
        try {
          parseOne(*p, protocol, output, input);
        } catch (const ProtocolError&) {
          // the client logs it, or drops the connection
        }
      }
    }
  } catch (const ProtocolError&) {
    // the stream went out of step: the client drops the connection
  }
  return 0;
}
