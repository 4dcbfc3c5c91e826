#pragma once
// The Fig. 3 flow as a pure state machine (ALGORITHMS.md §9.1): which state follows from the
// outcome of the current state's work, with the reason logged and the retries bounded. No
// sensors here: the stepping (pipeline.hpp) runs a state's work and reports its Outcome, so
// every transition, the ways back included, is testable with scripted outcomes.

#include <string>
#include <vector>

namespace osr::pipeline {

enum class State {
  kSearch,    // detection on the left image, the head panning over the street
  kConfirm,   // the same target over several frames
  kTrack,     // CAMSHIFT, the head keeping the target centred; its ground position
  kScan,      // tilt the LRF over the target, dense around it
  kMeasure,   // floor out, posture in Σr, checked against the track
  kApproach,  // running control to the grasp position
  kGrasp,     // the hand-eye sequence
  kCheck,     // the strain gauge says whether something is held
  kSort,      // the magnetic sensor picks the bin
  kDone,      // nothing left to find (or the time is up)
};
const char* to_string(State state);  // "search", "confirm", …

// What a state's work ended with.
enum class Outcome {
  kNothingFound,     // search: no detection in this view (more views to look at)
  kStreetClear,      // search: every view looked at, nothing (left) to pick up
  kDetected,         // search: a detection
  kFoundByScan,      // search: the LRF's sweep confirmed a detection; its centre is known
  kConfirmed,        // confirm: the candidate persisted
  kNotPersistent,    // confirm: it did not
  kLocated,          // track: centred, ground position known, within LRF range
  kNoObject,         // track: stereo sees nothing standing out of the floor there
  kLost,             // track / approach: the target is lost
  kScanned,          // scan: a tilt scan taken
  kMeasuredFar,      // measure: posture agrees with the track, not yet in reach
  kMeasuredInReach,  // measure: posture agrees, the target is at the grasp position
  kDisagrees,        // measure: no object where the track put it
  kDealtWith,        // measure: the object is a target given up a moment ago
  kArrived,          // approach: at the stand-off for the fine scan
  kOutOfReach,       // approach / grasp: the arm cannot reach it
  kGraspDone,        // grasp: the hand closed on the target
  kHeld,             // check: the strain gauge feels the item
  kNotHeld,          // check: it does not
  kSorted,           // sort: released into its bin
  kTimeout,          // the state ran past its time limit
};
const char* to_string(Outcome outcome);

// Bounds of the ways back.
struct RetryLimits {
  int max_rescans = 2;         // measure disagrees → scan again, this many times per target
  int max_grasp_attempts = 3;  // grasp failed → re-measure and retry, this many attempts
  std::string validate() const;
};

// Why the pipeline gave up a target (eval pick's failures by cause).
enum class FailureCause { kNone, kLost, kMisMeasured, kGraspMissed, kOutOfReach, kTimeout };
const char* to_string(FailureCause cause);

// Per target: what has been tried (reset when a new target is confirmed).
struct TargetAttempts {
  int rescans = 0;
  int grasp_attempts = 0;
  bool fine_scan = false;  // the next scan is the close one before the grasp
};

struct Decision {
  State next = State::kSearch;
  std::string reason;
  // Set when the target is given up (next is then kSearch): why.
  FailureCause gave_up = FailureCause::kNone;
  bool collected = false;  // the target went into a bin
};

// The next state after `state` ended with `outcome`; updates `attempts`. An outcome that does
// not belong to `state` is a ContractViolation.
Decision decide(State state, Outcome outcome, TargetAttempts& attempts, const RetryLimits& limits);

}  // namespace osr::pipeline
