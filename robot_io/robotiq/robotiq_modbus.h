// The Robotiq 2F-85 over Modbus RTU (RS-485, 115200 8N1, slave 0x09; digest 6.2, the 2F-85
// manual's register pages and examples, RQROS comModbusRtu.py / baseRobotiq2FGripper.py).
// Frames are slave id, function, data, CRC-16/MODBUS; registers are big-endian, the CRC goes
// low byte first. Client side: the write of the three action request registers (function 0x10)
// and the read of the status registers (0x04, or 0x03 as older manuals and RQROS use) with its
// reply decoded. Server side, for the emulator: a request decoded and replies encoded. Frames
// only: no serial port here. Positions, speeds and forces are device counts 0..255.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "byte_io.h"
#include "robotiq/robotiq_status.h"

namespace busboy {

inline constexpr std::uint8_t kRobotiqSlaveId = 0x09;
inline constexpr std::uint16_t kRobotiqActionRegister = 0x03E8;  // first robot-output register
inline constexpr std::uint16_t kRobotiqStatusRegister = 0x07D0;  // first robot-input register
inline constexpr std::uint16_t kRobotiqRegisterCount = 3;        // each block is 3 registers

enum class ModbusFunction : std::uint8_t {
  ReadHoldingRegisters = 0x03,
  ReadInputRegisters = 0x04,
  WriteMultipleRegisters = 0x10,
};

enum class ModbusException : std::uint8_t {
  IllegalFunction = 0x01,
  IllegalDataAddress = 0x02,
  IllegalDataValue = 0x03,
  ServerDeviceFailure = 0x04,
};

// CRC-16/MODBUS: init 0xFFFF, reflected polynomial 0xA001, no final xor.
std::uint16_t crc16Modbus(std::span<const std::uint8_t> bytes);

// The action request registers 0x03E8..0x03EA.
struct RobotiqActionRequest {
  bool activate = false;                // rACT: 0 resets (and clears a fault), 1 activates
  bool go_to = false;                   // rGTO: move to the requested position
  bool auto_release = false;            // rATR: automatic release (emergency)
  bool auto_release_direction = false;  // rARD: polarity unverified (digest 6.2)
  std::uint8_t position = 0;            // rPR: 0 open .. 255 closed
  std::uint8_t speed = 0;               // rSP: 0 slowest .. 255 fastest
  std::uint8_t force = 0;               // rFR: 0 least .. 255 most
  bool operator==(const RobotiqActionRequest&) const = default;
};

using RobotiqRegisters = std::array<std::uint16_t, kRobotiqRegisterCount>;

RobotiqRegisters encodeActionRegisters(const RobotiqActionRequest& request);
// Reserved bits are ignored, as the gripper does.
RobotiqActionRequest decodeActionRegisters(const RobotiqRegisters& registers);
RobotiqRegisters encodeStatusRegisters(const RobotiqStatus& status);
// 1 to 3 registers from 0x07D0 (activation is polled with one); fields of registers not read
// stay 0. Throws std::invalid_argument for none or more than 3.
RobotiqStatus decodeStatusRegisters(std::span<const std::uint16_t> registers);

// ---- client side ----------------------------------------------------------------------------

// 09 10 03 E8 00 03 06 <6 bytes> CRC: the three action request registers.
Bytes encodeActionRequestFrame(const RobotiqActionRequest& request,
                               std::uint8_t slave = kRobotiqSlaveId);
// 09 <fn> 07 D0 00 <count> CRC. Throws std::invalid_argument for a count outside 1..3 or a
// function other than 0x03 / 0x04.
Bytes encodeStatusRequestFrame(std::uint16_t count = kRobotiqRegisterCount,
                               ModbusFunction function = ModbusFunction::ReadInputRegisters,
                               std::uint8_t slave = kRobotiqSlaveId);
// The length of the reply a serial reader waits for (an exception reply is 5 bytes, told by
// bit 7 of the function byte).
std::size_t replyLength(ModbusFunction function, std::uint16_t count);
inline constexpr std::size_t kModbusExceptionLength = 5;

// Each throws ProtocolError naming the frame and what is wrong, checked in this order: too
// short, bad CRC, another slave, an exception reply (its code named), another function, the
// wrong length or byte count, another register address or count echoed.
void decodeActionRequestReply(std::span<const std::uint8_t> frame,
                              std::uint8_t slave = kRobotiqSlaveId);
RobotiqStatus decodeStatusReply(std::span<const std::uint8_t> frame,
                                std::uint16_t count = kRobotiqRegisterCount,
                                ModbusFunction function = ModbusFunction::ReadInputRegisters,
                                std::uint8_t slave = kRobotiqSlaveId);

// ---- server side (the emulator) -------------------------------------------------------------

struct ModbusRequest {
  std::uint8_t slave = 0;
  ModbusFunction function = ModbusFunction::ReadInputRegisters;
  std::uint16_t address = 0;
  std::uint16_t count = 0;
  std::vector<std::uint16_t> values;  // WriteMultipleRegisters: the registers written
};

// A request the server must answer with an exception reply (a function it lacks, a count out
// of range); what() says why. Bad CRCs and short frames are plain ProtocolErrors: a Modbus
// server stays silent on those.
class ModbusRequestRefused : public ProtocolError {
 public:
  ModbusRequestRefused(const std::string& why, std::uint8_t slave, std::uint8_t function,
                       ModbusException code)
      : ProtocolError(why), slave_(slave), function_(function), code_(code) {}
  ModbusRequestRefused(const ModbusRequestRefused&) = default;
  ModbusRequestRefused& operator=(const ModbusRequestRefused&) = default;
  ModbusRequestRefused(ModbusRequestRefused&&) = default;
  ModbusRequestRefused& operator=(ModbusRequestRefused&&) = default;
  ~ModbusRequestRefused() override = default;
  std::uint8_t slave() const { return slave_; }
  std::uint8_t function() const { return function_; }
  ModbusException code() const { return code_; }

 private:
  std::uint8_t slave_;
  std::uint8_t function_;
  ModbusException code_;
};

// Any slave id (the server compares it with its own). Throws ProtocolError or
// ModbusRequestRefused.
ModbusRequest decodeRequest(std::span<const std::uint8_t> frame);
// 09 10 <address> <count> CRC
Bytes encodeWriteReply(std::uint8_t slave, std::uint16_t address, std::uint16_t count);
// 09 <fn> <2 * n> <registers> CRC
Bytes encodeReadReply(std::uint8_t slave, ModbusFunction function,
                      std::span<const std::uint16_t> registers);
// 09 <fn | 0x80> <code> CRC
Bytes encodeExceptionReply(std::uint8_t slave, std::uint8_t function, ModbusException code);

}  // namespace busboy
