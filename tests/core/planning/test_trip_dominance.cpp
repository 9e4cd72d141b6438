// Which candidate trips the exact search may leave out, on literal candidates.
#include "planning/trip_dominance.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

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

}  // namespace
}  // namespace busboy
