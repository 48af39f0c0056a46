#pragma once
// Logging for every percept program: spdlog to stderr, one line per event,
// "key=value" fields after a short event name so lines can be grepped and
// parsed, e.g.  [perceptd] info start version=0.1.0 robot_id=3

#include <string>
#include <string_view>
#include <vector>

namespace percept {

// Levels accepted by setup_logging, for settings choices.
const std::vector<std::string>& log_level_names();

// Installs the default logger named `program`; `level` is one of
// log_level_names(). Throws std::invalid_argument for an unknown level.
void setup_logging(std::string_view program, std::string_view level);

}  // namespace percept
