# perceptd 0.1.0 settings
robot:
  # number of this robot, sent in every frame [non-negative integer, default 0]
  id: 0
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
