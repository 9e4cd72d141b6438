// The builder behind tripCandidates (planning/trip_candidates.h), shared by its two source files:
// trip_candidates.cpp makes the trips of one action, built_trips.cpp the trips of a bare stack or
// pull and the action it prepares. Internal to the planning layer.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "model/stack_geometry.h"
#include "model/table_state.h"
#include "planning/action.h"
#include "planning/action_cost.h"
#include "planning/grasp_candidates.h"
#include "planning/planning_model.h"
#include "planning/stack_set_map.h"
#include "planning/trip_candidates.h"
#include "planning/trip_dominance.h"

namespace busboy::trip_builder {

// A stack further than this from the line between two stacks cannot touch a pull's corridor
// or a stacked unit's footprint there: twice the largest footprint radius (a utensil's half
// length or a bowl's rim, 0.085 m) and a margin.
constexpr double kBlockerReach = 0.2;

// The multi-object grasp's height window (and a pull's, which such a grasp follows), checked
// before a rule that would refuse for it is asked, as most are refused there and the rules say
// why in words the builder does not read. It looks at the two units alone.
inline bool withinHeightWindow(double a, double b, const PlanningModel& model) {
  return std::abs(a - b) <= model.rules.multi_grasp_height_threshold + 1e-12;
}
// Whether the jaws of a multi-object grasp reach across two units standing at `ca` and `cb`
// with grasp radii `ra` and `rb` (metres): the rule's own test of the opening
// (multiGraspGeometry), before the rest of it is asked.
inline bool withinJawReach(Vec2 ca, double ra, Vec2 cb, double rb, const PlanningModel& model) {
  return multiGraspGeometry(ca, ra, cb, rb).lateral_distance < model.rules.grasp_opening;
}
// A cheap rule a recipe's final action is refused by, checked before it is planned (most are),
// with the multi-object grasp's height window: the stacking radius of what moves against what it
// would stand on. It does not depend on the other stacks, so what it refuses is refused with any
// of them present too.
inline bool mayStandOn(const Item& moved, const Item& below, const PlanningModel& model) {
  return !(stackingRadius(moved, model.cell.tableware) >
           stackingRadius(below, model.cell.tableware));
}
inline double wholeHeight(const Stack& s, const PlanningModel& model) {
  return graspHeight(s, 0, model.cell.tableware, model.cell.gripper);
}

// The stacks of a set, lowest index first.
inline std::vector<std::size_t> members(StackSet set) {
  std::vector<std::size_t> out;
  for (StackSet rest = set; rest != 0; rest &= rest - 1)
    out.push_back(static_cast<std::size_t>(std::countr_zero(rest)));
  return out;
}

// Whether the rules allow `actions`, one after the other, from `at` (interleaved_trips.cpp).
bool allowedInOrder(TableState at, const std::vector<Action>& actions, const PlanningModel& model);

// The second action of a built trip, made in any state that holds the trip's stacks (the
// observed state after the first action, or the same with only the trip's own stacks), by the
// ids of their bottom items; nullopt when the rules refuse it there.
using FinalAction = std::function<std::optional<Action>(const TableState&)>;

class CandidateBuilder;

// The stacks split into a top part and the rest (CandidateOptions::part_grasps, part_trips.cpp).
struct StackParts {
  std::vector<std::size_t> level;  // by observed stack: the level its top part starts at, or 0
  std::vector<StackSet> top;       // by observed stack: its top part's bit, or 0
  bool any() const;
  // `set` with the top part of each of its split stacks, but those of `bottoms_only`: a trip
  // planned with such a stack as observed takes, or needs, the whole of it.
  StackSet whole(StackSet set, StackSet bottoms_only = 0) const;
};
// The split of the stacks of `state` under `options`.
StackParts splitStacks(const TableState& state, const PlanningModel& model,
                       const CandidateOptions& options);

// A chained trip's bare stack, as the builder of the actions after it sees it.
struct ChainStart {
  CandidateBuilder* parent = nullptr;    // the builder over the observed state
  std::vector<std::size_t> as_observed;  // the parent's index of each stack after the bare stack
  StackSet unit = 0;                     // the stack the bare stack built, after it
  StackSet moved = 0;                    // the parent's stack it moved onto the unit
  double seconds = 0.0;                  // its expected seconds
  StackSet blocked = 0;                  // the parent's stacks it waits for
  StackSet needs = 0;                    // the parent's stack a bare pull went toward
  // After a bare pull of i toward j, the second action j onto i (indices after the pull), or a
  // stack beside i (CandidateBuilder::besidePulled).
  std::optional<std::pair<std::size_t, std::size_t>> second_stack{};
  // After a bare stack, the stacks there only for the far pulls (indices after it;
  // CandidateOptions::far_pulls): each is a partner of nothing, and goes into a trip only
  // through one of `far_pulls`, a bare pull (pulled, toward) that starts the trip's rest.
  // With CandidateOptions::far_chain_stacks, also through one of `far_stacks`, a bare stack
  // (moved, onto) of a far stack onto one of the nearest.
  StackSet far = 0;
  std::vector<std::pair<std::size_t, std::size_t>> far_pulls{};
  std::vector<std::pair<std::size_t, std::size_t>> far_stacks{};
  bool far_only = false;  // only the trips that start with one of them can pay
  // The parent's stacks of a set of stacks after the bare stack.
  StackSet asObserved(StackSet set) const;
};

class CandidateBuilder {
 public:
  // With `parts`, also the trips that take a split stack's top part (part_trips.cpp); with
  // `focus` (a rest's builder), only trips that take one of its stacks are sought, besides the
  // single grasp of every stack.
  CandidateBuilder(const TableState& state, const PlanningModel& model, const ActionCost& cost,
                   const CandidateOptions& options, const StackParts* parts = nullptr,
                   StackSet focus = 0);
  // The builder of a chained trip's last two actions (chained_trips.cpp): `state` is the
  // parent's observed state after the chain's bare stack, with some of its stacks alone. Only
  // trips that take the built unit are made, none the parent would leave out with the bare
  // stack before them, and the other stacks' best rim angles and single grasps are the
  // parent's, as they are the same stacks.
  CandidateBuilder(const TableState& state, const ChainStart& chain,
                   const CandidateOptions& options);
  CandidateBuilder(const CandidateBuilder&) = delete;
  CandidateBuilder& operator=(const CandidateBuilder&) = delete;
  CandidateBuilder(CandidateBuilder&&) = delete;
  CandidateBuilder& operator=(CandidateBuilder&&) = delete;
  ~CandidateBuilder() = default;

  std::vector<TripCandidate> build();
  // Never-blocked trips made elsewhere that are trips of this table too (of the stacks a rest's
  // builder shares with the observed table), each as the stacks it takes and its expected
  // seconds: with least_time_only, they split the trips this builder makes as its own do.
  void seedSplits(std::vector<std::pair<StackSet, double>> seeds) {
    split_seeds_ = std::move(seeds);
  }
  // The single grasps of every stack but `except` are those `from` made, a builder with parts
  // over the same stacks, after its build().
  void reuseSingles(const CandidateBuilder& from, std::size_t except) {
    if (from.singles_.size() != n_)
      throw std::logic_error("reuseSingles: the builder has no single grasps of these stacks");
    singles_from_ = &from;
    singles_except_ = except;
  }

 private:
  // trip_candidates.cpp: trips of one action.
  ItemLocation unit(std::size_t k) const;
  // chained_trips.cpp, which bare actions start chains: whether a bare stack of i onto j opens a
  // multi-object grasp window for one of the chain_partners stacks nearest to j: a height of
  // that stack, alone or after one of its build_partners is stacked onto it, within the window
  // of the unit's and not of j's alone; or the height of the unit stacked onto one of them within
  // the window of another, and that of j alone on it not.
  bool opensGraspWindow(std::size_t i, std::size_t j) const;
  // After a chain's bare pull: whether i onto j can be its second action as a stack beside the
  // pulled stack, which neither is: j within the jaws' reach of it, where it now stands.
  bool besidePulled(std::size_t i, std::size_t j) const;
  // Whether the jaws of a multi-object grasp reach across stack i, moved by `displacement` (a
  // pull's, metres; zero for where it stands), and stack m where it stands.
  bool reachesPulled(std::size_t i, Vec2 displacement, std::size_t m) const;
  // Whether a bare pull of i toward j (`start`) could be followed by a stack of one of j's
  // chain_partners onto another m that i now reaches, and maybe a third onto those, with the
  // result's grasp height within i's window and m's alone not: consolidate makes chains after a
  // pull only then (CandidateOptions::chain_pulls).
  struct BareStart;
  bool pullOpensGraspWindow(const BareStart& start) const;
  // The far pulls that may follow a bare stack of i onto j (`stack`) in a chain, beyond
  // `near` (j's chain_partners nearest) (CandidateOptions::far_pulls): each bare pull of a stack p
  // toward q of this builder that leaves p within the jaws' reach of j, or of one of `near` the
  // unit can stand on, with p's grasp height within the window of the unit's there, and p or q not
  // among `near`. `stacked`: the bare stack's estimate; `costs`: each bare start's, as build() made
  // them. Only pulls after which such a trip could still pay, at its least, are kept.
  std::vector<std::pair<std::size_t, std::size_t>> farPulls(
      const BareStart& stack, const ActionEstimate& stacked, const std::vector<std::size_t>& near,
      const std::vector<std::optional<ActionEstimate>>& costs);
  // The far stacks that may follow the same bare stack (CandidateOptions::far_chain_stacks): each
  // bare stack of a stack p from beyond `near` onto q, one of them, after which q's grasp height
  // is within the window of the unit's. Only those cheaper than p's own trip after which a trip
  // of the four could still pay, at its least, and of each p the cheapest.
  std::vector<std::pair<std::size_t, std::size_t>> farStacks(
      const BareStart& stack, const ActionEstimate& stacked, const std::vector<std::size_t>& near,
      const std::vector<std::optional<ActionEstimate>>& costs);
  // Of `pulls` (indices into bare_starts_, with each one's seconds), the cheapest of each moved
  // stack, as (moved, toward or onto).
  std::vector<std::pair<std::size_t, std::size_t>> cheapestOfEach(
      const std::vector<std::pair<std::size_t, double>>& starts) const;
  std::optional<TripCandidate> evaluate(Action action, StackSet takes, StackSet blocked_by) const;
  std::optional<TripCandidate> cheapest(std::vector<Action> ways, StackSet takes,
                                        StackSet blocked_by) const;
  void add(std::optional<TripCandidate> candidate);
  void addSingles(std::size_t k);
  std::vector<std::vector<bool>> neighbours();
  // The observed stacks `keep` alone, in that order.
  TableState only(const std::vector<std::size_t>& keep) const;
  template <typename Rule>
  StackSet blockers(std::size_t a, std::size_t b, const Rule& allowed_alone_with) const;
  void addMulti(std::size_t i, std::size_t j);
  // `grasps` false: only the bare pull or stack is kept, to start trips of two actions.
  void addPullGrasp(std::size_t i, std::size_t j, bool grasps);
  void addStackGrasps(std::size_t i, std::size_t j, const std::vector<bool>& near_j, bool grasps);
  // Whether a trip taking `set` can serve: after a chain's bare stack, only one that takes its
  // unit; in a builder with a focus, only one that takes some of it.
  bool focused(StackSet set) const {
    return (chain_ == nullptr || (set & chain_->unit) != 0) && (focus_ == 0 || (set & focus_) != 0);
  }
  // The cost of an action, checked against the cost's own lower bound.
  std::optional<ActionEstimate> estimate(const Action& action, const TableState& before) const;
  // The same, unless `too_dear` says true of the least it can cost (ActionCost::estimateUnless).
  std::optional<ActionEstimate> estimate(const Action& action, const TableState& before,
                                         const std::function<bool(double least)>& too_dear) const;
  // `e`, checked against the least of its kind: throws std::logic_error below it.
  ActionEstimate checked(const Action& action, const ActionEstimate& e) const;
  // Whether a trip that takes `takes` for `seconds` and waits for `blocked` can be left out: a
  // trip made before takes them for no more and waits for no stack but some of `blocked` (for
  // any objective: undominatedTrips would keep that one); or never-blocked trips made before
  // take the same stacks in two or more trips for no more (with least_time_only), which makes
  // it useless to a least-time plan whatever it waits for (undominatedTrips), and with
  // count_trips_too a trip made before takes them and waits for no more; or, after a chain's
  // bare stack, the parent would leave out the trip of both.
  // `needs`: the stacks besides `takes` it needs on the table (TripCandidate::needs).
  // While pair ends are made (addPairEnds), whether no pair with it could pay instead.
  bool useless(StackSet takes, double seconds, StackSet blocked, StackSet needs = 0);
  bool uselessAlone(StackSet takes, double seconds, StackSet blocked, StackSet needs);

  // The stack of `moved` onto stack `onto`, picked at `angle`, and the stacks it waits for: planned
  // on the observed state, or where other stacks refuse it there, on the two stacks alone, with
  // each other stack that refuses it on its own; nullopt when the two alone refuse it, or
  // nothing that a removal changes does.
  std::optional<std::pair<StackMove, StackSet>> stackWithBlockers(ItemLocation moved,
                                                                  std::size_t onto,
                                                                  double angle) const;
  // After `move` (taking `takes` and waiting for `blocked`), a stack-grasp of `result` in `after`
  // alone (unless `alone` is false, at rim angle `angle`) and with each of `partners`
  // (graspPartners), each adding its bits.
  void addGraspsAfter(const StackMove& move, const TableState& after, ItemLocation result,
                      double angle, StackSet takes, StackSet blocked,
                      const std::vector<std::pair<ItemLocation, StackSet>>& partners,
                      bool alone = true);
  // part_trips.cpp: split stack k's top part grasped alone, every rim angle tried (top_angle_
  // keeps the best), then with another stack, and stacked onto one and grasped with it.
  void addTopSingle(std::size_t k);
  void addTopPairs(std::size_t k);
  ItemLocation topOf(std::size_t k) const { return {k, parts_->level[k]}; }
  bool split(std::size_t k) const { return parts_ != nullptr && parts_->level[k] != 0; }
  // The partners a multi-object grasp of `result` in `after` (the observed state after a stack
  // that left the stacks `near` where they stand, but for the rest of `rest_of` if it moved that
  // one's top part) can take: each of `near` that is whole, and with `tops` each one's top part if
  // it is split, within the result's height window and the rule's reach; each as its unit in
  // `after` and the bits it adds to a trip's.
  static constexpr std::size_t kNone = ~std::size_t{0};
  std::vector<std::pair<ItemLocation, StackSet>> graspPartners(const TableState& after,
                                                               ItemLocation result,
                                                               const std::vector<std::size_t>& near,
                                                               bool tops,
                                                               std::size_t rest_of = kNone) const;
  // The cheapest single grasp of unit `u` over the rim angles, as a trip taking `takes`, and
  // the angle it grasps at.
  std::optional<TripCandidate> bestSingle(ItemLocation u, StackSet takes, double& angle) const;

  // built_trips.cpp: a bare stack or pull, then the action it prepares: addBuiltTrips makes
  // those of one bare start, which costs `cost`, by its kind.
  void addBuiltTrips(const BareStart& start, const ActionEstimate& cost);
  void addBuiltStacks(std::size_t i, std::size_t j, const StackMove& build,
                      const ActionEstimate& built, StackSet blocked);
  void addBuiltPulls(std::size_t i, std::size_t j, const Pull& pull, const ActionEstimate& pulled,
                     StackSet blocked);
  // chained_trips.cpp: a bare stack of i onto j or pull of i toward j (`first`), then a trip of
  // two actions that takes the unit it built or the stack it moved, among i, j and `near` (the
  // chain partners nearest to j), or that starts with one of `far` (farPulls, farStacks).
  struct FarStarts {
    std::vector<std::pair<std::size_t, std::size_t>> pulls;
    std::vector<std::pair<std::size_t, std::size_t>> stacks;
  };
  void addChains(std::size_t i, std::size_t j, const Action& first, const ActionEstimate& built,
                 StackSet blocked, const std::vector<std::size_t>& near, const FarStarts& far);
  // interleaved_trips.cpp: after each bare start that `costs` (one per bare start) could cost,
  // its action, then a whole trip it clears the way for, then the rest of a trip it begins,
  // which that trip's stacks were in the way of.
  void addInterleaved(const std::vector<std::optional<ActionEstimate>>& costs);
  // The pairs of bare start s (which costs `cost`), with `goes_between` (indices into out_,
  // trips of one trip each): those that the stack the bare action moves blocks, and those that
  // take the stack it goes onto or toward.
  void addInterleavedAfter(std::size_t s, const std::vector<std::size_t>& goes_between,
                           const ActionEstimate& cost);
  // Of `goes_between`, the trips that can go between bare start s and the rest of its trips.
  std::vector<std::size_t> pairBetween(std::size_t s,
                                       const std::vector<std::size_t>& goes_between) const;
  // With CandidateOptions::pair_ends, the trips of two actions bare start s begins that the
  // builder left out as useless on their own, to `made`: each one that some pair with one of
  // `between` (pairBetween) could pay for. A trip of the same start that stands in for one
  // (takes the same stacks for no more, and waits for and needs no more) keeps it out.
  void addPairEnds(std::size_t s, const std::vector<std::size_t>& between,
                   const ActionEstimate& cost, std::vector<TripCandidate>& made);
  // While addPairEnds makes them: the bare start, the trips that can go between, and the ends.
  struct PairEnds {
    std::size_t start;
    const std::vector<std::size_t>* between;
    std::vector<TripCandidate> made;
  };
  PairEnds* pair_ends_ = nullptr;
  // Whether a pair of one of pair_ends_->between and an end that takes `takes` for `seconds`,
  // waiting for `blocked` and needing `needs`, could pay: useless() while pair ends are made.
  bool endCouldPay(StackSet takes, double seconds, StackSet blocked, StackSet needs);
  void addPairEnd(TripCandidate candidate);
  // The observed stacks that a bare pull of `trip` after its first action goes toward, which
  // must still be on the table then.
  StackSet neededAfterFirst(const TripCandidate& trip) const;
  // The splits of the trips made so far (least_time_only).
  void makeSplits();
  // Whether every chained trip after a bare action (costing bare_seconds, waiting for
  // `blocked`, needing `needs`) that takes `taken` and one or more of `others` is useless even
  // at the least its last two actions can cost: then none is built.
  bool cannotPay(StackSet taken, const std::vector<std::size_t>& others, double bare_seconds,
                 StackSet blocked, StackSet needs);
  // A bare stack or pull that starts trips of two actions: the action, its cost, the stacks it
  // waits for, and the states after it with only a trip's own stacks, made once for each set of
  // stacks (the recipes after one first action share most of their sets).
  struct BuiltStart {
    const Action& first;
    const ActionEstimate& cost;
    StackSet blocked;
    StackSet toward = 0;  // a bare pull's stack it goes toward, which a trip needs if not taken
    std::unordered_map<StackSet, TableState> own_after{};
  };
  // The observed stacks `takes` alone, after start.first.
  const TableState& ownAfter(BuiltStart& start, StackSet takes) const;
  // After the bare pull of i toward j that `start` begins with, a stack of k onto m grasped
  // with i (CandidateOptions::stacks_beside_pull).
  void addStacksBesidePull(BuiltStart& start, std::size_t i, std::size_t j, const Pull& pull);
  // After a chain's far stack of i onto j (farStacks): the grasps of the result with the unit,
  // a pull-grasp either way or a multi-object grasp.
  void addFarStackGrasps(BuiltStart& start, std::size_t i, std::size_t j);
  // start.first then `final`, an action of `kind`, taking `takes`, as a candidate that waits for
  // every stack whose presence alone makes the rules refuse `final` (and for the first action's).
  // A multi-object grasp's rule looks at its two units alone: `others_can_refuse` false skips
  // the search for such stacks.
  void addBuilt(BuiltStart& start, StackSet takes, ActionKind kind, const FinalAction& final,
                bool others_can_refuse = true);
  // Whether observed stack k is near enough to the line between two of `own` to refuse an
  // action among them.
  bool withinReach(std::size_t k, const std::vector<std::size_t>& own) const;
  // start.first, then the stack of (the bottom item) `moved` onto `onto` and a grasp of the
  // result alone (unless `alone` is false) or with one of the observed stacks `partners`.
  void addBuiltStackGrasps(BuiltStart& start, StackSet takes, std::size_t moved, std::size_t onto,
                           const std::vector<std::size_t>& partners, bool alone = true);
  // The other stacks nearest to observed stack k, up to `limit` of them, none of `used`, each
  // whole-graspable.
  std::vector<std::size_t> partners(std::size_t k, std::initializer_list<std::size_t> used,
                                    int limit) const;
  // The partners of a built trip's third stack, and of a multi-object grasp.
  std::vector<std::size_t> buildPartners(std::size_t k,
                                         std::initializer_list<std::size_t> used) const {
    return partners(k, used, options_.build_partners);
  }
  std::vector<std::size_t> pairPartners(std::size_t k,
                                        std::initializer_list<std::size_t> used) const {
    return partners(k, used, options_.pair_neighbours);
  }
  const std::string& bottomId(std::size_t k) const { return state_.stack(k).bottom().id; }

  const TableState& state_;
  const PlanningModel& model_;
  const ActionCost& cost_;
  const CandidateOptions& options_;
  const ChainStart* chain_ = nullptr;  // for a chained trip's builder
  const StackParts* parts_ = nullptr;  // the split stacks whose top parts it takes too
  StackSet focus_ = 0;
  std::size_t n_;
  std::vector<double> best_angle_;
  std::vector<double> single_seconds_;  // expected seconds of the best single grasp
  std::vector<double> top_angle_;       // the best rim angle of each split stack's top part
  std::vector<bool> whole_;
  std::vector<std::vector<std::size_t>> ranked_;  // the other stacks, nearest first
  std::vector<TripCandidate> out_;
  // The bare stacks and pulls that start trips of two actions, made after every trip of one
  // action (so that the least-time filter of addBuilt knows them all).
  struct BareStart {
    std::size_t i;
    std::size_t j;
    Action first;
    StackSet blocked;
  };
  std::vector<BareStart> bare_starts_;
  // The candidates each bare start begins, by its index: the trips an interleaved pair of trips
  // ends with (interleaved_trips.cpp). While a bare start's trips are made, starting_ is its
  // index.
  static constexpr std::size_t kNoStart = ~std::size_t{0};
  std::size_t starting_ = kNoStart;
  std::unordered_map<std::size_t, std::vector<std::size_t>> by_start_;
  class StartedBy {
   public:
    StartedBy(CandidateBuilder& builder, std::size_t start) : builder_(builder) {
      builder_.starting_ = start;
    }
    StartedBy(const StartedBy&) = delete;
    StartedBy& operator=(const StartedBy&) = delete;
    StartedBy(StartedBy&&) = delete;
    StartedBy& operator=(StartedBy&&) = delete;
    ~StartedBy() { builder_.starting_ = kNoStart; }

   private:
    CandidateBuilder& builder_;
  };
  // With least_time_only: of the trips of one action, then of those of two before the chained
  // trips are made.
  std::optional<FreeSplits> free_splits_;
  std::vector<std::pair<StackSet, double>> split_seeds_;
  std::vector<TripCandidate> singles_;  // with parts: each stack's single grasp, for reuseSingles
  const CandidateBuilder* singles_from_ = nullptr;
  std::size_t singles_except_ = 0;
  StackSetMap<std::vector<std::size_t>> by_takes_;  // indices into out_
  // Whether a candidate made so far takes `takes` for at most `seconds` and waits for no stack
  // but some of `blocked`.
  bool alreadyBetter(StackSet takes, double seconds, StackSet blocked, StackSet needs = 0) const;
  // The same whatever the candidate costs: for the count of trips (count_trips_too).
  bool alreadyTaken(StackSet takes, StackSet blocked, StackSet needs = 0) const;
};

// To `out`, the trips that clear the rest of each split stack once its top part is gone: every
// trip of the table with that top removed that takes the rest, waiting for the top's bit (of
// one action, or with rest_trips_of_two of two). `observed` built the table's own trips, `out`.
void addBottomTrips(const TableState& state, const PlanningModel& model, const ActionCost& cost,
                    const CandidateOptions& options, const StackParts& parts,
                    const CandidateBuilder& observed, std::vector<TripCandidate>& out);

}  // namespace busboy::trip_builder
