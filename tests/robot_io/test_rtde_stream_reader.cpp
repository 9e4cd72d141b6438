// The RTDE stream reader: packages come out whole whether the socket delivered them a byte at a
// time or several in one read, and a size no package can have stops the stream for good.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "rtde/rtde_stream_reader.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

const Bytes kVersion = {0x00, 0x05, 0x56, 0x00, 0x02};
const Bytes kStartReply = {0x00, 0x04, 0x53, 0x01};
const Bytes kText = {0x00, 0x0B, 0x4D, 0x02, 'h', 'i', 0x03, 's', 'r', 'c', 0x03};

TEST(RtdeStreamReader, JoinedReadsComeOutAsSeparatePackages) {
  RtdeStreamReader r;
  Bytes all = kVersion;
  all.insert(all.end(), kStartReply.begin(), kStartReply.end());
  all.insert(all.end(), kText.begin(), kText.end());
  r.feed(all);
  EXPECT_EQ(r.next(), kVersion);
  EXPECT_EQ(r.next(), kStartReply);
  EXPECT_EQ(r.next(), kText);
  EXPECT_EQ(r.next(), std::nullopt);
  EXPECT_EQ(r.buffered(), 0u);
}

TEST(RtdeStreamReader, SplitReadsWaitForTheWholePackage) {
  RtdeStreamReader r;
  // One byte at a time: nothing until the last byte of each package.
  Bytes all = kText;
  all.insert(all.end(), kVersion.begin(), kVersion.end());
  std::vector<Bytes> out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    r.feed(std::span(all).subspan(i, 1));
    while (auto p = r.next()) out.push_back(*p);
    if (i + 1 < kText.size()) {
      EXPECT_TRUE(out.empty()) << i;
    }
  }
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], kText);
  EXPECT_EQ(out[1], kVersion);
}

TEST(RtdeStreamReader, APackageSplitAcrossTheBoundaryOfAnother) {
  RtdeStreamReader r;
  Bytes first = kStartReply;
  first.insert(first.end(), kVersion.begin(), kVersion.begin() + 2);  // the next size only
  r.feed(first);
  EXPECT_EQ(r.next(), kStartReply);
  EXPECT_EQ(r.next(), std::nullopt);
  EXPECT_EQ(r.buffered(), 2u);
  r.feed(std::span(kVersion).subspan(2));
  EXPECT_EQ(r.next(), kVersion);
}

TEST(RtdeStreamReader, ASizeBelowTheHeaderStopsTheStream) {
  RtdeStreamReader r;
  r.feed(kStartReply);
  r.feed(Bytes{0x00, 0x02, 0x55});
  EXPECT_EQ(r.next(), kStartReply);
  try {
    r.next();
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("RTDE stream: size: 2 at stream byte 4 is outside 3..4096 (00 02 55)"));
  }
  r.feed(kVersion);
  EXPECT_THROW(r.next(), ProtocolError);  // out of step for good
  r.reset();
  r.feed(kVersion);
  EXPECT_EQ(r.next(), kVersion);
}

TEST(RtdeStreamReader, ASizeAboveTheMaximumIsRefusedBeforeItArrives) {
  RtdeStreamReader r(64);
  r.feed(Bytes{0x00, 0x41});
  try {
    r.next();
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("RTDE stream: size: 65 at stream byte 0 is outside 3..64 (00 41)"));
  }
  EXPECT_THROW(RtdeStreamReader(2), std::invalid_argument);
  EXPECT_THROW(RtdeStreamReader(65536), std::invalid_argument);
}

}  // namespace
}  // namespace busboy
