// The robot-table fit: exact on noiseless points, the expected residual with noise, and refusals
// that say why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "calibration/robot_table_fit.h"
#include "common/rng.h"

namespace busboy {
namespace {

Eigen::Isometry3d randomPose(Rng& rng) {
  Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  q.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return pose;
}

// Points on the table and the base positions that a robot at `base_to_table` reports for them.
std::vector<PointPair> pairsFor(const Eigen::Isometry3d& base_to_table,
                                const std::vector<Eigen::Vector3d>& table, Rng& rng, double sigma) {
  std::vector<PointPair> pairs;
  for (const Eigen::Vector3d& t : table) {
    const Eigen::Vector3d noise(rng.normal(0, sigma), rng.normal(0, sigma), rng.normal(0, sigma));
    pairs.push_back(PointPair{base_to_table.inverse() * t + noise, t});
  }
  return pairs;
}

// Three well spread points, then random ones.
std::vector<Eigen::Vector3d> tablePoints(Rng& rng, int n) {
  std::vector<Eigen::Vector3d> points{{-0.3, -0.25, 0.0}, {0.3, -0.25, 0.02}, {0.0, 0.25, 0.05}};
  points.resize(static_cast<std::size_t>(std::min(n, 3)));
  for (int i = 3; i < n; ++i)
    points.emplace_back(rng.uniform(-0.35, 0.35), rng.uniform(-0.28, 0.28), rng.uniform(0, 0.1));
  return points;
}

TEST(RobotTableFit, ExactOnNoiselessPointsFromRandomPoses) {
  Rng rng(14);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Isometry3d truth = randomPose(rng);
    const int n = 3 + trial % 6;
    const auto fit = fitRobotToTable(pairsFor(truth, tablePoints(rng, n), rng, 0.0));
    ASSERT_TRUE(fit.ok()) << fit.reason;
    EXPECT_LT((fit->base_to_table.matrix() - truth.matrix()).cwiseAbs().maxCoeff(), 1e-9)
        << "trial " << trial;
    EXPECT_LT(fit->worst_residual_m, 1e-9);
    EXPECT_EQ(fit->residuals_m.size(), static_cast<std::size_t>(n));
  }
}

TEST(RobotTableFit, ExactOnCoplanarBoardPoints) {
  // The board's marked points all lie at z = 0: the fit must not come back a reflection.
  const CharucoBoardSpec board;
  const auto marked = boardMarkedPoints(board);
  ASSERT_EQ(marked.size(), 4u);
  std::vector<Eigen::Vector3d> table;
  for (const auto& m : marked) table.push_back(m.in_table);
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.translation() = Eigen::Vector3d(0.0, -0.42, 0.0);
  truth.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Rng rng(1);
  const auto fit = fitRobotToTable(pairsFor(truth, table, rng, 0.0));
  ASSERT_TRUE(fit.ok()) << fit.reason;
  EXPECT_LT((fit->base_to_table.matrix() - truth.matrix()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(fit->base_to_table.linear().determinant(), 0.0);
}

TEST(RobotTableFit, NoiseGivesTheExpectedResidual) {
  // Isotropic noise of sigma per axis on N points: the fit absorbs 6 of the 3N degrees of
  // freedom, so the RMS residual is about sigma * sqrt(3 (N - 2) / N).
  Rng rng(7);
  const double sigma = 0.0005;
  const int n = 40;
  double sum_squares = 0.0;
  const int trials = 50;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::Isometry3d truth = randomPose(rng);
    RobotTableFitOptions options;
    options.max_residual_m = 1.0;
    const auto fit = fitRobotToTable(pairsFor(truth, tablePoints(rng, n), rng, sigma), options);
    ASSERT_TRUE(fit.ok()) << fit.reason;
    sum_squares += fit->rms_residual_m * fit->rms_residual_m;
    // The points' middle is where the fit is best determined.
    const Eigen::Vector3d middle = truth.inverse() * Eigen::Vector3d(0.0, 0.0, 0.05);
    EXPECT_LT((fit->base_to_table * middle - truth * middle).norm(), 0.0005);
  }
  const double expected = sigma * std::sqrt(3.0 * (n - 2) / n);
  EXPECT_NEAR(std::sqrt(sum_squares / trials), expected, 0.05 * expected);
}

TEST(RobotTableFit, RefusesFewerThanThreePoints) {
  Rng rng(3);
  const auto fit =
      fitRobotToTable(pairsFor(Eigen::Isometry3d::Identity(), tablePoints(rng, 2), rng, 0.0));
  ASSERT_FALSE(fit.ok());
  EXPECT_NE(fit.reason.find("2 point pairs, at least 3"), std::string::npos) << fit.reason;
}

TEST(RobotTableFit, RefusesCollinearPoints) {
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 5; ++i) line.emplace_back(-0.2 + 0.1 * i, 0.05 + 0.05 * i, 0.0);
  Rng rng(4);
  const auto fit = fitRobotToTable(pairsFor(randomPose(rng), line, rng, 0.0));
  ASSERT_FALSE(fit.ok());
  EXPECT_NE(fit.reason.find("5 points in the table frame are collinear"), std::string::npos)
      << fit.reason;
  EXPECT_NE(fit.reason.find("0.0000 m from their common line"), std::string::npos) << fit.reason;
}

TEST(RobotTableFit, RefusesCoincidentPoints) {
  const std::vector<Eigen::Vector3d> same(4, Eigen::Vector3d(0.1, 0.1, 0.0));
  Rng rng(5);
  const auto fit = fitRobotToTable(pairsFor(randomPose(rng), same, rng, 0.0));
  ASSERT_FALSE(fit.ok());
  EXPECT_NE(fit.reason.find("collinear or coincident"), std::string::npos) << fit.reason;
}

TEST(RobotTableFit, RefusesAResidualOverTheLimitNamingThePair) {
  Rng rng(6);
  auto pairs = pairsFor(randomPose(rng), tablePoints(rng, 6), rng, 0.0);
  pairs[4].in_base += Eigen::Vector3d(0.0, 0.0, 0.02);  // the TCP pressed 2 cm too deep
  const auto fit = fitRobotToTable(pairs);
  ASSERT_FALSE(fit.ok());
  EXPECT_NE(fit.reason.find("pair 4"), std::string::npos) << fit.reason;
  EXPECT_NE(fit.reason.find("more than 0.0020 m"), std::string::npos) << fit.reason;
}

TEST(RobotTableFit, ThrowsForANonFiniteCoordinateNamingThePair) {
  Rng rng(8);
  auto pairs = pairsFor(Eigen::Isometry3d::Identity(), tablePoints(rng, 4), rng, 0.0);
  pairs[2].in_table.x() = std::nan("");
  try {
    (void)fitRobotToTable(pairs);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pair 2"), std::string::npos) << e.what();
  }
}

TEST(RobotTableFit, MarkedPointsAreTheCornerSquaresInnerCorners) {
  const CharucoBoardSpec board;  // 9 x 7 squares of 0.065 m, centred on the table
  const auto marked = boardMarkedPoints(board);
  ASSERT_EQ(marked.size(), 4u);
  // One square in from the board's edges, 0.2925 m and 0.2275 m from the centre; the image's top
  // at +y.
  EXPECT_LT((marked[0].in_table - Eigen::Vector3d(-0.2275, 0.1625, 0.0)).norm(), 1e-12);
  EXPECT_LT((marked[1].in_table - Eigen::Vector3d(0.2275, 0.1625, 0.0)).norm(), 1e-12);
  EXPECT_LT((marked[2].in_table - Eigen::Vector3d(-0.2275, -0.1625, 0.0)).norm(), 1e-12);
  EXPECT_LT((marked[3].in_table - Eigen::Vector3d(0.2275, -0.1625, 0.0)).norm(), 1e-12);
  EXPECT_EQ(marked[3].corner_id, 47);
  EXPECT_NE(marked[0].name.find("top-left"), std::string::npos);
}

}  // namespace
}  // namespace busboy
