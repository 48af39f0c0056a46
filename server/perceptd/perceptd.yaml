# perceptd 0.1.0 settings
robot:
  # number of this robot, sent in every frame [non-negative integer, default 0]
  id: 0
log:
  # least severe log level shown (trace|debug|info|warn|error|off) [string, default info]
  level: info
  # seconds between status lines in the log; 0 turns them off [number, default 1]
  status_interval_s: 1
