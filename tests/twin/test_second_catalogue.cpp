// The second tableware catalogue (resources/cells/two-cups-and-a-plate.json) through the twin and
// the detector: the twin draws each model from its dimensions, and the detector tells the two
// cup sizes and the plate from the design's bowl, alone and nested, with the D455's artefacts on.
#include <gtest/gtest.h>

#include "camera_rig.h"
#include "execution/cell_motion.h"
#include "kinematics/urdf_robot.h"
#include "model/cell_file.h"
#include "perception/detection_score.h"
#include "perception/item_detector.h"
#include "planning/policy.h"
#include "scenario/tiers.h"
#include "sim/episode.h"
#include "twin_cells.h"

namespace busboy {
namespace {

const CellParameters& secondCatalogue() {
  static const CellParameters cell =
      readCellFile(resourceDirectory() / "cells" / "two-cups-and-a-plate.json").cell;
  return cell;
}

Item dish(const std::string& id, Kind kind, int model, double x, double y) {
  Item it{id, kind, UtensilVariant::None, x, y, 0.0};
  it.model = model;
  return it;
}

// The detected stacks' models bottom to top, at the stack nearest (x, y), as "plate+espresso".
std::string modelsAt(const Detection& d, double x, double y, const TablewareDimensions& dims) {
  const Stack* best = nullptr;
  for (const Stack& s : d.state.stacks()) {
    if (!best ||
        distance(s.bottom().centre(), Vec2{x, y}) < distance(best->bottom().centre(), Vec2{x, y}))
      best = &s;
  }
  if (!best || distance(best->bottom().centre(), Vec2{x, y}) > 0.01) return "nothing";
  std::string out;
  for (const Item& it : best->items) {
    out += (out.empty() ? "" : "+") + catalogueName(it, dims);
  }
  return out;
}

CameraRigOptions withArtifacts() {
  CameraRigOptions o;
  o.artifacts.enabled = true;
  return o;
}

TEST(SecondCatalogueDetection, TellsEveryModelAloneAndNested) {
  const CellParameters& cell = secondCatalogue();
  CameraRig rig(withArtifacts(), cell);
  const TableState truth(
      cell.table,
      {Stack{{dish("cup-1", Kind::Cup, 0, -0.25, 0.17)}},
       Stack{{dish("cup-2", Kind::Cup, 1, -0.08, 0.2)}},
       Stack{{dish("cup-3", Kind::Cup, 0, 0.1, 0.18), dish("cup-4", Kind::Cup, 1, 0.1, 0.18)}},
       Stack{{dish("bowl-1", Kind::Bowl, 1, -0.22, -0.1)}},
       Stack{{dish("bowl-2", Kind::Bowl, 1, 0.02, -0.12),
              dish("bowl-3", Kind::Bowl, 1, 0.02, -0.12)}},
       Stack{{dish("bowl-4", Kind::Bowl, 1, 0.25, -0.1), dish("bowl-5", Kind::Bowl, 0, 0.25, -0.1),
              dish("cup-5", Kind::Cup, 1, 0.25, -0.1)}},
       Stack{{dish("bowl-6", Kind::Bowl, 0, 0.28, 0.17)}}},
      cell.tableware);
  Rng rng(5);
  const Detection d = detectItems(rig.shoot(truth, rng), cell);
  const DetectionScore s = scoreDetection(truth, d.state);
  for (const std::string& m : s.mistakes) ADD_FAILURE() << m;
  EXPECT_EQ(s.kind_right, s.true_items) << "every dish of its own model";
  EXPECT_EQ(modelsAt(d, -0.08, 0.2, cell.tableware), "espresso");
  EXPECT_EQ(modelsAt(d, 0.1, 0.18, cell.tableware), "cup+espresso");
  EXPECT_EQ(modelsAt(d, -0.22, -0.1, cell.tableware), "plate");
  EXPECT_EQ(modelsAt(d, 0.02, -0.12, cell.tableware), "plate+plate");
  EXPECT_EQ(modelsAt(d, 0.25, -0.1, cell.tableware), "plate+bowl+espresso");
}

TEST(SecondCatalogueDetection, FindsTheTiersOfTheSecondCatalogue) {
  const CellParameters& cell = secondCatalogue();
  CameraRig rig(withArtifacts(), cell);
  DetectionScore total;
  for (const Tier tier : {Tier::Cups0, Tier::Bowls0, Tier::One, Tier::Two}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const TableState truth = generateScene(tier, seed, cell);
      Rng rng(seed);
      total.add(scoreDetection(truth, detectItems(rig.shoot(truth, rng), cell).state));
    }
  }
  for (const std::string& m : total.mistakes) std::cout << "  " << m << "\n";
  for (const Kind k : {Kind::Cup, Kind::Bowl}) {
    EXPECT_GE(total.recall(k), 0.99) << toString(k);
    EXPECT_GE(total.precision(k), 0.99) << toString(k);
  }
  EXPECT_GE(total.kindAccuracy(), 0.99);
  EXPECT_GE(total.stackAccuracy(), 0.95);
}

TEST(SecondCatalogueDetection, TheCellClearsTablesItSeesOnlyThroughTheCamera) {
  // The closed loop the console runs: every decision from the detection of a rendered frame, the
  // detector told the cell's own catalogue.
  const CellParameters& cell = secondCatalogue();
  const PlanningModel model = makePlanningModel(cell);
  const OutcomeSimulator simulator(model, NoiseModel::off());
  const auto motion = std::make_shared<const CellMotion>(defaultCellRobot(), cell);
  CameraRig rig(withArtifacts(), cell);
  for (const Tier tier : {Tier::One, Tier::Two}) {
    const TableState scene = generateScene(tier, 4, cell);
    auto c = perceivingTwinCell(rig, motion, {}, scene, 4, simulator);
    const RunMetrics r = runEpisode(*c, *makePolicy("consolidate", model), model, 4);
    EXPECT_TRUE(r.cleared) << toString(tier) << ": " << r.left_on_table << " left";
    EXPECT_EQ(r.binned, r.items);
    EXPECT_GT(r.opt, 1.5) << toString(tier);
  }
}

}  // namespace
}  // namespace busboy
