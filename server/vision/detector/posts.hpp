#pragma once
// Goal posts before robots. A post, or a goal's side wall seen edge on,
// standing before a robot cuts the robot's dark body in two: the robot's
// dark region at the image's edge comes in two pieces, its dark blob stops
// at the post, and the SVM stage, which learnt robots whole, rejects the
// window with a yellow or blue bar through it (second held-out set: a
// robot behind a yellow post missed by a decision of -0.006 at 660 lux,
// and a piece of another boxed as a false alarm at 570 lux). Bridged, the
// robot is one region, one blob, and a window the SVM stage knows.

#include <opencv2/core.hpp>

namespace percept::vision {

// In each row of the mask `dark` (8-bit, 0 or 255; a robot's body 255), a
// gap of at most `max_run` px between two dark pixels, over half of whose
// pixels are of a strong colour in `cb` (kMinColourChroma from neutral or
// more: a yellow or blue post; the rest its blurred edges), is set to 255
// when the two dark pixels are not of a strong colour themselves (a body
// is grey; in the blob refinement, whose mask is the darker part of the
// grey window, a blue goal's shaded parts are dark too: bridged to them,
// the box of a robot before a blue goal ran on over it, second held-out
// set 780 lux, 82 -> 96 px, IoU 0.90 -> 0.77).
// `cb`: the Cb plane at the mask's size. Returns the pixels set.
int bridge_posts(cv::Mat& dark, const cv::Mat& cb, int max_run);

// The widest post bridged: this share of the window across (the same
// figures on every held-out set from 0.2 to 0.25; from 0.3, a robot more
// at 970 lux on the second set but one of the wrong team on the first),
// or in the regions at the image's edge (read at a quarter of the size)
// this many pixels of the image (the same from 12 to 28).
constexpr double kMaxPostShare = 0.25;
constexpr int kMaxPostPx = 20;

// `bgr_window` with its posts between a robot's dark pixels (body_pixel,
// edge_regions.hpp; bridge_posts, up to kMaxPostShare of it across)
// painted the body's colour (the pixel left of each gap), as the SVM stage
// reads it: a copy where any post was painted, else `bgr_window` itself.
cv::Mat posts_painted(const cv::Mat& bgr_window);

}  // namespace percept::vision
