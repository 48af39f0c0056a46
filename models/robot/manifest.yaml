# percept-train 0.1.0
class: robot
voc_names: [teammate, opponent]
margin: 0.15
object_size_cm: 15.412
size_spread: 0.0541755
outside: 0.5
channel: grey
shape: box
refine: dark_blob
one_per_team: false
marker_share: 0.55
teams: [blue, yellow]
model: cascade+svm
dataset: build/datasets/train
images: 1500
positives: 3260
training_seconds: 127.869
stages_trained: 15
features_used: 228
svm_negatives: 2500
svm_threshold: 0
svm_held_out_hit_rate: 0.995
svm_held_out_false_alarm: 0.01
settings:
  train:
    voc_names: teammate,opponent
    window_px: 20
    channel: grey
    shape: box
    team_colour: marker
    refine: dark_blob
    one_per_team: false
    window_aspect: 1
    stages: 15
    min_hit_rate: 0.9995
    max_false_alarm: 0.5
    max_weak: 60
    max_features: 6000
    negatives_per_stage: 0
    svm_negatives: 2500
    svm_positives: 2000
    svm_min_hit_rate: 0.99
    svm_window_px: 24
    svm_grey_bins: 8
    min_box_px: 8
    margin: 0.15
    outside: 0.5
    object_size_cm: 0
    marker_share: 0.55
    seed: 1
    threads: 2
  camera:
    fx_px: 554.3
    fy_px: 554.3
    cx_px: 319.5
    cy_px: 239.5
    k1: -0.08
    k2: 0.01
  head:
    pan_x_cm: 4
    pan_y_cm: 0
    pan_z_cm: 22
    tilt_forward_cm: 1.5
    tilt_up_cm: 3
    camera_forward_cm: 2
    camera_up_cm: 1
stages:
  - {stage: 1, positives: 3260, negatives: 6549, stumps: 3, hit_rate: 0.999693, false_alarm: 0.255764, background_acceptance: 0.0891069, seconds: 8.50425}
  - {stage: 2, positives: 3259, negatives: 6569, stumps: 4, hit_rate: 0.999693, false_alarm: 0.436292, background_acceptance: 0.0328983, seconds: 7.96612}
  - {stage: 3, positives: 3258, negatives: 6534, stumps: 6, hit_rate: 1, false_alarm: 0.314356, background_acceptance: 0.0219969, seconds: 9.06561}
  - {stage: 4, positives: 3258, negatives: 6527, stumps: 7, hit_rate: 1, false_alarm: 0.431898, background_acceptance: 0.00681524, seconds: 14.3898}
  - {stage: 5, positives: 3258, negatives: 6522, stumps: 8, hit_rate: 0.999693, false_alarm: 0.418583, background_acceptance: 0.00301833, seconds: 12.1791}
  - {stage: 6, positives: 3257, negatives: 6554, stumps: 9, hit_rate: 0.999693, false_alarm: 0.478944, background_acceptance: 0.00148281, seconds: 13.7478}
  - {stage: 7, positives: 3256, negatives: 6520, stumps: 14, hit_rate: 0.999693, false_alarm: 0.468252, background_acceptance: 0.000841148, seconds: 18.384}
  - {stage: 8, positives: 3255, negatives: 6528, stumps: 16, hit_rate: 0.999693, false_alarm: 0.47932, background_acceptance: 0.000417926, seconds: 19.6853}
  - {stage: 9, positives: 3254, negatives: 6520, stumps: 22, hit_rate: 0.999693, false_alarm: 0.496166, background_acceptance: 0.000209916, seconds: 25.8715}
  - {stage: 10, positives: 3253, negatives: 6527, stumps: 23, hit_rate: 0.999693, false_alarm: 0.49211, background_acceptance: 0.000104499, seconds: 38.0862}
  - {stage: 11, positives: 3252, negatives: 6520, stumps: 26, hit_rate: 0.999692, false_alarm: 0.484663, background_acceptance: 5.31014e-05, seconds: 48.242}
  - {stage: 12, positives: 3251, negatives: 4099, stumps: 27, hit_rate: 0.999692, false_alarm: 0.464016, background_acceptance: 2.84653e-05, seconds: 45.6538}
  - {stage: 13, positives: 3250, negatives: 2187, stumps: 37, hit_rate: 0.999692, false_alarm: 0.487883, background_acceptance: 1.51875e-05, seconds: 49.087}
  - {stage: 14, positives: 3249, negatives: 1168, stumps: 40, hit_rate: 0.999692, false_alarm: 0.486301, background_acceptance: 8.11111e-06, seconds: 44.8044}
  - {stage: 15, positives: 3248, negatives: 678, stumps: 41, hit_rate: 0.999692, false_alarm: 0.457227, background_acceptance: 4.70833e-06, seconds: 39.2737}
