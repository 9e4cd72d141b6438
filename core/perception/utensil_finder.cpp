#include "perception/utensil_finder.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "model/vec.h"
#include "perception/utensil_shape.h"

namespace busboy {
namespace {

Eigen::Vector2d axisOf(double theta) { return {std::cos(theta), std::sin(theta)}; }
Eigen::Vector2d normalOf(double theta) { return {-std::sin(theta), std::cos(theta)}; }

Eigen::Vector2d at(const HeightMap& map, int index) {
  return map.cellCentre(index % map.columns(), index / map.columns());
}
double heightOf(const HeightMap& map, int index) {
  return map.heights()[static_cast<std::size_t>(index)];
}

// The principal axis angle of the cells' second moment about `origin`, in [0, pi).
double principalAngle(const HeightMap& map, const std::vector<int>& cells,
                      const Eigen::Vector2d& origin) {
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  for (const int i : cells) {
    const Eigen::Vector2d d = at(map, i) - origin;
    m += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(m);
  const Eigen::Vector2d major = solver.eigenvectors().col(1);
  return wrapAxisAngle(std::atan2(major.y(), major.x()));
}

// The line with the most cells within a window of +-half_width: angle and offset along its normal.
std::pair<double, double> bestLine(const HeightMap& map, const std::vector<int>& cells,
                                   const UtensilFinderParameters& p) {
  const double bin = 0.5 * map.cell();
  const int window = static_cast<int>(std::lround(2.0 * p.window_half_width / bin));
  int best_count = -1;
  std::pair<double, double> best{0.0, 0.0};
  std::vector<int> histogram;
  for (int k = 0; k < p.angle_steps; ++k) {
    const double theta = std::numbers::pi * k / p.angle_steps;
    const Eigen::Vector2d n = normalOf(theta);
    double lo = 1e9;
    double hi = -1e9;
    for (const int i : cells) {
      const double t = at(map, i).dot(n);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    histogram.assign(static_cast<std::size_t>((hi - lo) / bin) + 2, 0);
    for (const int i : cells) ++histogram[static_cast<std::size_t>((at(map, i).dot(n) - lo) / bin)];
    int sum = 0;
    for (std::size_t b = 0; b < histogram.size(); ++b) {
      sum += histogram[b];
      if (b >= static_cast<std::size_t>(window))
        sum -= histogram[b - static_cast<std::size_t>(window)];
      if (sum > best_count) {
        best_count = sum;
        best = {theta, lo + (static_cast<double>(b) + 1.0 - 0.5 * window) * bin};
      }
    }
  }
  return best;
}

// Whether the axis between s0 and s1 (m from origin) shows no bare table anywhere: something
// stands over the gap (a cup over the middle of a fork), so the two sides may be one utensil.
bool hiddenBetween(const HeightMap& map, const Eigen::Vector2d& origin, const Eigen::Vector2d& u,
                   double s0, double s1, double min_height) {
  for (double s = s0 + map.cell(); s < s1 - 0.5 * map.cell(); s += map.cell()) {
    const Eigen::Vector2d q = origin + u * s;
    const std::optional<double> h = map.heightAt(q.x(), q.y());
    if (h && *h < min_height) return false;
  }
  return true;
}

// The longest run of the cells along the axis through `origin` at `theta`: gaps up to max_gap,
// or any gap that something hides, are bridged.
std::vector<int> longestRun(const HeightMap& map, std::vector<int> cells,
                            const Eigen::Vector2d& origin, double theta,
                            const UtensilFinderParameters& p) {
  const Eigen::Vector2d u = axisOf(theta);
  const auto s_of = [&](int i) { return (at(map, i) - origin).dot(u); };
  std::sort(cells.begin(), cells.end(), [&](int a, int b) { return s_of(a) < s_of(b); });
  std::size_t best_begin = 0;
  std::size_t best_end = 0;
  std::size_t begin = 0;
  for (std::size_t i = 0; i <= cells.size(); ++i) {
    bool split = i == cells.size();
    if (!split && i > 0) {
      const double s0 = s_of(cells[i - 1]);
      const double s1 = s_of(cells[i]);
      split = s1 - s0 > p.max_gap &&
              (s1 - s0 > p.max_length || !hiddenBetween(map, origin, u, s0, s1, p.min_height));
    }
    if (!split) continue;
    if (i - begin > best_end - best_begin) {
      best_begin = begin;
      best_end = i;
    }
    begin = i;
  }
  return {cells.begin() + static_cast<std::ptrdiff_t>(best_begin),
          cells.begin() + static_cast<std::ptrdiff_t>(best_end)};
}

// Whether the map shows the bare table at p: seen, and lower than any object.
bool bareTable(const HeightMap& map, const Eigen::Vector2d& p, double min_height) {
  const std::optional<double> h = map.heightAt(p.x(), p.y());
  return h && *h < min_height;
}

// Everything about a utensil on the line through `origin` at `theta` from the cells it explains.
// In a dish (`in_dish`) it is centred on origin; free, it is centred on its run, or, when one end
// runs into something that hides it (a dish's rim), half a utensil from the end that is clear.
FoundUtensil describe(const HeightMap& map, std::vector<int> cells, const Eigen::Vector2d& origin,
                      double theta, bool in_dish, const UtensilFinderParameters& p) {
  FoundUtensil u;
  u.theta = theta;
  u.cells = std::move(cells);
  const Eigen::Vector2d axis = axisOf(theta);
  const Eigen::Vector2d normal = normalOf(theta);
  double lo = 1e9;
  double hi = -1e9;
  double t_sum = 0.0;
  std::vector<double> heights;
  for (const int i : u.cells) {
    const Eigen::Vector2d d = at(map, i) - origin;
    lo = std::min(lo, d.dot(axis));
    hi = std::max(hi, d.dot(axis));
    t_sum += d.dot(normal);
    heights.push_back(heightOf(map, i));
  }
  u.visible_length = hi - lo + map.cell();
  const double t_mean = u.cells.empty() ? 0.0 : t_sum / static_cast<double>(u.cells.size());
  const Eigen::Vector2d line = origin + normal * t_mean;
  double centre_s = 0.5 * (lo + hi);
  if (!in_dish) {
    const auto clear = [&](double s_end, double outward) {
      for (int k = 1; k <= 3; ++k) {
        if (!bareTable(map, line + axis * (s_end + outward * k * map.cell()), p.min_height))
          return false;
      }
      return true;
    };
    const bool lo_clear = clear(lo, -1.0);
    const bool hi_clear = clear(hi, 1.0);
    if (lo_clear && !hi_clear) centre_s = std::max(centre_s, lo + kVisibleHalfLength);
    if (hi_clear && !lo_clear) centre_s = std::min(centre_s, hi - kVisibleHalfLength);
  }
  u.centre = in_dish ? origin : Eigen::Vector2d(line + axis * centre_s);
  std::nth_element(heights.begin(),
                   heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2),
                   heights.end());
  u.median_height = heights.empty() ? 0.0 : heights[heights.size() / 2];
  std::vector<double> middle;
  for (const int i : u.cells) {
    if (std::abs((at(map, i) - u.centre).dot(axis)) <= p.middle_half_length)
      middle.push_back(heightOf(map, i));
  }
  std::nth_element(middle.begin(), middle.begin() + static_cast<std::ptrdiff_t>(middle.size() / 2),
                   middle.end());
  u.middle_height = middle.empty() ? u.median_height : middle[middle.size() / 2];

  WidthProfile profile;
  double top = -1.0;
  double top_s = 0.0;
  for (const int i : u.cells) {
    const double s = (at(map, i) - u.centre).dot(axis);
    profile.add(s, map.cell() * map.cell());
    const double h = heightOf(map, i);
    if (h > top || (h == top && std::abs(s) < std::abs(top_s))) {
      top = h;
      top_s = s;
    }
  }
  for (int b = 0; b < WidthProfile::kBins; ++b) {
    const Eigen::Vector2d on_axis = u.centre + axis * WidthProfile::binCentre(b);
    if (in_dish) {
      // The middle is where a second utensil in the dish crosses; fork and spoon agree there.
      if (std::abs(WidthProfile::binCentre(b)) < p.crossing_half_length) profile.markHidden(b);
      continue;
    }
    if (bareTable(map, on_axis, p.min_height)) profile.markBare(b);
    // Across the axis: something higher than a utensil (a dish's rim) over its width, or cells
    // unseen within its narrowest part (it is behind a taller thing, seen from the camera), hide
    // part of its width. Its own occlusion shadow on the table lies just outside its edges.
    for (double t = -p.window_half_width; t <= p.window_half_width + 1e-9; t += 0.5 * map.cell()) {
      const std::optional<double> h =
          map.heightAt(on_axis.x() + normal.x() * t, on_axis.y() + normal.y() * t);
      if ((h && *h > p.max_height) || (!h && std::abs(t) <= p.core_half_width))
        profile.markHidden(b);
    }
  }
  const VariantFit fit = classifyVariant(profile);
  u.variant = fit.variant;
  u.variant_confidence = fit.confidence;
  // The highest point, on the axis.
  const Eigen::Vector2d g = u.centre + axis * top_s;
  u.grasp_point = Eigen::Vector3d(g.x(), g.y(), top);
  return u;
}

void removeCells(std::vector<int>& from, const std::vector<int>& taken) {
  std::vector<int> sorted = taken;
  std::sort(sorted.begin(), sorted.end());
  std::erase_if(from, [&](int i) { return std::binary_search(sorted.begin(), sorted.end(), i); });
}

std::vector<int> withinLine(const HeightMap& map, const std::vector<int>& cells,
                            const Eigen::Vector2d& origin, double theta, double half_width,
                            double reach) {
  std::vector<int> out;
  const Eigen::Vector2d u = axisOf(theta);
  const Eigen::Vector2d n = normalOf(theta);
  for (const int i : cells) {
    const Eigen::Vector2d d = at(map, i) - origin;
    if (std::abs(d.dot(n)) <= half_width && std::abs(d.dot(u)) <= reach) out.push_back(i);
  }
  return out;
}

// Utensils peeled off one blob's cells, best line first; the cells no utensil explains stay.
std::vector<FoundUtensil> peelLines(const HeightMap& map, std::vector<int>& cells,
                                    const UtensilFinderParameters& p) {
  std::vector<FoundUtensil> found;
  const double min_cells =
      p.min_length * 2.0 * p.window_half_width / (map.cell() * map.cell()) * 0.5;
  std::vector<int> rejected;  // lines too short to be a utensil: left for the caller
  while (static_cast<double>(cells.size()) >= min_cells) {
    const auto [theta0, offset] = bestLine(map, cells, p);
    const Eigen::Vector2d origin = normalOf(theta0) * offset;
    std::vector<int> inliers = withinLine(map, cells, origin, theta0, p.inlier_half_width, 1e9);
    // Refined on its own cells: the principal axis through their mean.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const int i : inliers) mean += at(map, i);
    mean /= static_cast<double>(std::max<std::size_t>(1, inliers.size()));
    const double theta = principalAngle(map, longestRun(map, inliers, origin, theta0, p), mean);
    std::vector<int> run = longestRun(
        map, withinLine(map, cells, mean, theta, p.inlier_half_width, 1e9), mean, theta, p);
    Eigen::Vector2d run_mean = Eigen::Vector2d::Zero();
    for (const int i : run) run_mean += at(map, i);
    run_mean /= static_cast<double>(std::max<std::size_t>(1, run.size()));
    FoundUtensil u = describe(map, run, run_mean, theta, false, p);
    if (u.visible_length < p.min_length || static_cast<double>(run.size()) < min_cells) {
      // Not a utensil: set these cells aside so the next line can be tried.
      const std::vector<int>& aside = run.empty() ? inliers : run;
      if (aside.empty()) break;
      removeCells(cells, aside);
      rejected.insert(rejected.end(), aside.begin(), aside.end());
      continue;
    }
    removeCells(cells, u.cells);
    found.push_back(std::move(u));
  }
  cells.insert(cells.end(), rejected.begin(), rejected.end());
  return found;
}

}  // namespace

std::vector<FoundUtensil> findBrokenUtensils(const HeightMap& map, std::vector<int>& cells,
                                             const UtensilFinderParameters& p) {
  return peelLines(map, cells, p);
}

std::vector<FoundUtensil> findFreeUtensils(const HeightMap& map, std::vector<int>& cells,
                                           const UtensilFinderParameters& p) {
  // One connected blob at a time: lines are searched among the cells that can belong together.
  cv::Mat mask(map.rows(), map.columns(), CV_8UC1, cv::Scalar(0));
  for (const int i : cells) mask.at<std::uint8_t>(i / map.columns(), i % map.columns()) = 255;
  cv::Mat labels;
  const int count = cv::connectedComponents(mask, labels, 8, CV_32S);
  std::vector<std::vector<int>> blobs(static_cast<std::size_t>(std::max(count, 1)));
  for (const int i : cells)
    blobs[static_cast<std::size_t>(labels.at<int>(i / map.columns(), i % map.columns()))].push_back(
        i);
  std::vector<FoundUtensil> found;
  std::vector<int> left;
  for (std::vector<int>& blob : blobs) {
    std::vector<FoundUtensil> in_blob = peelLines(map, blob, p);
    for (FoundUtensil& u : in_blob) found.push_back(std::move(u));
    left.insert(left.end(), blob.begin(), blob.end());
  }
  cells = std::move(left);
  return found;
}

std::vector<FoundUtensil> findUtensilsThrough(const HeightMap& map, std::vector<int>& evidence,
                                              const Eigen::Vector2d& centre,
                                              const UtensilFinderParameters& p) {
  std::vector<FoundUtensil> found;
  std::vector<double> taken_angles;
  while (static_cast<int>(evidence.size()) >= p.min_in_dish_cells) {
    int best_count = 0;
    double best_theta = 0.0;
    for (int k = 0; k < p.angle_steps; ++k) {
      const double theta = std::numbers::pi * k / p.angle_steps;
      const bool near_taken = std::any_of(taken_angles.begin(), taken_angles.end(), [&](double a) {
        const double d = std::abs(theta - a);
        return std::min(d, std::numbers::pi - d) < p.min_crossing_angle;
      });
      if (near_taken) continue;
      const auto n = static_cast<int>(
          withinLine(map, evidence, centre, theta, p.window_half_width, p.reach).size());
      if (n > best_count) {
        best_count = n;
        best_theta = theta;
      }
    }
    if (best_count < p.min_in_dish_cells) break;
    std::vector<int> inliers =
        withinLine(map, evidence, centre, best_theta, p.inlier_half_width, p.reach);
    const double theta = principalAngle(map, inliers, centre);
    inliers = withinLine(map, evidence, centre, theta, p.inlier_half_width, p.reach);
    const Eigen::Vector2d u = axisOf(theta);
    const auto positive = std::count_if(inliers.begin(), inliers.end(),
                                        [&](int i) { return (at(map, i) - centre).dot(u) > 0.0; });
    const double share = static_cast<double>(std::min<std::ptrdiff_t>(
                             positive, static_cast<std::ptrdiff_t>(inliers.size()) - positive)) /
                         static_cast<double>(inliers.size());
    taken_angles.push_back(best_theta);
    if (share < p.min_in_dish_half_share) continue;  // one-sided: not a utensil through the centre
    removeCells(evidence, inliers);
    found.push_back(describe(map, std::move(inliers), centre, theta, true, p));
  }
  if (found.size() < 2) return found;
  // Utensils crossing at a small angle share cells near the centre, which pull each axis towards
  // the other: share the cells out to the nearer axis and refit, a few times.
  std::vector<int> all;
  for (const FoundUtensil& u : found) all.insert(all.end(), u.cells.begin(), u.cells.end());
  std::vector<double> angles;
  for (const FoundUtensil& u : found) angles.push_back(u.theta);
  std::vector<std::vector<int>> share(found.size());
  for (int pass = 0; pass < 3; ++pass) {
    for (auto& cells : share) cells.clear();
    for (const int i : all) {
      const Eigen::Vector2d d = at(map, i) - centre;
      std::size_t nearest = 0;
      for (std::size_t k = 1; k < angles.size(); ++k) {
        if (std::abs(d.dot(normalOf(angles[k]))) < std::abs(d.dot(normalOf(angles[nearest]))))
          nearest = k;
      }
      share[nearest].push_back(i);
    }
    for (std::size_t k = 0; k < angles.size(); ++k) {
      if (share[k].size() >= 8) angles[k] = principalAngle(map, share[k], centre);
    }
  }
  for (std::size_t k = 0; k < found.size(); ++k) {
    // Each keeps its own line's cells (the crossing counts for both) under its refined axis.
    found[k] = describe(map, withinLine(map, all, centre, angles[k], p.inlier_half_width, p.reach),
                        centre, angles[k], true, p);
  }
  return found;
}

std::pair<FoundUtensil, FoundUtensil> splitTwoDeep(const HeightMap& map, const FoundUtensil& u,
                                                   double support, const UtensilDimensions& dims,
                                                   bool in_dish, const UtensilFinderParameters& p) {
  const Eigen::Vector2d axis = axisOf(u.theta);
  const double half = 0.5 * dims.length;
  std::vector<int> top;
  std::vector<int> bottom;
  for (const int i : u.cells) {
    const double s = (at(map, i) - u.centre).dot(axis);
    // A lone utensil's top surface: its arch, highest in the middle, plus its thickness.
    const double arch =
        (dims.highest_point - dims.thickness) * std::max(0.0, 1.0 - (s / half) * (s / half)) +
        dims.thickness;
    (heightOf(map, i) - support - arch > 0.5 * dims.thickness ? top : bottom).push_back(i);
  }
  // Only where the bottom one shows enough of itself beside the top one do the axes part, and
  // never further than the pair's own outline allows (both lie within it).
  const bool shown = static_cast<double>(bottom.size()) >=
                         p.min_bottom_share * static_cast<double>(u.cells.size()) &&
                     top.size() >= 8;
  const auto offAxis = [&](double a) {
    const double d = std::abs(wrapAxisAngle(a) - wrapAxisAngle(u.theta));
    return std::min(d, std::numbers::pi - d);
  };
  double top_theta = shown ? principalAngle(map, top, u.centre) : u.theta;
  double bottom_theta = shown ? principalAngle(map, bottom, u.centre) : u.theta;
  const bool apart = shown && offAxis(top_theta) <= p.max_pair_spread &&
                     offAxis(bottom_theta) <= p.max_pair_spread;
  if (!apart) top_theta = bottom_theta = u.theta;
  FoundUtensil upper = describe(map, u.cells, u.centre, top_theta, true, p);
  FoundUtensil lower = describe(map, apart ? bottom : u.cells, u.centre, bottom_theta, true, p);
  if (!in_dish) {
    upper.centre = lower.centre = u.centre;
  }
  return {lower, upper};
}

}  // namespace busboy
