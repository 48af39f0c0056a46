#pragma once
// percept-train calibration: a calibration model folder from placements
// (server/calibration/). percept-train camera: the camera.* settings from
// chessboard images. percept-train floor: the free-space floor model from
// images of clear floor.

namespace percept::train {

int calibration_main(int argc, const char* const* argv);
int camera_main(int argc, const char* const* argv);
int floor_main(int argc, const char* const* argv);

}  // namespace percept::train
