// The closed loop: the simulated cell seen through the twin camera, every decision made from the
// detected and tracked state of a rendered frame, and the grounding of perceived items in the
// world (a decision about something not there closes the gripper on nothing).
#include <gtest/gtest.h>

#include "camera_rig.h"
#include "execution/cell_motion.h"
#include "kinematics/urdf_robot.h"
#include "planning/grasp_candidates.h"
#include "planning/policy.h"
#include "scenario/tiers.h"
#include "sim/episode.h"
#include "sim/simulated_cell.h"

namespace busboy {
namespace {

class PerceivingCellTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { rig_ = std::make_unique<CameraRig>(); }
  static void TearDownTestSuite() { rig_.reset(); }

  // The cell with a fresh twin camera on the suite's rig; actions timed (or on the devices).
  static std::unique_ptr<SimulatedCell> cell(const TableState& scene, std::uint64_t seed,
                                             bool devices = false) {
    static const SimpleTimeModel time;
    static const auto motion =
        std::make_shared<const CellMotion>(defaultCellRobot(), defaultCell());
    std::shared_ptr<TwinCamera> camera = rig_->camera(mixSeed(seed, "observer"));
    SimulatedCellOptions o;
    if (devices)
      o.motion = motion;
    else
      o.time_model = &time;
    o.camera = camera;
    o.show = [camera](const TableState& t) { camera->setTruth(t); };
    return std::make_unique<SimulatedCell>(scene, simulator(), seed, std::move(o));
  }
  static const OutcomeSimulator& simulator() {
    static const OutcomeSimulator sim(defaultPlanningModel(), NoiseModel::off());
    return sim;
  }

 private:
  inline static std::unique_ptr<CameraRig> rig_;
};

TEST_F(PerceivingCellTest, ClearsATableSeenOnlyThroughTheCamera) {
  const PlanningModel& model = defaultPlanningModel();
  for (const Tier tier : {Tier::One, Tier::Two}) {
    auto c = cell(generateScene(tier, 5), 5);
    const RunMetrics r = runEpisode(*c, *makePolicy("stack", model), model, 5);
    EXPECT_TRUE(r.cleared) << toString(tier) << ": " << r.left_on_table << " left";
    ASSERT_NE(c->perceiver(), nullptr);
    EXPECT_EQ(c->perceiver()->counts().frames, r.actions + 1);  // the last one sees the table clear
    EXPECT_EQ(c->phantoms(), 0);
    EXPECT_EQ(c->perceiver()->counts().unexplained, 0);
  }
}

TEST_F(PerceivingCellTest, KeepsTheIdsItSawFromFrameToFrame) {
  const PlanningModel& model = defaultPlanningModel();
  auto c = cell(generateScene(Tier::Cups0, 2), 2, true);
  const RunMetrics r = runEpisode(*c, *makePolicy("stack", model), model, 2);
  ASSERT_TRUE(r.cleared);
  // Every cup seen in the first frame was tracked to the bin: none appeared or vanished unplanned.
  EXPECT_EQ(c->perceiver()->counts().appeared, 0);
  EXPECT_EQ(c->perceiver()->counts().vanished, 0);
}

TEST_F(PerceivingCellTest, ADecisionAboutSomethingNotThereClosesOnNothing) {
  const TableState truth = generateScene(Tier::Bowls0, 3);
  auto c = cell(truth, 3, true);
  const Perception seen = c->perceive();
  ASSERT_TRUE(seen.sighting.has_value());
  ASSERT_EQ(seen.sighting->table.itemCount(), truth.itemCount());
  ASSERT_NE(seen.sighting->frame, nullptr);
  ASSERT_NE(seen.sighting->detection, nullptr);
  // A bowl the camera saw but whose id the world cannot place: a phantom.
  TableState believed = seen.sighting->table;
  Item bowl = believed.stacks()[0].bottom();
  const std::string real_id = bowl.id;
  bowl.id = "bowl-99";
  believed = TableState(believed.table(), {Stack{{bowl}}});
  const Grasp phantom = makeSingleGrasp(believed, {0, 0}, 0.0, defaultPlanningModel());
  ExecutionControl control;
  const CellActionResult done = c->execute(phantom, believed, control, {}, {});
  EXPECT_EQ(done.execution.status, ExecutionStatus::Failed);
  EXPECT_TRUE(done.execution.empty_grasp);
  EXPECT_EQ(done.effects.binned.size(), 0u);
  EXPECT_EQ(c->phantoms(), 1);
  EXPECT_EQ(c->truth(), truth);  // the world is as it was
  // The same grasp of the bowl as it was seen reaches it.
  const Perception again = c->perceive();
  ASSERT_TRUE(again.sighting.has_value());
  const auto at = again.sighting->table.locate(real_id);
  ASSERT_TRUE(at.has_value()) << real_id;
  const Grasp real =
      makeSingleGrasp(again.sighting->table, {at->stack, 0}, 0.0, defaultPlanningModel());
  const CellActionResult taken = c->execute(real, again.sighting->table, control, {}, {});
  EXPECT_TRUE(taken.execution.succeeded()) << taken.execution.message;
  EXPECT_EQ(taken.effects.binned.size(), 1u);
  EXPECT_EQ(c->itemsOnTable(), static_cast<int>(truth.itemCount()) - 1);
}

}  // namespace
}  // namespace busboy
