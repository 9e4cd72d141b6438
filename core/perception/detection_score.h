// How well a detected table state matches the true one: the accuracy figures of the perception
// benchmark. Items are matched one to one, nearest centres first (a kind or a stack level that
// differs counts as slightly farther, so items stacked at one centre pair up by kind and level),
// within a gating distance; stacks are matched by their bottom items.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "model/table_state.h"

namespace busboy {

struct DetectionScore {
  int true_items = 0;
  int detected_items = 0;
  int matched = 0;                    // true items with a detection within the gate
  int kind_right = 0;                 // matched with the right kind (and, for dishes, model)
  int variant_items = 0;              // matched utensils of the right kind
  int variant_right = 0;              // of those, fork or spoon right
  int true_stacks = 0;                // stacks of two or more items
  int stacks_right = 0;               // of those, detected with the same kinds bottom to top
  int stacks_exact = 0;               // of those, with fork or spoon right as well
  std::vector<double> centre_errors;  // m, per matched item
  std::vector<double> angle_errors;   // radians, per matched utensil of the right kind
  std::vector<std::string> mistakes;  // one line per missed, phantom, wrong or misstacked item
  // Per kind (index Kind::Cup, Bowl, Utensil): true items, detected items, and the matches of the
  // same kind, for recall (matched / true) and precision (matched / detected) kind by kind.
  std::array<int, 3> true_of_kind{};
  std::array<int, 3> detected_of_kind{};
  std::array<int, 3> matched_of_kind{};

  void add(const DetectionScore& other);
  double recall() const;
  double precision() const;
  double kindAccuracy() const;
  double variantAccuracy() const;
  double stackAccuracy() const;  // 1 when there were no stacks
  double stackExactAccuracy() const;
  double recall(Kind kind) const;
  double precision(Kind kind) const;
};

// One true item and the detected item it was matched to (the same physical thing).
struct ItemMatch {
  std::string true_id;
  std::string detected_id;
  double distance = 0.0;  // between their centres, m
};

// One-to-one matches, nearest first; a differing kind counts 0.01 m farther, a differing stack
// level 0.002 m, so items stacked at one centre pair up by kind and level.
std::vector<ItemMatch> matchItems(const TableState& truth, const TableState& detected,
                                  double gate = 0.03);

// Mistakes also name every centre more than `centre_limit` (m) and every utensil axis more than
// `angle_limit` (radians) off.
DetectionScore scoreDetection(const TableState& truth, const TableState& detected,
                              double gate = 0.03, double centre_limit = 0.005,
                              double angle_limit = 0.0524);

}  // namespace busboy
