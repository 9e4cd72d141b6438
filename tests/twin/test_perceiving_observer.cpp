// The closed loop: episodes whose every decision is made from the detected state of a rendered
// frame, and the grounding of perceived items in the world.
#include "perceiving_observer.h"

#include <gtest/gtest.h>

#include "planning/policy.h"
#include "scenario/tiers.h"
#include "sim/episode.h"
#include "sim/outcome_simulator.h"
#include "sim/time_model.h"

namespace busboy {
namespace {

class PerceivingObserverTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { rig_ = std::make_unique<CameraRig>(); }
  static void TearDownTestSuite() { rig_.reset(); }
  static CameraRig& rig() { return *rig_; }

 private:
  inline static std::unique_ptr<CameraRig> rig_;
};

TEST_F(PerceivingObserverTest, ClearsATableSeenOnlyThroughTheCamera) {
  const PlanningModel& model = defaultPlanningModel();
  const OutcomeSimulator simulator(model, NoiseModel::off());
  for (const Tier tier : {Tier::One, Tier::Two}) {
    PerceivingObserver observer(rig());
    const EpisodeResult r = runEpisode(generateScene(tier, 5), *makePolicy("stack", model), simulator, SimpleTimeModel{}, 5,
                                       EpisodeOptions{}, &observer);
    EXPECT_TRUE(r.cleared) << toString(tier) << ": " << r.left_on_table << " left";
    EXPECT_EQ(observer.counts().frames, r.actions);
    EXPECT_EQ(observer.counts().phantoms, 0);
    EXPECT_EQ(observer.counts().unexplained, 0);
  }
}

TEST_F(PerceivingObserverTest, KeepsTheIdsItSawFromFrameToFrame) {
  const PlanningModel& model = defaultPlanningModel();
  const OutcomeSimulator simulator(model, NoiseModel::off());
  PerceivingObserver observer(rig());
  EpisodeOptions options;
  options.record_actions = true;
  const EpisodeResult r = runEpisode(generateScene(Tier::Cups0, 2), *makePolicy("stack", model), simulator, SimpleTimeModel{}, 2,
                                     options, &observer);
  ASSERT_TRUE(r.cleared);
  // Every cup seen in the first frame was tracked to the bin: none appeared or vanished unplanned.
  EXPECT_EQ(observer.counts().appeared, 0);
  EXPECT_EQ(observer.counts().vanished, 0);
}

TEST_F(PerceivingObserverTest, ADecisionAboutSomethingNotThereGraspsNothing) {
  PerceivingObserver observer(rig());
  const TableState truth = generateScene(Tier::Bowls0, 3);
  Rng rng(1);
  const TableState seen = observer.observe(truth, rng);
  ASSERT_EQ(seen.itemCount(), truth.itemCount());
  Grasp real;
  real.targets = {seen.stacks()[0].bottom().id};
  const std::optional<Action> grounded = observer.ground(real, truth);
  ASSERT_TRUE(grounded.has_value());
  const std::string true_id = std::get<Grasp>(*grounded).targets[0];
  EXPECT_TRUE(truth.locate(true_id).has_value());
  EXPECT_LT(distance(truth.item(*truth.locate(true_id)).centre(), seen.stacks()[0].bottom().centre()), 0.003);
  Grasp phantom;
  phantom.targets = {"bowl-99"};
  EXPECT_FALSE(observer.ground(phantom, truth).has_value());
  EXPECT_EQ(observer.counts().phantoms, 1);
}

}  // namespace
}  // namespace busboy
