#include "perceptd/config.hpp"

#include "logging/logging.hpp"

namespace percept::perceptd {

void Config::register_all(settings::Registry& r) {
  r.add("robot.id", &robot_id, "number of this robot, sent in every frame");
  r.add_choice("log.level", &log_level, log_level_names(), "least severe log level shown");
  r.add("log.status_interval_s", &status_interval_s,
        "seconds between status lines in the log; 0 turns them off");
  link.register_all(r);
}

}  // namespace percept::perceptd
