# percept-train 0.1.0
class: goal
voc_names: [goal]
margin: 0.15
object_size_cm: 16.1234
outside: 0.5
channel: cb
shape: box
teams: [blue, yellow]
model: cascade+svm
dataset: build/datasets/train
images: 1500
positives: 360
training_seconds: 213.857
stages_trained: 15
features_used: 145
svm_negatives: 2500
svm_threshold: -0.604019
svm_held_out_hit_rate: 0.992063
svm_held_out_false_alarm: 0.144
settings:
  train:
    voc_names: ""
    window_px: 12
    channel: cb
    shape: box
    window_aspect: 3
    stages: 15
    min_hit_rate: 0.9995
    max_false_alarm: 0.5
    max_weak: 60
    max_features: 6000
    negatives_per_stage: 0
    svm_negatives: 2500
    svm_positives: 2000
    svm_min_hit_rate: 0.99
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
  - {stage: 1, positives: 360, negatives: 720, stumps: 6, hit_rate: 1, false_alarm: 0.329167, background_acceptance: 0.029484, seconds: 0.789731}
  - {stage: 2, positives: 360, negatives: 730, stumps: 7, hit_rate: 1, false_alarm: 0.309589, background_acceptance: 0.0114141, seconds: 0.948371}
  - {stage: 3, positives: 360, negatives: 733, stumps: 6, hit_rate: 1, false_alarm: 0.462483, background_acceptance: 0.00443326, seconds: 0.921355}
  - {stage: 4, positives: 360, negatives: 737, stumps: 10, hit_rate: 1, false_alarm: 0.49118, background_acceptance: 0.00368136, seconds: 1.17044}
  - {stage: 5, positives: 360, negatives: 725, stumps: 12, hit_rate: 1, false_alarm: 0.45931, background_acceptance: 0.0038629, seconds: 1.38594}
  - {stage: 6, positives: 360, negatives: 721, stumps: 10, hit_rate: 1, false_alarm: 0.468793, background_acceptance: 0.00194127, seconds: 1.17774}
  - {stage: 7, positives: 360, negatives: 723, stumps: 13, hit_rate: 1, false_alarm: 0.378976, background_acceptance: 0.00118327, seconds: 1.43797}
  - {stage: 8, positives: 360, negatives: 723, stumps: 12, hit_rate: 1, false_alarm: 0.282158, background_acceptance: 0.000619469, seconds: 1.66847}
  - {stage: 9, positives: 360, negatives: 724, stumps: 10, hit_rate: 1, false_alarm: 0.455801, background_acceptance: 0.000429746, seconds: 1.47426}
  - {stage: 10, positives: 360, negatives: 727, stumps: 14, hit_rate: 1, false_alarm: 0.445667, background_acceptance: 0.000296524, seconds: 2.0651}
  - {stage: 11, positives: 360, negatives: 721, stumps: 14, hit_rate: 1, false_alarm: 0.327323, background_acceptance: 0.00018708, seconds: 2.269}
  - {stage: 12, positives: 360, negatives: 721, stumps: 15, hit_rate: 1, false_alarm: 0.485437, background_acceptance: 0.000129812, seconds: 3.42985}
  - {stage: 13, positives: 360, negatives: 720, stumps: 14, hit_rate: 1, false_alarm: 0.465278, background_acceptance: 8.25803e-05, seconds: 5.52886}
  - {stage: 14, positives: 360, negatives: 726, stumps: 15, hit_rate: 1, false_alarm: 0.429752, background_acceptance: 5.98455e-05, seconds: 4.98197}
  - {stage: 15, positives: 360, negatives: 726, stumps: 18, hit_rate: 1, false_alarm: 0.413223, background_acceptance: 3.15743e-05, seconds: 8.64333}
