#pragma once
// percept-cat's command line and settings.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cat/frame_printer.hpp"
#include "cat/sources.hpp"
#include "client/endpoint.hpp"

namespace percept::cat {

struct CatOptions {
  std::vector<client::Endpoint> hosts;  // TCP (or, with udp_port, perceptd's UDP command port)
  OutputFormat format = OutputFormat::kText;
  std::uint64_t count = 0;    // stop after this many frames; 0: no limit
  double duration_s = 0;      // stop after this long; 0: no limit
  std::optional<std::uint16_t> udp_port;
  std::optional<client::Endpoint> multicast;
  std::string interface_address;
  std::string log_level = "info";
  SourceSettings source;
};

// nullopt: run; otherwise the exit code (after --help, --version,
// --print-config, or a bad option, which is reported on stderr).
std::optional<int> parse_cat_options(int argc, const char* const* argv, CatOptions& out);

}  // namespace percept::cat
