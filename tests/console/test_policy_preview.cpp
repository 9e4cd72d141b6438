// Before choosing: every policy simulated to the end from the perceived table, noise off.
#include "policy_preview.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "execution/cell_motion.h"
#include "kinematics/urdf_robot.h"
#include "planning/policy.h"
#include "scenario/tiers.h"
#include "sim/episode.h"
#include "sim/kinematic_time_model.h"
#include "sim/time_model_cost.h"

namespace busboy {
namespace {

const KinematicTimeModel& timeModel() {
  static const KinematicTimeModel model(
      std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell()),
      KinematicTimeModel::Parameters{});
  return model;
}

TEST(PolicyPreview, EveryPolicySideBySideAsAnEpisodeWouldGo) {
  const TableState table = generateScene(Tier::Two, 3);
  const std::vector<PolicyPreview> rows =
      previewPolicies(table, policyNames(), timeModel(), defaultPlanningModel(), 7);
  ASSERT_EQ(rows.size(), policyNames().size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].policy, policyNames()[i]);
    EXPECT_TRUE(rows[i].cleared) << rows[i].policy;
    EXPECT_GT(rows[i].time_s, 0.0);
    EXPECT_DOUBLE_EQ(rows[i].opt, static_cast<double>(table.itemCount()) / rows[i].trips);
  }
  // The same figures as the episode itself, consolidate minimising the same time model.
  const OutcomeSimulator exact(defaultPlanningModel(), NoiseModel::off());
  const TimeModelCost cost(timeModel(), defaultPlanningModel(), NoiseModel::off());
  const auto consolidate = makePolicy("consolidate", defaultPlanningModel(), &cost);
  const RunMetrics m = runEpisode(table, *consolidate, exact, timeModel(), 7);
  EXPECT_DOUBLE_EQ(rows[3].time_s, m.time_s);
  EXPECT_EQ(rows[3].trips, m.trips);
}

TEST(PolicyPreview, AnEmptyTableHasNothingToDo) {
  const std::vector<std::string_view> names{"random", "stack"};
  const auto rows =
      previewPolicies(TableState(TableSize{}), names, timeModel(), defaultPlanningModel(), 1);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[0].cleared);
  EXPECT_EQ(rows[0].actions, 0);
  EXPECT_DOUBLE_EQ(rows[1].time_s, 0.0);
}

TEST(PolicyPreview, AnUnknownPolicyIsNamed) {
  const std::vector<std::string_view> names{"greedy"};
  try {
    (void)previewPolicies(generateScene(Tier::One, 1), names, timeModel(), defaultPlanningModel(),
                          1);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown policy \"greedy\""));
  }
}

}  // namespace
}  // namespace busboy
