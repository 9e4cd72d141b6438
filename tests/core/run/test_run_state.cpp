// The run's state machine: every pair of states is either a legal transition or refused with
// both states named.
#include "run/run_state.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "common/check.h"

namespace busboy {
namespace {

using ::testing::HasSubstr;
using S = RunState;

// The legal transitions, written out once more by hand.
const std::set<std::pair<S, S>>& legal() {
  static const std::set<std::pair<S, S>> table = [] {
    std::set<std::pair<S, S>> t{
        {S::Idle, S::Perceiving},
        {S::Perceiving, S::Deciding},
        {S::Perceiving, S::Done},
        {S::Perceiving, S::Paused},
        {S::Perceiving, S::Faulted},
        {S::Deciding, S::AwaitingOperator},
        {S::Deciding, S::Executing},
        {S::Deciding, S::Paused},
        {S::AwaitingOperator, S::Executing},
        {S::AwaitingOperator, S::Deciding},
        {S::AwaitingOperator, S::Paused},
        {S::Executing, S::Perceiving},
        {S::Executing, S::Paused},
        {S::Executing, S::Faulted},
        {S::Paused, S::Perceiving},
        {S::Paused, S::Deciding},
        {S::Paused, S::AwaitingOperator},
        {S::Paused, S::Executing},
        {S::Faulted, S::Paused},
    };
    for (const S s : kAllRunStates) {
      if (s != S::Done && s != S::Aborted) t.insert({s, S::Aborted});
    }
    return t;
  }();
  return table;
}

TEST(RunState, EveryPairIsLegalExactlyWhenTheTableSaysSo) {
  int legal_count = 0;
  for (const S from : kAllRunStates) {
    for (const S to : kAllRunStates) {
      const bool expected = legal().count({from, to}) > 0;
      EXPECT_EQ(isLegalTransition(from, to), expected) << toString(from) << " -> " << toString(to);
      legal_count += expected ? 1 : 0;
    }
  }
  EXPECT_EQ(legal_count, 26);
}

// Drives a machine along `path` (which must be legal from Idle).
RunStateMachine machineAt(const std::vector<S>& path) {
  RunStateMachine m;
  for (const S s : path) (void)m.to(s, "test");
  return m;
}

TEST(RunState, TheMachineTakesEveryLegalTransitionAndStampsIt) {
  // A path from Idle to each state, so every legal transition can be tried from its source.
  const std::map<S, std::vector<S>> to_reach{
      {S::Idle, {}},
      {S::Perceiving, {S::Perceiving}},
      {S::Deciding, {S::Perceiving, S::Deciding}},
      {S::AwaitingOperator, {S::Perceiving, S::Deciding, S::AwaitingOperator}},
      {S::Executing, {S::Perceiving, S::Deciding, S::Executing}},
      {S::Paused, {S::Perceiving, S::Paused}},
      {S::Faulted, {S::Perceiving, S::Faulted}},
      {S::Done, {S::Perceiving, S::Done}},
      {S::Aborted, {S::Aborted}},
  };
  for (const S from : kAllRunStates) {
    for (const S to : kAllRunStates) {
      RunStateMachine m = machineAt(to_reach.at(from));
      ASSERT_EQ(m.state(), from);
      if (isLegalTransition(from, to)) {
        const auto before = std::chrono::steady_clock::now();
        const RunTransition t = m.to(to, "because");
        EXPECT_EQ(t.from, from);
        EXPECT_EQ(t.to, to);
        EXPECT_EQ(t.why, "because");
        EXPECT_GE(t.at, before);
        EXPECT_EQ(m.state(), to);
      } else {
        try {
          (void)m.to(to, "because");
          FAIL() << toString(from) << " -> " << toString(to) << " was allowed";
        } catch (const InternalError& e) {
          EXPECT_THAT(e.what(), HasSubstr(std::string("from ") + std::string(toString(from)) +
                                          " to " + std::string(toString(to))));
        }
        EXPECT_EQ(m.state(), from);
      }
    }
  }
}

TEST(RunState, DoneAndAbortedAreFinal) {
  EXPECT_TRUE(isFinal(S::Done));
  EXPECT_TRUE(isFinal(S::Aborted));
  EXPECT_FALSE(isFinal(S::Faulted));
  EXPECT_FALSE(isFinal(S::Paused));
}

// Which control fits which state and mode: counted over every combination, and the reasons.
TEST(RunState, ControlsFitTheirStatesAndModes) {
  std::map<RunControl, int> allowed;
  for (const S s : kAllRunStates) {
    for (const RunMode m : {RunMode::Step, RunMode::Approve, RunMode::Auto}) {
      for (const RunControl c : kAllRunControls)
        allowed[c] += controlAllowed(c, s, m, false).ok() ? 1 : 0;
    }
  }
  EXPECT_EQ(allowed[RunControl::Next], 1);     // awaiting, in step mode
  EXPECT_EQ(allowed[RunControl::Approve], 1);  // awaiting, in approve mode
  EXPECT_EQ(allowed[RunControl::Skip], 1);
  EXPECT_EQ(allowed[RunControl::Pause], 4 * 3);    // perceiving, deciding, awaiting, executing
  EXPECT_EQ(allowed[RunControl::Resume], 3);       // paused
  EXPECT_EQ(allowed[RunControl::Abort], 7 * 3);    // all but done and aborted
  EXPECT_EQ(allowed[RunControl::Acknowledge], 3);  // faulted
  EXPECT_TRUE(controlAllowed(RunControl::Next, S::AwaitingOperator, RunMode::Step, false).ok());
  EXPECT_EQ(controlAllowed(RunControl::Next, S::AwaitingOperator, RunMode::Approve, false).reason,
            "next: the run is in approve mode");
  EXPECT_EQ(controlAllowed(RunControl::Skip, S::Executing, RunMode::Approve, false).reason,
            "skip: the run is executing");
  EXPECT_EQ(controlAllowed(RunControl::Pause, S::Executing, RunMode::Auto, true).reason,
            "pause: a pause is already on its way");
  EXPECT_TRUE(controlAllowed(RunControl::Resume, S::Executing, RunMode::Auto, true).ok());
  EXPECT_EQ(controlAllowed(RunControl::Acknowledge, S::Paused, RunMode::Auto, false).reason,
            "acknowledge: the run is paused, not faulted");
  EXPECT_EQ(controlAllowed(RunControl::Abort, S::Done, RunMode::Auto, false).reason,
            "abort: the run is done");
}

TEST(RunState, ModesReadAndWrite) {
  for (const RunMode m : {RunMode::Step, RunMode::Approve, RunMode::Auto})
    EXPECT_EQ(parseRunMode(toString(m)), m);
  EXPECT_FALSE(parseRunMode("fast").has_value());
}

}  // namespace
}  // namespace busboy
