#pragma once
// Candidates the cascade cannot give: a goal seen close is cut by the
// image's edge and wider (or taller) than any window of the cascade's 3:1
// shape that fits, and the ground prior, which expects a whole goal
// standing on the floor, rules out the windows on its visible part. Such a
// goal is a large region of strong colour touching the image's edge: the
// regions of a chroma plane (Cb for goals) at least 30 from neutral, at
// least `min_height_px` tall, that touch the left, top or right edge, and
// are not on a robot's dark body (the grey just around them averages 75 or
// more: a team marker seen close is a region of the goals' colours too; on
// the goal training set this drops two thirds of the regions that are not
// goals and 4 % of those that are). They go on to the model's SVM stage
// like the cascade's candidates, which rejects the rest that is not a goal.

#include <cstdlib>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/detector/box_refine.hpp"
#include "vision/detector/channel.hpp"

namespace percept::vision {

// The regions' boxes, in image pixels, of the frame's plane `chroma`; its
// grey plane for the ring round them. Both are read at a quarter of their
// size (FrameChannels::shrunk). Each search here also takes the planes
// themselves, as a frame of them (FrameChannels::of_planes; the chroma as
// Cb, or Cr for balls).
std::vector<cv::Rect> edge_regions(FrameChannels& planes, Channel chroma, int min_height_px);
std::vector<cv::Rect> edge_regions(const cv::Mat& chroma, const cv::Mat& grey, int min_height_px);

// The windows a cascade of window `window` and crop margin `margin` would
// have had on those regions (twice its window tall or more): each region's
// object_crop, which may pass the image's edge. Detector and percept-train
// (whose SVM stage learns from them) both take them from here.
std::vector<cv::Rect> edge_region_windows(FrameChannels& planes, Channel chroma, cv::Size window, double margin);
std::vector<cv::Rect> edge_region_windows(const cv::Mat& chroma, const cv::Mat& grey, cv::Size window, double margin);

// Which robots cut by the image's edge dark_edge_regions gives, beyond
// those half in view of their own: for percept-train both false (the
// shipped robot SVM learnt without either; see edge_candidates).
struct DarkEdgeSearch {
  // A region cut by the image's top and bottom, taller than the image.
  bool taller_than_image = true;
  // The piece of a region at a side up to where its bottom drops by a
  // quarter of its height or more (two columns on): there the body of a
  // robot behind, cut by the side, meets the taller body of one in front
  // and the two are one dark region; the piece is a region of its own if it
  // shows half a robot (second held-out set: at 970 lux 98.74 -> 99.37 %,
  // one robot more; no false alarm more on any set; a drop of a third or a
  // fifth of the height: one false alarm more on one set).
  bool pieces_behind = true;
  // Goal posts before a robot bridged (bridge_posts, posts.hpp, up to
  // kMaxPostPx): the robot is one region, not two pieces.
  bool bridge_posts = true;
};
constexpr DarkEdgeSearch kTrainingEdgeSearch{false, false, false};

// Robots cut by the image's edge likewise (the ground prior expects a
// whole robot, and a window centred on the part in view holds the edge's
// repeated pixels): the dark grey regions (a robot's body: grey under 70,
// |Cr - 128| + |Cb - 128| at most 24) at least 24 px tall that touch the
// left, top or right edge and show at least half a robot: one at a side
// at least half as wide as tall (unless it touches the top and the bottom
// too and `search.taller_than_image`: a robot taller than the image, whose
// height is not its own), one at
// the top at least half as tall as wide (less, and under half of it is in
// view: the datasets' difficult objects, which nobody must find, and where
// a sliver's box rarely matches). Read at a quarter of the size, as
// edge_regions; and the pieces of robots behind (search.pieces_behind).
std::vector<cv::Rect> dark_edge_regions(FrameChannels& planes, DarkEdgeSearch search = {});
std::vector<cv::Rect> dark_edge_regions(const cv::Mat& grey, const cv::Mat& cr, const cv::Mat& cb,
                                        DarkEdgeSearch search = {});
std::vector<cv::Rect> dark_edge_region_windows(FrameChannels& planes, cv::Size window, double margin,
                                               DarkEdgeSearch search = {});
std::vector<cv::Rect> dark_edge_region_windows(const cv::Mat& grey, const cv::Mat& cr, const cv::Mat& cb, cv::Size window,
                                               double margin, DarkEdgeSearch search = {});

// Balls cut by the image's edge likewise: the regions of a chroma plane
// (the ball's Cr) at least 30 above neutral, at least the cascade's window
// tall, showing at least half a ball as dark_edge_regions asks of robots.
std::vector<cv::Rect> bright_edge_regions(FrameChannels& planes, Channel chroma, int min_height_px);
std::vector<cv::Rect> bright_edge_regions(const cv::Mat& chroma, int min_height_px);
std::vector<cv::Rect> bright_edge_region_windows(FrameChannels& planes, Channel chroma, cv::Size window, double margin);
std::vector<cv::Rect> bright_edge_region_windows(const cv::Mat& chroma, cv::Size window, double margin);

// The candidates from regions at the image's edge for a model refined by
// `refine`, of cascade window `window` and crop margin `margin` on its
// `channel` (grey, Cr or Cb) of the frame whose planes are `planes`: colour (goals)
// edge_region_windows, blob (the ball) bright_edge_region_windows,
// dark_blob (robots) dark_edge_region_windows, none none. Detector and
// percept-train (whose SVM stage learns from them) both take them here;
// percept-train with kTrainingEdgeSearch, without the robots taller than
// the image: with those among its windows (a few of thousands) the robot
// SVM, which samples 2000 of them, came out worse (held-out robots found
// 99.67 -> 99.33 % and 98.91 -> 98.71 %, false alarms on the second set
// 0.010 -> 0.013 per frame), so the shipped one was trained without them;
// and without the pieces of robots behind, which came after it.
std::vector<cv::Rect> edge_candidates(Refine refine, Channel channel, FrameChannels& planes, cv::Size window, double margin,
                                      DarkEdgeSearch search = {});

// How far a pixel's colour is from neutral grey: |Cr - 128| + |Cb - 128|.
inline int chroma_off_neutral(int cr, int cb) { return std::abs(cr - 128) + std::abs(cb - 128); }
// A robot's body is dark grey: within this of neutral (chroma_off_neutral;
// the simulator's bodies are within 6; a blue goal is 50 off). The team
// classifier reads markers off such pixels; dark_edge_regions finds
// bodies by them.
constexpr int kMaxBodyChroma = 24;
inline bool body_grey(int cr, int cb) { return chroma_off_neutral(cr, cb) <= kMaxBodyChroma; }
// A robot's body (grey 30-50 over 570-970 lux) is darker than this.
constexpr int kMaxDarkGrey = 70;
// A pixel of a robot's body: dark (under kMaxDarkGrey) and body_grey.
inline bool body_pixel(int grey, int cr, int cb) { return grey < kMaxDarkGrey && body_grey(cr, cb); }

// A strong colour in a chroma plane: this far from neutral (128) or more
// (box refinement's refine_colour asks it of a goal's colour above
// neutral, as a mean).
constexpr int kMinColourChroma = 30;
// `mask` (8-bit): 255 where `chroma` is kMinColourChroma or more above
// neutral (`above`: blue in Cb, the ball in Cr) or below it (yellow in
// Cb), else 0.
void colour_mask(const cv::Mat& chroma, bool above, cv::Mat& mask);

// Connected component i's box, from cv::connectedComponentsWithStats's
// `stats`.
cv::Rect component_box(const cv::Mat& stats, int i);

// The ring two pixels wide round region `label` of `labels` (8-bit or
// 32-bit labels; `box`, its box there), as the mask `ring` over the box
// and two pixels more (within the labels), which it returns: where the
// region's surroundings are read (on_dark_body, marker_regions).
cv::Rect ring_around(const cv::Mat& labels, int label, const cv::Rect& box, cv::Mat& ring);

// Whether region `label` of `labels` (8-bit or 32-bit labels; `box`, its
// box there) lies on a robot's dark body: the grey just around it, a ring
// two pixels wide inside the image, averages under 75 (`grey`: the grey
// plane at the labels' size). Box refinement asks it too, so that a
// marker does not join a goal's box.
bool on_dark_body(const cv::Mat& labels, int label, const cv::Rect& box, const cv::Mat& grey);

}  // namespace percept::vision
