// Fuzz target: the primary interface's byte stream (port 30001, primary/primary_packages.h) as
// PrimaryClient reads it: split by PrimaryStream, each package parsed by its type (robot state,
// version and key messages), the rest skipped.
// A bug: anything but ProtocolError escaping the stream or a parser, or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "primary/primary_packages.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace busboy;
  PrimaryStream stream;
  stream.feed(Bytes(data, data + size));
  try {
    while (const std::optional<Bytes> p = stream.next()) {
      try {
        const std::uint8_t type = (*p)[4];
        if (type == kPrimaryRobotState) {
          (void)parseRobotState(*p);
        } else if (type == kPrimaryRobotMessage) {
          const std::uint8_t message = robotMessageType(*p);
          if (message == 3) (void)parseVersion(*p);
          if (message == 7) (void)parseKey(*p);
        }
      } catch (const ProtocolError&) {
        // the client counts it and goes on with the next package
      }
    }
  } catch (const ProtocolError&) {
    // a size the stream cannot honour: the client drops the connection
  }
  return 0;
}
