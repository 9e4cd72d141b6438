// RTDE recipe setups (O, I) and their replies against the digest's literal bytes, the refusals
// NOT_FOUND and IN_USE, the protocol 1 layouts, and malformed packages refused by name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string_view>

#include "refusal.h"
#include "rtde/rtde_setup.h"

namespace busboy {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

Bytes cat(Bytes head, std::string_view text) {
  head.insert(head.end(), text.begin(), text.end());
  return head;
}

TEST(RtdeSetup, OutputSetupAt500HzIsTheDigestsBytes) {
  const RtdeSetupOutputs o{500.0, {"actual_q", "actual_qd"}};
  const Bytes expected =
      cat({0x00, 0x1D, 0x4F, 0x40, 0x7F, 0x40, 0, 0, 0, 0, 0}, "actual_q,actual_qd");
  EXPECT_EQ(o.serialize(), expected);
  const auto p = RtdeSetupOutputs::parse(expected);
  EXPECT_DOUBLE_EQ(p.frequency, 500.0);
  EXPECT_THAT(p.names, ElementsAre("actual_q", "actual_qd"));
  EXPECT_EQ(hex(RtdeSetupOutputs{125.0, {"timestamp"}}.serialize()).substr(0, 32),
            "00 14 4F 40 5F 40 00 00 00 00 00");
}

TEST(RtdeSetup, OutputSetupReplyWithRecipeOne) {
  const Bytes b = cat({0x00, 0x13, 0x4F, 0x01}, "DOUBLE,VECTOR6D");
  const auto r = RtdeSetupOutputsReply::parse(b);
  EXPECT_EQ(r.recipe_id, 1);
  EXPECT_THAT(r.types, ElementsAre(RtdeSetupSlot::of(RtdeFieldType::Double),
                                   RtdeSetupSlot::of(RtdeFieldType::Vector6d)));
  EXPECT_TRUE(r.accepted());
  EXPECT_EQ(r.serialize(), b);
  const RtdeRecipePtr recipe = r.recipeFor({"timestamp", "actual_q"});
  EXPECT_EQ(recipe->id(), 1);
  EXPECT_EQ(recipe->payloadSize(), 56u);
}

TEST(RtdeSetup, NotFoundIsRecognisedAndNamesTheField) {
  const Bytes b = cat({0x00, 0x16, 0x4F, 0x00}, "NOT_FOUND,VECTOR6D");
  const auto r = RtdeSetupOutputsReply::parse(b);
  EXPECT_EQ(r.recipe_id, 0);
  EXPECT_THAT(r.types,
              ElementsAre(RtdeSetupSlot::notFound(), RtdeSetupSlot::of(RtdeFieldType::Vector6d)));
  EXPECT_FALSE(r.accepted());
  EXPECT_EQ(r.serialize(), b);
  EXPECT_THAT(test::refusalOf([&] {
                r.recipeFor({"no_such_field", "actual_q"});
              }),
              HasSubstr("field 'no_such_field' is NOT_FOUND"));
}

TEST(RtdeSetup, InputSetupAndItsReplies) {
  const RtdeSetupInputs i{{"speed_slider_mask", "speed_slider_fraction"}};
  const Bytes expected = cat({0x00, 0x2A, 0x49}, "speed_slider_mask,speed_slider_fraction");
  EXPECT_EQ(i.serialize(), expected);
  EXPECT_THAT(RtdeSetupInputs::parse(expected).names,
              ElementsAre("speed_slider_mask", "speed_slider_fraction"));

  const Bytes ok = cat({0x00, 0x11, 0x49, 0x01}, "UINT32,DOUBLE");
  const auto r = RtdeSetupInputsReply::parse(ok);
  EXPECT_TRUE(r.accepted());
  const Bytes in_use = cat({0x00, 0x11, 0x49, 0x00}, "IN_USE,IN_USE");
  const auto u = RtdeSetupInputsReply::parse(in_use);
  EXPECT_THAT(u.types, ElementsAre(RtdeSetupSlot::inUse(), RtdeSetupSlot::inUse()));
  EXPECT_FALSE(u.accepted());
  EXPECT_EQ(u.serialize(), in_use);
  EXPECT_THAT(test::refusalOf([&] {
                u.recipeFor({"speed_slider_mask", "speed_slider_fraction"});
              }),
              HasSubstr("field 'speed_slider_mask' is IN_USE"));
}

TEST(RtdeSetup, ProtocolOneHasNoFrequencyAndNoRecipeId) {
  // URCL's protocol 1 vector: 00 15 4F "actual_q,actual_qd".
  const RtdeSetupOutputs o{500.0, {"actual_q", "actual_qd"}};
  EXPECT_EQ(o.serialize(RtdeProtocol::V1), cat({0x00, 0x15, 0x4F}, "actual_q,actual_qd"));
  EXPECT_THAT(RtdeSetupOutputs::parse(cat({0x00, 0x0C, 0x4F}, "timestamp"), RtdeProtocol::V1).names,
              ElementsAre("timestamp"));
  const Bytes reply = cat({0x00, 0x09, 0x4F}, "DOUBLE");
  const auto r = RtdeSetupOutputsReply::parse(reply, RtdeProtocol::V1);
  EXPECT_THAT(r.types, ElementsAre(RtdeSetupSlot::of(RtdeFieldType::Double)));
  EXPECT_TRUE(r.accepted(RtdeProtocol::V1));
  EXPECT_EQ(r.serialize(RtdeProtocol::V1), reply);
  const auto refused =
      RtdeSetupOutputsReply::parse(cat({0x00, 0x15, 0x4F}, "NOT_FOUND,VECTOR6D"), RtdeProtocol::V1);
  EXPECT_THAT(refused.types,
              ElementsAre(RtdeSetupSlot::notFound(), RtdeSetupSlot::of(RtdeFieldType::Vector6d)));
  EXPECT_FALSE(refused.accepted(RtdeProtocol::V1));
}

TEST(RtdeSetup, ShortLongAndCorruptSetupsAreRefused) {
  // Short: the frequency is cut off.
  EXPECT_THAT(test::refusalOf([] {
                RtdeSetupOutputs::parse(Bytes{0x00, 0x07, 0x4F, 0x40, 0x7F, 0x40, 0x00});
              }),
              HasSubstr("RTDE setup outputs: frequency: needs 8 bytes, 4 left"));
  // No names at all.
  EXPECT_THAT(test::refusalOf([] {
                RtdeSetupOutputs::parse(Bytes{0x00, 0x0B, 0x4F, 0x40, 0x7F, 0x40, 0, 0, 0, 0, 0});
              }),
              HasSubstr("RTDE setup outputs: names: none"));
  // An empty name between commas.
  EXPECT_THAT(test::refusalOf([] {
                RtdeSetupInputs::parse(cat({0x00, 0x07, 0x49}, "a,,b"));
              }),
              HasSubstr("RTDE setup inputs: names: item 2 of 'a,,b' (from byte 3) is empty"));
  // A frequency that is no rate.
  EXPECT_THAT(test::refusalOf([] {
                RtdeSetupOutputs::parse(cat({0x00, 0x0C, 0x4F, 0, 0, 0, 0, 0, 0, 0, 0}, "a"));
              }),
              HasSubstr("RTDE setup outputs: frequency: 0.000000 Hz is not a rate"));
  // A type no controller sends.
  EXPECT_THAT(test::refusalOf([] {
                RtdeSetupOutputsReply::parse(cat({0x00, 0x0B, 0x4F, 0x01}, "FLOAT32"));
              }),
              HasSubstr("RTDE setup outputs reply: types: 'FLOAT32' is no RTDE type"));
  // Short: the recipe id is missing.
  EXPECT_THAT(test::refusalOf([] {
                RtdeSetupInputsReply::parse(Bytes{0x00, 0x03, 0x49});
              }),
              HasSubstr("RTDE setup inputs reply: recipe id: needs 1 bytes, 0 left"));
  // The size field counts one byte more than arrived (a long package as seen from the field).
  EXPECT_THAT(test::refusalOf([] {
                RtdeSetupInputs::parse(cat({0x00, 0x05, 0x49}, "abc"));
              }),
              HasSubstr("RTDE setup inputs: size: field says 5 bytes, package has 6"));
  EXPECT_THAT(test::refusalOf([] {
                RtdeSetupInputs::parse(cat({0x00, 0x06, 0x4F}, "abc"));
              }),
              HasSubstr("RTDE setup inputs: type: 'O' (0x4F), expected 'I' (0x49)"));
}

TEST(RtdeSetup, SerializeRefusesNamesThatCannotBeSent) {
  EXPECT_THAT(test::refusalOf([] { RtdeSetupInputs{{"a,b"}}.serialize(); }),
              HasSubstr("RTDE setup inputs: names: 'a,b' (number 1) is empty or holds a comma"));
  EXPECT_THAT(test::refusalOf([] {
                RtdeSetupOutputs{125.0, {}}.serialize();
              }),
              HasSubstr("RTDE setup outputs: names: none"));
}

TEST(RtdeSetup, RecipeForRefusesAReplyOfAnotherLength) {
  const RtdeSetupReply r{1, {RtdeSetupSlot::of(RtdeFieldType::Double)}};
  EXPECT_THAT(test::refusalOf([&] {
                r.recipeFor({"timestamp", "actual_q"});
              }),
              HasSubstr("RTDE setup reply for recipe 1: 1 types for 2 names"));
}

}  // namespace
}  // namespace busboy
