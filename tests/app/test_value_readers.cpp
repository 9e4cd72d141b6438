// The readers of option values the tools share, and the wording of what they refuse.
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <string_view>

#include "cli/value_readers.h"

namespace busboy::cli {
namespace {

// The problem a reader finds with `text`, or "" when it reads a value.
template <typename T>
std::string problem(const Reader<T>& read, const std::string& text) {
  const Reading<T> reading = read(text);
  EXPECT_NE(reading.value.has_value(), !reading.problem.empty()) << text;
  return reading.problem;
}

TEST(ValueReaders, JoinAlternativesAsAMessageListsThem) {
  EXPECT_EQ(alternatives(std::vector<std::string>{"on"}), "on");
  EXPECT_EQ(alternatives(std::vector<std::string>{"ur5", "ur5e"}), "ur5 or ur5e");
  EXPECT_EQ(alternatives(std::vector<std::string>{"random", "pull", "stack"}),
            "random, pull or stack");
  EXPECT_EQ(expected("on or off", "maybe"), "expected on or off, got 'maybe'");
}

TEST(ValueReaders, CountIsAPlainDecimalWholeNumber) {
  EXPECT_EQ(count(1)("7").value, 7);
  EXPECT_EQ(count(1)("010").value, 10);  // decimal, not octal
  EXPECT_EQ(problem(count(1), "0"), "expected a whole number of at least 1, got '0'");
  EXPECT_EQ(problem(count(1), "12x"), "expected a whole number of at least 1, got '12x'");
  EXPECT_EQ(problem(count(1), "0x10"), "expected a whole number of at least 1, got '0x10'");
  EXPECT_EQ(problem(count(1), ""), "expected a whole number of at least 1, got ''");
  EXPECT_EQ(problem(count(1), "99999999999"),
            "expected a whole number of at least 1, got '99999999999'");
}

TEST(ValueReaders, WholeNumberKeepsToItsRangeAndWording) {
  const Reader<int> frames = wholeNumber(1, 10, "a number of frames");
  EXPECT_EQ(frames("10").value, 10);
  EXPECT_EQ(problem(frames, "11"), "expected a number of frames, got '11'");
}

TEST(ValueReaders, SeedIsNeverNegative) {
  EXPECT_EQ(seed()("18446744073709551615").value, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(problem(seed(), "-1"), "expected a non-negative whole number, got '-1'");
  EXPECT_EQ(problem(seed(), "1.5"), "expected a non-negative whole number, got '1.5'");
}

TEST(ValueReaders, SecondsRunFromZeroToTheLimit) {
  EXPECT_EQ(seconds(3600)("0").value, 0.0);
  EXPECT_EQ(seconds(3600)("12.5").value, 12.5);
  EXPECT_EQ(seconds(3600)("3600").value, 3600.0);
  EXPECT_EQ(problem(seconds(3600), "-1"), "expected seconds from 0 to 3600, got '-1'");
  EXPECT_EQ(problem(seconds(3600), "3601"), "expected seconds from 0 to 3600, got '3601'");
  EXPECT_EQ(problem(seconds(3600), "nan"), "expected seconds from 0 to 3600, got 'nan'");
  EXPECT_EQ(problem(seconds(3600), "soon"), "expected seconds from 0 to 3600, got 'soon'");
}

TEST(ValueReaders, NumberRefusesNaNAndValuesOutOfRange) {
  const Reader<double> opening = number(0.0, 0.085, "an opening from 0 to 0.085 m");
  EXPECT_EQ(opening("0.04").value, 0.04);
  EXPECT_EQ(problem(opening, "0.1"), "expected an opening from 0 to 0.085 m, got '0.1'");
  EXPECT_EQ(problem(opening, "nan"), "expected an opening from 0 to 0.085 m, got 'nan'");
}

TEST(ValueReaders, OnOffAndOneOf) {
  EXPECT_EQ(onOff()("on").value, true);
  EXPECT_EQ(onOff()("off").value, false);
  EXPECT_EQ(problem(onOff(), "yes"), "expected on or off, got 'yes'");
  const Reader<std::string> view = oneOf({"camera", "overview"});
  EXPECT_EQ(view("overview").value, "overview");
  EXPECT_EQ(problem(view, "side"), "expected camera or overview, got 'side'");
  EXPECT_EQ(anyText()("").value, "");
}

TEST(ValueReaders, TiersAreAllOrNamed) {
  EXPECT_EQ(tiers()("all").value, (std::vector<Tier>(allTiers().begin(), allTiers().end())));
  EXPECT_EQ(tiers()("0-cups,2,banquet").value,
            (std::vector<Tier>{Tier::Cups0, Tier::Two, Tier::Banquet}));
  EXPECT_EQ(problem(tiers(), "1,7"),
            "unknown tier '7' (expected all or 0-cups, 0-bowls, 0-utensils, 1, 2)");
  EXPECT_EQ(problem(tiers(), "1,"),
            "unknown tier '' (expected all or 0-cups, 0-bowls, 0-utensils, 1, 2)");
  EXPECT_EQ(tier()("0-bowls").value, Tier::Bowls0);
  EXPECT_EQ(problem(tier(), "3"),
            "unknown tier '3' (expected 0-cups, 0-bowls, 0-utensils, 1 or 2)");
}

TEST(ValueReaders, DistinctNamesAreKnownAndListedOnce) {
  constexpr std::array<std::string_view, 3> kPolicies{"random", "pull", "stack"};
  const Reader<std::vector<std::string>> policies = distinctNames("policy", kPolicies);
  EXPECT_EQ(policies("stack,random").value, (std::vector<std::string>{"stack", "random"}));
  EXPECT_EQ(problem(policies, "greedy"),
            "unknown policy 'greedy' (expected random, pull or stack)");
  EXPECT_EQ(problem(policies, "pull,pull"), "'pull' is listed twice");
}

TEST(ValueReaders, ListOfReadsEveryItemAndNamesTheBadOne) {
  const Reader<std::vector<double>> delays = listOf(seconds(3600));
  EXPECT_EQ(delays("0,3,5").value, (std::vector<double>{0.0, 3.0, 5.0}));
  EXPECT_EQ(problem(delays, "0,soon"), "expected seconds from 0 to 3600, got 'soon'");
  EXPECT_EQ(problem(delays, "3,"), "expected seconds from 0 to 3600, got ''");
}

}  // namespace
}  // namespace busboy::cli
