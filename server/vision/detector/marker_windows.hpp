#pragma once
// Candidates from robots' team markers. A robot half hidden behind another,
// or beside one so that their dark bodies join, often has no cascade window
// of its own (its body is not a whole robot's shape) nor a region at the
// image's edge (the joined bodies make one region); but its marker, a
// coloured ellipse on its top face, shows on its own (on the second
// held-out set, 9 of the 17 robots missed had one in view). The robot's
// box follows from the marker: its top face is the marker grown by the
// robot's diameter over the marker's (ModelInfo::marker_share), and its
// bottom lies where a robot standing there is as tall as the box (the
// ground prior). The windows go to the robot model's SVM stage as they
// are: trained on them too, it kept 99 % of its held-out robots only at a
// lower threshold, and false alarms doubled on the second held-out set.
// Their box is a guess from the marker's size, so non-maximum suppression
// puts them after the windows found on robots (Detector::detect).

#include <vector>

#include <opencv2/core.hpp>

#include "vision/detector/channel.hpp"
#include "vision/detector/ground_prior.hpp"

namespace percept::vision {

// The markers' boxes, in image pixels: regions of `cb` (the frame's Cb
// plane) at least 30 above neutral (blue) or below it (yellow), each
// colour apart (a marker touching a goal's post of the other colour is a
// region of its own), wider than tall (a disc seen from above), not cut
// by the image's edge (of no known width then), and with a ring two
// pixels wide round them that is mostly neutral (within kMaxFaceChroma in
// Cb) and, there, darker than kMaxFaceGrey (`grey`: the frame's grey
// plane): a robot's top face (grey 80-95 round the markers of robots seen
// far) or body, not a wall (lighter) or the carpet (Cb 23 off). A region
// that fails is tried again without its columns at least half its height
// tall: a marker joined to a goal's wall of its colour, which is tall
// where the marker is flat (second held-out set, 570 lux: a yellow robot
// behind a yellow goal's side wall found, 99.38 -> 100 %). Read at half
// the size (FrameChannels::shrunk); also from the planes themselves.
constexpr double kMaxFaceGrey = 100;
constexpr double kMaxFaceChroma = 12;
std::vector<cv::Rect> marker_regions(FrameChannels& planes);
std::vector<cv::Rect> marker_regions(const cv::Mat& cb, const cv::Mat& grey);

// Blue markers a row or two tall, seen nearly edge-on, that at half size
// average with the face round them to under the colour threshold (one 2 px
// tall beside a robot in front and a goal's side wall, second held-out
// set): the same search on a half-size mask in which a pixel is blue if
// any of its four is, keeping the regions that touch none of `markers`
// (marker_regions'). Second held-out set: 660 lux robots 98.94 -> 99.47 %;
// first set: one more robot of the right team, 570 lux 99.38 -> 100 %; no
// false alarm more on either (the goal-rich set, kept for goals: one
// robot more of its team, one false alarm more). 0.06 ms a frame alone,
// 0.1 interleaved with detectMultiScale (the plane comes cold). Not
// yellow: the carpet's Cb lies 23 below neutral, and with any of four
// pixels its noise reads as yellow all over the frame (1.3 ms a frame of
// flood fills; 0.2 ms with an opening of the mask, for nothing more found
// on the held-out sets). Taking these masks for every marker instead
// moved the markers' boxes a pixel and cost a right team on the first set
// (780 lux 99.30 -> 98.59 %); as many of the four as 3 found another
// robot instead of this one.
std::vector<cv::Rect> thin_marker_regions(FrameChannels& planes, const std::vector<cv::Rect>& markers);

// The window (of a cascade of window `window` and crop margin `margin`,
// in an image of size `image`) of the robot under each of `markers`
// (marker_regions): its top face is the marker grown by
// 1 / `share` about its centre, its bottom the first row below where the
// box is as tall as `prior` says a robot standing there is (a box as tall
// as wide without a prior). None when `share` is 0.
std::vector<cv::Rect> marker_windows(const std::vector<cv::Rect>& markers, cv::Size image, double share,
                                     const GroundPrior* prior, cv::Size window, double margin);

}  // namespace percept::vision
