// Big-endian bytes: numbers written and read back as the UR protocols lay them out, and a read
// past the end refused with the package, the field and the offset named.
#include "byte_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace busboy {
namespace {

TEST(ByteIo, NumbersAreBigEndian) {
  ByteWriter w;
  w.u16(0x0005);
  w.u8('V');
  w.u16(2);
  EXPECT_EQ(hex(w.bytes()), "00 05 56 00 02");
  ByteWriter f;
  f.f64(500.0);
  EXPECT_EQ(hex(f.bytes()), "40 7F 40 00 00 00 00 00");  // the digest's 500 Hz
  ByteReader r(f.bytes(), "test");
  EXPECT_DOUBLE_EQ(r.f64("frequency"), 500.0);
  r.expectEnd();
}

TEST(ByteIo, AShortPackageNamesItsField) {
  const Bytes b = {0x00, 0x13, 0x76, 0x00};
  ByteReader r(b, "RTDE controller version");
  r.u16("size");
  r.u8("type");
  try {
    r.u32("major");
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr(
                    "RTDE controller version: major: needs 4 bytes, 1 left (at byte 3 of 4)"));
  }
  ByteReader longer(b, "x");
  longer.u16("size");
  EXPECT_THROW(longer.expectEnd(), ProtocolError);
}

}  // namespace
}  // namespace busboy
