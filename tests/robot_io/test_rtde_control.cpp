// The RTDE handshake packages (V, v, S, P and their replies) against the digest's literal bytes,
// and every way a package can be wrong refused with the package and the field named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "refusal.h"
#include "rtde/rtde_control.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

TEST(RtdeControl, RequestProtocolVersionIsTheDigestsBytes) {
  EXPECT_EQ(hex(RtdeRequestProtocolVersion{2}.serialize()), "00 05 56 00 02");
  const Bytes b = {0x00, 0x05, 0x56, 0x00, 0x02};
  EXPECT_EQ(RtdeRequestProtocolVersion::parse(b).version, 2);
  EXPECT_EQ(hex(RtdeRequestProtocolVersion{1}.serialize()), "00 05 56 00 01");
}

TEST(RtdeControl, ProtocolVersionReplyAcceptedAndRefused) {
  EXPECT_EQ(hex(RtdeRequestProtocolVersionReply{true}.serialize()), "00 04 56 01");
  EXPECT_EQ(hex(RtdeRequestProtocolVersionReply{false}.serialize()), "00 04 56 00");
  EXPECT_TRUE(RtdeRequestProtocolVersionReply::parse(Bytes{0x00, 0x04, 0x56, 0x01}).accepted);
  EXPECT_FALSE(RtdeRequestProtocolVersionReply::parse(Bytes{0x00, 0x04, 0x56, 0x00}).accepted);
}

TEST(RtdeControl, UrControlVersionQueryAndReply) {
  EXPECT_EQ(hex(RtdeGetUrControlVersion{}.serialize()), "00 03 76");
  EXPECT_NO_THROW(RtdeGetUrControlVersion::parse(Bytes{0x00, 0x03, 0x76}));
  const RtdeGetUrControlVersionReply v{5, 12, 2, 0};
  EXPECT_EQ(hex(v.serialize()), "00 13 76 00 00 00 05 00 00 00 0C 00 00 00 02 00 00 00 00");
  const Bytes b = {0x00, 0x13, 0x76, 0, 0, 0, 5, 0, 0, 0, 12, 0, 0, 0, 2, 0, 0, 0, 0};
  const auto p = RtdeGetUrControlVersionReply::parse(b);
  EXPECT_EQ(p.major, 5u);
  EXPECT_EQ(p.minor, 12u);
  EXPECT_EQ(p.bugfix, 2u);
  EXPECT_EQ(p.build, 0u);
}

TEST(RtdeControl, StartAndPauseWithTheirReplies) {
  EXPECT_EQ(hex(RtdeStart{}.serialize()), "00 03 53");
  EXPECT_EQ(hex(RtdeStartReply{true}.serialize()), "00 04 53 01");
  EXPECT_EQ(hex(RtdePause{}.serialize()), "00 03 50");
  EXPECT_EQ(hex(RtdePauseReply{true}.serialize()), "00 04 50 01");
  EXPECT_NO_THROW(RtdeStart::parse(Bytes{0x00, 0x03, 0x53}));
  EXPECT_NO_THROW(RtdePause::parse(Bytes{0x00, 0x03, 0x50}));
  EXPECT_TRUE(RtdeStartReply::parse(Bytes{0x00, 0x04, 0x53, 0x01}).accepted);
  EXPECT_TRUE(RtdePauseReply::parse(Bytes{0x00, 0x04, 0x50, 0x01}).accepted);
  EXPECT_FALSE(RtdePauseReply::parse(Bytes{0x00, 0x04, 0x50, 0x00}).accepted);
}

TEST(RtdeControl, AShortPackageNamesTheMissingField) {
  // Size field and length agree, but the version needs two bytes.
  EXPECT_THAT(test::refusalOf([] {
                RtdeRequestProtocolVersion::parse(Bytes{0x00, 0x04, 0x56, 0x00});
              }),
              HasSubstr("RTDE request protocol version: version: needs 2 bytes, 1 left"));
  const Bytes b = {0x00, 0x0F, 0x76, 0, 0, 0, 5, 0, 0, 0, 12, 0, 0, 0, 2};
  EXPECT_THAT(test::refusalOf([&] { RtdeGetUrControlVersionReply::parse(b); }),
              HasSubstr("RTDE get URControl version reply: build: needs 4 bytes, 0 left"));
  EXPECT_THAT(test::refusalOf([] {
                RtdeStartReply::parse(Bytes{0x00, 0x03, 0x53});
              }),
              HasSubstr("RTDE start reply: accepted: needs 1 bytes, 0 left"));
  EXPECT_THAT(test::refusalOf([] { RtdeStart::parse(Bytes{0x00}); }),
              HasSubstr("RTDE start: size: needs 2 bytes, 1 left"));
  EXPECT_THAT(test::refusalOf([] {
                RtdeStart::parse(Bytes{0x00, 0x03});
              }),
              HasSubstr("RTDE start: type: needs 1 bytes"));
}

TEST(RtdeControl, ALongPackageNamesTheLastField) {
  EXPECT_THAT(
      test::refusalOf([] {
        RtdeRequestProtocolVersion::parse(Bytes{0x00, 0x06, 0x56, 0x00, 0x02, 0x00});
      }),
      HasSubstr("RTDE request protocol version: after version: 1 bytes more than its fields"));
  EXPECT_THAT(test::refusalOf([] {
                RtdePause::parse(Bytes{0x00, 0x04, 0x50, 0x01});
              }),
              HasSubstr("RTDE pause: after type: 1 bytes more than its fields"));
  EXPECT_THAT(test::refusalOf([] {
                RtdeStartReply::parse(Bytes{0x00, 0x05, 0x53, 0x01, 0x01});
              }),
              HasSubstr("RTDE start reply: after accepted: 1 bytes more"));
}

TEST(RtdeControl, ASizeFieldThatDisagreesIsRefused) {
  EXPECT_THAT(test::refusalOf([] {
                RtdeRequestProtocolVersion::parse(Bytes{0x00, 0x05, 0x56, 0x00});
              }),
              HasSubstr("RTDE request protocol version: size: field says 5 bytes, package has 4"));
  EXPECT_THAT(test::refusalOf([] {
                RtdeStartReply::parse(Bytes{0x00, 0x03, 0x53, 0x01});
              }),
              HasSubstr("RTDE start reply: size: field says 3 bytes, package has 4"));
}

TEST(RtdeControl, AWrongTypeOrACorruptValueIsRefused) {
  EXPECT_THAT(test::refusalOf([] {
                RtdeStartReply::parse(Bytes{0x00, 0x04, 0x50, 0x01});
              }),
              HasSubstr("RTDE start reply: type: 'P' (0x50), expected 'S' (0x53)"));
  EXPECT_THAT(test::refusalOf([] {
                RtdeRequestProtocolVersionReply::parse(Bytes{0x00, 0x04, 0x56, 0x02});
              }),
              HasSubstr("RTDE request protocol version reply: accepted: 2, not 0 or 1"));
  EXPECT_THAT(test::refusalOf([] {
                RtdeStart::parse(Bytes{0x00, 0x03, 0x00});
              }),
              HasSubstr("type: 0x00, expected 'S'"));
}

}  // namespace
}  // namespace busboy
