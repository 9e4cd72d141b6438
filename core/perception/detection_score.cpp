#include "perception/detection_score.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "common/format.h"
#include "perception/greedy_match.h"

namespace busboy {
namespace {

struct Placed {
  Item item;
  std::size_t stack;
  std::size_t level;
};

std::vector<Placed> placedItems(const TableState& s) {
  std::vector<Placed> out;
  for (std::size_t k = 0; k < s.stacks().size(); ++k) {
    for (std::size_t l = 0; l < s.stacks()[k].items.size(); ++l)
      out.push_back({s.stacks()[k].items[l], k, l});
  }
  return out;
}

// Of the same kind and, for dishes, the same model of the catalogue.
bool sameKind(const Item& a, const Item& b) { return a.kind == b.kind && a.model == b.model; }

std::string name(const Item& it) {
  std::string out(typeName(it));
  if (it.model != 0) out += " (model " + std::to_string(it.model) + ")";
  return out;
}

std::string composition(const Stack& s) {
  std::string out;
  for (const Item& it : s.items) out += (out.empty() ? "" : "+") + name(it);
  return out;
}

double ratio(int a, int b) { return b > 0 ? static_cast<double>(a) / b : 1.0; }

}  // namespace

void DetectionScore::add(const DetectionScore& o) {
  true_items += o.true_items;
  detected_items += o.detected_items;
  matched += o.matched;
  kind_right += o.kind_right;
  variant_items += o.variant_items;
  variant_right += o.variant_right;
  true_stacks += o.true_stacks;
  stacks_right += o.stacks_right;
  stacks_exact += o.stacks_exact;
  centre_errors.insert(centre_errors.end(), o.centre_errors.begin(), o.centre_errors.end());
  angle_errors.insert(angle_errors.end(), o.angle_errors.begin(), o.angle_errors.end());
  mistakes.insert(mistakes.end(), o.mistakes.begin(), o.mistakes.end());
  for (std::size_t k = 0; k < true_of_kind.size(); ++k) {
    true_of_kind[k] += o.true_of_kind[k];
    detected_of_kind[k] += o.detected_of_kind[k];
    matched_of_kind[k] += o.matched_of_kind[k];
  }
}

double DetectionScore::recall() const { return ratio(matched, true_items); }
double DetectionScore::precision() const { return ratio(matched, detected_items); }
double DetectionScore::kindAccuracy() const { return ratio(kind_right, matched); }
double DetectionScore::variantAccuracy() const { return ratio(variant_right, variant_items); }
double DetectionScore::recall(Kind kind) const {
  const auto k = static_cast<std::size_t>(kind);
  return ratio(matched_of_kind[k], true_of_kind[k]);
}
double DetectionScore::precision(Kind kind) const {
  const auto k = static_cast<std::size_t>(kind);
  return ratio(matched_of_kind[k], detected_of_kind[k]);
}
double DetectionScore::stackAccuracy() const { return ratio(stacks_right, true_stacks); }
double DetectionScore::stackExactAccuracy() const { return ratio(stacks_exact, true_stacks); }

namespace {

// For each true item, the index of the detected item it was matched to.
std::vector<std::optional<std::size_t>> matchPlaced(const std::vector<Placed>& t,
                                                    const std::vector<Placed>& d, double gate) {
  return greedyMatch(t.size(), d.size(),
                     [&](std::size_t i, std::size_t j) -> std::optional<double> {
                       const double dist = distance(t[i].item.centre(), d[j].item.centre());
                       if (dist > gate) return std::nullopt;
                       return dist + (!sameKind(t[i].item, d[j].item) ? 0.01 : 0.0) +
                              (t[i].level != d[j].level ? 0.002 : 0.0);
                     });
}

}  // namespace

std::vector<ItemMatch> matchItems(const TableState& truth, const TableState& detected,
                                  double gate) {
  const std::vector<Placed> t = placedItems(truth);
  const std::vector<Placed> d = placedItems(detected);
  const auto match = matchPlaced(t, d, gate);
  std::vector<ItemMatch> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (match[i])
      out.push_back({t[i].item.id, d[*match[i]].item.id,
                     distance(t[i].item.centre(), d[*match[i]].item.centre())});
  }
  return out;
}

DetectionScore scoreDetection(const TableState& truth, const TableState& detected, double gate,
                              double centre_limit, double angle_limit) {
  DetectionScore score;
  const std::vector<Placed> t = placedItems(truth);
  const std::vector<Placed> d = placedItems(detected);
  score.true_items = static_cast<int>(t.size());
  score.detected_items = static_cast<int>(d.size());
  const std::vector<std::optional<std::size_t>> match_of_true = matchPlaced(t, d, gate);
  std::vector<bool> used(d.size(), false);
  for (const auto& m : match_of_true) {
    if (m) used[*m] = true;
  }
  for (const Placed& p : t) ++score.true_of_kind[static_cast<std::size_t>(p.item.kind)];
  for (const Placed& p : d) ++score.detected_of_kind[static_cast<std::size_t>(p.item.kind)];
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (match_of_true[i] && sameKind(d[*match_of_true[i]].item, t[i].item)) {
      ++score.matched_of_kind[static_cast<std::size_t>(t[i].item.kind)];
    }
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Item& ti = t[i].item;
    if (!match_of_true[i]) {
      score.mistakes.push_back("missed " + ti.id + " at " + formatPoint(ti.x, ti.y));
      continue;
    }
    const Item& di = d[*match_of_true[i]].item;
    ++score.matched;
    score.centre_errors.push_back(distance(ti.centre(), di.centre()));
    if (score.centre_errors.back() > centre_limit) {
      score.mistakes.push_back(ti.id + " seen " +
                               formatFixed(1000.0 * score.centre_errors.back(), 1) + " mm off");
    }
    if (!sameKind(ti, di)) {
      score.mistakes.push_back(ti.id + " seen as a " + name(di));
      continue;
    }
    ++score.kind_right;
    if (ti.kind != Kind::Utensil) continue;
    ++score.variant_items;
    if (ti.variant == di.variant) {
      ++score.variant_right;
    } else {
      score.mistakes.push_back(ti.id + " seen as a " + name(di));
    }
    const double a = std::abs(wrapAxisAngle(ti.theta) - wrapAxisAngle(di.theta));
    score.angle_errors.push_back(std::min(a, std::numbers::pi - a));
    if (score.angle_errors.back() > angle_limit) {
      score.mistakes.push_back(
          ti.id + "'s axis seen " +
          formatFixed(score.angle_errors.back() * 180.0 / std::numbers::pi, 1) + " degrees off");
    }
  }
  for (std::size_t j = 0; j < d.size(); ++j) {
    if (!used[j])
      score.mistakes.push_back("phantom " + name(d[j].item) + " at " +
                               formatPoint(d[j].item.x, d[j].item.y));
  }
  // Stacks: the detected stack holding the match of the true bottom item.
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Stack& ts = truth.stacks()[t[i].stack];
    if (t[i].level != 0 || ts.size() < 2) continue;
    ++score.true_stacks;
    const std::optional<std::size_t> j = match_of_true[i];
    const Stack* ds = j ? &detected.stacks()[d[*j].stack] : nullptr;
    const auto same = [&](bool with_variant) {
      if (!ds || ds->size() != ts.size()) return false;
      for (std::size_t l = 0; l < ts.size(); ++l) {
        const Item& a = ts.items[l];
        const Item& b = ds->items[l];
        if (!sameKind(a, b) || (with_variant && a.variant != b.variant)) return false;
      }
      return true;
    };
    if (same(false)) {
      ++score.stacks_right;
    } else {
      score.mistakes.push_back("stack " + composition(ts) + " at " +
                               formatPoint(ts.bottom().x, ts.bottom().y) + " seen as " +
                               (ds ? composition(*ds) : std::string("nothing")));
    }
    if (same(true)) ++score.stacks_exact;
  }
  return score;
}

}  // namespace busboy
