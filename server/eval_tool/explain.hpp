#pragma once
// percept-eval --explain: one image's candidates, model by model, beside
// its labelled objects, to tell why an object was missed or a false alarm
// made: what the cascade, the regions at the image's edge and the robots'
// markers proposed, what the SVM stage made of each, which passed the
// suppression, their refined boxes, and the detections reported.

#include <string>
#include <vector>

#include "vision/dataset/voc.hpp"
#include "vision/detector/detector.hpp"

namespace percept::eval {

// The text, under `heading` (the image), one line per object, candidate
// and detection. `models`: the detector's, in the order of `stats`; each
// candidate (by its refined box, or else its window less the margin) and
// each detection names the labelled object of its model's classes that
// its box overlaps most (IoU).
std::string explain(const std::string& heading, const std::vector<vision::VocObject>& truth,
                    const std::vector<vision::ClassModel>& models, const std::vector<vision::ModelStats>& stats,
                    const std::vector<vision::Detection>& detections);

}  // namespace percept::eval
