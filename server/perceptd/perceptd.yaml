# perceptd 0.1.0 settings
robot:
  # number of this robot, sent in every frame [non-negative integer, default 0]
  id: 0
  pose:
    # the robot stands at the pose below (sent as field_pose in every frame); off: the simulator's pose, or none [boolean, default false]
    fixed: false
    # that pose: x from the centre spot toward the blue goal, cm [number, default 0]
    x_cm: 0
    # that pose: y, left of x, cm [number, default 0]
    y_cm: 0
    # that pose: heading, 0 along x, positive left, degrees [number, default 0]
    heading_deg: 0
  ir_mount:
    s1:
      # beam direction, 0 ahead, positive left [number, default 60]
      angle_deg: 60
      # mount ahead of the mass centre [number, default 4.5]
      x_cm: 4.5
      # mount left of the mass centre [number, default 7.79]
      y_cm: 7.79
    s2:
      # beam direction, 0 ahead, positive left [number, default 30]
      angle_deg: 30
      # mount ahead of the mass centre [number, default 7.79]
      x_cm: 7.79
      # mount left of the mass centre [number, default 4.5]
      y_cm: 4.5
    s3:
      # beam direction, 0 ahead, positive left [number, default 0]
      angle_deg: 0
      # mount ahead of the mass centre [number, default 9]
      x_cm: 9
      # mount left of the mass centre [number, default 0]
      y_cm: 0
    s4:
      # beam direction, 0 ahead, positive left [number, default -30]
      angle_deg: -30
      # mount ahead of the mass centre [number, default 7.79]
      x_cm: 7.79
      # mount left of the mass centre [number, default -4.5]
      y_cm: -4.5
    s5:
      # beam direction, 0 ahead, positive left [number, default -60]
      angle_deg: -60
      # mount ahead of the mass centre [number, default 4.5]
      x_cm: 4.5
      # mount left of the mass centre [number, default -7.79]
      y_cm: -7.79
    # beam width (emitter to receiver) [number, default 3]
    beam_width_cm: 3
log:
  # least severe log level shown (trace|debug|info|warn|error|off) [string, default info]
  level: info
  # seconds between status lines in the log; 0 turns them off [number, default 1]
  status_interval_s: 1
link:
  # serial port (or pty, or a symlink to one) of the firmware; empty: no link [string, default ""]
  port: ""
  # how to open the port: auto = termios for ptys, libserialport otherwise (auto|termios|serialport) [string, default auto]
  transport: auto
  # baud rate (the firmware uses 115200) [non-negative integer, default 115200]
  baud: 115200
  # period of the head setpoint (or a heartbeat) sent to the firmware [non-negative integer, default 100]
  heartbeat_ms: 100
  # period of clock-sync pings [non-negative integer, default 250]
  ping_interval_ms: 250
  # CONFIG is resent this often until acknowledged [non-negative integer, default 250]
  config_retry_ms: 250
  # first wait before reopening a lost port [non-negative integer, default 50]
  reconnect_min_ms: 50
  # longest wait between reopening attempts (the wait doubles) [non-negative integer, default 250]
  reconnect_max_ms: 250
firmware:
  # SENSORS reports per second (1..100) [non-negative integer, default 50]
  report_hz: 50
  # seconds between STATUS reports (0.1..25.5) [number, default 1]
  status_period_s: 1
  # the head goes to the safe pose after this long without a valid host frame; 0: never [non-negative integer, default 500]
  failsafe_timeout_ms: 500
  # servo slew limit in degrees per second; 0: none [number, default 0]
  slew_deg_s: 0
  # shortest servo pulse [non-negative integer, default 900]
  pulse_min_us: 900
  # longest servo pulse [non-negative integer, default 2100]
  pulse_max_us: 2100
  # servo pulse at 0 degrees [non-negative integer, default 1500]
  pulse_center_us: 1500
  # servo pulse change per degree [number, default 10]
  us_per_deg: 10
  # failsafe head pan, degrees (positive left) [number, default 0]
  safe_pan_deg: 0
  # failsafe head tilt, degrees (positive down) [number, default 0]
  safe_tilt_deg: 0
ir:
  # ADC reference voltage (AVCC) in volts [number, default 5]
  adc_ref_v: 5
  s1:
    # sensor curve d = a / (V - b): a in volt-cm [number, default 21]
    a_v_cm: 21
    # sensor curve d = a / (V - b): b in volts [number, default 0.2]
    b_v: 0.2
    # nearest valid reading, cm [number, default 10]
    min_cm: 10
    # farthest valid reading, cm [number, default 80]
    max_cm: 80
  s2:
    # sensor curve d = a / (V - b): a in volt-cm [number, default 21]
    a_v_cm: 21
    # sensor curve d = a / (V - b): b in volts [number, default 0.2]
    b_v: 0.2
    # nearest valid reading, cm [number, default 10]
    min_cm: 10
    # farthest valid reading, cm [number, default 80]
    max_cm: 80
  s3:
    # sensor curve d = a / (V - b): a in volt-cm [number, default 21]
    a_v_cm: 21
    # sensor curve d = a / (V - b): b in volts [number, default 0.2]
    b_v: 0.2
    # nearest valid reading, cm [number, default 10]
    min_cm: 10
    # farthest valid reading, cm [number, default 80]
    max_cm: 80
  s4:
    # sensor curve d = a / (V - b): a in volt-cm [number, default 21]
    a_v_cm: 21
    # sensor curve d = a / (V - b): b in volts [number, default 0.2]
    b_v: 0.2
    # nearest valid reading, cm [number, default 10]
    min_cm: 10
    # farthest valid reading, cm [number, default 80]
    max_cm: 80
  s5:
    # sensor curve d = a / (V - b): a in volt-cm [number, default 21]
    a_v_cm: 21
    # sensor curve d = a / (V - b): b in volts [number, default 0.2]
    b_v: 0.2
    # nearest valid reading, cm [number, default 10]
    min_cm: 10
    # farthest valid reading, cm [number, default 80]
    max_cm: 80
capture:
  # images from: empty none, sim the simulated robot (--sim), a V4L2 device, a video file or a URL [string, default ""]
  source: ""
  # image width [non-negative integer, default 640]
  width_px: 640
  # image height [non-negative integer, default 480]
  height_px: 480
  # stop perceptd when the camera ends (a video file played through); off: run on without a camera [boolean, default false]
  stop_at_end: false
camera:
  # focal length along x, pixels (at width_px) [number, default 554.3]
  fx_px: 554.3
  # focal length along y, pixels (at height_px) [number, default 554.3]
  fy_px: 554.3
  # principal point x, pixels [number, default 319.5]
  cx_px: 319.5
  # principal point y, pixels [number, default 239.5]
  cy_px: 239.5
  # radial distortion, r^2 term (negative: barrel) [number, default -0.08]
  k1: -0.08
  # radial distortion, r^4 term [number, default 0.01]
  k2: 0.01
head:
  # pan joint, ahead of the mass centre [number, default 4]
  pan_x_cm: 4
  # pan joint, left of the mass centre [number, default 0]
  pan_y_cm: 0
  # pan joint, above the floor [number, default 22]
  pan_z_cm: 22
  # tilt axis ahead of the pan joint [number, default 1.5]
  tilt_forward_cm: 1.5
  # tilt axis above the pan joint [number, default 3]
  tilt_up_cm: 3
  # optical centre ahead of the tilt axis [number, default 2]
  camera_forward_cm: 2
  # optical centre above the tilt axis [number, default 1]
  camera_up_cm: 1
  # without a firmware link (a camera on a fixed mount, a recorded video), reckon bearings at the pose below; off: objects have none [boolean, default false]
  fixed: false
  # that pose's pan, degrees (positive left) [number, default 0]
  fixed_pan_deg: 0
  # that pose's tilt, degrees (positive down) [number, default 0]
  fixed_tilt_deg: 0
sim:
  # scenario YAML for --sim; empty or demo: the built-in one [string, default ""]
  scenario: ""
  # simulated camera frames per second [number, default 30]
  fps: 30
  # seed of the simulated camera's noise (two robots on one machine: give each its own) [non-negative integer, default 1]
  seed: 1
  # percept-avrsim program; empty: the one installed beside perceptd, else the one built with it [string, default ""]
  avrsim: ""
  render:
    # illumination on the field in lux (the paper tests 570..970) [number, default 780]
    lux: 780
    # brighter under four lamps, darker between them [boolean, default false]
    uneven_lighting: false
    # sensor noise [boolean, default true]
    noise: true
    # darker image corners [boolean, default true]
    vignetting: true
    # blur moving objects over the exposure time [boolean, default true]
    motion_blur: true
    # exposure time, for motion blur [number, default 8]
    exposure_ms: 8
    # pass each image through JPEG at this quality (1..100); 0: off [non-negative integer, default 0]
    jpeg_quality: 0
vision:
  # run the detector on every camera frame [boolean, default true]
  enabled: true
  # model folder, one sub-folder per model (percept-train writes them); a relative one is looked for in the working folder, then in the installed data folder (share/percept/ beside the program's bin/), then, for a program run from its build folder, in the source tree [string, default models]
  models_dir: models
  # comma-separated models to load from it [string, default ball,robot,goal]
  models: ball,robot,goal
  # our robots' marker colour: robots of it are teammates (yellow|blue) [string, default yellow]
  team: yellow
  # smallest window searched, pixels (below the cascade's: upsampled) [non-negative integer, default 10]
  min_size_px: 10
  # step between window sizes (over 1) [number, default 1.15]
  scale_factor: 1.15
  # accepted windows a detection needs [non-negative integer, default 1]
  min_neighbors: 1
  # search each window size only where an object on the floor has that size [boolean, default true]
  ground_prior: true
  # models refined by colour (goals) also give their SVM stage the large regions of their colour at the image's edge (goals seen close, which no window of the cascade's shape holds), models refined as a blob (the ball) or a dark blob (robots) their bright or dark grey regions there (objects cut by the edge, which the ground prior gives no window) [boolean, default true]
  edge_regions: true
  # box heights allowed off the ground prior (fraction); 0: each model's own, its training objects' size spread plus half a scale step [number, default 0]
  prior_tolerance: 0
  # report only detections at least this sure (0..1; the SVM stage's own threshold is 0.5, so up to 0.5 nothing changes): fewer false alarms, fewer objects found (percept-eval --confidences shows both) [number, default 0]
  min_confidence: 0
free_space:
  # find free floor by template matching (seed 001); needs a floor model, see --capture-floor [boolean, default false]
  enabled: false
  # floor template file; a relative path is in the models folder [string, default floor.percept]
  model: floor.percept
  # capture the floor model from the first images (the floor in view must be clear) and save it to free_space.model; also perceptd --capture-floor or the (capture_floor) command [boolean, default false]
  capture_at_start: false
  # grid rows (the paper: 7) [non-negative integer, default 7]
  rows: 7
  # grid columns (the paper: 8) [non-negative integer, default 8]
  cols: 8
  # use the floor bank captured nearest the head's tilt if within this many degrees; else every cell is unknown [number, default 3]
  tilt_tolerance_deg: 3
  # a grid row whose floor lies farther than this gets no template [number, default 250]
  max_range_cm: 250
  # images of clear floor one capture takes [non-negative integer, default 10]
  capture_frames: 10
  # degree of the polynomial fitted to the clear-floor SAD (eq. 2); 0: each cell's own median [non-negative integer, default 2]
  polynomial_degree: 2
  # a capture matches every row_step-th row of a cell (2: half the work; the model keeps it) [non-negative integer, default 2]
  row_step: 2
  threshold:
    # the threshold on D/E is at least 1 + floor_k x the clear-floor spread [number, default 3]
    floor_k: 3
    # ... and at most 1 + ceiling_k x the clear-floor spread [number, default 6]
    ceiling_k: 6
    # a byte is an outlier when it differs from the floor by more than this times the clear-floor cut (the difference clear floor exceeds 1 time in 1000) [number, default 1.5]
    cut_margin: 1.5
    # a cell with a larger share of outlier bytes is occupied (0.005: a ball of 2 cm radius at 2.5 m) [number, default 0.005]
    max_outlier_share: 0.005
  lighting:
    # follow slow changes of light (eq. 12-14) [boolean, default true]
    enabled: true
    # largest difference of the free floor's intensity from what the templates expect that is followed, as a share (eq. 13): slow changes stay within it, a sudden step does not [number, default 0.06]
    sensitivity: 0.06
    # after this many frames in a row whose light was not followed or that had no free cell, the templates' brightness is taken afresh from the cells of carpet colour (a change that lasts) [non-negative integer, default 30]
    relock_frames: 30
  # suggested speed with the whole centre column free (eq. 4) [number, default 50]
  max_speed_cm_s: 50
  # the interest operator's response (eq. 6 over D/E; a cell of 1.5 among clear floor gives 4) a peak needs [number, default 4]
  interest_min: 4
  # a folder of LABEL_N.png templates (ball_1.png, goal_1.png ...) matched at the interest peak to name it; a relative path is in the models folder; empty: none [string, default ""]
  reassurance_dir: ""
  # the normalised correlation (-1..1) a template needs to name the peak [number, default 0.6]
  reassurance_min_score: 0.6
  voting:
    # frames the suggested motion is voted over (1: no filter) [non-negative integer, default 5]
    frames: 5
    # headings within one sector of this width vote alike [number, default 15]
    sector_deg: 15
calibration:
  # turn each seen object's pixels into bearing and range (the calibrate stage) [boolean, default true]
  enabled: true
  # hybrid: the head's geometric model plus the learned correction of its error (the most accurate, docs/calibration.md); svr: the paper's two regression SVMs; geometric: the head model alone (hybrid|svr|geometric) [string, default hybrid]
  method: hybrid
  # calibration model folder inside vision.models_dir, or an absolute path (percept-train calibration writes it); objects of other classes than it was trained on get the geometric place [string, default calibration]
  model: calibration
  # svr: add the mean angle error of the training's cross-validation (seed 000, section 5.1) [boolean, default false]
  bias_correction: false
fusion:
  # run the camera/IR fusion stage (fuse) after detection [boolean, default true]
  enabled: true
  sets:
    # SHADOW (too near for the IR) starts to fall and VERYCLOSE to rise, cm from the mass centre [number, default 17]
    veryclose_from_cm: 17
    # SHADOW is 0 and VERYCLOSE 1 from here, cm [number, default 21]
    shadow_to_cm: 21
    # VERYCLOSE starts to fall and CLOSE to rise, cm [number, default 25]
    close_from_cm: 25
    # VERYCLOSE is 0 and CLOSE 1 from here, cm [number, default 35]
    veryclose_to_cm: 35
    # CLOSE starts to fall and FAR to rise, cm [number, default 45]
    far_from_cm: 45
    # CLOSE is 0 and FAR 1 from here, cm [number, default 60]
    close_to_cm: 60
  # an object is in an IR beam when its floor point is within this of the beam's axis, cm [number, default 6]
  beam_lateral_cm: 6
  # the beam's range is the object's when it agrees with the camera's within max(agree_cm, agree_fraction x camera range) [number, default 8]
  agree_cm: 8
  # see agree_cm [number, default 0.2]
  agree_fraction: 0.2
  # report a valid IR range that no camera object explains as an OBSTACLE (IR sources) [boolean, default true]
  ir_obstacles: true
tracking:
  # track objects across frames: track ids, velocity in cm/s, fuzzy velocity [boolean, default true]
  enabled: true
  # standard deviation of a detection's bearing, degrees [number, default 1]
  bearing_sigma_deg: 1
  # standard deviation of a detection's range, cm (constant part) [number, default 2]
  range_sigma_cm: 2
  # standard deviation of a detection's range, part proportional to the range (0.06: 6%) [number, default 0.06]
  range_sigma_frac: 0.06
  # process noise: standard deviation of an object's acceleration, cm/s^2 (constant-velocity model) [number, default 150]
  accel_sigma_cm_s2: 150
  # standard deviation of a new track's velocity (it starts at rest), cm/s [number, default 100]
  init_speed_sigma_cm_s: 100
  # a detection may join a track below this squared Mahalanobis distance (chi-square, 2 dof; 9.21: 99%) [number, default 9.21]
  gate_chi2: 9.21
  # detections a new track needs to be confirmed [non-negative integer, default 3]
  confirm_hits: 3
  # frames in a row without its object that end a confirmed track [non-negative integer, default 10]
  end_misses: 10
  # frames in a row without its object that end a track not yet confirmed [non-negative integer, default 2]
  tentative_end_misses: 2
  # a track unseen this many seconds ends, whatever its misses [number, default 1]
  max_coast_s: 1
  # a track whose predicted position is out of the image (the head looked away) takes no misses, so it ends only after max_coast_s [boolean, default true]
  coast_out_of_view: true
  fuzzy:
    # fuzzy velocity: difP (centroid displacement per frame over the image diagonal) up to which low is 1 [number, default 0.005]
    low_full: 0.005
    # fuzzy velocity: difP where medium is 1 (low and high reach 0) [number, default 0.02]
    medium_peak: 0.02
    # fuzzy velocity: difP from which high is 1 (medium reaches 0) [number, default 0.06]
    high_full: 0.06
net:
  # serve frames to clients (TCP, UDP, multicast, metrics) [boolean, default true]
  enabled: true
  # address every listener binds; :: takes IPv4 and IPv6 (0.0.0.0 where the host has no IPv6) [string, default "::"]
  bind_address: "::"
  # TCP port of the Protobuf stream; 0: a free port (logged) [non-negative integer, default 5510]
  proto_port: 5510
  # TCP port of the s-expression stream; 0: a free port (logged) [non-negative integer, default 5511]
  text_port: 5511
  # UDP port for commands by datagram (unicast subscriptions); 0: a free port [non-negative integer, default 5512]
  udp_port: 5512
  # serve Prometheus metrics over HTTP at /metrics [boolean, default false]
  metrics_enabled: false
  # TCP port of /metrics (when net.metrics_enabled); 0: a free port (logged) [non-negative integer, default 5514]
  metrics_port: 5514
  multicast:
    # send every frame to the multicast group (Protobuf) [boolean, default false]
    enabled: false
    # multicast group address [string, default 239.255.80.67]
    group: 239.255.80.67
    # multicast UDP port [non-negative integer, default 5513]
    port: 5513
    # multicast time to live (hops); 1 stays on the local network [non-negative integer, default 1]
    ttl: 1
    # IPv4 address of the interface to send from; empty: the system's choice [string, default ""]
    interface: ""
  # most TCP connections served at once; one more is refused [non-negative integer, default 2048]
  max_clients: 2048
  # frames queued per client; when full the oldest is dropped and counted [non-negative integer, default 16]
  queue_frames: 16
  # kernel send buffer per TCP client (SO_SNDBUF); small keeps frames in our counted queue, not the kernel's; 0: the system's [non-negative integer, default 65536]
  send_buffer_bytes: 65536
  # threads that send each frame to the TCP clients (the caller and helpers); 1: all on the network thread [non-negative integer, default 2]
  fanout_threads: 2
  # a client whose writes make no progress this long is disconnected [number, default 5]
  stall_timeout_s: 5
  # largest Protobuf command accepted [non-negative integer, default 4096]
  max_command_bytes: 4096
  # largest datagram sent; a bigger frame loses its free space, then its detail, then is not sent (counted) [non-negative integer, default 65000]
  max_datagram_bytes: 65000
  # a UDP subscription lapses this long after its last subscribe [number, default 10]
  udp_lease_s: 10
  # most UDP unicast subscriptions at once [non-negative integer, default 256]
  max_udp_subscriptions: 256
  # a head controller's lease lapses this long after its last head command [number, default 2]
  head_lease_s: 2
  # when set, a head command must carry this token [string, default ""]
  head_token: ""
  # benchmark baseline only: a copy of each frame per client and unbounded queues [boolean, default false]
  naive_fanout: false
commands:
  # longest text command line [non-negative integer, default 4096]
  max_line_bytes: 4096
  # deepest list nesting in a text command [non-negative integer, default 16]
  max_depth: 16
  # longest symbol, number or string in a text command [non-negative integer, default 256]
  max_token_bytes: 256
  # most atoms and lists in a text command [non-negative integer, default 1024]
  max_nodes: 1024
