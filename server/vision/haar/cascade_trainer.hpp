#pragma once
// The cascade trainer (OpenCV 4.6 ships no trainer): stage after stage of
// Gentle AdaBoost on a seeded random subset of the Haar features, each stage
// trained on the positives the cascade still accepts and on negatives
// mined from background images by running the partial cascade (hard
// negatives, as Viola and Jones do). Seeded and reproducible: the same
// inputs and seed give the same cascade whatever the number of threads.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/haar/boost.hpp"
#include "vision/haar/cascade.hpp"

namespace percept::vision {

struct CascadeTrainOptions {
  cv::Size window{20, 20};
  int stages = 15;  // the paper's 15
  StageOptions stage;
  int negatives_per_stage = 0;  // 0: twice the positives
  int max_features = 6000;      // a random subset of the full set, per cascade
  std::uint64_t seed = 1;
  long max_negative_draws = 200'000'000;  // background windows tried per stage before stopping
};

struct StageReport {
  int stage = 0;
  int positives = 0, negatives = 0;
  StageStats stats;
  double background_acceptance = 0;  // share of random background windows the cascade accepted before this stage
  double seconds = 0;
};

// A grey image to mine negatives from, and boxes of the object class in it
// that negative windows must stay clear of.
struct Background {
  cv::Mat grey;
  std::vector<cv::Rect> avoid;
};

// `positives`: grey crops of the object at the window size (CV_8UC1).
// `progress` (may be empty) gets a line per stage.
Cascade train_cascade(const std::vector<cv::Mat>& positives, const std::vector<Background>& backgrounds,
                      const CascadeTrainOptions& options, std::vector<StageReport>* report = nullptr,
                      const std::function<void(const StageReport&)>& progress = {});

// The crop a positive is taken from: of the window's `aspect` (width /
// height; 1 square), centred on `centre` (the box's centre, or the object's
// centroid when known), the smallest that holds the box, `margin` (a
// fraction) larger; nullopt if it passes the image edge by more than
// `outside` of its size (an object cut by the edge).
std::optional<cv::Rect> object_crop(const cv::Rect& box, cv::Point centre, double margin, cv::Size image,
                                    double outside = 0, double aspect = 1);

// The object's box in a window: the window less the crop margin, about its
// centre (object_crop's inverse; a detector reports this).
cv::Rect object_box(const cv::Rect& window, double margin);

// The pixels of `r` in `image`, the image's border repeated where r passes
// it (as the scan pads windows that pass the edge).
cv::Mat crop_with_border(const cv::Mat& image, const cv::Rect& r);
// The same pixels without the copy when r lies inside the image: a view
// into it, for looking at a window once.
cv::Mat window_pixels(const cv::Mat& image, const cv::Rect& r);

// True if no more than a fifth of `window` lies on any of `objects` (a
// negative must not be mostly an object of the class).
bool clear_of(const cv::Rect& window, const std::vector<cv::Rect>& objects);

// Keeps only the features some stump uses (renumbering the stumps).
void compact_features(Cascade& cascade);

}  // namespace percept::vision
