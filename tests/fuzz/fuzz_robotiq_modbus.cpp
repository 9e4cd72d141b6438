// Fuzz target: Robotiq 2F-85 Modbus RTU frames (robotiq/robotiq_modbus.h): a reply to the action
// write and to the status read as the client decodes them, and a request as busboy's emulated
// gripper decodes it from its serial line. The first byte is the settings: bit 0 recomputes the
// frame's CRC (so that mutations get past the CRC check), bit 1 the read's function (0x03 or
// 0x04), bits 2-3 the register count (1 to 3); the rest is the frame.
// A bug: anything but ProtocolError escaping a decoder, or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <span>

#include "robotiq/robotiq_modbus.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace busboy;
  if (size == 0) return 0;
  const std::uint8_t settings = data[0];
  Bytes frame(data + 1, data + size);
  if ((settings & 1) != 0 && frame.size() >= 2) {
    const std::uint16_t crc = crc16Modbus(std::span(frame).first(frame.size() - 2));
    frame[frame.size() - 2] = static_cast<std::uint8_t>(crc & 0xFF);
    frame[frame.size() - 1] = static_cast<std::uint8_t>(crc >> 8);
  }
  const ModbusFunction function = (settings & 2) != 0 ? ModbusFunction::ReadHoldingRegisters
                                                      : ModbusFunction::ReadInputRegisters;
  const auto count = static_cast<std::uint16_t>(1 + ((settings >> 2) & 3) % 3);
  try {
    decodeActionRequestReply(frame);
  } catch (const ProtocolError&) {
  }
  try {
    (void)decodeStatusReply(frame, count, function);
  } catch (const ProtocolError&) {
  }
  try {
    const ModbusRequest request = decodeRequest(frame);
    if (request.function == ModbusFunction::WriteMultipleRegisters &&
        request.values.size() == kRobotiqRegisterCount) {
      (void)decodeActionRegisters({request.values[0], request.values[1], request.values[2]});
    }
  } catch (const ProtocolError&) {  // ModbusRequestRefused too
  }
  return 0;
}
