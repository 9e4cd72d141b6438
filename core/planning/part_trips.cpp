// Grasps of part of a stack (CandidateOptions::part_grasps): a stack of two items or more is
// split into its top item and the rest below it, each with a bit of its own, so that the exact
// search can clear the top in one trip and the rest in another.
//
// Why a bit for the top part is enough to keep the search over sets of bits: the top part can
// only leave before the rest or with it (the rest's own trips wait for the top's bit), so every
// state a plan passes through is the observed table less some stacks and less the top parts of
// some others. A trip planned with a split stack as observed takes or needs both its bits, so it
// goes only while the stack is whole; a trip of the rest is planned on the table without the
// top, so its geometry is the one it meets. A stack that only refuses an action (its items in a
// corridor or a footprint) refuses it by its rest's bit: the rest alone has fewer items in the
// way, so that is a restriction where the top alone was in the way, never a wrong plan.
//
// Not searched, restrictions without a proof (trip_candidates.h): a split below the top item; a
// top part in a trip of more than one action, or pulled; the rest's own split; a grasp of two
// top parts together.
#include <optional>
#include <utility>
#include <vector>

#include "model/stack_geometry.h"
#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/rules.h"
#include "planning/trip_builder.h"

namespace busboy::trip_builder {

bool StackParts::any() const {
  for (const StackSet t : top) {
    if (t != 0) return true;
  }
  return false;
}

StackSet StackParts::whole(StackSet set, StackSet bottoms_only) const {
  StackSet out = set;
  for (std::size_t k = 0; k < top.size(); ++k) {
    if ((set & ~bottoms_only & stackBit(k)) != 0) out |= top[k];
  }
  return out;
}

StackParts splitStacks(const TableState& state, const PlanningModel& model,
                       const CandidateOptions& options) {
  const std::size_t n = state.stacks().size();
  StackParts parts{std::vector<std::size_t>(n, 0), std::vector<StackSet>(n, 0)};
  if (!options.part_grasps) return parts;
  std::size_t next = n;  // the next free bit
  for (std::size_t k = 0; k < n && next < kMaxPartBits; ++k) {
    const Stack& s = state.stack(k);
    if (s.size() < 2 || lowestGraspableLevel(s, model.cell.tableware, model.cell.gripper) != 0 ||
        !checkGraspUnit(state, {k, s.size() - 1}, model))
      continue;
    parts.level[k] = s.size() - 1;
    parts.top[k] = stackBit(next++);
  }
  return parts;
}

void addBottomTrips(const TableState& state, const PlanningModel& model, const ActionCost& cost,
                    const CandidateOptions& options, const StackParts& parts,
                    const CandidateBuilder& observed, std::vector<TripCandidate>& out) {
  CandidateOptions rest_options = options;
  rest_options.part_grasps = false;
  rest_options.chain_partners = 0;
  rest_options.interleave = false;
  rest_options.build_stacks = options.rest_trips_of_two;
  rest_options.count_trips_too = false;
  const std::size_t observed_trips = out.size();  // the observed table's, before the rests'
  StackSet unsplit = 0;
  for (std::size_t k = 0; k < parts.top.size(); ++k) {
    if (parts.top[k] == 0) unsplit |= stackBit(k);
  }
  // The observed table's never-blocked trips of stacks none of which is split are trips of each
  // table without a top too, for the same time: they split its trips as well.
  std::vector<std::pair<StackSet, double>> seeds;
  for (std::size_t c = 0; c < observed_trips; ++c) {
    const TripCandidate& t = out[c];
    if (t.blocked_by == 0 && t.needs == 0 && (t.takes & ~unsplit) == 0)
      seeds.emplace_back(t.takes, t.expected_seconds);
  }
  for (std::size_t k = 0; k < parts.level.size(); ++k) {
    if (parts.level[k] == 0) continue;
    std::vector<Stack> stacks = state.stacks();
    stacks[k].items.resize(parts.level[k]);
    const TableState without_top(state, std::move(stacks));
    const StackSet rest = stackBit(k);
    CandidateBuilder builder(without_top, model, cost, rest_options, nullptr, rest);
    builder.seedSplits(seeds);
    builder.reuseSingles(observed, k);
    for (TripCandidate& c : builder.build()) {
      if ((c.takes & rest) == 0) continue;
      c.takes = parts.whole(c.takes, rest);
      c.needs = parts.whole(c.needs, rest);
      c.blocked_by |= parts.top[k];
      out.push_back(std::move(c));
    }
  }
}

void CandidateBuilder::addTopSingle(std::size_t k) {
  std::optional<TripCandidate> single = bestSingle(topOf(k), parts_->top[k], top_angle_[k]);
  add(std::move(single));
}

void CandidateBuilder::addTopPairs(std::size_t k) {
  const ItemLocation top = topOf(k);
  const StackSet top_bit = parts_->top[k];
  const double height = unitGraspHeight(state_, top, model_);
  for (const std::size_t m : pairPartners(k, {k})) {
    // Grasped with m, whose rule looks at the two units alone.
    if (withinHeightWindow(height, wholeHeight(state_.stack(m), model_), model_) &&
        checkMultiGrasp(state_, top, {m, 0}, model_))
      add(evaluate(Action{makeMultiGrasp(state_, top, {m, 0}, model_)}, top_bit | stackBit(m), 0));
    // Stacked onto m and grasped with it, alone or with a stack near m or the rest it came from.
    if (!mayStandOn(state_.item(top), state_.stack(m).top(), model_)) continue;
    const auto planned = stackWithBlockers(top, m, top_angle_[k]);
    if (!planned) continue;
    const auto& [move, blocked] = *planned;
    const TableState after = applyNominal(state_, Action{move});
    const ItemLocation result{requireLocation(after, move.moved).stack, 0};
    addGraspsAfter(move, after, result, best_angle_[m], top_bit | stackBit(m), blocked,
                   graspPartners(after, result, pairPartners(m, {m}), false, k));
  }
}

}  // namespace busboy::trip_builder
