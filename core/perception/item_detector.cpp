#include "perception/item_detector.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/imgproc.hpp>

#include "common/format.h"
#include "model/stack_geometry.h"
#include "perception/utensil_pixels.h"

namespace busboy {
namespace {

std::string at(const Eigen::Vector2d& p) { return formatPoint(p.x(), p.y()); }

void checkFrame(const RgbdFrame& frame) {
  const CameraIntrinsics& k = frame.intrinsics;
  const std::string size = std::to_string(k.width) + " x " + std::to_string(k.height);
  if (k.width <= 0 || k.height <= 0 || !(k.fx > 0.0) || !(k.fy > 0.0)) {
    throw FrameError("frame: the intrinsics need a positive width, height, fx and fy");
  }
  if (!(k.cx >= 0.0 && k.cx <= k.width && k.cy >= 0.0 && k.cy <= k.height)) {
    throw FrameError("frame: the principal point (" + formatFixed(k.cx, 1) + ", " +
                     formatFixed(k.cy, 1) + ") lies outside the " + size + " image");
  }
  const std::size_t pixels = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  if (frame.depth_mm.size() != pixels) {
    throw FrameError("frame: the depth image has " + std::to_string(frame.depth_mm.size()) +
                     " pixels, the intrinsics say " + size);
  }
  if (!frame.color.empty() && frame.color.size() != 3 * pixels) {
    throw FrameError("frame: the colour image has " + std::to_string(frame.color.size()) +
                     " bytes, an RGB " + size + " image has " + std::to_string(3 * pixels));
  }
  if (std::all_of(frame.depth_mm.begin(), frame.depth_mm.end(),
                  [](std::uint16_t d) { return d == 0; })) {
    throw FrameError("frame: no depth reading at all");
  }
}

// A dish stack's widest dish: the one whose rim is its outline.
const DishDimensions& outerDish(const DishStack& s, const TablewareDimensions& dims) {
  const DishDimensions* widest = &dishDimensions(s.dishes.front(), dims);
  for (const DishModel k : s.dishes) {
    if (dishDimensions(k, dims).rim_radius > widest->rim_radius) widest = &dishDimensions(k, dims);
  }
  return *widest;
}

struct Assignment {
  std::vector<std::vector<int>> evidence;  // per dish stack: cells above its surface
  std::vector<int> free;                   // cells no dish stack explains
};

// Which cells each dish stack explains, which stand above its surface, which are free.
Assignment assignCells(const HeightMap& map, const std::vector<DishStack>& stacks,
                       const TablewareDimensions& dims, const DetectorParameters& p) {
  Assignment a;
  a.evidence.resize(stacks.size());
  std::vector<double> reach(stacks.size());
  // Each stack's surface against the distance from its centre, every 0.5 mm: the highest it is
  // within 0.75 cell, since a cell's height is the highest point anywhere in it.
  constexpr double kStep = 0.0005;
  const double half = 0.75 * map.cell();
  std::vector<std::vector<double>> surface(stacks.size());
  for (std::size_t k = 0; k < stacks.size(); ++k) {
    reach[k] = outerDish(stacks[k], dims).rim_radius + p.dish_margin;
    const auto& dishes = stacks[k].dishes;
    for (int step = 0; step * kStep <= reach[k] + kStep; ++step) {
      const double r = step * kStep;
      surface[k].push_back(
          std::max({dishStackSurface(dishes, r - half, dims), dishStackSurface(dishes, r, dims),
                    dishStackSurface(dishes, r + half, dims)}));
    }
  }
  const std::vector<float>& h = map.heights();
  for (int i = 0; i < static_cast<int>(h.size()); ++i) {
    const float v = h[static_cast<std::size_t>(i)];
    if (!(v > p.min_height)) continue;
    const Eigen::Vector2d q = map.cellCentre(i % map.columns(), i / map.columns());
    std::optional<std::size_t> owner;
    double owner_d = 0.0;
    for (std::size_t k = 0; k < stacks.size(); ++k) {
      const double d = (q - stacks[k].centre).norm();
      if (d <= reach[k] && (!owner || d - reach[k] < owner_d - reach[*owner])) {
        owner = k;
        owner_d = d;
      }
    }
    if (!owner) {
      a.free.push_back(i);
      continue;
    }
    const std::vector<double>& profile = surface[*owner];
    const double rise =
        v - profile[std::min(profile.size() - 1,
                             static_cast<std::size_t>(std::lround(owner_d / kStep)))];
    if (!(rise > (map.metal(i) ? p.metal_rise : p.utensil_rise)))
      continue;  // the dish's own surface
    // Above it: inside its rims a utensil lying in it; outside, something beside it.
    if (owner_d > reach[*owner] - p.dish_margin - outerDish(stacks[*owner], dims).wall) {
      a.free.push_back(i);
    } else if (rise < p.utensil_max_rise) {
      a.evidence[*owner].push_back(i);
    }
  }
  return a;
}

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

DetectedItem utensilItem(const FoundUtensil& u, const UtensilDimensions& dims,
                         double expected_cells, std::size_t cells) {
  DetectedItem d;
  d.item.kind = Kind::Utensil;
  d.item.variant = u.variant;
  d.item.x = u.centre.x();
  d.item.y = u.centre.y();
  d.item.theta = wrapAxisAngle(u.theta);
  d.variant_confidence = u.variant_confidence;
  d.visible_length = u.visible_length;
  d.grasp_point = u.grasp_point;
  d.confidence =
      expected_cells > 0.0
          ? clamp01(static_cast<double>(cells) / expected_cells)
          : clamp01(1.0 - std::abs(u.visible_length - 0.92 * dims.length) / (0.5 * dims.length));
  return d;
}

// The base height of a utensil lying on `below` (the dishes under it; none: on the table), m.
// Whether a utensil seen lying there stands a utensil's thickness too high: two utensils at
// almost the same angle, one on the other.
double supportOf(const std::vector<Item>& below, const TablewareDimensions& dims) {
  Stack with{below};
  with.items.push_back(Item{"u", Kind::Utensil, UtensilVariant::Fork});
  return baseHeights(with, dims).back();
}
bool twoDeep(const FoundUtensil& u, const std::vector<Item>& below,
             const TablewareDimensions& dims) {
  return u.middle_height - supportOf(below, dims) >
         dims.utensil.highest_point + 0.5 * dims.utensil.thickness;
}

// Fork or spoon again, from the camera's pixels, which see between a fork's tines; of that and
// the height map's answer, the surer one stands.
void refineVariants(const RgbdFrame& frame, const std::vector<std::uint8_t>& metal,
                    std::vector<Stack>& stacks, std::vector<DetectedItem>& items,
                    const TablewareDimensions& dims) {
  for (Stack& stack : stacks) {
    const std::vector<double> base = baseHeights(stack, dims);
    std::vector<DishModel> dishes;
    for (const Item& it : stack.items) {
      if (isDish(it.kind)) dishes.push_back(dishModel(it));
    }
    const Eigen::Vector2d centre(stack.bottom().x, stack.bottom().y);
    const auto surface = [&](const Eigen::Vector2d& q) {
      return dishes.empty() ? 0.0 : dishStackSurface(dishes, (q - centre).norm(), dims);
    };
    for (std::size_t level = 0; level < stack.items.size(); ++level) {
      Item& it = stack.items[level];
      if (it.kind != Kind::Utensil) continue;
      auto found = std::find_if(items.begin(), items.end(),
                                [&](const DetectedItem& d) { return d.item.id == it.id; });
      const double length = found == items.end() ? 0.0 : found->visible_length;
      const VariantFit fit =
          classifyFromPixels(frame, metal, UtensilPose{{it.x, it.y}, it.theta, base[level], length},
                             dims.utensil, surface);
      // The surer of the two answers (measured: letting the colour's answer always stand is worse,
      // since the height map sees a fork's outline whole where the pixels' tines blur).
      if (found == items.end() || fit.confidence <= found->variant_confidence) continue;
      it.variant = fit.variant;
      found->item.variant = fit.variant;
      found->variant_confidence = fit.confidence;
    }
  }
}

// The unexplained blobs among `cells`, each large enough to matter, described.
std::vector<UnexplainedBlob> describeLeftovers(const HeightMap& map, const std::vector<int>& cells,
                                               const DetectorParameters& p) {
  cv::Mat mask(map.rows(), map.columns(), CV_8UC1, cv::Scalar(0));
  for (const int i : cells) mask.at<std::uint8_t>(i / map.columns(), i % map.columns()) = 255;
  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<UnexplainedBlob> out;
  const double cell_area = map.cell() * map.cell();
  for (int l = 1; l < count; ++l) {
    const double area = stats.at<int>(l, cv::CC_STAT_AREA) * cell_area;
    if (area < p.min_area) continue;
    double top = 0.0;
    for (const int i : cells) {
      if (labels.at<int>(i / map.columns(), i % map.columns()) == l)
        top = std::max(top, static_cast<double>(map.heights()[static_cast<std::size_t>(i)]));
    }
    const Eigen::Vector2d centre =
        map.cellCentre(0, 0) +
        map.cell() * Eigen::Vector2d(centroids.at<double>(l, 0), centroids.at<double>(l, 1));
    out.push_back({centre, top, area,
                   "blob at " + at(centre) + ", " + formatFixed(top * 1000.0, 0) + " mm high, " +
                       formatFixed(area * 1e4, 0) + " cm^2: no known kind"});
  }
  return out;
}

}  // namespace

void nameByKind(Detection& detection) {
  std::map<std::string, int> counts;
  std::map<std::string, std::string> renamed;
  for (DetectedItem& found : detection.items) {
    const std::string prefix(typeName(found.item));
    const std::string id = prefix + "-" + std::to_string(++counts[prefix]);
    renamed[found.item.id] = id;
    found.item.id = id;
  }
  std::vector<Stack> stacks = detection.state.stacks();
  for (Stack& s : stacks) {
    for (Item& it : s.items) it.id = renamed.at(it.id);
  }
  detection.state = TableState(detection.state, std::move(stacks));
}

Detection detectItems(const RgbdFrame& frame, const CellParameters& cell,
                      const DetectorParameters& parameters) {
  checkFrame(frame);
  // One threshold for "an object stands here", the utensil finder's included.
  DetectorParameters p = parameters;
  p.utensils.min_height = p.min_height;
  // Depth completed where the colour shows metal it lost, and the metal's cells marked.
  const std::vector<std::uint8_t> metal = metalPixels(frame, cell.table, p.metal);
  // Depth only: nothing after this reads the colour but through `metal`.
  RgbdFrame completed;
  completed.intrinsics = frame.intrinsics;
  completed.camera_to_table = frame.camera_to_table;
  completed.depth_mm = frame.depth_mm;
  completed.captured_at = frame.captured_at;
  fillMetalDepth(completed, metal, p.metal);
  HeightMap map(completed, cell.table, p.cell);
  markMetalCells(map, completed, cell.table, metal, p.metal);
  if (map.coverage() < 0.2) {
    throw FrameError("frame: the depth sees " + formatFixed(100.0 * map.coverage(), 0) +
                     "% of the table: is camera_to_table the camera's pose in the table frame?");
  }
  const TablewareDimensions& dims = cell.tableware;
  const std::vector<DishStack> dish_stacks =
      groupDishStacks(findDishRings(map, dims, p.dishes), dims, p.dishes);
  Assignment cells = assignCells(map, dish_stacks, dims, p);

  // Nothing higher than a utensil can be one.
  std::vector<int> leftover;
  std::erase_if(cells.free, [&](int i) {
    const bool high = map.heights()[static_cast<std::size_t>(i)] > p.utensils.max_height;
    if (high) leftover.push_back(i);
    return high;
  });
  std::vector<FoundUtensil> free = findFreeUtensils(map, cells.free, p.utensils);
  // Cells left near a dish are parts of a utensil in it that stick out past its rims.
  for (const int i : cells.free) {
    const Eigen::Vector2d q = map.cellCentre(i % map.columns(), i / map.columns());
    bool taken = false;
    for (std::size_t k = 0; k < dish_stacks.size() && !taken; ++k) {
      if ((q - dish_stacks[k].centre).norm() <= p.utensils.reach) {
        cells.evidence[k].push_back(i);
        taken = true;
      }
    }
    if (!taken) leftover.push_back(i);
  }

  Detection out;
  std::vector<Stack> stacks;
  const auto add = [&](Stack& stack, DetectedItem d) {
    d.item.id = "det-" + std::to_string(out.items.size() + 1);
    stack.items.push_back(d.item);
    out.items.push_back(std::move(d));
  };
  const double utensil_cells =
      dims.utensil.width * dims.utensil.length * 0.75 / (map.cell() * map.cell());
  for (std::size_t k = 0; k < dish_stacks.size(); ++k) {
    const DishStack& ds = dish_stacks[k];
    Stack stack;
    for (std::size_t level = 0; level < ds.dishes.size(); ++level) {
      DetectedItem d;
      d.item.kind = ds.dishes[level].kind;
      d.item.model = ds.dishes[level].model;
      d.item.x = ds.centre.x();
      d.item.y = ds.centre.y();
      for (const DishRing& r : ds.rings) {
        if (r.dish == ds.dishes[level]) d.radius = r.radius;
      }
      d.confidence = ds.confidence;
      add(stack, std::move(d));
    }
    const std::vector<Item> dishes = stack.items;
    std::vector<FoundUtensil> in =
        findUtensilsThrough(map, cells.evidence[k], ds.centre, p.utensils);
    std::sort(in.begin(), in.end(), [](const FoundUtensil& a, const FoundUtensil& b) {
      return a.median_height < b.median_height;
    });
    if (in.size() == 1 && twoDeep(in[0], dishes, dims)) {
      const auto [lower, upper] =
          splitTwoDeep(map, in[0], supportOf(dishes, dims), dims.utensil, true, p.utensils);
      in = {lower, upper};
    }
    for (const FoundUtensil& u : in)
      add(stack, utensilItem(u, dims.utensil, 0.4 * utensil_cells, u.cells.size()));
    leftover.insert(leftover.end(), cells.evidence[k].begin(), cells.evidence[k].end());
    stacks.push_back(std::move(stack));
  }
  // Free utensils crossing at one centre lie one on the other: the higher on top.
  std::vector<bool> placed(free.size(), false);
  for (std::size_t i = 0; i < free.size(); ++i) {
    if (placed[i]) continue;
    std::vector<const FoundUtensil*> group{&free[i]};
    placed[i] = true;
    for (std::size_t j = i + 1; j < free.size(); ++j) {
      if (!placed[j] && (free[j].centre - free[i].centre).norm() <= p.utensil_stack_gap) {
        group.push_back(&free[j]);
        placed[j] = true;
      }
    }
    std::sort(group.begin(), group.end(), [](const FoundUtensil* a, const FoundUtensil* b) {
      return a->median_height < b->median_height;
    });
    Stack stack;
    if (group.size() == 1 && twoDeep(*group[0], {}, dims)) {
      const auto [lower, upper] =
          splitTwoDeep(map, *group[0], 0.0, dims.utensil, false, p.utensils);
      add(stack, utensilItem(lower, dims.utensil, 0.0, 0));
      add(stack, utensilItem(upper, dims.utensil, 0.0, 0));
    } else {
      for (const FoundUtensil* u : group) add(stack, utensilItem(*u, dims.utensil, 0.0, 0));
    }
    stacks.push_back(std::move(stack));
  }
  std::vector<int> pieces;  // low enough for a utensil
  std::erase_if(leftover, [&](int i) {
    const bool low = map.heights()[static_cast<std::size_t>(i)] <= p.utensils.max_height;
    if (low) pieces.push_back(i);
    return low;
  });
  std::vector<FoundUtensil> broken = findBrokenUtensils(map, pieces, p.utensils);
  leftover.insert(leftover.end(), pieces.begin(), pieces.end());
  for (const FoundUtensil& u : broken) {
    // One centred on a dish would be in it, and what that dish's evidence left is no utensil.
    const bool on_dish = std::any_of(
        dish_stacks.begin(), dish_stacks.end(),
        [&](const DishStack& ds) { return (ds.centre - u.centre).norm() < p.utensil_stack_gap; });
    if (on_dish) {
      leftover.insert(leftover.end(), u.cells.begin(), u.cells.end());
      continue;
    }
    Stack stack;
    add(stack, utensilItem(u, dims.utensil, 0.0, 0));
    stacks.push_back(std::move(stack));
  }
  refineVariants(completed, metal, stacks, out.items, dims);
  out.unexplained = describeLeftovers(map, leftover, p);
  out.state = TableState(cell.table, std::move(stacks), dims);
  return out;
}

}  // namespace busboy
