#pragma once
// The image channel a model's cascade works on (a setting per model,
// train.channel): grey for objects that differ from the carpet in
// brightness (the robots' dark bodies, the goals' walls), Cr for the orange
// ball (seed 000 works in YCrCb; in Cr the ball is the one strongly red
// thing on a green field, it stays a blob when motion-blurred, and the
// carpet is flat, so most windows are rejected at once). cv::CascadeClassifier
// loads the same cascade; feed it the same channel.

#include <string>

#include <opencv2/core.hpp>

namespace percept::vision {

enum class Channel { kGrey, kY, kCr, kCb };
Channel parse_channel(const std::string& name);  // grey | y | cr | cb; throws std::invalid_argument
// CV_8UC1.
cv::Mat channel_of(const cv::Mat& bgr, Channel c);

// The channels of one frame, each converted on first use: Y, Cr and Cb
// come from one YCrCb conversion split into its planes (the ball's model
// wants Cr and the goal's Cb of the same frame).
class FrameChannels {
 public:
  explicit FrameChannels(const cv::Mat& bgr) : bgr_(bgr) {}
  const cv::Mat& get(Channel c);

 private:
  const cv::Mat& bgr_;
  cv::Mat grey_, ycc_[3];
};

}  // namespace percept::vision
