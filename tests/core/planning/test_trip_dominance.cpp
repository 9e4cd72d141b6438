// Which candidate trips the exact search may leave out, on literal candidates.
#include "planning/trip_dominance.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "common/rng.h"

namespace busboy {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TripCandidate trip(StackSet takes, StackSet blocked_by, double seconds) {
  TripCandidate c;
  c.takes = takes;
  c.blocked_by = blocked_by;
  c.expected_seconds = seconds;
  return c;
}

std::vector<double> secondsOf(const std::vector<TripCandidate>& all) {
  std::vector<double> out;
  out.reserve(all.size());
  for (const TripCandidate& c : all) out.push_back(c.expected_seconds);
  return out;
}

TEST(TripDominance, DropsATripThatNeverBlockedTripsDoForNoMore) {
  // Stacks 0 and 1 alone for 10 s each; together for 21 s (dominated) and for 19 s (kept).
  const std::vector<TripCandidate> all{trip(0b01, 0, 10.0), trip(0b10, 0, 10.0),
                                       trip(0b11, 0, 21.0), trip(0b11, 0, 19.0)};
  EXPECT_THAT(undominatedTrips(all, secondsOf(all)), ElementsAre(0, 1, 3));
}

TEST(TripDominance, DropsATripAsDearAsThreeOthersInTurn) {
  const std::vector<TripCandidate> all{trip(0b001, 0, 5.0), trip(0b010, 0, 5.0),
                                       trip(0b100, 0, 5.0), trip(0b111, 0, 15.0),
                                       trip(0b111, 0, 14.9)};
  EXPECT_THAT(undominatedTrips(all, secondsOf(all)), ElementsAre(0, 1, 2, 4));
}

TEST(TripDominance, KeepsACheapTripThatWaitsAndDropsOneThatWaitsForMore) {
  // The same stacks: 12 s waiting for stack 2, 11 s waiting for 2 and 3 (kept: cheaper), and
  // 13 s waiting for 2 and 3 (dropped: the 12 s one waits for less and costs less).
  const std::vector<TripCandidate> all{trip(0b011, 0b0100, 12.0), trip(0b011, 0b1100, 11.0),
                                       trip(0b011, 0b1100, 13.0), trip(0b001, 0, 10.0),
                                       trip(0b010, 0, 10.0)};
  EXPECT_THAT(undominatedTrips(all, secondsOf(all)), ElementsAre(0, 1, 3, 4));
}

TEST(TripDominance, ABlockedTripNeverStandsInForAnother) {
  // Stack 0 alone only once stack 2 is gone: it does not make the pair's 25 s trip redundant.
  const std::vector<TripCandidate> all{trip(0b001, 0b100, 5.0), trip(0b010, 0, 5.0),
                                       trip(0b011, 0, 25.0)};
  EXPECT_THAT(undominatedTrips(all, secondsOf(all)), ElementsAre(0, 1, 2));
}

TripCandidate needing(StackSet takes, StackSet needs, double seconds) {
  TripCandidate c = trip(takes, 0, seconds);
  c.needs = needs;
  return c;
}

TEST(TripDominance, ATripThatNeedsAStackStandsInForNoneThatDoesNot) {
  // Stack 0 for 5 s while stack 2 is there, or for 6 s whenever: both kept. Stacks 0 and 1 for
  // 11.5 s: no split of never-blocked trips that need nothing is as cheap (the 5 s one may find
  // stack 2 gone), so it is kept too.
  const std::vector<TripCandidate> all{needing(0b001, 0b100, 5.0), trip(0b001, 0, 6.0),
                                       trip(0b010, 0, 6.0), trip(0b011, 0, 11.5),
                                       trip(0b100, 0, 1.0)};
  EXPECT_THAT(undominatedTrips(all, secondsOf(all)), ElementsAre(0, 1, 2, 3, 4));
  // The other way round, the trip that needs nothing stands in for the one that does.
  const std::vector<TripCandidate> reverse{trip(0b001, 0, 5.0), needing(0b001, 0b100, 6.0),
                                           trip(0b100, 0, 1.0)};
  EXPECT_THAT(undominatedTrips(reverse, secondsOf(reverse)), ElementsAre(0, 2));
}

TEST(TripDominance, RefusesObjectivesOfAnotherLength) {
  const std::vector<TripCandidate> all{trip(0b1, 0, 1.0)};
  try {
    (void)undominatedTrips(all, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("0 objectives for 1 candidates"));
  }
}

// The least objective over every way of taking `set` in two or more of `one` (by set, the
// least single trip of it), tried by brute force over the part that holds its lowest stack.
double bruteSplit(StackSet set, const std::vector<double>& one, bool whole_too) {
  double best = std::numeric_limits<double>::infinity();
  if (whole_too) best = one[set];
  const StackSet lowest = set & (~set + 1);
  for (StackSet part = (set - 1) & set; part != 0; part = (part - 1) & set) {
    if ((part & lowest) != 0)
      best = std::min(best, bruteSplit(part, one, true) + bruteSplit(set & ~part, one, true));
  }
  return best;
}

// FreeSplits picks the trip that takes the set's lowest stack and splits the rest; that is the
// least over every partition into trips, which this checks against every part of the set.
TEST(FreeSplits, IsTheLeastOverEveryWayOfTakingASetInTwoTripsOrMore) {
  Rng rng(7);
  for (int table = 0; table < 20; ++table) {
    constexpr StackSet kAll = 0b111111;
    std::vector<double> one(kAll + 1, std::numeric_limits<double>::infinity());
    std::vector<TripCandidate> trips;
    for (StackSet set = 1; set <= kAll; ++set) {
      // Every single stack, and about a third of the larger sets, some twice.
      if (stackCount(set) > 1 && rng.below(3) != 0) continue;
      for (std::uint64_t copy = 0; copy <= rng.below(2); ++copy) {
        const double seconds = 5.0 * stackCount(set) + 4.0 * rng.uniform01();
        trips.push_back(trip(set, 0, seconds));
        one[set] = std::min(one[set], seconds);
      }
    }
    trips.push_back(trip(0b11, 0b100, 0.1));  // blocked: splits nothing
    FreeSplits splits(trips, secondsOf(trips));
    for (StackSet set = 1; set <= kAll; ++set) {
      if (stackCount(set) == 1) {  // a single stack has no split
        EXPECT_EQ(splits.split(set), std::numeric_limits<double>::infinity());
        continue;
      }
      EXPECT_NEAR(splits.split(set), bruteSplit(set, one, false), 1e-9)
          << "table " << table << ", set " << set;
    }
  }
}

TEST(FreeSplits, RefusesATripAddedOnceItHasSplitASet) {
  FreeSplits splits({trip(0b01, 0, 1.0), trip(0b10, 0, 1.0)}, {1.0, 1.0});
  splits.addTrip(0b100, 2.0);  // before any split: counted
  EXPECT_DOUBLE_EQ(splits.split(0b111), 4.0);
  try {
    splits.addTrip(0b11, 0.5);
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("added after splits were memoised"));
  }
}

}  // namespace
}  // namespace busboy
