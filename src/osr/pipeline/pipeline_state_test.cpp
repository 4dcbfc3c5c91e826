// Every transition of the Fig. 3 state machine, the ways back included, from scripted outcomes.

#include "osr/pipeline/pipeline_state.hpp"

#include <gtest/gtest.h>

#include "osr/core/error.hpp"

namespace osr::pipeline {
namespace {

struct Step {
  State from;
  Outcome outcome;
  State to;
};

// Runs a script of outcomes from SEARCH and checks every state reached.
void run_script(const std::vector<Step>& script, TargetAttempts& a, const RetryLimits& limits,
                Decision* last = nullptr) {
  State s = State::kSearch;
  for (const Step& step : script) {
    ASSERT_EQ(s, step.from) << to_string(step.outcome);
    const Decision d = decide(s, step.outcome, a, limits);
    EXPECT_EQ(d.next, step.to) << to_string(s) << " + " << to_string(step.outcome);
    EXPECT_FALSE(d.reason.empty());
    s = d.next;
    if (last) *last = d;
  }
}

TEST(PipelineState, FullPickCycleEndsCollected) {
  TargetAttempts a;
  Decision last;
  run_script({{State::kSearch, Outcome::kNothingFound, State::kSearch},
              {State::kSearch, Outcome::kDetected, State::kConfirm},
              {State::kConfirm, Outcome::kConfirmed, State::kTrack},
              {State::kTrack, Outcome::kLocated, State::kScan},
              {State::kScan, Outcome::kScanned, State::kMeasure},
              {State::kMeasure, Outcome::kMeasuredFar, State::kApproach},
              {State::kApproach, Outcome::kArrived, State::kScan},
              {State::kScan, Outcome::kScanned, State::kMeasure},
              {State::kMeasure, Outcome::kMeasuredInReach, State::kGrasp},
              {State::kGrasp, Outcome::kGraspDone, State::kCheck},
              {State::kCheck, Outcome::kHeld, State::kSort},
              {State::kSort, Outcome::kSorted, State::kSearch},
              {State::kSearch, Outcome::kStreetClear, State::kDone}},
             a, {}, &last);
  EXPECT_EQ(a.grasp_attempts, 1);
}

TEST(PipelineState, TargetFoundByTheScanIsScannedWithFreshAttempts) {
  TargetAttempts a;
  a.rescans = 2;
  a.grasp_attempts = 3;
  a.fine_scan = true;
  const Decision d = decide(State::kSearch, Outcome::kFoundByScan, a, {});
  EXPECT_EQ(d.next, State::kScan);
  EXPECT_EQ(a.rescans, 0);
  EXPECT_EQ(a.grasp_attempts, 0);
  EXPECT_FALSE(a.fine_scan);
}

TEST(PipelineState, SortMarksCollected) {
  TargetAttempts a;
  const Decision d = decide(State::kSort, Outcome::kSorted, a, {});
  EXPECT_TRUE(d.collected);
  EXPECT_EQ(d.gave_up, FailureCause::kNone);
}

TEST(PipelineState, CandidateThatDoesNotPersistGoesBackToSearch) {
  TargetAttempts a;
  EXPECT_EQ(decide(State::kConfirm, Outcome::kNotPersistent, a, {}).next, State::kSearch);
  EXPECT_EQ(decide(State::kConfirm, Outcome::kTimeout, a, {}).next, State::kSearch);
}

TEST(PipelineState, LostTargetGoesBackToSearchAndIsGivenUp) {
  TargetAttempts a;
  for (State s : {State::kTrack, State::kApproach}) {
    const Decision d = decide(s, Outcome::kLost, a, {});
    EXPECT_EQ(d.next, State::kSearch);
    EXPECT_EQ(d.gave_up, FailureCause::kLost);
  }
}

TEST(PipelineState, DisagreementScansAgainThenGivesUp) {
  TargetAttempts a;
  RetryLimits limits;
  limits.max_rescans = 2;
  EXPECT_EQ(decide(State::kMeasure, Outcome::kDisagrees, a, limits).next, State::kScan);
  EXPECT_EQ(decide(State::kMeasure, Outcome::kDisagrees, a, limits).next, State::kScan);
  const Decision d = decide(State::kMeasure, Outcome::kDisagrees, a, limits);
  EXPECT_EQ(d.next, State::kSearch);
  EXPECT_EQ(d.gave_up, FailureCause::kMisMeasured);
  EXPECT_EQ(a.rescans, 2);
}

TEST(PipelineState, NoObjectByStereoAndATargetAlreadyGivenUpEndTheTargetAtOnce) {
  TargetAttempts a;
  for (const auto& [s, out] : {std::pair{State::kTrack, Outcome::kNoObject},
                               std::pair{State::kMeasure, Outcome::kDealtWith}}) {
    const Decision d = decide(s, out, a, {});
    EXPECT_EQ(d.next, State::kSearch);
    EXPECT_EQ(d.gave_up, FailureCause::kMisMeasured);
  }
  EXPECT_EQ(a.rescans, 0);
  EXPECT_STREQ(to_string(Outcome::kNoObject), "no_object");
  EXPECT_STREQ(to_string(Outcome::kDealtWith), "dealt_with");
}

TEST(PipelineState, FailedGraspReMeasuresAndRetriesBounded) {
  TargetAttempts a;
  RetryLimits limits;
  limits.max_grasp_attempts = 2;
  EXPECT_EQ(decide(State::kGrasp, Outcome::kGraspDone, a, limits).next, State::kCheck);
  const Decision retry = decide(State::kCheck, Outcome::kNotHeld, a, limits);
  EXPECT_EQ(retry.next, State::kScan);  // re-measure first
  EXPECT_TRUE(a.fine_scan);
  EXPECT_EQ(decide(State::kGrasp, Outcome::kGraspDone, a, limits).next, State::kCheck);
  const Decision last = decide(State::kCheck, Outcome::kNotHeld, a, limits);
  EXPECT_EQ(last.next, State::kSearch);
  EXPECT_EQ(last.gave_up, FailureCause::kGraspMissed);
}

TEST(PipelineState, OutOfReachAndTimeoutsGiveUp) {
  TargetAttempts a;
  EXPECT_EQ(decide(State::kGrasp, Outcome::kOutOfReach, a, {}).gave_up, FailureCause::kOutOfReach);
  EXPECT_EQ(decide(State::kApproach, Outcome::kOutOfReach, a, {}).gave_up,
            FailureCause::kOutOfReach);
  EXPECT_EQ(decide(State::kMeasure, Outcome::kOutOfReach, a, {}).gave_up,
            FailureCause::kOutOfReach);
  for (State s : {State::kTrack, State::kScan, State::kMeasure, State::kApproach, State::kGrasp}) {
    const Decision d = decide(s, Outcome::kTimeout, a, {});
    EXPECT_EQ(d.next, State::kSearch) << to_string(s);
    EXPECT_EQ(d.gave_up, FailureCause::kTimeout) << to_string(s);
  }
  EXPECT_EQ(decide(State::kSearch, Outcome::kTimeout, a, {}).next, State::kDone);
}

TEST(PipelineState, ConfirmedTargetStartsWithFreshAttempts) {
  TargetAttempts a;
  a.rescans = 2;
  a.grasp_attempts = 3;
  decide(State::kConfirm, Outcome::kConfirmed, a, {});
  EXPECT_EQ(a.rescans, 0);
  EXPECT_EQ(a.grasp_attempts, 0);
}

TEST(PipelineState, OutcomeOfAnotherStateIsAContractViolation) {
  TargetAttempts a;
  EXPECT_THROW(decide(State::kSearch, Outcome::kHeld, a, {}), ContractViolation);
  EXPECT_THROW(decide(State::kDone, Outcome::kDetected, a, {}), ContractViolation);
}

}  // namespace
}  // namespace osr::pipeline
