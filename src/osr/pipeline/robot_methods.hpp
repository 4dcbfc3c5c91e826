#pragma once
// The robot module's methods behind the pipeline's interfaces: the running control
// (robot::ApproachController), the safety rule (robot::safety_stop) and the hand-eye grasp
// sequence of ALGORITHMS.md §10.3 (inverse kinematics, the hand-eye servo, descend, close,
// lift) on a robot::RobotBody.

#include <string>

#include "osr/pipeline/pipeline.hpp"
#include "osr/robot/approach_controller.hpp"
#include "osr/robot/hand_eye_servo.hpp"
#include "osr/vision/litter_proposals.hpp"

namespace osr::pipeline {

struct GraspSequenceOptions {
  double hover_m = 0.20;  // the hand starts this far above the measured centre
  // ... or lower where the arm does not reach that high (a standing item's centre is high),
  // but with the grip point at least this far above the item's top.
  double min_hover_clearance_m = 0.04;
  int max_servo_steps = 25;  // hand-eye servo steps at most
  // The LRF's posture is good to a few mm: the servo may move the hand at most this far from
  // it (a hand-eye view that shows only part of a large bottle must not pull the hand off).
  double max_servo_shift_m = 0.02;
  double max_slice_s = 0.25;            // an arm motion is cut into slices this short, gated each
  double grip_margin_m = 0.03;          // the hand opens to the item's diameter plus this
  double standing_grip_fraction = 0.6;  // a standing item is gripped at this share of its height
  robot::HandEyeServoOptions servo;
  // Finds the item in the hand-eye image; close up it may fill most of the view.
  vision::ProposalOptions proposals = hand_eye_proposals();
  static vision::ProposalOptions hand_eye_proposals();
  std::string validate() const;
};

ApproachLaw approach_law(const robot::RobotConfig& config,
                         const robot::ApproachOptions& options = {});
PersonCheck person_check();
GraspSequence hand_eye_grasp(const GraspSequenceOptions& options = {});

// The item's horizontal offset from the hand-eye image's centre (px, x_t), from the proposal
// nearest the centre; nullopt when the image shows none.
std::optional<double> hand_eye_offset(const cv::Mat& bgr, const geometry::CameraIntrinsics& k,
                                      const vision::ProposalOptions& proposals);

}  // namespace osr::pipeline
