// A second tableware catalogue end to end in the planning core: two cup sizes and a plate-like
// shallow bowl beside the design's bowl (resources/cells/two-cups-and-a-plate.json). Every tier
// generator draws every model, the scene file keeps them, and every policy clears the tables
// with its decisions checked against the rules.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "kinematics/urdf_robot.h"
#include "model/cell_file.h"
#include "model/scene_file.h"
#include "model/stack_geometry.h"
#include "planning/policy.h"
#include "scenario/tiers.h"
#include "sim/episode.h"

namespace busboy {
namespace {

using testing::HasSubstr;

const CellParameters& secondCatalogue() {
  static const CellParameters cell =
      readCellFile(resourceDirectory() / "cells" / "two-cups-and-a-plate.json").cell;
  return cell;
}

TEST(SecondCatalogue, TheFileListsTwoCupsAndAPlate) {
  const TablewareDimensions& w = secondCatalogue().tableware;
  ASSERT_EQ(w.cups.size(), 2u);
  ASSERT_EQ(w.bowls.size(), 2u);
  EXPECT_EQ(w.cups[1].name, "espresso");
  EXPECT_EQ(w.bowls[1].name, "plate");
  EXPECT_LT(w.bowls[1].height, 0.045)
      << "the plate is lower than any lip the design's finder looked for";
}

TEST(SecondCatalogue, EveryTierGeneratorDrawsEveryModel) {
  const CellParameters& cell = secondCatalogue();
  for (const Tier tier : {Tier::Cups0, Tier::Bowls0, Tier::One, Tier::Two, Tier::Banquet}) {
    std::map<std::string, int> seen;
    int stacked_across_models = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const TableState scene = generateScene(tier, seed, cell);  // validated: on the table, stable
      for (const Stack& s : scene.stacks()) {
        for (const Item& it : s.items) ++seen[catalogueName(it, cell.tableware)];
        for (std::size_t l = 1; l < s.items.size(); ++l) {
          stacked_across_models += isDish(s.items[l].kind) && isDish(s.items[l - 1].kind) &&
                                   dishModel(s.items[l]) != dishModel(s.items[l - 1]);
        }
        EXPECT_LE(lipSpread(s, 0, cell.tableware), cell.gripper.jaw_height + 1e-12);
      }
    }
    if (tier != Tier::Bowls0) {
      EXPECT_GT(seen["cup"], 0) << toString(tier);
      EXPECT_GT(seen["espresso"], 0) << toString(tier);
    }
    if (tier != Tier::Cups0) {
      EXPECT_GT(seen["bowl"], 0) << toString(tier);
      EXPECT_GT(seen["plate"], 0) << toString(tier);
    }
    if (tier == Tier::Two) {
      EXPECT_GT(stacked_across_models, 0) << "Tier 2 nests models in one another";
    }
  }
}

TEST(SecondCatalogue, TheSceneFileKeepsEachDishsModel) {
  const CellParameters& cell = secondCatalogue();
  const TableState scene = generateScene(Tier::Two, 3, cell);
  const std::string text = serializeScene(scene, nlohmann::json::object(), cell.tableware);
  EXPECT_THAT(text, HasSubstr("\"model\": \"espresso\""));
  EXPECT_EQ(parseScene(text, "scene.json", cell).state, scene);
  // The design's catalogue has no espresso cup: the field names it and what there is.
  try {
    (void)parseScene(text, "scene.json");
    FAIL() << "no exception";
  } catch (const SceneError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr(".model: no cup \"espresso\" in the cell's catalogue (it has cup)"));
  }
}

TEST(SecondCatalogue, EveryPolicyClearsEveryTier) {
  const PlanningModel model = makePlanningModel(secondCatalogue());
  const OutcomeSimulator simulator(model, NoiseModel::off());
  const SimpleTimeModel time;
  for (const std::string_view name : policyNames()) {
    const auto policy = makePolicy(name, model);
    for (const Tier tier : {Tier::Cups0, Tier::Bowls0, Tier::Utensils0, Tier::One, Tier::Two}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const TableState scene = generateScene(tier, seed, model.cell);
        EpisodeOptions options;
        options.record_actions = false;
        const RunMetrics r =
            runEpisode(scene, *policy, simulator, time, seed, options);  // rules checked
        EXPECT_TRUE(r.cleared) << name << ", tier " << toString(tier) << ", seed " << seed;
        EXPECT_EQ(r.binned, r.items);
        if (name != "random" && (tier == Tier::Two || tier == Tier::One)) {
          EXPECT_GT(r.opt, 1.0) << name << " carries more than one item a trip, tier "
                                << toString(tier);
        }
      }
    }
  }
}

}  // namespace
}  // namespace busboy
