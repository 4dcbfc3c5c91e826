#pragma once
// What the Fig. 3 pipeline can be tuned by: the search views, confirmation and centring, the
// scan and measurement, the approach, safety, and a time limit for every state.

#include <optional>
#include <string>
#include <vector>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/pipeline/pipeline_state.hpp"
#include "osr/vision/track_loop.hpp"

namespace osr::pipeline {

// Simulated seconds a state may run (of the head's clock) before it times out.
struct StateTimeouts {
  double search_s = 120.0, confirm_s = 5.0, track_s = 10.0, scan_s = 30.0, measure_s = 5.0;
  double approach_s = 60.0, grasp_s = 60.0;
  std::string validate() const;
};

enum class LrfSearch { kOff, kEmptyRound, kEveryView };
const char* to_string(LrfSearch mode);  // "off", "empty_round", "every_view"
std::optional<LrfSearch> lrf_search_from_string(const std::string& name);  // nullopt: no such

struct PipelineOptions {
  RetryLimits retries;
  StateTimeouts timeouts;
  // SEARCH: the views looked at in turn: every pan (rad, Σr) at the first tilt, then at the
  // next (rad; 25° sees about 0.6–2.5 m, 50° what lies near the robot); after every view came
  // back empty the robot drives search_drive_m forward, at most search_drives times.
  std::vector<double> search_pans{0.0, 0.45, -0.45, 0.9, -0.9, 1.35, -1.35};
  std::vector<double> search_tilts{0.436332, 0.872665};
  int search_drives = 1;
  double search_drive_m = 0.8;
  // ... but first, at every place, the robot turns in place by search_turn_rad (0, or
  // sensing_only: never) and looks at the views again.
  double search_turn_rad = 0.0;
  // The LRF in the search (Methods::detect_with_scan): a view where the camera finds nothing is
  // swept (search_sweep_lines lines over ±search_sweep_half_deg of tilt around the view's) and
  // looked at again with the scan's bodies; a detection a body confirms has its centre in Σr, so
  // the pipeline goes from SEARCH straight to SCAN. kEmptyRound sweeps only in one more round
  // of the views, once every view came back empty to the camera and the drives on are used
  // up (the street would count as clear);
  // kEveryView in every empty view; kOff (or no such method): camera only.
  LrfSearch lrf_search = LrfSearch::kOff;
  int search_sweep_lines = 50;
  double search_sweep_half_deg = 12.0;
  // Detections whose ground point lies this close to a target already collected or given up
  // are not that target again (m, odometry frame) — except that a target given up is looked
  // at again once revisit_after_s have passed, at most max_revisits times.
  double ignore_radius_m = 0.30;
  double revisit_after_s = 30.0;
  int max_revisits = 1;
  double max_target_range_m = 3.2;  // m: detections farther away are not pursued
  // m: a located target this near (Σr, horizontal) is checked by Methods::stereo, the range
  // the chapter designed the cameras' stereo for.
  double stereo_range_m = 2.0;
  // CONFIRM / TRACK (the vision loop's confirmation and CAMSHIFT).
  vision::TrackLoopOptions track;
  int confirm_max_frames = 6;     // frames to wait for the loop's confirmation
  double centred_px = 24.0;       // the target counts as centred within this of the image centre
  int max_centring_moves = 3;     // head moves to centre it
  double target_height_m = 0.03;  // the box centre's height above the floor (a lying bottle)
  // SCAN: a sweep of scan_lines lines over ±scan_half_deg of tilt around the target's
  // depression angle (±fine_half_deg close to the grasp).
  int scan_lines = 40;
  double scan_half_deg = 7.0;
  double fine_half_deg = 12.0;
  // MEASURE
  cloud::ScanMeasurementOptions measure;
  double agree_m = 0.35;      // the measured object lies this close to the track's point
  double in_reach_m = 0.10;   // the object lies this close to RobotConfig::grasp_position
  int max_approach_legs = 4;  // approach → fine scan → approach again, at most this often
  // APPROACH: drive in steps of approach_step_s; a target farther than leg_m from the grasp
  // position is first brought to leg_stop_m from it, for a re-measure on the way.
  double approach_step_s = 0.25;
  double arrive_m = 0.03;  // m: the target this close to the grasp position
  double leg_m = 1.2;
  double leg_stop_m = 0.8;
  // SAFETY: a motion takes time, so nothing starts while someone is within
  // RobotConfig::safety_distance_m + safety_margin_m; once stopped, the robot waits in steps of
  // safety_wait_s until nobody is within that + resume_margin_m for resume_hold_s (a person
  // who just walked past may still be near), at most max_safety_wait_s, then the state times
  // out. The body's own safety controller (RobotConfig::safety_stop_response_s) halts a
  // motion already under way.
  double safety_margin_m = 0.3;
  double resume_margin_m = 0.3;
  double resume_hold_s = 1.0;
  double safety_wait_s = 0.2;
  double max_safety_wait_s = 60.0;
  double max_seconds = 600.0;  // simulated seconds for the whole run
  // Recorded data (osr demo --replay): nothing can be driven or grasped, so a target measured
  // in or out of reach ends there (TargetRecord::not_executed) and the search goes on; APPROACH
  // and GRASP never run.
  bool sensing_only = false;
  std::string validate() const;
};

}  // namespace osr::pipeline
