#pragma once
// percept-eval calibration: seed 000's Tables 1-3 and the distance error for
// every calibration method, end to end and on the map's true boxes.

namespace percept::eval {

int calibration_main(int argc, const char* const* argv);

}  // namespace percept::eval
