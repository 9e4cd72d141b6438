#include "perception/dish_finder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "model/stack_geometry.h"
#include "perception/circle_fit.h"

namespace busboy {
namespace {

struct Offset {
  int dc;
  int dr;
};

// The integer offsets within half a cell of a circle of `radius` cells.
std::vector<Offset> ringOffsets(double radius) {
  std::vector<Offset> out;
  const int reach = static_cast<int>(std::ceil(radius + 1.0));
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      if (std::abs(std::sqrt(static_cast<double>(dc * dc + dr * dr)) - radius) <= 0.5)
        out.push_back({dc, dr});
    }
  }
  return out;
}

// Cells that are the highest of their neighbourhood (within lip_band) and high enough for a lip.
std::vector<std::uint8_t> lipMask(const HeightMap& map, double lip_min_height,
                                  const DishFinderParameters& p) {
  const std::vector<float>& h = map.heights();
  cv::Mat heights(map.rows(), map.columns(), CV_32F);
  for (int i = 0; i < static_cast<int>(h.size()); ++i) {
    heights.at<float>(i / map.columns(), i % map.columns()) =
        std::isnan(h[static_cast<std::size_t>(i)]) ? -1.0f : h[static_cast<std::size_t>(i)];
  }
  const cv::Mat window =
      cv::getStructuringElement(cv::MORPH_RECT, cv::Size(p.lip_window, p.lip_window));
  cv::Mat local_max;
  cv::Mat local_min;
  cv::dilate(heights, local_max, window);
  cv::erode(heights, local_min, window);
  std::vector<std::uint8_t> lip(h.size(), 0);
  for (int i = 0; i < static_cast<int>(h.size()); ++i) {
    const int r = i / map.columns();
    const int c = i % map.columns();
    const float v = heights.at<float>(r, c);
    // A rim drops away steeply beside it; a flat dish floor high in a stack does not.
    lip[static_cast<std::size_t>(i)] = v >= lip_min_height &&
                                       v >= local_max.at<float>(r, c) - p.lip_band &&
                                       v - local_min.at<float>(r, c) >= p.lip_drop;
  }
  return lip;
}

struct Peak {
  DishModel dish;
  int index;
  double support;
};

// Hough votes of every lip cell for the centres of rims of one model; peaks above min_support.
void votePeaks(const HeightMap& map, const std::vector<int>& lip_cells, DishModel dish,
               double rim_radius, const DishFinderParameters& p, std::vector<Peak>& peaks) {
  const int columns = map.columns();
  const int rows = map.rows();
  const std::vector<Offset> ring = ringOffsets(rim_radius / map.cell());
  std::vector<int> votes(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows), 0);
  for (const int i : lip_cells) {
    const int c = i % columns;
    const int r = i / columns;
    for (const Offset& o : ring) {
      const int cc = c + o.dc;
      const int rr = r + o.dr;
      if (cc >= 0 && rr >= 0 && cc < columns && rr < rows)
        ++votes[static_cast<std::size_t>(rr * columns + cc)];
    }
  }
  const int threshold =
      static_cast<int>(std::ceil(p.min_support * static_cast<double>(ring.size())));
  for (int r = 1; r + 1 < rows; ++r) {
    for (int c = 1; c + 1 < columns; ++c) {
      const int v = votes[static_cast<std::size_t>(r * columns + c)];
      if (v < threshold) continue;
      bool is_max = true;  // a plateau keeps its first cell
      for (int dr = -1; dr <= 1 && is_max; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int w = votes[static_cast<std::size_t>((r + dr) * columns + c + dc)];
          if (w > v || (w == v && (dr < 0 || (dr == 0 && dc < 0)))) {
            is_max = false;
            break;
          }
        }
      }
      if (is_max)
        peaks.push_back(
            {dish, r * columns + c, static_cast<double>(v) / static_cast<double>(ring.size())});
    }
  }
}

// The lip cells within `band` of the circle, fitted; nullopt when the fit strays from the model.
std::optional<DishRing> refine(const HeightMap& map, const std::vector<int>& lip_cells,
                               DishModel dish, Eigen::Vector2d centre, double rim_radius,
                               const DishFinderParameters& p) {
  DishRing ring;
  ring.dish = dish;
  double radius = rim_radius;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Eigen::Vector2d> points;
    ring.cells.clear();
    for (const int i : lip_cells) {
      const Eigen::Vector2d q = map.cellCentre(i % map.columns(), i / map.columns());
      if (std::abs((q - centre).norm() - radius) <= p.refine_band) {
        points.push_back(q);
        ring.cells.push_back(i);
      }
    }
    const std::optional<Circle> fit = fitCircle(points);
    if (!fit || std::abs(fit->radius - rim_radius) > p.radius_tolerance) return std::nullopt;
    centre = fit->centre;
    radius = fit->radius;
  }
  ring.centre = centre;
  ring.radius = radius;
  std::vector<double> heights;
  std::vector<bool> sectors(36, false);
  for (const int i : ring.cells) {
    heights.push_back(map.heights()[static_cast<std::size_t>(i)]);
    const Eigen::Vector2d d = map.cellCentre(i % map.columns(), i / map.columns()) - centre;
    const double a = std::atan2(d.y(), d.x()) + std::numbers::pi;
    sectors[std::min<std::size_t>(
        35, static_cast<std::size_t>(a / (2.0 * std::numbers::pi) * 36.0))] = true;
  }
  std::nth_element(heights.begin(),
                   heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2),
                   heights.end());
  ring.lip_height = heights[heights.size() / 2];
  ring.coverage = static_cast<double>(std::count(sectors.begin(), sectors.end(), true)) / 36.0;
  return ring;
}

// The middle of a model's rim, where its lip cells lie: the outer radius less half the wall.
double votingRadius(DishModel dish, const TablewareDimensions& dims) {
  const DishDimensions& d = dishDimensions(dish, dims);
  return d.rim_radius - 0.5 * d.wall;
}

// The dishes of a stack from the rims seen (one per model, widest first): every count of each
// model is scored by how far its predicted top-lip height of each model is from the measured one.
void decideComposition(DishStack& stack, const TablewareDimensions& dims,
                       const DishFinderParameters& p) {
  const std::size_t seen = stack.rings.size();
  std::vector<int> counts(seen, 1);
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    Stack candidate;
    std::vector<std::size_t> top_of(seen);
    for (std::size_t m = 0; m < seen; ++m) {
      for (int k = 0; k < counts[m]; ++k) {
        Item dish{"", stack.rings[m].dish.kind};
        dish.model = stack.rings[m].dish.model;
        candidate.items.push_back(dish);
      }
      top_of[m] = candidate.items.size() - 1;
    }
    const std::vector<double> lips = lipHeights(candidate, dims);
    double error = 0.0;
    for (std::size_t m = 0; m < seen; ++m)
      error = std::max(error, std::abs(lips[top_of[m]] - stack.rings[m].lip_height));
    if (error < best) {
      best = error;
      stack.dishes.clear();
      for (const Item& it : candidate.items) stack.dishes.push_back(dishModel(it));
    }
    // The next combination of counts, 1..max_per_kind each.
    std::size_t m = 0;
    while (m < seen && counts[m] == p.max_per_kind) counts[m++] = 1;
    if (m == seen) break;
    ++counts[m];
  }
  stack.height_error = best;
}

}  // namespace

std::vector<DishRing> findDishRings(const HeightMap& map, const TablewareDimensions& dims,
                                    const DishFinderParameters& p) {
  const std::vector<DishModel> models = allDishModels(dims);
  double lowest_dish = std::numeric_limits<double>::infinity();
  for (const DishModel m : models)
    lowest_dish = std::min(lowest_dish, dishDimensions(m, dims).height);
  const std::vector<std::uint8_t> lip =
      lipMask(map, std::min(p.lip_min_height, 0.75 * lowest_dish), p);
  std::vector<int> lip_cells;
  for (int i = 0; i < static_cast<int>(lip.size()); ++i) {
    if (lip[static_cast<std::size_t>(i)]) lip_cells.push_back(i);
  }
  // Wider models vote first, so that equal support keeps the order the design's bowls and cups had.
  std::vector<DishModel> by_width = models;
  std::stable_sort(by_width.begin(), by_width.end(), [&](DishModel a, DishModel b) {
    return votingRadius(a, dims) > votingRadius(b, dims);
  });
  std::vector<Peak> peaks;
  for (const DishModel m : by_width) votePeaks(map, lip_cells, m, votingRadius(m, dims), p, peaks);
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const Peak& a, const Peak& b) { return a.support > b.support; });

  std::vector<DishRing> rings;
  std::vector<std::uint8_t> claimed(lip.size(), 0);
  for (const Peak& peak : peaks) {
    const Eigen::Vector2d centre =
        map.cellCentre(peak.index % map.columns(), peak.index / map.columns());
    const double r = votingRadius(peak.dish, dims);
    std::optional<DishRing> ring = refine(map, lip_cells, peak.dish, centre, r, p);
    if (!ring) continue;
    const auto taken = std::count_if(ring->cells.begin(), ring->cells.end(), [&](int i) {
      return claimed[static_cast<std::size_t>(i)] != 0;
    });
    if (2 * taken > static_cast<std::ptrdiff_t>(ring->cells.size()))
      continue;  // another ring's cells
    const bool duplicate = std::any_of(rings.begin(), rings.end(), [&](const DishRing& o) {
      return o.dish == ring->dish && (o.centre - ring->centre).norm() < r;
    });
    if (duplicate) continue;
    for (const int i : ring->cells) claimed[static_cast<std::size_t>(i)] = 1;
    rings.push_back(std::move(*ring));
  }
  return rings;
}

std::vector<DishStack> groupDishStacks(const std::vector<DishRing>& rings,
                                       const TablewareDimensions& dims,
                                       const DishFinderParameters& p) {
  // Widest models first: a narrower ring joins the wider ring it is concentric with, one ring of
  // each model per stack.
  std::vector<std::size_t> order(rings.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto width = [&](std::size_t i) { return votingRadius(rings[i].dish, dims); };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return width(a) > width(b); });
  std::vector<DishStack> stacks;
  std::vector<bool> used(rings.size(), false);
  for (const std::size_t i : order) {
    if (used[i]) continue;
    DishStack stack;
    stack.rings.push_back(rings[i]);
    used[i] = true;
    for (const std::size_t j : order) {
      if (used[j] || !(width(j) < width(i))) continue;
      const double off = (rings[j].centre - rings[i].centre).norm();
      // Strictly narrower than the ring below it, so no model comes twice.
      if (off <= p.concentric && width(j) < votingRadius(stack.rings.back().dish, dims)) {
        stack.rings.push_back(rings[j]);
        used[j] = true;
      } else if (off > p.concentric && off + width(j) <= width(i) + p.concentric) {
        // Wholly inside this rim but off its centre: a dish in a dish stands at its centre, so
        // this is the inside of the stack (its inner walls, what lies in it), not a dish.
        used[j] = true;
      }
    }
    stack.centre = stack.rings.back().centre;
    decideComposition(stack, dims, p);
    double coverage = 1.0;
    for (const DishRing& r : stack.rings) coverage = std::min(coverage, r.coverage);
    stack.confidence = std::clamp(
        coverage * (1.0 - stack.height_error / (0.5 * dims.same_kind_nesting_rise)), 0.0, 1.0);
    stacks.push_back(std::move(stack));
  }
  return stacks;
}

double dishStackSurface(const std::vector<DishModel>& dishes, double r,
                        const TablewareDimensions& dims) {
  Stack stack;
  for (const DishModel k : dishes) {
    stack.items.push_back(Item{"", k.kind});
    stack.items.back().model = k.model;
  }
  const std::vector<double> base = baseHeights(stack, dims);
  double top = 0.0;
  for (std::size_t i = 0; i < dishes.size(); ++i) {
    const DishDimensions& d = dishDimensions(dishes[i], dims);
    const double inner_foot = d.base_radius - d.wall;
    const double inner_lip = d.rim_radius - d.wall;
    double z = 0.0;
    if (r > d.rim_radius) continue;
    if (r >= inner_lip) {
      z = d.height;
    } else if (r <= inner_foot) {
      z = dims.floor_thickness;
    } else {
      z = dims.floor_thickness +
          (d.height - dims.floor_thickness) * (r - inner_foot) / (inner_lip - inner_foot);
    }
    top = std::max(top, base[i] + z);
  }
  return top;
}

}  // namespace busboy
