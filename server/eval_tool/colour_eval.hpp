#pragma once
// percept-eval colour: the colour baseline (the paper's earlier system)
// trained with each SVM kernel on one dataset and scored on another, beside
// the paper's Table 5.
//
// Matching rule: the baseline reports centroids, not boxes, so a blob
// matches a must-find object when its centroid lies inside the object's box
// and its class is the object's (ball; robot or goal of the right team
// colour). Each object and each blob match at most once. The
// classification rate is the share of must-find balls, robots and goals
// matched; false blobs per frame are the blobs matching nothing (blobs on
// difficult objects count neither way).

#include <string>
#include <vector>

namespace percept::eval {

int run_colour(const std::string& train_dataset, const std::string& test_dataset, const std::vector<std::string>& kernels,
               int train_images, const std::string& json);

}  // namespace percept::eval
