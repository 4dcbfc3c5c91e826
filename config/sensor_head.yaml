# The default osr sensor head (OSR-02, chapter Fig. 1–2): a Hokuyo URG-04LX between two colour
# CCD cameras, the three turned together by pan/tilt/roll stepping motors.
# Units: metres; angles in degrees where the key ends in _deg. Frames as in ALGORITHMS.md §1.1:
# Σr x forward, y left, z up, on the ground under the pan axis; Σl the same at zero angles;
# camera frames optical (z along the axis, x right, y down).
# Values not given by the chapter are ours: pivot height 0.40 m, the camera height of the
# chapter's template set (§3.1.1), which makes depression angles of 10–40° cover the 0.5–2 m
# detection range; baseline 0.12 m and f_x = 540 px, so f·b = 64.8 px·m (a tenth of a pixel of
# disparity is 6 mm of depth at 2 m, ALGORITHMS.md §12.5).

head:
  pivot_in_robot: [0.0, 0.0, 0.40]        # p^r_l at zero motor angles
  lrf_offset_from_pivot: [0.0, 0.0, 0.0]  # the LRF turns about its own optical centre (Eq. 1–4)

motors:                                   # angle = direction·(pulses − zero)·360°/(steps·micro·gear)
  pan:                                    # α, about z
    steps_per_revolution: 200
    microsteps: 16
    gear_ratio: 10
    zero_pulses: 0
    direction: 1
    min_angle_deg: -120
    max_angle_deg: 120
  tilt:                                   # β, about y, positive = nose down
    steps_per_revolution: 200
    microsteps: 16
    gear_ratio: 10
    zero_pulses: 0
    direction: 1
    min_angle_deg: -30
    max_angle_deg: 75
  roll:                                   # γ, about x
    steps_per_revolution: 200
    microsteps: 16
    gear_ratio: 10
    zero_pulses: 0
    direction: 1
    min_angle_deg: -30
    max_angle_deg: 30

lrf:
  model: URG-04LX                         # parameters come from the device (PP); see lrf module

cameras:
  left:
    # Pose in Σl (H^l_cl, Eq. 6): p^l_cl = −p^l_cr, optical axis parallel to the scan plane.
    translation: [0.0, 0.06, 0.0]
    rotation:                             # R^l_cl: columns are the camera's x, y, z in Σl
      rows: 3
      cols: 3
      data: [0, 0, 1,
             -1, 0, 0,
             0, -1, 0]
    focal_length: 0.004                   # f (m); s_x = f_x / f (Eq. 10)
    # ROS camera_info fields (a calibration file can be given instead: intrinsics_file: x.yaml)
    camera_name: left
    image_width: 640
    image_height: 480
    camera_matrix:
      rows: 3
      cols: 3
      data: [540.0, 0.0, 319.5,
             0.0, 540.0, 239.5,
             0.0, 0.0, 1.0]
    distortion_model: plumb_bob
    distortion_coefficients:
      rows: 1
      cols: 5
      data: [0.0, 0.0, 0.0, 0.0, 0.0]
  right:
    translation: [0.0, -0.06, 0.0]
    rotation:
      rows: 3
      cols: 3
      data: [0, 0, 1,
             -1, 0, 0,
             0, -1, 0]
    focal_length: 0.004
    camera_name: right
    image_width: 640
    image_height: 480
    camera_matrix:
      rows: 3
      cols: 3
      data: [540.0, 0.0, 319.5,
             0.0, 540.0, 239.5,
             0.0, 0.0, 1.0]
    distortion_model: plumb_bob
    distortion_coefficients:
      rows: 1
      cols: 5
      data: [0.0, 0.0, 0.0, 0.0, 0.0]

hardware:                                 # the real head's devices (osr run --head hw; docs/hardware.md)
  left_camera: /dev/video0                # V4L2 device, video file or image folder
  right_camera: /dev/video2               # (a UVC camera often has a second, metadata node)
  urg: /dev/ttyACM0                       # the URG-04LX (CDC-ACM)
  motors: /dev/ttyUSB0                    # the stepper board (stepper line protocol)
  motor_baud: 115200
