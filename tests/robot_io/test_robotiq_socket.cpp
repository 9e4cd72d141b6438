// The Robotiq URCap's socket lines (digest 6.1, as ur_rtde and robotiq_gripper.py send and
// compare them): SET and GET formatted, "ack" and "<VAR> <int>" parsed, anything else refused
// with the request and the reply named; the emulator's side against the same literal lines.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "refusal.h"
#include "robotiq/robotiq_socket.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;
using V = RobotiqVariable;

TEST(RobotiqSocket, SetLines) {
  const std::vector<RobotiqSetting> move{{V::Pos, 128}, {V::Spe, 255}, {V::For, 150}, {V::Gto, 1}};
  EXPECT_EQ(formatSet(move), "SET POS 128 SPE 255 FOR 150 GTO 1\n");
  const std::vector<RobotiqSetting> reset{{V::Act, 0}};
  EXPECT_EQ(formatSet(reset), "SET ACT 0\n");
  const std::vector<RobotiqSetting> release{{V::Atr, 0}, {V::Ard, 1}};
  EXPECT_EQ(formatSet(release), "SET ATR 0 ARD 1\n");
}

TEST(RobotiqSocket, GetLines) {
  const std::vector<std::pair<V, std::string>> all{
      {V::Act, "GET ACT\n"}, {V::Gto, "GET GTO\n"}, {V::Atr, "GET ATR\n"}, {V::Ard, "GET ARD\n"},
      {V::Pos, "GET POS\n"}, {V::Spe, "GET SPE\n"}, {V::For, "GET FOR\n"}, {V::Sta, "GET STA\n"},
      {V::Pre, "GET PRE\n"}, {V::Obj, "GET OBJ\n"}, {V::Flt, "GET FLT\n"},
  };
  for (const auto& [variable, line] : all) {
    EXPECT_EQ(formatGet(variable), line);
    const auto request = parseSocketRequest(line);
    EXPECT_EQ(request.kind, RobotiqSocketRequest::Kind::Get);
    EXPECT_EQ(request.variable, variable);
  }
}

TEST(RobotiqSocket, BadSetsAreRefusedBeforeSending) {
  const auto message = [](std::vector<RobotiqSetting> s) {
    return test::refusalOf<std::invalid_argument>([&] { formatSet(s); });
  };
  EXPECT_EQ(message({{V::Pos, 256}}), "Robotiq SET POS: value 256 is not 0..255");
  EXPECT_EQ(message({{V::Gto, 2}}), "Robotiq SET GTO: value 2 is not 0..1");
  EXPECT_EQ(message({{V::Spe, -1}}), "Robotiq SET SPE: value -1 is not 0..255");
  EXPECT_EQ(message({{V::Sta, 3}}), "Robotiq SET STA: the variable is read only");
  EXPECT_EQ(message({}), "Robotiq SET: no variable given");
}

TEST(RobotiqSocket, AckIsExactlyAck) {
  EXPECT_NO_THROW(parseAck("SET ACT 1\n", "ack"));
  EXPECT_NO_THROW(parseAck("SET ACT 1\n", "ack\n"));
  EXPECT_THAT(test::refusalOf([] { parseAck("SET POS 128 GTO 1\n", "nack"); }),
              HasSubstr("Robotiq socket 'SET POS 128 GTO 1': expected 'ack', got 'nack'"));
  EXPECT_THAT(test::refusalOf([] { parseAck("SET ACT 1\n", "ACK"); }),
              HasSubstr("expected 'ack', got 'ACK'"));
  EXPECT_THAT(test::refusalOf([] { parseAck("SET ACT 1\n", ""); }),
              HasSubstr("expected 'ack', got ''"));
  EXPECT_EQ(kRobotiqAck, "ack");  // what the emulator sends, without a line break
}

TEST(RobotiqSocket, GetReplies) {
  EXPECT_EQ(parseGetReply(V::Pos, "POS 123\n"), 123);
  EXPECT_EQ(parseGetReply(V::Pos, "POS 0"), 0);
  EXPECT_EQ(parseGetReply(V::Sta, "STA 3\n"), 3);
  EXPECT_EQ(parseGetReply(V::Obj, "OBJ 2\n"), 2);
  EXPECT_EQ(parseGetReply(V::Flt, "FLT 14\n"), 14);
  EXPECT_EQ(parseGetReply(V::Pre, "PRE 255\n"), 255);
  EXPECT_EQ(parseGetReply(V::Act, "ACT 1\n"), 1);
}

TEST(RobotiqSocket, BadGetRepliesNameRequestAndReply) {
  EXPECT_THAT(test::refusalOf([] { parseGetReply(V::Pos, "PRE 123\n"); }),
              HasSubstr("Robotiq socket 'GET POS': reply 'PRE 123\n': names PRE, not POS"));
  EXPECT_THAT(test::refusalOf([] { parseGetReply(V::Pos, "ack"); }),
              HasSubstr("Robotiq socket 'GET POS': reply 'ack': expected 'POS <value>'"));
  EXPECT_THAT(test::refusalOf([] { parseGetReply(V::Pos, "POS 12a"); }),
              HasSubstr("value '12a' is not a number"));
  EXPECT_THAT(test::refusalOf([] { parseGetReply(V::Pos, "POS 300"); }),
              HasSubstr("value 300 is not 0..255"));
  EXPECT_THAT(test::refusalOf([] { parseGetReply(V::Sta, "STA 4"); }),
              HasSubstr("value 4 is not 0..3"));
  EXPECT_THAT(test::refusalOf([] { parseGetReply(V::Pos, "POS 1 2"); }),
              HasSubstr("expected 'POS <value>'"));
  EXPECT_THAT(test::refusalOf([] { parseGetReply(V::Pos, "POS -1"); }),
              HasSubstr("value -1 is not 0..255"));
}

TEST(RobotiqSocket, ServerParsesSetAndFormatsGet) {
  const auto set = parseSocketRequest("SET POS 128 SPE 255 FOR 150 GTO 1\n");
  EXPECT_EQ(set.kind, RobotiqSocketRequest::Kind::Set);
  const std::vector<RobotiqSetting> expected{
      {V::Pos, 128}, {V::Spe, 255}, {V::For, 150}, {V::Gto, 1}};
  EXPECT_EQ(set.settings, expected);
  EXPECT_EQ(formatGetReply(V::Pos, 123), "POS 123\n");
  EXPECT_EQ(parseGetReply(V::Obj, formatGetReply(V::Obj, 3)), 3);
  EXPECT_THROW(formatGetReply(V::Flt, 16), std::invalid_argument);
}

TEST(RobotiqSocket, ServerRefusesBadRequests) {
  EXPECT_THAT(test::refusalOf([] { parseSocketRequest("MOVE 3\n"); }),
              HasSubstr("Robotiq socket request 'MOVE 3': unknown verb 'MOVE'"));
  EXPECT_THAT(test::refusalOf([] { parseSocketRequest("GET XYZ\n"); }),
              HasSubstr("unknown variable 'XYZ'"));
  EXPECT_THAT(test::refusalOf([] { parseSocketRequest("SET POS\n"); }),
              HasSubstr("SET takes pairs of variable and value"));
  EXPECT_THAT(test::refusalOf([] { parseSocketRequest("SET OBJ 1\n"); }),
              HasSubstr("OBJ is read only"));
  EXPECT_THAT(test::refusalOf([] { parseSocketRequest("SET POS x\n"); }),
              HasSubstr("POS value 'x' is not a number"));
  EXPECT_THAT(test::refusalOf([] { parseSocketRequest("SET ACT 2\n"); }),
              HasSubstr("ACT value 2 is not 0..1"));
  EXPECT_THAT(test::refusalOf([] { parseSocketRequest("GET  POS\n"); }),
              HasSubstr("GET takes one variable"));
  EXPECT_THAT(test::refusalOf([] { parseSocketRequest("\n"); }), HasSubstr("unknown verb ''"));
}

}  // namespace
}  // namespace busboy
