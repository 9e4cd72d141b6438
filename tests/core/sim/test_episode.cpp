// Episodes: the bookkeeping of one scene cleared (or not) by a policy.
#include "sim/episode.h"

#include <gtest/gtest.h>

#include <numeric>

#include "../planning/scene_builders.h"
#include "common/check.h"
#include "planning/grasp_candidates.h"
#include "scenario/tiers.h"

namespace busboy {
namespace {

using test::cup;
using test::model;

TEST(Episode, AClearedSceneAddsUp) {
  const OutcomeSimulator sim(model(), NoiseModel::off());
  const SimpleTimeModel time;
  for (const std::string name : {"random", "pull", "stack"}) {
    const auto policy = makePolicy(name);
    for (const Tier tier : {Tier::One, Tier::Two}) {
      const TableState scene = generateScene(tier, 42);
      const RunMetrics r = runEpisode(scene, *policy, sim, time, 7);
      EXPECT_EQ(r.policy, name);
      EXPECT_EQ(r.seed, 7U);
      EXPECT_EQ(r.items, static_cast<int>(scene.itemCount()));
      EXPECT_TRUE(r.cleared) << name;
      EXPECT_EQ(r.binned, r.items);
      EXPECT_EQ(r.failures, 0);
      EXPECT_EQ(r.dropped, 0);
      EXPECT_EQ(r.left_on_table, 0);
      ASSERT_GT(r.trips, 0);
      EXPECT_DOUBLE_EQ(r.opt, static_cast<double>(r.binned) / r.trips);
      ASSERT_EQ(r.records.size(), static_cast<std::size_t>(r.actions));
      double seconds = 0.0;
      int trips = 0;
      TableState before = scene;
      for (const ActionRecord& rec : r.records) {
        EXPECT_GT(rec.measured_s, 0.0);
        EXPECT_DOUBLE_EQ(rec.measured_s, *time.seconds(rec.decision.action, before));
        EXPECT_EQ(rec.observed, before);
        seconds += rec.measured_s;
        trips += rec.effects.trips;
        ASSERT_TRUE(rec.effects.world_after.has_value());
        before = *rec.effects.world_after;
      }
      EXPECT_TRUE(before.empty());
      EXPECT_NEAR(r.time_s, seconds, 1e-9);
      EXPECT_EQ(r.trips, trips);
      if (name == std::string("random")) {
        EXPECT_EQ(r.trips, r.items) << "the baseline carries one item per trip";
      }
    }
  }
}

TEST(Episode, APolicyThatNeverClearsStopsAtTheBudget) {
  NoiseModel slip = NoiseModel::off();
  slip.grasp_failure_base = 1.0;  // every grasp slips; drop_share 0 keeps the items on the table
  const OutcomeSimulator sim(model(), slip);
  const SimpleTimeModel time;
  const TableState scene = generateScene(Tier::Cups0, 3);
  ASSERT_EQ(scene.itemCount(), 6U);
  for (const std::string name : {"random", "pull", "stack"}) {
    const auto policy = makePolicy(name);
    const RunMetrics r = runEpisode(scene, *policy, sim, time, 9);
    EXPECT_EQ(r.actions, 18) << name << ": max(10, 3 x 6)";
    EXPECT_FALSE(r.cleared);
    EXPECT_EQ(r.binned, 0);
    EXPECT_EQ(r.dropped, 0);
    EXPECT_EQ(r.left_on_table, 6);
    EXPECT_EQ(r.failures, 6);
    EXPECT_EQ(r.trips, 18) << "every action ends in a grasp, so in a trip";
    EXPECT_DOUBLE_EQ(r.opt, 0.0);
  }
  EpisodeOptions options;
  options.min_actions = 25;
  options.record_actions = false;
  const RunMetrics r = runEpisode(scene, *makePolicy("random"), sim, time, 9, options);
  EXPECT_EQ(r.actions, 25);
  EXPECT_TRUE(r.records.empty());
  EXPECT_EQ(r.failures, 6);
}

TEST(Episode, DroppedItemsAreFailures) {
  NoiseModel drop = NoiseModel::off();
  drop.grasp_failure_base = 1.0;
  drop.drop_share = 1.0;
  const OutcomeSimulator sim(model(), drop);
  const TableState scene = generateScene(Tier::Bowls0, 5);
  const RunMetrics r = runEpisode(scene, *makePolicy("random"), sim, SimpleTimeModel{}, 1);
  EXPECT_EQ(r.dropped, 6);
  EXPECT_EQ(r.left_on_table, 0);
  EXPECT_EQ(r.failures, 6);
  EXPECT_EQ(r.binned, 0);
  EXPECT_FALSE(r.cleared);
  EXPECT_EQ(r.actions, 6) << "the table is empty after six drops";
}

TEST(Episode, TheSameSeedGivesTheSameEpisode) {
  const OutcomeSimulator sim(model(), NoiseModel{});
  const SimpleTimeModel time;
  for (const std::string name : {"random", "pull", "stack"}) {
    const auto policy = makePolicy(name);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const TableState scene = generateScene(Tier::Two, seed);
      const RunMetrics a = runEpisode(scene, *policy, sim, time, seed);
      const RunMetrics b = runEpisode(scene, *policy, sim, time, seed);
      EXPECT_EQ(a.actions, b.actions);
      EXPECT_EQ(a.trips, b.trips);
      EXPECT_EQ(a.binned, b.binned);
      EXPECT_EQ(a.dropped, b.dropped);
      EXPECT_EQ(a.failures, b.failures);
      EXPECT_EQ(a.time_s, b.time_s);
      EXPECT_EQ(a.opt, b.opt);
      ASSERT_EQ(a.records.size(), b.records.size());
      for (std::size_t i = 0; i < a.records.size(); ++i) {
        EXPECT_EQ(a.records[i].decision.action, b.records[i].decision.action);
        EXPECT_EQ(a.records[i].effects.world_after, b.records[i].effects.world_after);
        EXPECT_EQ(a.records[i].effects.events, b.records[i].effects.events);
      }
      EXPECT_EQ(a.failures, a.dropped + a.left_on_table);
      EXPECT_EQ(a.cleared, a.binned == a.items);
    }
  }
}

// A policy that grasps a cup off its rim: forbidden, so the episode's rule check must object.
class CheatingPolicy final : public Policy {
 public:
  std::string_view name() const override { return "cheat"; }
  std::optional<Decision> propose(const TableState& observed, Rng&,
                                  const Exclusions&) const override {
    Grasp g = makeSingleGrasp(observed, {0, 0}, 0.0, model());
    g.pose.point.x += 0.02;
    return Decision{g, "cheat", nullptr};
  }
};

TEST(Episode, AForbiddenDecisionIsAnInternalError) {
  const OutcomeSimulator sim(model(), NoiseModel::off());
  const TableState scene = test::loose({cup("cup-1", 0.0, 0.0)});
  const CheatingPolicy cheat;
  EXPECT_THROW((void)runEpisode(scene, cheat, sim, SimpleTimeModel{}, 1), InternalError);
  EpisodeOptions unchecked;
  unchecked.check_rules = false;
  EXPECT_NO_THROW((void)runEpisode(scene, cheat, sim, SimpleTimeModel{}, 1, unchecked));
}

}  // namespace
}  // namespace busboy
