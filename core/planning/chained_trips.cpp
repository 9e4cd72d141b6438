// Trips of three actions: a bare stack of i onto j, or a bare pull of i toward j, then a trip of
// two actions (built_trips.cpp) that takes the unit the stack built or the stack the pull moved
// (see planning/trip_candidates.h). The trip of two actions is made by a builder of its own
// over the state after the bare action, with i, j and j's nearest stacks alone, which is where
// the second bare action and the grasp find their partners; its stacks are then mapped back
// onto the observed state's by their bottom items.
#include <algorithm>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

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

StackSet ChainStart::asObserved(StackSet set) const {
  StackSet out = 0;
  for (std::size_t s = 0; s < as_observed.size(); ++s) {
    if ((set & stackBit(s)) != 0) out |= stackBit(as_observed[s]);
  }
  return out;
}

void CandidateBuilder::addChains(std::size_t i, std::size_t j, const Action& first,
                                 const ActionEstimate& built, StackSet blocked) {
  // A bare stack builds a unit on j's bottom item, which the trip takes with i in it; a bare
  // pull leaves i beside j, and the trip takes i and needs j on the table if it does not take it.
  const bool pull = std::holds_alternative<Pull>(first);
  std::vector<std::size_t> others = partners(j, {i, j}, options_.chain_partners);
  if (pull) others.insert(others.begin(), j);
  const StackSet taken = pull ? stackBit(i) : stackBit(i) | stackBit(j);
  const StackSet needs = pull ? stackBit(j) : 0;
  if (cannotPay(taken, others, built.expected_seconds, blocked, needs)) return;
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
