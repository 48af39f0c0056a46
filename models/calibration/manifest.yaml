# percept-train calibration
object_class: ball
data: "build/calibration-map-11/calibration.csv"
placements: 1271
off_floor: 0
folds_seed: 1
training_seconds: 397.4
angle_bias_deg: -0.0025
folds: 5
models:
  svr_angle: {c: 100, gamma: 0.1, epsilon_sd: 0.01, cv_mean_abs_error_deg: 0.0748}
  svr_dist: {c: 10, gamma: 3, epsilon_sd: 0.01, cv_mean_abs_error_cm: 2.1991}
  hybrid_angle: {c: 10, gamma: 0.3, epsilon_sd: 0.01, cv_mean_abs_error_deg: 0.0201}
  hybrid_dist: {c: 100, gamma: 0.1, epsilon_sd: 0.01, cv_mean_abs_error_cm: 0.0664}
