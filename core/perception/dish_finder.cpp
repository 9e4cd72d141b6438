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
      if (std::abs(std::sqrt(static_cast<double>(dc * dc + dr * dr)) - radius) <= 0.5) out.push_back({dc, dr});
    }
  }
  return out;
}

// Cells that are the highest of their neighbourhood (within lip_band) and high enough for a lip.
std::vector<std::uint8_t> lipMask(const HeightMap& map, const DishFinderParameters& p) {
  const std::vector<float>& h = map.heights();
  cv::Mat heights(map.rows(), map.columns(), CV_32F);
  for (int i = 0; i < static_cast<int>(h.size()); ++i) {
    heights.at<float>(i / map.columns(), i % map.columns()) = std::isnan(h[static_cast<std::size_t>(i)]) ? -1.0f : h[static_cast<std::size_t>(i)];
  }
  const cv::Mat window = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(p.lip_window, p.lip_window));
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
    lip[static_cast<std::size_t>(i)] = v >= p.lip_min_height && v >= local_max.at<float>(r, c) - p.lip_band &&
                                       v - local_min.at<float>(r, c) >= p.lip_drop;
  }
  return lip;
}

struct Peak {
  Kind kind;
  int index;
  double support;
};

// Hough votes of every lip cell for the centres of rims of one kind; peaks above min_support.
void votePeaks(const HeightMap& map, const std::vector<int>& lip_cells, Kind kind, double rim_radius,
               const DishFinderParameters& p, std::vector<Peak>& peaks) {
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
      if (cc >= 0 && rr >= 0 && cc < columns && rr < rows) ++votes[static_cast<std::size_t>(rr * columns + cc)];
    }
  }
  const int threshold = static_cast<int>(std::ceil(p.min_support * static_cast<double>(ring.size())));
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
      if (is_max) peaks.push_back({kind, r * columns + c, static_cast<double>(v) / static_cast<double>(ring.size())});
    }
  }
}

// The lip cells within `band` of the circle, fitted; nullopt when the fit strays from the kind.
std::optional<DishRing> refine(const HeightMap& map, const std::vector<int>& lip_cells, Kind kind, Eigen::Vector2d centre,
                               double rim_radius, const DishFinderParameters& p) {
  DishRing ring;
  ring.kind = kind;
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
    sectors[std::min<std::size_t>(35, static_cast<std::size_t>(a / (2.0 * std::numbers::pi) * 36.0))] = true;
  }
  std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2), heights.end());
  ring.lip_height = heights[heights.size() / 2];
  ring.coverage = static_cast<double>(std::count(sectors.begin(), sectors.end(), true)) / 36.0;
  return ring;
}

// The dishes of a stack from the rims seen: every composition of bowls under cups is scored by
// how far its predicted top-lip height of each kind is from the measured one.
void decideComposition(DishStack& stack, const TablewareDimensions& dims, const DishFinderParameters& p) {
  std::optional<double> bowl_lip;
  std::optional<double> cup_lip;
  for (const DishRing& r : stack.rings) (r.kind == Kind::Bowl ? bowl_lip : cup_lip) = r.lip_height;
  double best = std::numeric_limits<double>::infinity();
  for (int bowls = bowl_lip ? 1 : 0; bowls <= (bowl_lip ? p.max_per_kind : 0); ++bowls) {
    for (int cups = cup_lip ? 1 : 0; cups <= (cup_lip ? p.max_per_kind : 0); ++cups) {
      Stack candidate;
      for (int k = 0; k < bowls + cups; ++k) candidate.items.push_back(Item{"", k < bowls ? Kind::Bowl : Kind::Cup});
      const std::vector<double> lips = lipHeights(candidate, dims);
      double error = 0.0;
      if (bowl_lip) error = std::max(error, std::abs(lips[static_cast<std::size_t>(bowls - 1)] - *bowl_lip));
      if (cup_lip) error = std::max(error, std::abs(lips.back() - *cup_lip));
      if (error < best) {
        best = error;
        stack.dishes.clear();
        for (const Item& it : candidate.items) stack.dishes.push_back(it.kind);
      }
    }
  }
  stack.height_error = best;
}

}  // namespace

std::vector<DishRing> findDishRings(const HeightMap& map, const TablewareDimensions& dims, const DishFinderParameters& p) {
  const std::vector<std::uint8_t> lip = lipMask(map, p);
  std::vector<int> lip_cells;
  for (int i = 0; i < static_cast<int>(lip.size()); ++i) {
    if (lip[static_cast<std::size_t>(i)]) lip_cells.push_back(i);
  }
  // Votes go to the rim's middle: its outer radius less half the wall.
  const double cup_r = dims.cup.rim_radius - 0.5 * dims.cup.wall;
  const double bowl_r = dims.bowl.rim_radius - 0.5 * dims.bowl.wall;
  std::vector<Peak> peaks;
  votePeaks(map, lip_cells, Kind::Bowl, bowl_r, p, peaks);
  votePeaks(map, lip_cells, Kind::Cup, cup_r, p, peaks);
  std::stable_sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.support > b.support; });

  std::vector<DishRing> rings;
  std::vector<std::uint8_t> claimed(lip.size(), 0);
  for (const Peak& peak : peaks) {
    const Eigen::Vector2d centre = map.cellCentre(peak.index % map.columns(), peak.index / map.columns());
    const double r = peak.kind == Kind::Bowl ? bowl_r : cup_r;
    std::optional<DishRing> ring = refine(map, lip_cells, peak.kind, centre, r, p);
    if (!ring) continue;
    const auto taken = std::count_if(ring->cells.begin(), ring->cells.end(),
                                     [&](int i) { return claimed[static_cast<std::size_t>(i)] != 0; });
    if (2 * taken > static_cast<std::ptrdiff_t>(ring->cells.size())) continue;  // another ring's cells
    const bool duplicate = std::any_of(rings.begin(), rings.end(), [&](const DishRing& o) {
      return o.kind == ring->kind && (o.centre - ring->centre).norm() < r;
    });
    if (duplicate) continue;
    for (const int i : ring->cells) claimed[static_cast<std::size_t>(i)] = 1;
    rings.push_back(std::move(*ring));
  }
  return rings;
}

std::vector<DishStack> groupDishStacks(const std::vector<DishRing>& rings, const TablewareDimensions& dims,
                                       const DishFinderParameters& p) {
  std::vector<DishStack> stacks;
  std::vector<bool> used(rings.size(), false);
  // Bowls first: a cup ring joins the bowl ring it is concentric with.
  for (const Kind kind : {Kind::Bowl, Kind::Cup}) {
    for (std::size_t i = 0; i < rings.size(); ++i) {
      if (used[i] || rings[i].kind != kind) continue;
      DishStack stack;
      stack.rings.push_back(rings[i]);
      used[i] = true;
      for (std::size_t j = 0; j < rings.size() && kind == Kind::Bowl; ++j) {
        if (used[j] || rings[j].kind != Kind::Cup) continue;
        if ((rings[j].centre - rings[i].centre).norm() <= p.concentric) {
          stack.rings.push_back(rings[j]);
          used[j] = true;
          break;
        }
      }
      stack.centre = stack.rings.back().centre;
      decideComposition(stack, dims, p);
      double coverage = 1.0;
      for (const DishRing& r : stack.rings) coverage = std::min(coverage, r.coverage);
      stack.confidence = std::clamp(coverage * (1.0 - stack.height_error / (0.5 * dims.same_kind_nesting_rise)), 0.0, 1.0);
      stacks.push_back(std::move(stack));
    }
  }
  return stacks;
}

double dishStackSurface(const std::vector<Kind>& dishes, double r, const TablewareDimensions& dims) {
  Stack stack;
  for (const Kind k : dishes) stack.items.push_back(Item{"", k});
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
      z = dims.floor_thickness + (d.height - dims.floor_thickness) * (r - inner_foot) / (inner_lip - inner_foot);
    }
    top = std::max(top, base[i] + z);
  }
  return top;
}

}  // namespace busboy
