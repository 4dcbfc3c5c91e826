# The OSR-02 robot body (ALGORITHMS.md §10.1; docs/robot.md): two 5-DOF arms with 1-DOF hands,
# a hand-eye camera in each hand, a strain gauge and a magnetic sensor in the claws, two drive
# wheels, a low safety scanner. The chapter's table lost its values: EVERY VALUE HERE IS OURS,
# chosen for a street robot about 1.2 m high that runs at walking speed or less.
# Units: metres, seconds; angles in degrees where the key ends in _deg, radians in _rad.
# Frames: Σr x forward, y left, z up, on the ground midway between the drive wheels.

body:
  height_m: 1.20                  # to the top of the sensor head
  width_m: 0.70
  depth_m: 0.75
  weight_kg: 60

base:                             # differential drive
  wheel_separation_m: 0.50
  wheel_radius_m: 0.10
  max_speed_m_s: 0.8              # <= 1.0: walking speed
  max_turn_rad_s: 1.0
  max_accel_m_s2: 0.5
  max_turn_accel_rad_s2: 2.0
  footprint_radius_m: 0.45        # a circle about Σr's origin holding the whole body

# Each arm: q0 shoulder yaw, q1 shoulder pitch, q2 elbow, q3 wrist pitch (positive pitch turns
# down), q4 wrist roll θ_hr5. link_lengths_m: shoulder offset, upper arm, forearm, wrist → grasp
# point between the claw tips. hand_eye_camera: pinhole intrinsics (pixels) and the camera's
# optical frame in the hand frame (hand z = approach, y = closing direction, x = grip axis).
arms:
  right:
    shoulder_in_robot: [0.30, -0.20, 0.60]
    link_lengths_m: [0.10, 0.40, 0.35, 0.12]
    joints:
      shoulder_yaw:   {min_deg: -170, max_deg: 170, max_speed_deg_s: 60}
      shoulder_pitch: {min_deg: -90, max_deg: 120, max_speed_deg_s: 60}
      elbow:          {min_deg: -150, max_deg: 150, max_speed_deg_s: 75}
      wrist_pitch:    {min_deg: -120, max_deg: 120, max_speed_deg_s: 90}
      wrist_roll:     {min_deg: -180, max_deg: 180, max_speed_deg_s: 120}
    hand: {min_opening_m: 0.0, max_opening_m: 0.12, speed_m_s: 0.10}
    hand_eye_camera:
      image_width: 320
      image_height: 240
      focal_length: 0.002          # m; s_x = fx / f
      fx: 270.0
      fy: 270.0
      cx: 159.5
      cy: 119.5
      rotation: [0, -1, 0,  1, 0, 0,  0, 0, 1]   # row-major hand_from_camera
      translation: [0.03, 0.0, -0.10]
  left:                            # the right arm mirrored in y
    shoulder_in_robot: [0.30, 0.20, 0.60]
    link_lengths_m: [0.10, 0.40, 0.35, 0.12]
    joints:
      shoulder_yaw:   {min_deg: -170, max_deg: 170, max_speed_deg_s: 60}
      shoulder_pitch: {min_deg: -90, max_deg: 120, max_speed_deg_s: 60}
      elbow:          {min_deg: -150, max_deg: 150, max_speed_deg_s: 75}
      wrist_pitch:    {min_deg: -120, max_deg: 120, max_speed_deg_s: 90}
      wrist_roll:     {min_deg: -180, max_deg: 180, max_speed_deg_s: 120}
    hand: {min_opening_m: 0.0, max_opening_m: 0.12, speed_m_s: 0.10}
    hand_eye_camera:
      image_width: 320
      image_height: 240
      focal_length: 0.002
      fx: 270.0
      fy: 270.0
      cx: 159.5
      cy: 119.5
      rotation: [0, -1, 0,  1, 0, 0,  0, 0, 1]
      translation: [0.03, 0.0, -0.10]

grasp_position: [0.45, -0.20]      # Σr: where the running control brings the target (right hand)
bins:                              # release points over the bins on the robot's sides, Σr
  steel_cans: [-0.05, -0.30, 0.45]
  other: [-0.05, 0.30, 0.45]

safety:
  distance_m: 0.8                  # anything nearer a scanner stops drive and arms
  # The scan plane: above the tallest litter standing up (a 2 L bottle, 0.31 m) and below a
  # person's knees, so the scanners see legs, not the litter the robot has come for.
  scanner_height_m: 0.40
  scanner_position: [0.30, 0.0]    # Σr, the front scanner, its field centred on +x
  scanner_fov_deg: 270
  scanner_beams: 541
  scanner_max_range_m: 4.0
  # The rear scanner (same field, facing -x): with it the two see all round the body, so a
  # person coming from behind stops the robot too. Leave it out for the front scanner only.
  rear_scanner_position: [-0.35, 0.0]
  # The safety controller halts every motion (base, arms, hands) within this time of a scanner
  # seeing anything within distance_m, and resumes when clear; 0 or left out: only the
  # pipeline's own stops before each motion.
  stop_response_s: 0.05

grip_force_threshold_n: 2.0        # strain gauge above this: something is held
