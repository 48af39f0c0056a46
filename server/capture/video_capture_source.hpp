#pragma once
// Camera sources of a real robot, through OpenCV's VideoCapture.

#include <memory>
#include <string>

#include "frame_source/frame_source.hpp"

namespace percept::capture {

// OpenCV's VideoCapture: "/dev/video0" or "0" (a V4L2 device), a file, or a
// URL, its frames made 8-bit BGR of width_px x height_px (conform_frame).
// Throws std::runtime_error with the source named if it cannot open.
std::unique_ptr<FrameSource> open_video_capture(const std::string& source, int width_px, int height_px);

}  // namespace percept::capture
