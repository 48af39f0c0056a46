#pragma once
// percept-team's command line and settings.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cat/sources.hpp"
#include "client/endpoint.hpp"
#include "team/team_view.hpp"
#include "team/view_format.hpp"

namespace percept::team {

struct TeamOptions {
  std::vector<client::Endpoint> hosts;  // TCP, one per robot
  std::optional<client::Endpoint> multicast;
  std::string interface_address;
  ViewFormat format = ViewFormat::kTable;
  double interval_s = 0.5;   // between views
  std::uint64_t count = 0;   // stop after this many views; 0: no limit
  double duration_s = 0;     // stop after this long; 0: no limit
  std::string log_level = "info";
  ViewSettings view;
  cat::SourceSettings source;
};

// nullopt: run; otherwise the exit code (after --help, --version,
// --print-config, or a bad option, which is reported on stderr).
std::optional<int> parse_team_options(int argc, const char* const* argv, TeamOptions& out);

}  // namespace percept::team
