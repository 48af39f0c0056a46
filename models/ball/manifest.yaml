# percept-train 0.1.0
class: ball
voc_names: [ball]
margin: 0.15
object_size_cm: 4.33509
size_spread: 0.0426794
outside: 0.5
channel: cr
shape: sphere
refine: blob
one_per_team: false
teams: []
model: cascade+svm
dataset: build/datasets/train
images: 1500
positives: 2730
training_seconds: 82.3654
stages_trained: 11
features_used: 61
svm_negatives: 2500
svm_threshold: -0.320545
svm_held_out_hit_rate: 0.995
svm_held_out_false_alarm: 0.006
settings:
  train:
    voc_names: ""
    window_px: 20
    channel: cr
    shape: sphere
    team_colour: marker
    refine: blob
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
    svm_min_hit_rate: 0.995
    svm_window_px: 24
    svm_grey_bins: 0
    min_box_px: 8
    margin: 0.15
    outside: 0.5
    object_size_cm: 0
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
  - {stage: 1, positives: 2730, negatives: 5491, stumps: 2, hit_rate: 0.999634, false_alarm: 0.116372, background_acceptance: 0.0569293, seconds: 12.3003}
  - {stage: 2, positives: 2729, negatives: 5541, stumps: 3, hit_rate: 1, false_alarm: 0.28623, background_acceptance: 0.00950447, seconds: 13.9651}
  - {stage: 3, positives: 2729, negatives: 5477, stumps: 4, hit_rate: 1, false_alarm: 0.490049, background_acceptance: 0.0030524, seconds: 16.6919}
  - {stage: 4, positives: 2729, negatives: 5461, stumps: 5, hit_rate: 0.999634, false_alarm: 0.323018, background_acceptance: 0.00175934, seconds: 16.0916}
  - {stage: 5, positives: 2728, negatives: 5463, stumps: 5, hit_rate: 1, false_alarm: 0.321069, background_acceptance: 0.00059149, seconds: 13.3633}
  - {stage: 6, positives: 2728, negatives: 5460, stumps: 6, hit_rate: 1, false_alarm: 0.419048, background_acceptance: 0.000216289, seconds: 26.5981}
  - {stage: 7, positives: 2728, negatives: 5460, stumps: 5, hit_rate: 0.999633, false_alarm: 0.496154, background_acceptance: 0.000103159, seconds: 24.6132}
  - {stage: 8, positives: 2727, negatives: 5461, stumps: 7, hit_rate: 0.999633, false_alarm: 0.464018, background_acceptance: 4.96942e-05, seconds: 34.5}
  - {stage: 9, positives: 2726, negatives: 3210, stumps: 9, hit_rate: 0.999633, false_alarm: 0.424922, background_acceptance: 2.22917e-05, seconds: 51.0354}
  - {stage: 10, positives: 2725, negatives: 1573, stumps: 8, hit_rate: 0.999633, false_alarm: 0.434202, background_acceptance: 1.09236e-05, seconds: 49.4887}
  - {stage: 11, positives: 2724, negatives: 772, stumps: 12, hit_rate: 0.999633, false_alarm: 0.42228, background_acceptance: 5.36111e-06, seconds: 51.752}
  - {stage: 12, positives: 2723, negatives: 426, stumps: 0, hit_rate: 0, false_alarm: 0, background_acceptance: 2.95833e-06, seconds: 0}
