// Trips of three actions: a bare stack of i onto j, then a trip of two actions (built_trips.cpp)
// that takes the unit it built (see planning/trip_candidates.h). The trip of two actions is
// made by a builder of its own over the state after the bare stack, with i, j and j's nearest
// stacks alone, which is where the second bare action and the grasp find their partners; its
// stacks are then mapped back onto the observed state's by their bottom items.
#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

#include "planning/nominal_outcome.h"
#include "planning/trip_builder.h"

namespace busboy::trip_builder {

bool CandidateBuilder::cannotPay(const std::vector<std::size_t>& own, double bare_seconds,
                                 StackSet blocked) {
  // The bare stack, then a second bare stack or pull and a final grasp, each at its least.
  const double least =
      bare_seconds +
      std::min(cost_.leastSeconds(ActionKind::Stack), cost_.leastSeconds(ActionKind::Pull)) +
      std::min({cost_.leastSeconds(ActionKind::Grasp), cost_.leastSeconds(ActionKind::PullGrasp),
                cost_.leastSeconds(ActionKind::StackGrasp)});
  // The trip takes the bare stack's two stacks (own[0] and own[1]) and one or more others.
  const StackSet pair = stackBit(own[0]) | stackBit(own[1]);
  const std::size_t others = own.size() - 2;
  for (std::size_t pick = 1; pick < (std::size_t{1} << others); ++pick) {
    StackSet takes = pair;
    for (std::size_t o = 0; o < others; ++o) {
      if ((pick >> o & 1U) != 0) takes |= stackBit(own[2 + o]);
    }
    if (!useless(takes, least, blocked)) return false;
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

void CandidateBuilder::addChains(std::size_t i, std::size_t j, const StackMove& build,
                                 const ActionEstimate& built, StackSet blocked) {
  const Action first{build};
  std::vector<std::size_t> own{i, j};
  for (const std::size_t k : partners(j, {i, j}, options_.chain_partners)) own.push_back(k);
  if (cannotPay(own, built.expected_seconds, blocked)) return;
  const TableState after = applyNominal(only(own), first);
  // The stacks of `after` as observed stacks, by their bottom items (the unit stands on j's).
  std::unordered_map<std::string, std::size_t> observed;
  for (const std::size_t k : own) observed.emplace(bottomId(k), k);
  ChainStart chain{this, {}, 0, stackBit(i), built.expected_seconds, blocked};
  for (const Stack& s : after.stacks()) chain.as_observed.push_back(observed.at(s.bottom().id));
  chain.unit = stackBit(requireLocation(after, bottomId(j)).stack);
  CandidateOptions options = options_;
  options.chain_partners = 0;
  const std::vector<TripCandidate> rest = CandidateBuilder(after, chain, options).build();
  for (const TripCandidate& r : rest) {
    if (r.actions.size() != 2 || (r.takes & chain.unit) == 0) continue;
    const StackSet takes = chain.asObserved(r.takes) | chain.moved;
    const double seconds = chain.seconds + r.expected_seconds;
    StackSet waits = chain.blocked | chain.asObserved(r.blocked_by);
    const StackSet needs = chain.asObserved(r.needs) & ~takes;
    if (useless(takes, seconds, waits, needs)) continue;  // it can only wait for more below
    // The stacks left out of `after` may refuse the last two actions, each on its own.
    for (std::size_t k = 0; k < n_; ++k) {
      if (std::find(own.begin(), own.end(), k) != own.end() || !withinReach(k, own)) continue;
      std::vector<std::size_t> with = own;
      with.push_back(k);
      if (!allowedInOrder(only(with), {first, r.actions[0], r.actions[1]}, model_))
        waits |= stackBit(k);
    }
    if (useless(takes, seconds, waits, needs)) continue;
    add(TripCandidate{{first, r.actions[0], r.actions[1]},
                      {built, r.estimates[0], r.estimates[1]},
                      seconds,
                      takes,
                      waits,
                      r.items,
                      1,
                      needs});
  }
}

}  // namespace busboy::trip_builder
