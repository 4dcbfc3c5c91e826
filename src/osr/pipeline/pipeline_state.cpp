#include "osr/pipeline/pipeline_state.hpp"

#include "osr/core/error.hpp"

namespace osr::pipeline {

const char* to_string(State state) {
  switch (state) {
    case State::kSearch:
      return "search";
    case State::kConfirm:
      return "confirm";
    case State::kTrack:
      return "track";
    case State::kScan:
      return "scan";
    case State::kMeasure:
      return "measure";
    case State::kApproach:
      return "approach";
    case State::kGrasp:
      return "grasp";
    case State::kCheck:
      return "check";
    case State::kSort:
      return "sort";
    case State::kDone:
      return "done";
  }
  return "?";
}

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::kNothingFound:
      return "nothing_found";
    case Outcome::kStreetClear:
      return "street_clear";
    case Outcome::kDetected:
      return "detected";
    case Outcome::kFoundByScan:
      return "found_by_scan";
    case Outcome::kConfirmed:
      return "confirmed";
    case Outcome::kNotPersistent:
      return "not_persistent";
    case Outcome::kLocated:
      return "located";
    case Outcome::kNoObject:
      return "no_object";
    case Outcome::kLost:
      return "lost";
    case Outcome::kScanned:
      return "scanned";
    case Outcome::kMeasuredFar:
      return "measured_far";
    case Outcome::kMeasuredInReach:
      return "measured_in_reach";
    case Outcome::kDisagrees:
      return "disagrees";
    case Outcome::kDealtWith:
      return "dealt_with";
    case Outcome::kArrived:
      return "arrived";
    case Outcome::kOutOfReach:
      return "out_of_reach";
    case Outcome::kGraspDone:
      return "grasp_done";
    case Outcome::kHeld:
      return "held";
    case Outcome::kNotHeld:
      return "not_held";
    case Outcome::kSorted:
      return "sorted";
    case Outcome::kTimeout:
      return "timeout";
  }
  return "?";
}

const char* to_string(FailureCause cause) {
  switch (cause) {
    case FailureCause::kNone:
      return "none";
    case FailureCause::kLost:
      return "lost";
    case FailureCause::kMisMeasured:
      return "mis_measured";
    case FailureCause::kGraspMissed:
      return "grasp_missed";
    case FailureCause::kOutOfReach:
      return "out_of_reach";
    case FailureCause::kTimeout:
      return "timeout";
  }
  return "?";
}

std::string RetryLimits::validate() const {
  if (max_rescans < 0) return "max_rescans must be >= 0";
  if (max_grasp_attempts < 1) return "max_grasp_attempts must be >= 1";
  return {};
}

namespace {

Decision go(State next, std::string reason) { return {next, std::move(reason)}; }

Decision give_up(FailureCause cause, std::string reason) {
  Decision d{State::kSearch, std::move(reason)};
  d.gave_up = cause;
  return d;
}

[[noreturn]] void no_such_outcome(State state, Outcome outcome) {
  OSR_CHECK(false, std::string("outcome ") + to_string(outcome) + " does not belong to state " +
                       to_string(state));
  throw;  // unreachable: OSR_CHECK(false) throws
}

}  // namespace

Decision decide(State state, Outcome outcome, TargetAttempts& a, const RetryLimits& limits) {
  const bool timeout = outcome == Outcome::kTimeout;
  switch (state) {
    case State::kSearch:
      if (outcome == Outcome::kNothingFound) return go(State::kSearch, "no detection; next view");
      if (outcome == Outcome::kDetected) return go(State::kConfirm, "detection; confirm it");
      if (outcome == Outcome::kFoundByScan) {
        a = {};
        return go(State::kScan, "the LRF's sweep confirmed a detection; scan it");
      }
      if (outcome == Outcome::kStreetClear)
        return go(State::kDone, "every view searched, nothing left");
      if (timeout) return go(State::kDone, "search time limit");
      break;
    case State::kConfirm:
      if (outcome == Outcome::kConfirmed) {
        a = {};
        return go(State::kTrack, "candidate persisted; track it");
      }
      if (outcome == Outcome::kNotPersistent)
        return go(State::kSearch, "candidate did not persist");
      if (timeout) return go(State::kSearch, "confirm time limit");
      break;
    case State::kTrack:
      if (outcome == Outcome::kLocated) return go(State::kScan, "target centred and located");
      if (outcome == Outcome::kLost)
        return give_up(FailureCause::kLost, "target lost while tracking");
      if (outcome == Outcome::kNoObject)
        return give_up(FailureCause::kMisMeasured, "stereo: nothing stands out of the floor there");
      if (timeout) return give_up(FailureCause::kTimeout, "track time limit");
      break;
    case State::kScan:
      if (outcome == Outcome::kScanned) return go(State::kMeasure, "tilt scan taken");
      if (timeout) return give_up(FailureCause::kTimeout, "scan time limit");
      break;
    case State::kMeasure:
      if (outcome == Outcome::kMeasuredInReach)
        return go(State::kGrasp, "posture agrees; target at the grasp position");
      if (outcome == Outcome::kMeasuredFar) {
        a.fine_scan = false;
        return go(State::kApproach, "posture agrees; drive to it");
      }
      if (outcome == Outcome::kDisagrees) {
        if (a.rescans < limits.max_rescans) {
          ++a.rescans;
          return go(State::kScan, "no object where the track put it; scan again");
        }
        return give_up(FailureCause::kMisMeasured, "measurement keeps disagreeing with the track");
      }
      if (outcome == Outcome::kOutOfReach)
        return give_up(FailureCause::kOutOfReach,
                       "still not at the grasp position after every leg");
      if (outcome == Outcome::kDealtWith)
        return give_up(FailureCause::kMisMeasured, "the track led to a target given up");
      if (timeout) return give_up(FailureCause::kTimeout, "measure time limit");
      break;
    case State::kApproach:
      if (outcome == Outcome::kArrived) {
        a.fine_scan = true;
        return go(State::kScan, "at the grasp position; fine scan");
      }
      if (outcome == Outcome::kLost) return give_up(FailureCause::kLost, "target lost on the way");
      if (outcome == Outcome::kOutOfReach)
        return give_up(FailureCause::kOutOfReach, "cannot drive there");
      if (timeout) return give_up(FailureCause::kTimeout, "approach time limit");
      break;
    case State::kGrasp:
      if (outcome == Outcome::kGraspDone) {
        ++a.grasp_attempts;
        return go(State::kCheck, "hand closed; check the grip");
      }
      if (outcome == Outcome::kOutOfReach)
        return give_up(FailureCause::kOutOfReach, "the arm cannot reach it");
      if (timeout) return give_up(FailureCause::kTimeout, "grasp time limit");
      break;
    case State::kCheck:
      if (outcome == Outcome::kHeld) return go(State::kSort, "strain gauge: held");
      if (outcome == Outcome::kNotHeld) {
        if (a.grasp_attempts < limits.max_grasp_attempts) {
          a.fine_scan = true;
          return go(State::kScan, "strain gauge: empty hand; re-measure and retry");
        }
        return give_up(FailureCause::kGraspMissed, "grasp failed on every attempt");
      }
      break;
    case State::kSort:
      if (outcome == Outcome::kSorted) {
        Decision d = go(State::kSearch, "item in its bin; search again");
        d.collected = true;
        return d;
      }
      break;
    case State::kDone:
      break;
  }
  no_such_outcome(state, outcome);
}

}  // namespace osr::pipeline
