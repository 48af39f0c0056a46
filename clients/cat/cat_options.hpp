#pragma once
// percept-cat's command line and settings.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cat/frame_printer.hpp"
#include "cat/sources.hpp"
#include "client/endpoint.hpp"
#include "settings/registry.hpp"

#include <boost/program_options.hpp>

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

// Shared by the client programs (percept-cat, percept-team).
// The HOST[:PORT] arguments and --multicast GROUP:PORT into endpoints; with
// neither, localhost. Empty, or what was wrong.
std::string parse_servers(const std::vector<std::string>& hosts, const std::string& multicast,
                          std::uint16_t default_port, std::vector<client::Endpoint>& out_hosts,
                          std::optional<client::Endpoint>& out_multicast);
// The standard options, the program's own (`desc`), HOST arguments, then
// `apply` (empty, or the error to report with exit code 2).
std::optional<int> parse_program(int argc, const char* const* argv, const char* program, const char* summary,
                                 settings::Registry& registry, boost::program_options::options_description& desc,
                                 const std::function<std::string()>& apply);

}  // namespace percept::cat
