#pragma once
// Every setting of perceptd, with its default. perceptd.yaml beside this file
// is `perceptd --print-config` (a test keeps the two equal).

#include <cstdint>
#include <string>

#include "link/link_config.hpp"
#include "settings/registry.hpp"

namespace percept::perceptd {

struct Config {
  std::uint32_t robot_id = 0;
  std::string log_level = "info";
  double status_interval_s = 1.0;
  link::LinkConfig link;  // link.*, firmware.*, ir.*

  // Registers every field; the registry keeps pointers into this object.
  void register_all(settings::Registry& registry);
};

}  // namespace percept::perceptd
