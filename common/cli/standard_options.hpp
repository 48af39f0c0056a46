#pragma once
// Options every percept program has: --help, --version, --config FILE,
// --set KEY=VALUE (repeatable) and --print-config.

#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "settings/registry.hpp"

namespace percept::cli {

struct StandardOptions {
  std::string config_path;
  std::vector<std::string> assignments;
};

// Adds the standard options to `desc`, storing into `out`.
void add_standard_options(boost::program_options::options_description& desc, StandardOptions& out);

// Parses argv with `desc`; on --help/--version prints and returns an exit
// code; otherwise loads --config then --set into `registry`, and on
// --print-config prints the effective settings and returns 0. Bad options or
// settings print a message to stderr and return 2. nullopt: go on.
std::optional<int> parse(int argc, const char* const* argv, const std::string& program,
                         const std::string& summary,
                         const boost::program_options::options_description& desc,
                         const StandardOptions& options, settings::Registry& registry,
                         boost::program_options::variables_map& vm,
                         const boost::program_options::positional_options_description* positional = nullptr);

}  // namespace percept::cli
