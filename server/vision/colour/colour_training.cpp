#include "vision/colour/colour_training.hpp"

#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "vision/colour/blob_detector.hpp"
#include "vision/dataset/voc.hpp"

namespace percept::vision {

ColourClassifier train_colour(const std::string& dataset, const ColourTrainOptions& o, int* count) {
  const auto images = read_voc(dataset);
  if (images.empty()) throw std::runtime_error(dataset + ": no images");
  cv::RNG rng(o.seed);
  cv::Mat samples, labels;
  const std::size_t step = std::max<std::size_t>(1, images.size() / static_cast<std::size_t>(std::max(1, o.images)));
  for (std::size_t i = 0; i < images.size(); i += step) {
    const cv::Mat bgr = cv::imread(images[i].image_path, cv::IMREAD_COLOR);
    if (bgr.empty()) throw std::runtime_error(images[i].image_path + ": cannot read the image");
    sample_pixels(bgr, images[i].objects, o.per_object, o.background, rng, samples, labels);
  }
  if (samples.rows == 0) throw std::runtime_error(dataset + ": no pixels to train the colour classifier on");
  ColourClassifier c;
  c.train(samples, labels, o.kernel);
  if (count) *count = samples.rows;
  return c;
}

}  // namespace percept::vision
