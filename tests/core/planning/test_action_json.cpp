// Actions as JSON: every primitive round-trips bit for bit; a broken document names its field.
#include "planning/action_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace busboy {
namespace {

using ::testing::HasSubstr;

const Grasp kGrasp{{"cup-1", "cup-2"}, GraspPose{{0.1, -0.2, 0.0865}, 1.0471975511965976}};
const Pull kPull{"bowl-1", "bowl-2", {0.3, 0.1, 0.01}, 0.3, {0.25, 0.12, 0.01}, 0.3, {-0.05, 0.02}};
const StackMove kStack{
    "fork-1", "bowl-2", GraspPose{{0.0, 0.0, 0.015}, 2.0}, {0.2, 0.1, 0.07}, 0.5};

TEST(ActionJson, EveryPrimitiveRoundTripsExactly) {
  const std::vector<Action> actions = {kGrasp, kPull, kStack, PullGrasp{kPull, kGrasp},
                                       StackGrasp{kStack, kGrasp}};
  for (const Action& a : actions) {
    const nlohmann::json j = actionToJson(a);
    EXPECT_EQ(j["type"], std::string(actionName(a) == "multi-grasp" ? "grasp" : actionName(a)));
    // Through text, as the run log keeps it.
    const Action back = actionFromJson(nlohmann::json::parse(j.dump()), "test");
    EXPECT_TRUE(back == a) << j.dump();
  }
}

TEST(ActionJson, ABrokenDocumentNamesTheSourceAndTheField) {
  nlohmann::json j = actionToJson(PullGrasp{kPull, kGrasp});
  j["pull"]["start"] = {1.0, 2.0};
  try {
    actionFromJson(j, "run 3, action 2");
    FAIL() << "read a two-number point";
  } catch (const ActionJsonError& e) {
    EXPECT_THAT(e.what(), HasSubstr("run 3, action 2: pull.start: expected 3 numbers"));
  }
  EXPECT_THROW(actionFromJson({{"type", "juggle"}}, "x"), ActionJsonError);
  EXPECT_THROW(actionFromJson(nlohmann::json::array(), "x"), ActionJsonError);
  nlohmann::json no_targets = actionToJson(kGrasp);
  no_targets.erase("targets");
  try {
    actionFromJson(no_targets, "x");
    FAIL();
  } catch (const ActionJsonError& e) {
    EXPECT_THAT(e.what(), HasSubstr("grasp.targets: missing"));
  }
}

}  // namespace
}  // namespace busboy
