#pragma once
// Box refinement for objects that stand out in their model's channel (the
// ball bright in Cr, robots' bodies dark in grey): the grouped window's box is the mean of neighbouring
// windows, a few pixels off and a scale step too small or large, which for
// a small ball is the difference between IoU 0.45 and 0.8. The object's own
// pixels give its box exactly: Otsu's threshold over the window splits it
// into object and background, and the bright part at the window's centre
// is the object.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/detector/channel.hpp"

namespace percept::vision {

enum class Refine { kNone, kBlob, kDarkBlob, kColour };
// none | blob | dark_blob | colour; throws std::invalid_argument
Refine parse_refine(const std::string& name);

// The box of the bright connected region of `channel` (8-bit) inside
// `window` that holds the window's centre, or else the largest such region
// overlapping `box`; nullopt when there is none or it is implausible (the
// bright part is under 30 grey levels above the rest, or its box overlaps
// `box` by IoU under 0.3).
// `dark`: the dark region instead (robots' bodies in grey); then `cb`, the
// frame's Cb plane if given, bridges goal posts before the body
// (bridge_posts, posts.hpp, up to kMaxPostShare of the window across), so
// a robot behind one is boxed whole.
std::optional<cv::Rect> refine_blob(const cv::Mat& channel, const cv::Rect& window, const cv::Rect& box, bool dark = false,
                                    const cv::Mat& cb = {});

// Orange lies below neutral in Cb as yellow does, but far higher in Cr:
// regions of the yellow goals average Cr 142-143 at every illumination
// (99 % of their pixels at most 149), the field's orange obstacles 154-157
// and the ball 170 or more.
constexpr double kMaxYellowCr = 150;

// Whether the middle of `box` (its central half each way) in the Cr plane
// `cr` averages above kMaxYellowCr: orange or redder. A ball's box
// (refined in Cr, where the ball is bright) that is not lies on a yellow
// goal's post or a white line, brighter in Cr than the green carpet too
// (second held-out set: ball false alarms 0.006 -> 0.002 a frame, first
// 0.002 -> 0.001; no ball lost, at 140 or 155 either).
bool orange_middle(const cv::Mat& cr, const cv::Rect& box);

// The box of a robot seen behind others, `box` (its dark_blob box), with
// its bottom where its own body ends: in grey its body joins theirs, and
// the box ran on down into the body in front (first held-out set: six of
// its eight robot false alarms were such boxes of a robot behind, cut by
// the image's top). `in_front`: the boxes of the robots in front of it
// (lower in the image) that overlap it. The bottom is the lowest row whose
// pixels are dark (grey under kMaxDarkGrey) in at least a fifth of the
// box's columns that none of them covers; `box` as it is when under a
// fifth of its columns are free (one of the six, a tenth free, keeps its
// box), or no row is dark there, or that row leaves 90 % of the box's
// height or more (kMinTrim).
cv::Rect trim_behind(const cv::Mat& grey, const cv::Rect& box, const std::vector<cv::Rect>& in_front);

// For objects of a strong colour in a chroma channel (goals in Cb: yellow
// far below neutral 128, blue far above): Otsu's threshold splits the
// window, the part farther from neutral is the object's colour, and the box
// is that of its sizeable regions (a goal may show in parts beside the
// robots in front of it), grown by the regions clearly of that colour it
// touches outside the window (a goal seen close is wider than any
// window). nullopt, and the detection is dropped, when that part is not a
// colour (under 30 from neutral above it: at 40, half the goals were lost,
// blue ones in dim light among them; under 40 below it, where the green
// carpet lies too, 23 off) or not clearly apart from the rest (under 30:
// the carpet against a white line or a robot). `grey`, the frame's
// grey plane, if given: regions of the colour on a robot's dark body (its
// team marker: on_dark_body, edge_regions.hpp) join no goal's box, and a
// window whose colour is all on dark bodies gives none (nullopt). `red`,
// the frame's Cr plane, if given: regions below neutral whose Cr is that
// of orange, not yellow (the ball, the field's orange obstacles), join no
// goal's box either, and a window whose colour is all orange gives none.
std::optional<cv::Rect> refine_colour(const cv::Mat& chroma, const cv::Rect& window, const cv::Mat& grey = {},
                                      const cv::Mat& red = {});
// The same on a frame's planes (FrameChannels, which keeps the quarter
// planes for all of a frame's candidates): `chroma`, and its grey with
// `markers_apart`, its Cr with `orange_apart`. `robots`: the boxes of the
// robots found in the frame. A region of the colour that is flat (at
// least kFlatPart times as wide as tall) and lies mostly (kOnRobot of it)
// inside one of them is that robot's marker, an ellipse seen from the
// side, and joins no goal's box as one of its parts: its ring is half the
// wall behind the robot's top rim, not dark (first held-out set, 660 lux:
// a post and a marker 230 px apart had made one goal; goal false alarms
// 0.013 -> 0.007 a frame, the same for a flatness of 2 to 5; without it,
// a goal's part showing between two robots, inside one's box, was lost:
// 970 lux 100 -> 94.7 %).
constexpr double kFlatPart = 3, kOnRobot = 0.7;
std::optional<cv::Rect> refine_colour(FrameChannels& planes, Channel chroma, const cv::Rect& window, bool markers_apart,
                                      bool orange_apart, const std::vector<cv::Rect>& robots = {});

}  // namespace percept::vision
