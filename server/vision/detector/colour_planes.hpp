#pragma once
// The three planes the detector's models read, grey, Cr and Cb, from one
// pass over a BGR frame, value for value what cv::cvtColor gives
// (COLOR_BGR2GRAY, and planes 1 and 2 of COLOR_BGR2YCrCb) for every one of
// the 2^24 colours.
//
// Why not cvtColor: the YCrCb conversion writes an interleaved image that
// must then be split, and grey is a second pass over the frame; together
// 0.7 ms of a 640x480 frame in the detector, against about 0.1 ms for one
// pass that writes only the planes. The pass uses AVX2 where the processor
// has it (checked at run time, so one build runs on any x86-64;
// vision/haar/cpu_features.hpp) and cvtColor elsewhere; the pass rounds
// exactly as OpenCV does (its fixed-point coefficients: grey in 15 bits,
// YCrCb in 14).

#include <opencv2/core.hpp>

namespace percept::vision {

// `bgr`: CV_8UC3 (any step, e.g. a region of a frame). The planes are
// (re)allocated to its size, CV_8UC1.
void colour_planes(const cv::Mat& bgr, cv::Mat& grey, cv::Mat& cr, cv::Mat& cb);

// Whether colour_planes takes the AVX2 path here (avx2_enabled).
bool colour_planes_vectorised();

}  // namespace percept::vision
