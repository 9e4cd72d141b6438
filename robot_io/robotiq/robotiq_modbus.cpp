#include "robotiq/robotiq_modbus.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace busboy {
namespace {

std::string hex16(std::uint16_t v) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%04X", v);
  return b;
}

std::string hex8(std::uint8_t v) {
  char b[8];
  std::snprintf(b, sizeof b, "0x%02X", v);
  return b;
}

std::string functionName(std::uint8_t function) {
  switch (function) {
    case 0x03: return "read holding registers";
    case 0x04: return "read input registers";
    case 0x10: return "write multiple registers";
    default: return "function " + hex8(function);
  }
}

std::string exceptionName(std::uint8_t code) {
  switch (code) {
    case 0x01: return "illegal function";
    case 0x02: return "illegal data address";
    case 0x03: return "illegal data value";
    case 0x04: return "server device failure";
    default: return "exception code " + hex8(code);
  }
}

void appendCrc(ByteWriter& w) {
  const auto crc = crc16Modbus(w.bytes());
  w.u8(static_cast<std::uint8_t>(crc & 0xFF));  // low byte first, unlike the registers
  w.u8(static_cast<std::uint8_t>(crc >> 8));
}

std::uint16_t receivedCrc(std::span<const std::uint8_t> frame) {
  return static_cast<std::uint16_t>(frame[frame.size() - 2] | (frame[frame.size() - 1] << 8));
}

bool crcMatches(std::span<const std::uint8_t> frame) {
  return receivedCrc(frame) == crc16Modbus(frame.first(frame.size() - 2));
}

[[noreturn]] void refuse(const std::string& what, std::span<const std::uint8_t> frame,
                         const std::string& why) {
  throw ProtocolError(what + ": " + why + " in [" + hex(frame) + "]");
}

// The checks every reply shares, in the order that names the real cause: a corrupt frame shows
// as a bad CRC before its slave or function can be trusted.
void checkReply(std::span<const std::uint8_t> frame, const std::string& what, std::uint8_t slave,
                std::uint8_t function, std::size_t length) {
  if (frame.size() < kModbusExceptionLength) {
    refuse(what, frame, std::to_string(frame.size()) + " bytes, too short for a reply");
  }
  if (!crcMatches(frame)) {
    refuse(what, frame,
           "bad CRC: received " + hex16(receivedCrc(frame)) + ", computed " +
               hex16(crc16Modbus(frame.first(frame.size() - 2))));
  }
  if (frame[0] != slave)
    refuse(what, frame, "from slave " + hex8(frame[0]) + ", expected " + hex8(slave));
  if (frame[1] == (function | 0x80)) {
    if (frame.size() != kModbusExceptionLength) {
      refuse(what, frame,
             "exception reply of " + std::to_string(frame.size()) + " bytes, expected 5");
    }
    refuse(what, frame, "exception " + hex8(frame[2]) + " (" + exceptionName(frame[2]) + ")");
  }
  if (frame[1] != function) {
    refuse(what, frame, "function " + hex8(frame[1]) + ", expected " + hex8(function));
  }
  if (frame.size() != length) {
    refuse(what, frame,
           std::to_string(frame.size()) + " bytes, expected " + std::to_string(length));
  }
}

std::uint8_t bit(bool b, int at) { return static_cast<std::uint8_t>((b ? 1 : 0) << at); }
std::uint16_t reg(std::uint8_t high, std::uint8_t low) {
  return static_cast<std::uint16_t>((high << 8) | low);
}
std::uint8_t high(std::uint16_t r) { return static_cast<std::uint8_t>(r >> 8); }
std::uint8_t low(std::uint16_t r) { return static_cast<std::uint8_t>(r & 0xFF); }

bool isRead(std::uint8_t function) { return function == 0x03 || function == 0x04; }

}  // namespace

std::uint16_t crc16Modbus(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0xFFFF;
  for (const auto b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i)
      crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0xA001)
                      : static_cast<std::uint16_t>(crc >> 1);
  }
  return crc;
}

RobotiqRegisters encodeActionRegisters(const RobotiqActionRequest& r) {
  const auto action =
      static_cast<std::uint8_t>(bit(r.activate, 0) | bit(r.go_to, 3) | bit(r.auto_release, 4) |
                                bit(r.auto_release_direction, 5));
  return {reg(action, 0), reg(0, r.position), reg(r.speed, r.force)};
}

RobotiqActionRequest decodeActionRegisters(const RobotiqRegisters& registers) {
  const auto action = high(registers[0]);
  RobotiqActionRequest r;
  r.activate = (action & 0x01) != 0;
  r.go_to = (action & 0x08) != 0;
  r.auto_release = (action & 0x10) != 0;
  r.auto_release_direction = (action & 0x20) != 0;
  r.position = low(registers[1]);
  r.speed = high(registers[2]);
  r.force = low(registers[2]);
  return r;
}

RobotiqRegisters encodeStatusRegisters(const RobotiqStatus& s) {
  const auto status = static_cast<std::uint8_t>(bit(s.activated, 0) | bit(s.go_to, 3) |
                                                ((static_cast<unsigned>(s.activation) & 3U) << 4) |
                                                ((objectStatusCode(s.object) & 3U) << 6));
  return {reg(status, 0), reg(static_cast<std::uint8_t>(s.fault & 0x0F), s.requested_position),
          reg(s.position, s.current)};
}

RobotiqStatus decodeStatusRegisters(std::span<const std::uint16_t> registers) {
  if (registers.empty() || registers.size() > kRobotiqRegisterCount) {
    throw std::invalid_argument("Robotiq status: " + std::to_string(registers.size()) +
                                " registers, expected 1..3");
  }
  const auto status = high(registers[0]);
  RobotiqStatus s;
  s.activated = (status & 0x01) != 0;
  s.go_to = (status & 0x08) != 0;
  s.activation = static_cast<RobotiqActivation>((status >> 4) & 3);
  s.object = objectStatusFromCode(static_cast<std::uint8_t>((status >> 6) & 3));
  if (registers.size() > 1) {
    s.fault = static_cast<std::uint8_t>(high(registers[1]) &
                                        0x0F);  // the high nibble (kFLT) is unverified
    s.requested_position = low(registers[1]);
  }
  if (registers.size() > 2) {
    s.position = high(registers[2]);
    s.current = low(registers[2]);
  }
  return s;
}

// ---- client side ----------------------------------------------------------------------------

Bytes encodeActionRequestFrame(const RobotiqActionRequest& request, std::uint8_t slave) {
  ByteWriter w;
  w.u8(slave);
  w.u8(static_cast<std::uint8_t>(ModbusFunction::WriteMultipleRegisters));
  w.u16(kRobotiqActionRegister);
  w.u16(kRobotiqRegisterCount);
  w.u8(2 * kRobotiqRegisterCount);
  for (const auto r : encodeActionRegisters(request)) w.u16(r);
  appendCrc(w);
  return w.take();
}

Bytes encodeStatusRequestFrame(std::uint16_t count, ModbusFunction function, std::uint8_t slave) {
  if (count < 1 || count > kRobotiqRegisterCount) {
    throw std::invalid_argument("Robotiq status request: count " + std::to_string(count) +
                                " is not 1..3");
  }
  if (!isRead(static_cast<std::uint8_t>(function))) {
    throw std::invalid_argument(
        "Robotiq status request: " + functionName(static_cast<std::uint8_t>(function)) +
        " does not read registers");
  }
  ByteWriter w;
  w.u8(slave);
  w.u8(static_cast<std::uint8_t>(function));
  w.u16(kRobotiqStatusRegister);
  w.u16(count);
  appendCrc(w);
  return w.take();
}

std::size_t replyLength(ModbusFunction function, std::uint16_t count) {
  return function == ModbusFunction::WriteMultipleRegisters ? 8 : 5 + 2 * std::size_t{count};
}

void decodeActionRequestReply(std::span<const std::uint8_t> frame, std::uint8_t slave) {
  const std::string what =
      "Robotiq Modbus reply to write multiple registers " + hex16(kRobotiqActionRegister) + " x3";
  checkReply(frame, what, slave, static_cast<std::uint8_t>(ModbusFunction::WriteMultipleRegisters),
             replyLength(ModbusFunction::WriteMultipleRegisters, kRobotiqRegisterCount));
  ByteReader r(frame.first(frame.size() - 2), what);
  r.u8("slave");
  r.u8("function");
  const auto address = r.u16("address");
  const auto count = r.u16("count");
  if (address != kRobotiqActionRegister || count != kRobotiqRegisterCount) {
    refuse(what, frame, "echoes address " + hex16(address) + " count " + std::to_string(count));
  }
}

RobotiqStatus decodeStatusReply(std::span<const std::uint8_t> frame, std::uint16_t count,
                                ModbusFunction function, std::uint8_t slave) {
  const auto fn = static_cast<std::uint8_t>(function);
  if (count < 1 || count > kRobotiqRegisterCount || !isRead(fn)) {
    throw std::invalid_argument("Robotiq status reply: cannot decode " + functionName(fn) + " of " +
                                std::to_string(count) + " registers");
  }
  const std::string what = "Robotiq Modbus reply to " + functionName(fn) + " " +
                           hex16(kRobotiqStatusRegister) + " x" + std::to_string(count);
  checkReply(frame, what, slave, fn, replyLength(function, count));
  ByteReader r(frame.first(frame.size() - 2), what);
  r.u8("slave");
  r.u8("function");
  const auto bytes = r.u8("byte count");
  if (bytes != 2 * count)
    refuse(what, frame,
           "byte count " + std::to_string(bytes) + ", expected " + std::to_string(2 * count));
  std::vector<std::uint16_t> registers;
  for (std::uint16_t i = 0; i < count; ++i) registers.push_back(r.u16("register"));
  r.expectEnd();
  return decodeStatusRegisters(registers);
}

// ---- server side ----------------------------------------------------------------------------

ModbusRequest decodeRequest(std::span<const std::uint8_t> frame) {
  const std::string what = "Modbus request";
  if (frame.size() < 8)
    refuse(what, frame, std::to_string(frame.size()) + " bytes, too short for a request");
  if (!crcMatches(frame)) {
    refuse(what, frame,
           "bad CRC: received " + hex16(receivedCrc(frame)) + ", computed " +
               hex16(crc16Modbus(frame.first(frame.size() - 2))));
  }
  ByteReader r(frame.first(frame.size() - 2), what);
  ModbusRequest q;
  q.slave = r.u8("slave");
  const auto fn = r.u8("function");
  const auto refused = [&](ModbusException code, const std::string& why) {
    throw ModbusRequestRefused(
        what + " (" + functionName(fn) + "): " + why + " in [" + hex(frame) + "]", q.slave, fn,
        code);
  };
  if (!isRead(fn) && fn != static_cast<std::uint8_t>(ModbusFunction::WriteMultipleRegisters)) {
    refused(ModbusException::IllegalFunction, "function not supported");
  }
  q.function = static_cast<ModbusFunction>(fn);
  q.address = r.u16("address");
  q.count = r.u16("count");
  if (isRead(fn)) {
    r.expectEnd();
    if (q.count < 1 || q.count > 125)
      refused(ModbusException::IllegalDataValue, "count " + std::to_string(q.count));
    return q;
  }
  const auto bytes = r.u8("byte count");
  if (bytes != r.left()) {
    refuse(
        what, frame,
        "byte count " + std::to_string(bytes) + ", " + std::to_string(r.left()) + " bytes follow");
  }
  if (q.count < 1 || q.count > 123 || bytes != 2 * q.count) {
    refused(ModbusException::IllegalDataValue,
            "count " + std::to_string(q.count) + " with byte count " + std::to_string(bytes));
  }
  for (std::uint16_t i = 0; i < q.count; ++i) q.values.push_back(r.u16("register"));
  return q;
}

Bytes encodeWriteReply(std::uint8_t slave, std::uint16_t address, std::uint16_t count) {
  ByteWriter w;
  w.u8(slave);
  w.u8(static_cast<std::uint8_t>(ModbusFunction::WriteMultipleRegisters));
  w.u16(address);
  w.u16(count);
  appendCrc(w);
  return w.take();
}

Bytes encodeReadReply(std::uint8_t slave, ModbusFunction function,
                      std::span<const std::uint16_t> registers) {
  if (!isRead(static_cast<std::uint8_t>(function)) || registers.empty() || registers.size() > 125) {
    throw std::invalid_argument(
        "Modbus read reply: " + functionName(static_cast<std::uint8_t>(function)) + " of " +
        std::to_string(registers.size()) + " registers");
  }
  ByteWriter w;
  w.u8(slave);
  w.u8(static_cast<std::uint8_t>(function));
  w.u8(static_cast<std::uint8_t>(2 * registers.size()));
  for (const auto v : registers) w.u16(v);
  appendCrc(w);
  return w.take();
}

Bytes encodeExceptionReply(std::uint8_t slave, std::uint8_t function, ModbusException code) {
  ByteWriter w;
  w.u8(slave);
  w.u8(static_cast<std::uint8_t>(function | 0x80));
  w.u8(static_cast<std::uint8_t>(code));
  appendCrc(w);
  return w.take();
}

}  // namespace busboy
