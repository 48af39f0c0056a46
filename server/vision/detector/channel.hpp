#pragma once
// The image channel a model's cascade works on (a setting per model,
// train.channel): grey for objects that differ from the carpet in
// brightness (the robots' dark bodies), Cr for the orange ball (seed 000
// works in YCrCb; in Cr the ball is the one strongly red thing on a green
// field, it stays a blob when motion-blurred, and the carpet is flat, so
// most windows are rejected at once), Cb for the yellow and blue goals.
// YCrCb's Y is grey up to rounding (one level, at 0.3 % of pixels) and free
// once the ball's Cr is made, but a robot cascade trained on Y came out a
// stage short and at twice the false alarms of the grey one, so robots stay
// on grey. cv::CascadeClassifier loads the same cascade; feed it the same
// channel.

#include <string>

#include <opencv2/core.hpp>

namespace percept::vision {

enum class Channel { kGrey, kY, kCr, kCb };
Channel parse_channel(const std::string& name);  // grey | y | cr | cb; throws std::invalid_argument
// CV_8UC1.
cv::Mat channel_of(const cv::Mat& bgr, Channel c);

// The channels of one frame, converted on first use: grey, Cr and Cb
// together, in one pass (colour_planes; the ball's model wants Cr, the
// goal's Cb and the robot's grey of the same frame), Y on its own. One
// FrameChannels kept from frame to frame (reset) converts into the same
// buffers: fresh ones for every 640x480 frame cost as much in page faults
// as the conversions.
class FrameChannels {
 public:
  FrameChannels() = default;
  explicit FrameChannels(const cv::Mat& bgr) { reset(bgr); }
  // A frame given by its grey, Cr and Cb planes (CV_8UC1, one size; an
  // empty one for a plane nobody reads) rather than its colours: it has
  // no Y.
  static FrameChannels of_planes(const cv::Mat& grey, const cv::Mat& cr, const cv::Mat& cb);
  // Another frame; what get and shrunk returned before is overwritten on
  // next use.
  void reset(const cv::Mat& bgr);
  const cv::Mat& get(Channel c);
  // Plane c (grey, Cr or Cb) at 1/`factor` (2 or 4) of the frame's size
  // a side (area_resize, exact 2x2 averages), made once a frame, the
  // quarter from the half (the same pixels): the searches for regions at
  // the image's edge and for markers, and colour refinement, read the
  // planes at these sizes, each of them once made for itself (0.016 ms
  // a quarter plane, a few times a frame).
  const cv::Mat& shrunk(Channel c, int factor);

 private:
  cv::Mat bgr_;
  cv::Mat grey_, cr_, cb_, ycc_, y_;
  bool have_planes_ = false, have_y_ = false;
  cv::Mat shrunk_[3][2];  // [grey, Cr, Cb][half, quarter]
  bool have_shrunk_[3][2] = {};
};

}  // namespace percept::vision
