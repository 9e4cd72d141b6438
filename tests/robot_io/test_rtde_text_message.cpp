// RTDE text messages in both protocol layouts against literal bytes, and the malformed ones
// refused with the field named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string_view>

#include "refusal.h"
#include "rtde/rtde_text_message.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

TEST(RtdeTextMessage, VersionTwoIsTheDigestsBytes) {
  const RtdeTextMessage m{"hi", "src", RtdeTextLevel::Info};
  EXPECT_EQ(hex(m.serialize()), "00 0B 4D 02 68 69 03 73 72 63 03");
  const Bytes b = {0x00, 0x0B, 0x4D, 0x02, 'h', 'i', 0x03, 's', 'r', 'c', 0x03};
  const auto p = RtdeTextMessage::parse(b);
  EXPECT_EQ(p.message, "hi");
  EXPECT_EQ(p.source, "src");
  EXPECT_EQ(p.level, RtdeTextLevel::Info);
}

TEST(RtdeTextMessage, VersionOneIsLevelThenTheRest) {
  const RtdeTextMessage m{"hi", "", RtdeTextLevel::Error};
  EXPECT_EQ(hex(m.serialize(RtdeProtocol::V1)), "00 06 4D 01 68 69");
  const auto p = RtdeTextMessage::parse(Bytes{0x00, 0x06, 0x4D, 0x01, 'h', 'i'}, RtdeProtocol::V1);
  EXPECT_EQ(p.message, "hi");
  EXPECT_EQ(p.source, "");
  EXPECT_EQ(p.level, RtdeTextLevel::Error);
  EXPECT_THAT(test::refusalOf([] {
                RtdeTextMessage{"hi", "src", RtdeTextLevel::Info}.serialize(RtdeProtocol::V1);
              }),
              HasSubstr("RTDE text message: source: protocol 1 has none"));
}

TEST(RtdeTextMessage, ShortLongAndCorruptMessagesAreRefused) {
  // The message length claims 5 bytes; "hi" and what follows are only 4.
  EXPECT_THAT(test::refusalOf([] {
                RtdeTextMessage::parse(Bytes{0x00, 0x08, 0x4D, 0x05, 'h', 'i', 0x00, 0x03});
              }),
              HasSubstr("RTDE text message: message: needs 5 bytes, 4 left"));
  // No level.
  EXPECT_THAT(
      test::refusalOf([] {
        RtdeTextMessage::parse(Bytes{0x00, 0x0A, 0x4D, 0x02, 'h', 'i', 0x03, 's', 'r', 'c'});
      }),
      HasSubstr("RTDE text message: level: needs 1 bytes, 0 left"));
  // A byte after the level.
  EXPECT_THAT(test::refusalOf([] {
                RtdeTextMessage::parse(
                    Bytes{0x00, 0x0C, 0x4D, 0x02, 'h', 'i', 0x03, 's', 'r', 'c', 0x03, 0x00});
              }),
              HasSubstr("RTDE text message: after level: 1 bytes more than its fields"));
  EXPECT_THAT(
      test::refusalOf([] {
        RtdeTextMessage::parse(Bytes{0x00, 0x0B, 0x4D, 0x02, 'h', 'i', 0x03, 's', 'r', 'c', 0x09});
      }),
      HasSubstr("RTDE text message: level: 9 is none of 0..3"));
  EXPECT_THAT(test::refusalOf([] {
                RtdeTextMessage{std::string(256, 'x'), "", RtdeTextLevel::Info}.serialize();
              }),
              HasSubstr("RTDE text message: message: 256 bytes"));
}

}  // namespace
}  // namespace busboy
