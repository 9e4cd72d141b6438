// The time model's calibration: the fit itself, and that the shipped default overhead is the
// fitted one and puts Random within 15% of the paper on every tier.
#include "sim/calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>

#include "execution/cell_motion.h"
#include "sim/kinematic_time_model.h"
#include "sim/paper_table.h"

namespace busboy {
namespace {

EvaluationRow randomRow(std::string tier, double time_s, double actions) {
  EvaluationRow row;
  row.tier = std::move(tier);
  row.policy = "random";
  row.time_s = time_s;
  row.actions = actions;
  return row;
}

TEST(Calibration, RecoversAnExactOverhead) {
  // Motion times chosen so that an overhead of 4 s per action gives the paper's times exactly.
  std::vector<EvaluationRow> rows;
  for (const PaperRow& p : paperTableOne()) {
    if (p.policy != "random") continue;
    rows.push_back(randomRow(std::string(p.tier), p.time_s - 4.0 * 10.0, 10.0));
  }
  const Calibration c = calibrateActionOverhead(rows);
  EXPECT_NEAR(c.overhead_s, 4.0, 1e-6);
  EXPECT_NEAR(c.worst_error, 0.0, 1e-6);
  EXPECT_EQ(c.tiers.size(), 5u);
}

TEST(Calibration, BalancesTheLargestErrors) {
  // One tier wants 2 s per action, the other 6 s: the minimax fit sits where the errors match.
  const std::vector<EvaluationRow> rows{randomRow("1", 121.3 - 2.0 * 10.0, 10.0),
                                        randomRow("2", 93.5 - 6.0 * 10.0, 10.0)};
  const Calibration c = calibrateActionOverhead(rows);
  ASSERT_EQ(c.tiers.size(), 2u);
  EXPECT_NEAR(std::abs(c.tiers[0].relative_error), std::abs(c.tiers[1].relative_error), 1e-6);
  EXPECT_GT(c.overhead_s, 2.0);
  EXPECT_LT(c.overhead_s, 6.0);
}

TEST(Calibration, IgnoresOtherPoliciesAndNeedsRandom) {
  EvaluationRow stack = randomRow("1", 50.0, 5.0);
  stack.policy = "stack";
  EXPECT_THROW((void)calibrateActionOverhead({stack}), std::invalid_argument);
  EXPECT_THROW((void)calibrateActionOverhead({randomRow("file-scene", 50.0, 5.0)}),
               std::invalid_argument);
}

// The shipped default is the fit of busboy-eval --calibrate (100 scenes per tier, seed 1, noise
// on), and with it Random is within 15% of the paper's Table I on every tier.
TEST(Calibration, DefaultOverheadIsTheFitAndMeetsTheTarget) {
  const PlanningModel& model = defaultPlanningModel();
  const auto motion = std::make_shared<const CellMotion>(defaultCellRobot(), model.cell);
  std::vector<SceneSet> sets;
  for (const Tier t : allTiers()) sets.push_back(generateTierScenes(t, 100, 1, model.cell));
  EvaluationSettings settings;
  settings.policies = {"random"};
  settings.threads = 2;
  settings.optimum = false;  // the check below reads Random's times only
  const Calibration c = calibrateOnRandom(sets, settings, model, motion);
  EXPECT_NEAR(c.overhead_s, KinematicTimeModel::Parameters{}.sensing_s, 0.01);

  const auto rows =
      evaluate(sets, settings, model, KinematicTimeModel(motion, KinematicTimeModel::Parameters{}));
  for (const EvaluationRow& row : rows) {
    const auto paper = paperRow(row.tier, "random");
    ASSERT_TRUE(paper) << row.tier;
    EXPECT_LE(std::abs(row.time_s / paper->time_s - 1.0), 0.15)
        << "tier " << row.tier << ": " << row.time_s << " s against the paper's " << paper->time_s;
  }
}

}  // namespace
}  // namespace busboy
