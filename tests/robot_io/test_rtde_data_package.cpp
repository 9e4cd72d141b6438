// RTDE recipes and data packages: the known fields' canonical types, the digest's 60-byte output
// package and 8-byte input package, typed getters that name the field, and packages that do not
// fit their recipe refused with the field named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "refusal.h"
#include "rtde/rtde_data_package.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;

RtdeRecipePtr outputs(std::uint8_t id, std::vector<std::string> names) {
  return std::make_shared<const RtdeRecipe>(RtdeRecipe::outputs(id, std::move(names)));
}

TEST(RtdeRecipe, KnownFieldsHaveTheirCanonicalTypes) {
  EXPECT_EQ(rtdeOutputFieldType("timestamp"), RtdeFieldType::Double);
  for (const char* n :
       {"actual_q", "actual_qd", "target_q", "actual_TCP_pose", "actual_TCP_speed"}) {
    EXPECT_EQ(rtdeOutputFieldType(n), RtdeFieldType::Vector6d) << n;
  }
  for (const char* n : {"robot_mode", "safety_mode", "safety_status"}) {
    EXPECT_EQ(rtdeOutputFieldType(n), RtdeFieldType::Int32) << n;
  }
  for (const char* n : {"runtime_state", "robot_status_bits", "safety_status_bits",
                        "output_bit_registers0_to_31"}) {
    EXPECT_EQ(rtdeOutputFieldType(n), RtdeFieldType::UInt32) << n;
  }
  EXPECT_EQ(rtdeOutputFieldType("speed_scaling"), RtdeFieldType::Double);
  EXPECT_EQ(rtdeOutputFieldType("target_speed_fraction"), RtdeFieldType::Double);
  EXPECT_EQ(rtdeOutputFieldType("joint_mode"), RtdeFieldType::Vector6Int32);
  EXPECT_EQ(rtdeOutputFieldType("actual_digital_output_bits"), RtdeFieldType::UInt64);
  EXPECT_EQ(rtdeOutputFieldType("actual_tool_accelerometer"), RtdeFieldType::Vector3d);
  EXPECT_EQ(rtdeOutputFieldType("output_int_register_0"), RtdeFieldType::Int32);
  EXPECT_EQ(rtdeOutputFieldType("output_int_register_47"), RtdeFieldType::Int32);
  EXPECT_EQ(rtdeOutputFieldType("output_double_register_24"), RtdeFieldType::Double);
  EXPECT_EQ(rtdeOutputFieldType("output_bit_register_64"), RtdeFieldType::Bool);
  EXPECT_EQ(rtdeOutputFieldType("output_bit_register_127"), RtdeFieldType::Bool);
  EXPECT_EQ(rtdeInputFieldType("input_int_register_24"), RtdeFieldType::Int32);
  EXPECT_EQ(rtdeInputFieldType("input_double_register_47"), RtdeFieldType::Double);
  EXPECT_EQ(rtdeInputFieldType("speed_slider_mask"), RtdeFieldType::UInt32);
  EXPECT_EQ(rtdeInputFieldType("speed_slider_fraction"), RtdeFieldType::Double);
  EXPECT_EQ(rtdeInputFieldType("standard_digital_output_mask"), RtdeFieldType::UInt8);
  EXPECT_EQ(rtdeInputFieldType("standard_digital_output"), RtdeFieldType::UInt8);
  // Out of range, leading zeros, the other side, nonsense.
  for (const char* n :
       {"output_int_register_48", "output_int_register_07", "output_bit_register_63",
        "output_bit_register_128", "output_double_register_", "speed_slider_mask", "nonsense"}) {
    EXPECT_FALSE(rtdeOutputFieldType(n)) << n;
  }
  EXPECT_FALSE(rtdeInputFieldType("actual_q"));
}

TEST(RtdeRecipe, TypeStringsAndSizes) {
  EXPECT_EQ(rtdeTypeString(RtdeFieldType::Vector6UInt32), "VECTOR6UINT32");
  EXPECT_EQ(rtdeTypeFromString("VECTOR3D"), RtdeFieldType::Vector3d);
  EXPECT_FALSE(rtdeTypeFromString("vector3d"));
  EXPECT_EQ(rtdeTypeSize(RtdeFieldType::Bool), 1u);
  EXPECT_EQ(rtdeTypeSize(RtdeFieldType::UInt8), 1u);
  EXPECT_EQ(rtdeTypeSize(RtdeFieldType::Int32), 4u);
  EXPECT_EQ(rtdeTypeSize(RtdeFieldType::UInt64), 8u);
  EXPECT_EQ(rtdeTypeSize(RtdeFieldType::Vector3d), 24u);
  EXPECT_EQ(rtdeTypeSize(RtdeFieldType::Vector6d), 48u);
  EXPECT_EQ(rtdeTypeSize(RtdeFieldType::Vector6Int32), 24u);
}

TEST(RtdeRecipe, BadNamesAreRefusedByName) {
  EXPECT_THROW(RtdeRecipe::outputs(1, {"timestamp", "timestamp"}), std::invalid_argument);
  try {
    RtdeRecipe::outputs(1, {"timestamp", "actual_qq"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown field 'actual_qq'"));
  }
  EXPECT_THROW(RtdeRecipe(1, {"a,b"}, {RtdeFieldType::Bool}), std::invalid_argument);
  EXPECT_THROW(RtdeRecipe(1, {"a"}, {}), std::invalid_argument);
}

TEST(RtdeDataPackage, TimestampAndActualQIsSixtyBytes) {
  const auto recipe = outputs(1, {"timestamp", "actual_q"});
  RtdeDataPackage p(recipe);
  p.set("timestamp", 12.5);
  p.set("actual_q", std::array<double, 6>{0.0, -1.5707963267948966, 1.0, -0.5, 2.0, 3.0});
  const Bytes b = p.serialize();
  ASSERT_EQ(b.size(), 60u);
  EXPECT_EQ(hex(std::span(b).first(4)), "00 3C 55 01");
  EXPECT_EQ(hex(std::span(b).subspan(4, 8)), "40 29 00 00 00 00 00 00");   // 12.5
  EXPECT_EQ(hex(std::span(b).subspan(20, 8)), "BF F9 21 FB 54 44 2D 18");  // -pi/2

  const auto q = RtdeDataPackage::parse(b, recipe);
  EXPECT_DOUBLE_EQ(q.getDouble("timestamp"), 12.5);
  EXPECT_DOUBLE_EQ(q.getVector6d("actual_q")[1], -1.5707963267948966);
  EXPECT_DOUBLE_EQ(q.getVector6d("actual_q")[5], 3.0);
}

TEST(RtdeDataPackage, InputPackageForTheSpeedSlider) {
  const auto recipe =
      std::make_shared<const RtdeRecipe>(RtdeRecipe::inputs(1, {"speed_slider_mask"}));
  RtdeDataPackage p(recipe);
  p.set("speed_slider_mask", std::uint32_t{1});
  EXPECT_EQ(hex(p.serialize()), "00 08 55 01 00 00 00 01");
  EXPECT_EQ(RtdeDataPackage::parse(Bytes{0x00, 0x08, 0x55, 0x01, 0, 0, 0, 1}, recipe)
                .getUInt32("speed_slider_mask"),
            1u);
  EXPECT_EQ(hex(p.serialize(RtdeProtocol::V1)), "00 07 55 00 00 00 01");
}

TEST(RtdeDataPackage, EveryTypeRoundTrips) {
  const auto recipe = std::make_shared<const RtdeRecipe>(
      7, std::vector<std::string>{"b", "u8", "i32", "u32", "u64", "d", "v3", "v6", "v6i", "v6u"},
      std::vector<RtdeFieldType>{
          RtdeFieldType::Bool, RtdeFieldType::UInt8, RtdeFieldType::Int32, RtdeFieldType::UInt32,
          RtdeFieldType::UInt64, RtdeFieldType::Double, RtdeFieldType::Vector3d,
          RtdeFieldType::Vector6d, RtdeFieldType::Vector6Int32, RtdeFieldType::Vector6UInt32});
  RtdeDataPackage p(recipe);
  p.set("b", true);
  p.set("u8", std::uint8_t{200});
  p.set("i32", std::int32_t{-1});
  p.set("u32", std::uint32_t{0xDEADBEEF});
  p.set("u64", std::uint64_t{0x0102030405060708});
  p.set("d", -0.25);
  p.set("v3", std::array<double, 3>{1, 2, 3});
  p.set("v6", std::array<double, 6>{1, 2, 3, 4, 5, 6});
  p.set("v6i", std::array<std::int32_t, 6>{-1, 2, -3, 4, -5, 253});
  p.set("v6u", std::array<std::uint32_t, 6>{1, 2, 3, 4, 5, 6});
  const Bytes b = p.serialize();
  EXPECT_EQ(b.size(), 4 + recipe->payloadSize());
  EXPECT_EQ(recipe->payloadSize(), 1u + 1 + 4 + 4 + 8 + 8 + 24 + 48 + 24 + 24);
  const auto q = RtdeDataPackage::parse(b, recipe);
  EXPECT_EQ(q.values(), p.values());
  EXPECT_EQ(q.getInt32("i32"), -1);
  EXPECT_EQ((q.get<std::array<std::int32_t, 6>>("v6i")[5]), 253);
  EXPECT_EQ(q.getUInt64("u64"), 0x0102030405060708u);
}

TEST(RtdeDataPackage, GettersNameAMissingOrMistypedField) {
  const auto recipe = outputs(1, {"timestamp", "actual_q"});
  const RtdeDataPackage p(recipe);
  EXPECT_THAT(test::refusalOf([&] { p.getInt32("robot_mode"); }),
              HasSubstr("RTDE data package: field 'robot_mode' is not in recipe 1"));
  EXPECT_THAT(test::refusalOf([&] { p.getInt32("timestamp"); }),
              HasSubstr("RTDE data package: field 'timestamp' is DOUBLE, not INT32"));
  RtdeDataPackage w(recipe);
  EXPECT_THAT(test::refusalOf([&] { w.set("actual_q", 1.0); }),
              HasSubstr("field 'actual_q' is VECTOR6D, not DOUBLE"));
}

TEST(RtdeDataPackage, PackagesThatDoNotFitTheRecipeAreRefused) {
  const auto recipe = outputs(1, {"timestamp", "actual_q"});
  Bytes b = RtdeDataPackage(recipe).serialize();
  // Another recipe's id.
  Bytes other = b;
  other[3] = 2;
  EXPECT_THAT(test::refusalOf([&] { RtdeDataPackage::parse(other, recipe); }),
              HasSubstr("RTDE data package: recipe id: 2, expected 1"));
  // Short: actual_q cut by 8 bytes, size field made to agree.
  Bytes shorter(b.begin(), b.end() - 8);
  shorter[1] = static_cast<std::uint8_t>(shorter.size());
  EXPECT_THAT(test::refusalOf([&] { RtdeDataPackage::parse(shorter, recipe); }),
              HasSubstr("RTDE data package: actual_q: needs 8 bytes, 0 left (at byte 52 of 52)"));
  // Long: a byte more than the recipe.
  Bytes longer = b;
  longer.push_back(0);
  longer[1] = static_cast<std::uint8_t>(longer.size());
  EXPECT_THAT(test::refusalOf([&] { RtdeDataPackage::parse(longer, recipe); }),
              HasSubstr("RTDE data package: after actual_q: 1 bytes more than its fields"));
  // The size field disagrees with the bytes.
  b[1] = 0x3D;
  EXPECT_THAT(test::refusalOf([&] { RtdeDataPackage::parse(b, recipe); }),
              HasSubstr("RTDE data package: size: field says 61 bytes, package has 60"));
  // A BOOL that is neither 0 nor 1.
  const auto bits = outputs(3, {"output_bit_register_64"});
  EXPECT_THAT(test::refusalOf([&] {
                RtdeDataPackage::parse(Bytes{0x00, 0x05, 0x55, 0x03, 0x02}, bits);
              }),
              HasSubstr("RTDE data package: output_bit_register_64: BOOL is 2, not 0 or 1"));
}

}  // namespace
}  // namespace busboy
