# percept-train 0.1.0
class: goal
voc_names: [goal]
margin: 0.15
object_size_cm: 16.2183
size_spread: 0.181504
outside: 0.5
channel: cb
shape: box
refine: colour
one_per_team: true
teams: [blue, yellow]
model: cascade+svm
dataset: build/datasets/goal-train
images: 2000
positives: 1556
training_seconds: 56.7061
stages_trained: 15
features_used: 282
svm_negatives: 2500
svm_threshold: -0.77609
svm_held_out_hit_rate: 1
svm_held_out_false_alarm: 0.234
settings:
  train:
    voc_names: ""
    window_px: 12
    channel: cb
    shape: box
    team_colour: object
    refine: colour
    one_per_team: true
    window_aspect: 3
    stages: 15
    min_hit_rate: 0.9995
    max_false_alarm: 0.5
    max_weak: 60
    max_features: 6000
    negatives_per_stage: 0
    svm_negatives: 2500
    svm_positives: 2000
    svm_min_hit_rate: 0.999
    svm_window_px: 12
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
  - {stage: 1, positives: 1556, negatives: 3179, stumps: 13, hit_rate: 1, false_alarm: 0.36458, background_acceptance: 0.0256282, seconds: 5.66075}
  - {stage: 2, positives: 1556, negatives: 3128, stumps: 15, hit_rate: 1, false_alarm: 0.229859, background_acceptance: 0.012038, seconds: 6.40948}
  - {stage: 3, positives: 1556, negatives: 3118, stumps: 18, hit_rate: 1, false_alarm: 0.417575, background_acceptance: 0.00568352, seconds: 6.90781}
  - {stage: 4, positives: 1556, negatives: 3156, stumps: 23, hit_rate: 1, false_alarm: 0.451204, background_acceptance: 0.00264736, seconds: 9.89452}
  - {stage: 5, positives: 1556, negatives: 3166, stumps: 20, hit_rate: 1, false_alarm: 0.368288, background_acceptance: 0.00244568, seconds: 9.11229}
  - {stage: 6, positives: 1556, negatives: 3116, stumps: 29, hit_rate: 1, false_alarm: 0.485879, background_acceptance: 0.00162671, seconds: 12.4076}
  - {stage: 7, positives: 1556, negatives: 3114, stumps: 21, hit_rate: 1, false_alarm: 0.466281, background_acceptance: 0.00109459, seconds: 9.3437}
  - {stage: 8, positives: 1556, negatives: 3146, stumps: 28, hit_rate: 1, false_alarm: 0.490146, background_acceptance: 0.000568956, seconds: 10.642}
  - {stage: 9, positives: 1556, negatives: 3113, stumps: 34, hit_rate: 1, false_alarm: 0.463861, background_acceptance: 0.000336613, seconds: 15.0642}
  - {stage: 10, positives: 1556, negatives: 3112, stumps: 32, hit_rate: 1, false_alarm: 0.473329, background_acceptance: 0.000180686, seconds: 19.1477}
  - {stage: 11, positives: 1556, negatives: 3112, stumps: 34, hit_rate: 1, false_alarm: 0.451157, background_acceptance: 0.000123846, seconds: 20.5192}
  - {stage: 12, positives: 1556, negatives: 3114, stumps: 40, hit_rate: 1, false_alarm: 0.397881, background_acceptance: 6.63457e-05, seconds: 29.0588}
  - {stage: 13, positives: 1556, negatives: 3119, stumps: 37, hit_rate: 1, false_alarm: 0.491183, background_acceptance: 3.46848e-05, seconds: 38.801}
  - {stage: 14, positives: 1556, negatives: 3117, stumps: 39, hit_rate: 1, false_alarm: 0.495348, background_acceptance: 1.79208e-05, seconds: 51.8545}
  - {stage: 15, positives: 1556, negatives: 1948, stumps: 36, hit_rate: 1, false_alarm: 0.469713, background_acceptance: 1.01458e-05, seconds: 53.7966}
