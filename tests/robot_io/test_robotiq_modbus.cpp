// The 2F-85's Modbus RTU frames against the literal bytes of the manual's examples (digest 6.2,
// CRCs included): the action request write, the status read and its replies decoded into the
// gripper status, replies refused for a bad CRC, another slave, an exception, a wrong length;
// the emulator's side (request decoded, replies encoded) against the same bytes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "refusal.h"
#include "robotiq/robotiq_modbus.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

// "09 10 03 E8" -> bytes.
Bytes frame(const std::string& text) {
  std::istringstream in(text);
  Bytes out;
  std::string byte;
  while (in >> byte) out.push_back(static_cast<std::uint8_t>(std::stoul(byte, nullptr, 16)));
  return out;
}

TEST(RobotiqModbus, CrcIsCrc16Modbus) {
  const std::string check = "123456789";
  const Bytes b(check.begin(), check.end());
  EXPECT_EQ(crc16Modbus(b), 0x4B37);  // the catalogue's check value for CRC-16/MODBUS
  EXPECT_EQ(crc16Modbus(frame("09 04 07 D0 00 01")), 0x0F30);  // sent 30 0F: low byte first
}

TEST(RobotiqModbus, ActionRequestFramesMatchTheManual) {
  RobotiqActionRequest clear;
  EXPECT_EQ(hex(encodeActionRequestFrame(clear)), "09 10 03 E8 00 03 06 00 00 00 00 00 00 73 30");
  RobotiqActionRequest activate;
  activate.activate = true;
  EXPECT_EQ(hex(encodeActionRequestFrame(activate)),
            "09 10 03 E8 00 03 06 01 00 00 00 00 00 72 E1");
  RobotiqActionRequest close{true, true, false, false, 0xFF, 0xFF, 0xFF};
  EXPECT_EQ(hex(encodeActionRequestFrame(close)), "09 10 03 E8 00 03 06 09 00 00 FF FF FF 42 29");
  RobotiqActionRequest open{true, true, false, false, 0x00, 0xFF, 0xFF};
  EXPECT_EQ(hex(encodeActionRequestFrame(open)), "09 10 03 E8 00 03 06 09 00 00 00 FF FF 72 19");
  RobotiqActionRequest half{true, true, false, false, 128, 255, 150};
  EXPECT_EQ(hex(encodeActionRequestFrame(half)), "09 10 03 E8 00 03 06 09 00 00 80 FF 96 B3 DF");
  // rATR bit 4, rARD bit 5 of the action byte.
  RobotiqActionRequest release{true, false, true, true, 0, 0, 0};
  EXPECT_EQ(encodeActionRegisters(release)[0], 0x3100);
  EXPECT_EQ(decodeActionRegisters(encodeActionRegisters(half)), half);
  EXPECT_EQ(decodeActionRegisters(encodeActionRegisters(release)), release);
}

TEST(RobotiqModbus, WriteReplyIsAccepted) {
  EXPECT_NO_THROW(decodeActionRequestReply(frame("09 10 03 E8 00 03 01 30")));
  EXPECT_EQ(hex(encodeWriteReply(0x09, 0x03E8, 3)), "09 10 03 E8 00 03 01 30");
}

TEST(RobotiqModbus, StatusRequestFramesMatchTheManual) {
  EXPECT_EQ(hex(encodeStatusRequestFrame(1)), "09 04 07 D0 00 01 30 0F");
  EXPECT_EQ(hex(encodeStatusRequestFrame(1, ModbusFunction::ReadHoldingRegisters)),
            "09 03 07 D0 00 01 85 CF");
  EXPECT_EQ(hex(encodeStatusRequestFrame()), "09 04 07 D0 00 03 B1 CE");
  EXPECT_THROW(encodeStatusRequestFrame(4), std::invalid_argument);
  EXPECT_THROW(encodeStatusRequestFrame(0), std::invalid_argument);
  EXPECT_THROW(encodeStatusRequestFrame(1, ModbusFunction::WriteMultipleRegisters),
               std::invalid_argument);
  EXPECT_EQ(replyLength(ModbusFunction::ReadInputRegisters, 3), 11u);
  EXPECT_EQ(replyLength(ModbusFunction::ReadInputRegisters, 1), 7u);
  EXPECT_EQ(replyLength(ModbusFunction::WriteMultipleRegisters, 3), 8u);
}

TEST(RobotiqModbus, ActivationRepliesDecode) {
  const auto activating = decodeStatusReply(frame("09 04 02 11 00 54 A1"), 1);
  EXPECT_TRUE(activating.activated);
  EXPECT_FALSE(activating.go_to);
  EXPECT_EQ(activating.activation, RobotiqActivation::Activating);
  EXPECT_EQ(activating.object, GripperObjectStatus::Moving);
  const auto active = decodeStatusReply(frame("09 04 02 31 00 4D 61"), 1);
  EXPECT_EQ(active.activation, RobotiqActivation::Active);
  const auto holding =
      decodeStatusReply(frame("09 03 02 31 00 4C 15"), 1, ModbusFunction::ReadHoldingRegisters);
  EXPECT_EQ(holding.activation, RobotiqActivation::Active);
}

TEST(RobotiqModbus, FullStatusRepliesDecode) {
  const auto moving = decodeStatusReply(frame("09 04 06 39 00 00 00 BB 10 71 06"));
  EXPECT_TRUE(moving.activated);
  EXPECT_TRUE(moving.go_to);
  EXPECT_EQ(moving.activation, RobotiqActivation::Active);
  EXPECT_EQ(moving.object, GripperObjectStatus::Moving);
  EXPECT_EQ(moving.fault, 0);
  EXPECT_EQ(moving.requested_position, 0x00);
  EXPECT_EQ(moving.position, 0xBB);
  EXPECT_EQ(moving.current, 0x10);
  EXPECT_DOUBLE_EQ(moving.currentAmps(), 0.16);

  const auto held = decodeStatusReply(frame("09 04 06 B9 00 00 FF BD 00 5C 9A"));
  EXPECT_EQ(held.object, GripperObjectStatus::StoppedClosing);
  EXPECT_EQ(held.requested_position, 0xFF);
  EXPECT_EQ(held.position, 0xBD);

  const auto open = decodeStatusReply(frame("09 04 06 F9 00 00 00 0D 00 17 AA"));
  EXPECT_EQ(open.object, GripperObjectStatus::AtPosition);
  EXPECT_EQ(open.position, 0x0D);

  // The emulator encodes what the client decodes, byte for byte.
  EXPECT_EQ(
      hex(encodeReadReply(0x09, ModbusFunction::ReadInputRegisters, encodeStatusRegisters(held))),
      "09 04 06 B9 00 00 FF BD 00 5C 9A");
  EXPECT_EQ(
      hex(encodeReadReply(0x09, ModbusFunction::ReadInputRegisters, encodeStatusRegisters(moving))),
      "09 04 06 39 00 00 00 BB 10 71 06");
}

TEST(RobotiqModbus, FaultNibbleDecodes) {
  RobotiqStatus s;
  s.activated = true;
  s.activation = RobotiqActivation::Activating;
  s.fault = static_cast<std::uint8_t>(RobotiqFault::ActivationBitNotSet);
  const auto regs = encodeStatusRegisters(s);
  EXPECT_EQ(regs[1], 0x0700);
  EXPECT_EQ(decodeStatusRegisters(regs), s);
  EXPECT_EQ(describeRobotiqFault(0x07), "0x07 activation bit not set");
  EXPECT_EQ(describeRobotiqFault(0x0E), "0x0E over-current");
  EXPECT_EQ(describeRobotiqFault(0x03), "0x03 reserved fault code");
}

TEST(RobotiqModbus, BadRepliesAreRefusedWithTheirCause) {
  // One bit flipped in gPO.
  EXPECT_THAT(test::refusalOf([] { decodeStatusReply(frame("09 04 06 39 00 00 00 BA 10 71 06")); }),
              HasSubstr("Robotiq Modbus reply to read input registers 0x07D0 x3: bad CRC: received "
                        "0x0671, computed "));
  // Another slave (CRC recomputed for it).
  Bytes other = frame("0A 04 02 31 00");
  const auto crc = crc16Modbus(other);
  other.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  other.push_back(static_cast<std::uint8_t>(crc >> 8));
  EXPECT_THAT(test::refusalOf([&] { decodeStatusReply(other, 1); }),
              HasSubstr("from slave 0x0A, expected 0x09"));
  // Exception replies: illegal data address to a read, to a write.
  EXPECT_THAT(test::refusalOf([] { decodeStatusReply(frame("09 84 02 43 03")); }),
              HasSubstr("read input registers 0x07D0 x3: exception 0x02 (illegal data address) in "
                        "[09 84 02 43 03]"));
  EXPECT_THAT(
      test::refusalOf([] { decodeActionRequestReply(frame("09 90 02 4C 03")); }),
      HasSubstr("write multiple registers 0x03E8 x3: exception 0x02 (illegal data address)"));
  // A one-register reply where three were asked for: the wrong length.
  EXPECT_THAT(test::refusalOf([] { decodeStatusReply(frame("09 04 02 31 00 4D 61")); }),
              HasSubstr("7 bytes, expected 11"));
  // A reply to the other read function.
  EXPECT_THAT(test::refusalOf([] { decodeStatusReply(frame("09 03 02 31 00 4C 15"), 1); }),
              HasSubstr("function 0x03, expected 0x04"));
  EXPECT_THAT(test::refusalOf([] { decodeStatusReply(frame("09 04 02")); }),
              HasSubstr("3 bytes, too short for a reply"));
  // A write reply echoing other registers.
  EXPECT_THAT(test::refusalOf([] { decodeActionRequestReply(encodeWriteReply(0x09, 0x03E8, 2)); }),
              HasSubstr("echoes address 0x03E8 count 2"));
  // The byte count disagreeing with the registers asked for.
  Bytes two = frame("09 04 06 31 00 00 00");  // 9 bytes as for two registers, but says 6
  const auto c2 = crc16Modbus(two);
  two.push_back(static_cast<std::uint8_t>(c2 & 0xFF));
  two.push_back(static_cast<std::uint8_t>(c2 >> 8));
  EXPECT_THAT(test::refusalOf([&] { decodeStatusReply(two, 2); }),
              HasSubstr("byte count 6, expected 4"));
}

TEST(RobotiqModbus, ServerDecodesRequests) {
  const auto write = decodeRequest(frame("09 10 03 E8 00 03 06 09 00 00 80 FF 96 B3 DF"));
  EXPECT_EQ(write.slave, 0x09);
  EXPECT_EQ(write.function, ModbusFunction::WriteMultipleRegisters);
  EXPECT_EQ(write.address, 0x03E8);
  EXPECT_EQ(write.count, 3);
  ASSERT_EQ(write.values.size(), 3u);
  const RobotiqActionRequest half{true, true, false, false, 128, 255, 150};
  EXPECT_EQ(decodeActionRegisters({write.values[0], write.values[1], write.values[2]}), half);

  const auto read = decodeRequest(frame("09 04 07 D0 00 03 B1 CE"));
  EXPECT_EQ(read.function, ModbusFunction::ReadInputRegisters);
  EXPECT_EQ(read.address, 0x07D0);
  EXPECT_EQ(read.count, 3);
  EXPECT_EQ(decodeRequest(frame("09 03 07 D0 00 01 85 CF")).function,
            ModbusFunction::ReadHoldingRegisters);

  EXPECT_EQ(hex(encodeExceptionReply(0x09, 0x04, ModbusException::IllegalDataAddress)),
            "09 84 02 43 03");
  EXPECT_EQ(hex(encodeReadReply(0x09, ModbusFunction::ReadInputRegisters,
                                std::vector<std::uint16_t>{0x3100})),
            "09 04 02 31 00 4D 61");
}

TEST(RobotiqModbus, ServerRefusesBadRequests) {
  EXPECT_THAT(test::refusalOf([] { decodeRequest(frame("09 04 07 D0 00 03 B1 CF")); }),
              HasSubstr("Modbus request: bad CRC: received 0xCFB1, computed 0xCEB1"));
  EXPECT_THAT(test::refusalOf([] { decodeRequest(frame("09 04 07 D0")); }),
              HasSubstr("4 bytes, too short for a request"));
  // A write whose byte count disagrees with what follows.
  Bytes bad = frame("09 10 03 E8 00 03 08 09 00 00 80 FF 96");
  const auto crc = crc16Modbus(bad);
  bad.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  bad.push_back(static_cast<std::uint8_t>(crc >> 8));
  EXPECT_THAT(test::refusalOf([&] { decodeRequest(bad); }),
              HasSubstr("byte count 8, 6 bytes follow"));
  // A function the gripper lacks: answered with an exception, so the error carries what to send.
  Bytes coils = frame("09 01 00 00 00 08");
  const auto c = crc16Modbus(coils);
  coils.push_back(static_cast<std::uint8_t>(c & 0xFF));
  coils.push_back(static_cast<std::uint8_t>(c >> 8));
  try {
    decodeRequest(coils);
    FAIL();
  } catch (const ModbusRequestRefused& e) {
    EXPECT_THAT(e.what(), HasSubstr("Modbus request (function 0x01): function not supported"));
    EXPECT_EQ(e.slave(), 0x09);
    EXPECT_EQ(e.function(), 0x01);
    EXPECT_EQ(e.code(), ModbusException::IllegalFunction);
  }
}

}  // namespace
}  // namespace busboy
