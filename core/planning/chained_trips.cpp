// Trips of three actions: a bare stack of i onto j, or a bare pull of i toward j, then a trip of
// two actions (built_trips.cpp) that takes the unit the stack built or the stack the pull moved
// (see planning/trip_candidates.h). The trip of two actions is made by a builder of its own
// over the state after the bare action, with i, j and j's nearest stacks alone, which is where
// the second bare action and the grasp find their partners; its stacks are then mapped back
// onto the observed state's by their bottom items.
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "planning/grasp_candidates.h"
#include "planning/nominal_outcome.h"
#include "planning/trip_builder.h"

namespace busboy::trip_builder {

bool CandidateBuilder::cannotPay(StackSet taken, const std::vector<std::size_t>& others,
                                 double bare_seconds, StackSet blocked, StackSet needs) {
  // The bare action, then a second bare stack or pull and a final grasp, each at its least.
  const double least =
      bare_seconds +
      std::min(cost_.leastSeconds(ActionKind::Stack), cost_.leastSeconds(ActionKind::Pull)) +
      std::min({cost_.leastSeconds(ActionKind::Grasp), cost_.leastSeconds(ActionKind::PullGrasp),
                cost_.leastSeconds(ActionKind::StackGrasp)});
  // The trip takes `taken` and one or more of the others.
  for (std::size_t pick = 1; pick < (std::size_t{1} << others.size()); ++pick) {
    StackSet takes = taken;
    for (std::size_t o = 0; o < others.size(); ++o) {
      if ((pick >> o & 1U) != 0) takes |= stackBit(others[o]);
    }
    if (!useless(takes, least, blocked, needs & ~takes)) return false;
  }
  return true;
}

// Whether a bare action starts chains at all, where the options restrict them.
bool CandidateBuilder::pullOpensGraspWindow(const BareStart& start) const {
  const Vec2 displacement = std::get<Pull>(start.first).displacement;
  const double height = wholeHeight(state_.stack(start.i), model_);
  const std::vector<std::size_t> near =
      partners(start.j, {start.i, start.j}, options_.chain_partners);
  for (const std::size_t m : near) {
    // Where m alone is within the window already, the chain opens none: a restriction for the
    // time of a decision, as chain_only_when_cheaper's (findOptimum makes every chain).
    if (withinHeightWindow(wholeHeight(state_.stack(m), model_), height, model_) ||
        !reachesPulled(start.i, displacement, m))
      continue;
    for (const std::size_t k : near) {
      if (k == m || !mayStandOn(state_.stack(k).bottom(), state_.stack(m).top(), model_)) continue;
      const Stack km = stackedResult(state_.stack(k), 0, state_.stack(m));
      if (withinHeightWindow(wholeHeight(km, model_), height, model_)) return true;
      for (const std::size_t l : near) {
        if (l == k || l == m || !mayStandOn(state_.stack(l).bottom(), km.top(), model_)) continue;
        if (withinHeightWindow(wholeHeight(stackedResult(state_.stack(l), 0, km), model_), height,
                               model_))
          return true;
      }
    }
  }
  return false;
}

bool CandidateBuilder::besidePulled(std::size_t i, std::size_t j) const {
  const std::size_t pulled = static_cast<std::size_t>(std::countr_zero(chain_->unit));
  return i != pulled && j != pulled && reachesPulled(pulled, {0.0, 0.0}, j);
}

bool CandidateBuilder::reachesPulled(std::size_t i, Vec2 displacement, std::size_t m) const {
  return withinJawReach(unitCentre(state_, {i, 0}) + displacement,
                        unitGraspRadius(state_, {i, 0}, model_), unitCentre(state_, {m, 0}),
                        unitGraspRadius(state_, {m, 0}, model_), model_);
}

bool CandidateBuilder::opensGraspWindow(std::size_t i, std::size_t j) const {
  const Stack built = stackedResult(state_, unit(i), j);
  const double before = wholeHeight(state_.stack(j), model_);
  const double after = wholeHeight(built, model_);
  if (std::abs(after - before) <= 1e-9) return false;
  const auto opens = [&](double partner) {
    return withinHeightWindow(after, partner, model_) &&
           !withinHeightWindow(before, partner, model_);
  };
  const std::vector<std::size_t> near = partners(j, {i, j}, options_.chain_partners);
  std::vector<double> heights;  // of each of `near`, as it stands
  heights.reserve(near.size());
  for (const std::size_t k : near) heights.push_back(wholeHeight(state_.stack(k), model_));
  for (std::size_t a = 0; a < near.size(); ++a) {
    const std::size_t k = near[a];
    if (opens(heights[a])) return true;
    for (const std::size_t m : partners(k, {i, j, k}, options_.build_partners)) {
      if (opens(wholeHeight(stackedResult(state_, unit(m), k), model_))) return true;
    }
  }
  // Or the unit stacked onto one of them, k, and grasped with another, l: the unit on k within
  // l's window, and j alone on k not (a fork stacked onto a fork, the two onto a third, and the
  // three grasped with a bowl).
  for (std::size_t a = 0; a < near.size(); ++a) {
    const std::size_t k = near[a];
    const double on_k = wholeHeight(stackedResult(built, 0, state_.stack(k)), model_);
    const double j_on_k = wholeHeight(stackedResult(state_, unit(j), k), model_);
    for (std::size_t b = 0; b < near.size(); ++b) {
      if (b != a && withinHeightWindow(on_k, heights[b], model_) &&
          !withinHeightWindow(j_on_k, heights[b], model_))
        return true;
    }
  }
  return false;
}

StackSet ChainStart::asObserved(StackSet set) const {
  StackSet out = 0;
  for (std::size_t s = 0; s < as_observed.size(); ++s) {
    if ((set & stackBit(s)) != 0) out |= stackBit(as_observed[s]);
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> CandidateBuilder::farPulls(
    const BareStart& stack, const ActionEstimate& stacked, const std::vector<std::size_t>& near,
    const std::vector<std::optional<ActionEstimate>>& costs) {
  const std::size_t i = stack.i;
  const std::size_t j = stack.j;
  // Where the unit can stand, each with the grasp height of what it builds there.
  const Stack built = stackedResult(state_, unit(i), j);
  std::vector<std::pair<std::size_t, double>> places{{j, wholeHeight(built, model_)}};
  for (const std::size_t m : near) {
    if (mayStandOn(built.bottom(), state_.stack(m).top(), model_))
      places.emplace_back(m, wholeHeight(stackedResult(built, 0, state_.stack(m)), model_));
  }
  const auto chained = [&](std::size_t k) {
    return k == j || std::find(near.begin(), near.end(), k) != near.end();
  };
  const double least_grasp =
      std::min({cost_.leastSeconds(ActionKind::Grasp), cost_.leastSeconds(ActionKind::PullGrasp),
                cost_.leastSeconds(ActionKind::StackGrasp)});
  std::vector<std::pair<std::size_t, double>> kept;  // bare starts, with their seconds
  for (std::size_t s = 0; s < bare_starts_.size(); ++s) {
    const BareStart& start = bare_starts_[s];
    const auto* pull = std::get_if<Pull>(&start.first);
    const std::size_t p = start.i;
    const std::size_t q = start.j;
    // A pull that costs at least p's own trip pays only where the grasp costs less with p than
    // without it: left out (far pulls are a restriction without a proof either way).
    if (pull == nullptr || !costs[s] || p == i || p == j || q == i || (chained(p) && chained(q)) ||
        !(costs[s]->expected_seconds < single_seconds_[p]))
      continue;
    const double height = wholeHeight(state_.stack(p), model_);
    // The stack, the pull, and a grasp of the unit with p where it stands, at their least.
    const double least = stacked.expected_seconds + costs[s]->expected_seconds + least_grasp;
    const StackSet blocked = stack.blocked | start.blocked;
    if (std::none_of(places.begin(), places.end(), [&](const auto& place) {
          const StackSet takes = stackBit(i) | stackBit(j) | stackBit(p) | stackBit(place.first);
          return place.first != p && withinHeightWindow(place.second, height, model_) &&
                 reachesPulled(p, pull->displacement, place.first) &&
                 !reachesPulled(p, {0.0, 0.0}, place.first) &&
                 !alreadyBetter(takes, least, blocked, stackBit(q) & ~takes) &&
                 (!free_splits_ || least < free_splits_->split(takes));
        }))
      continue;
    kept.emplace_back(s, costs[s]->expected_seconds);
  }
  return cheapestOfEach(kept);
}

std::vector<std::pair<std::size_t, std::size_t>> CandidateBuilder::cheapestOfEach(
    const std::vector<std::pair<std::size_t, double>>& starts) const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::vector<double> seconds;  // of each of `out`
  for (const auto& [s, cost] : starts) {
    const std::size_t p = bare_starts_[s].i;
    const auto same =
        std::find_if(out.begin(), out.end(), [&](const auto& o) { return o.first == p; });
    const auto at = static_cast<std::size_t>(same - out.begin());
    if (same == out.end()) {
      out.emplace_back(p, bare_starts_[s].j);
      seconds.push_back(cost);
    } else if (cost < seconds[at]) {
      *same = {p, bare_starts_[s].j};
      seconds[at] = cost;
    }
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> CandidateBuilder::farStacks(
    const BareStart& stack, const ActionEstimate& stacked, const std::vector<std::size_t>& near,
    const std::vector<std::optional<ActionEstimate>>& costs) {
  const std::size_t i = stack.i;
  const std::size_t j = stack.j;
  const double unit_height = wholeHeight(stackedResult(state_, unit(i), j), model_);
  const auto among = [&](std::size_t k) {
    return std::find(near.begin(), near.end(), k) != near.end();
  };
  const double least_grasp =
      std::min(cost_.leastSeconds(ActionKind::Grasp), cost_.leastSeconds(ActionKind::PullGrasp));
  std::vector<std::pair<std::size_t, double>> kept;  // bare starts, with their seconds
  for (std::size_t s = 0; s < bare_starts_.size(); ++s) {
    const BareStart& start = bare_starts_[s];
    const std::size_t p = start.i;
    const std::size_t q = start.j;
    // As with the far pulls, one that costs at least p's own trip is left out.
    if (!std::holds_alternative<StackMove>(start.first) || !costs[s] || p == i || p == j ||
        among(p) || !among(q) || !(costs[s]->expected_seconds < single_seconds_[p]))
      continue;
    const double on_q = wholeHeight(stackedResult(state_, unit(p), q), model_);
    if (!withinHeightWindow(on_q, unit_height, model_)) continue;
    // The stack, the far stack and a grasp of the two results, at their least.
    const double least = stacked.expected_seconds + costs[s]->expected_seconds + least_grasp;
    const StackSet takes = stackBit(i) | stackBit(j) | stackBit(p) | stackBit(q);
    const StackSet blocked = stack.blocked | start.blocked;
    if (alreadyBetter(takes, least, blocked) ||
        (free_splits_ && !(least < free_splits_->split(takes))))
      continue;
    kept.emplace_back(s, costs[s]->expected_seconds);
  }
  return cheapestOfEach(kept);
}

void CandidateBuilder::addChains(std::size_t i, std::size_t j, const Action& first,
                                 const ActionEstimate& built, StackSet blocked,
                                 const std::vector<std::size_t>& near, const FarStarts& far) {
  // A bare stack builds a unit on j's bottom item, which the trip takes with i in it; a bare
  // pull leaves i beside j, and the trip takes i and needs j on the table if it does not take it.
  const bool pull = std::holds_alternative<Pull>(first);
  std::vector<std::size_t> others = near;
  if (pull) others.insert(others.begin(), j);
  if (focus_ != 0) {  // the trip takes i, and some of j and the others
    StackSet own_stacks = stackBit(i) | stackBit(j);
    for (const std::size_t o : others) own_stacks |= stackBit(o);
    if ((own_stacks & focus_) == 0) return;
  }
  const StackSet taken = pull ? stackBit(i) : stackBit(i) | stackBit(j);
  const StackSet needs = pull ? stackBit(j) : 0;
  // Where no trip among the nearest can pay, only those that start with a far pull are sought
  // (farPulls kept the pulls after which one can); with chain_only_when_cheaper, none.
  const bool far_only = cannotPay(taken, others, built.expected_seconds, blocked, needs);
  const bool none_far = far.pulls.empty() && far.stacks.empty();
  if (far_only && (none_far || options_.chain_only_when_cheaper)) return;
  // The far starts' stacks, each once: beyond `others`.
  StackSet far_bits = 0;
  for (const auto& [p, q] : far.pulls) far_bits |= stackBit(p) | stackBit(q);
  for (const auto& [p, q] : far.stacks) far_bits |= stackBit(p) | stackBit(q);
  for (const std::size_t o : others) far_bits &= ~stackBit(o);
  far_bits &= ~(stackBit(i) | stackBit(j));
  for (std::size_t k = 0; k < n_; ++k) {
    if ((far_bits & stackBit(k)) != 0) others.push_back(k);
  }
  std::vector<std::size_t> own{i};
  if (!pull) own.push_back(j);
  own.insert(own.end(), others.begin(), others.end());
  const TableState after = applyNominal(only(own), first);
  // The stacks of `after` as observed stacks, by their bottom items.
  std::unordered_map<std::string, std::size_t> observed;
  for (const std::size_t k : own) observed.emplace(bottomId(k), k);
  ChainStart chain{this, {}, 0, pull ? 0 : stackBit(i), built.expected_seconds, blocked, needs};
  for (const Stack& s : after.stacks()) chain.as_observed.push_back(observed.at(s.bottom().id));
  chain.unit = stackBit(requireLocation(after, bottomId(pull ? i : j)).stack);
  const auto at = [&](std::size_t k) { return requireLocation(after, bottomId(k)).stack; };
  for (std::size_t k = 0; k < n_; ++k) {
    if ((far_bits & stackBit(k)) != 0) chain.far |= stackBit(at(k));
  }
  for (const auto& [p, q] : far.pulls) chain.far_pulls.emplace_back(at(p), at(q));
  for (const auto& [p, q] : far.stacks) chain.far_stacks.emplace_back(at(p), at(q));
  chain.far_only = far_only;
  if (pull) {
    chain.second_stack.emplace(requireLocation(after, bottomId(j)).stack,
                               requireLocation(after, bottomId(i)).stack);
  }
  CandidateOptions options = options_;
  options.chain_partners = 0;
  const std::vector<TripCandidate> rest = CandidateBuilder(after, chain, options).build();
  for (const TripCandidate& r : rest) {
    if (r.actions.size() != 2 || (r.takes & chain.unit) == 0) continue;
    const StackSet takes = chain.asObserved(r.takes) | chain.moved;
    const double seconds = chain.seconds + r.expected_seconds;
    StackSet waits = chain.blocked | chain.asObserved(r.blocked_by);
    const StackSet r_needs = (chain.asObserved(r.needs) | needs) & ~takes;
    if (useless(takes, seconds, waits, r_needs)) continue;  // it can only wait for more below
    // The stacks left out of `after` may refuse the last two actions, each on its own.
    for (std::size_t k = 0; k < n_; ++k) {
      if (std::find(own.begin(), own.end(), k) != own.end() || !withinReach(k, own)) continue;
      std::vector<std::size_t> with = own;
      with.push_back(k);
      if (!allowedInOrder(only(with), {first, r.actions[0], r.actions[1]}, model_))
        waits |= stackBit(k);
    }
    if (useless(takes, seconds, waits, r_needs)) continue;
    add(TripCandidate{{first, r.actions[0], r.actions[1]},
                      {built, r.estimates[0], r.estimates[1]},
                      seconds,
                      takes,
                      waits,
                      r.items,
                      1,
                      r_needs});
  }
}

}  // namespace busboy::trip_builder
