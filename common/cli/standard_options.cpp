#include "cli/standard_options.hpp"

#include <iostream>

#include "version/version.hpp"

namespace percept::cli {

namespace po = boost::program_options;

void add_standard_options(po::options_description& desc, StandardOptions& out) {
  desc.add_options()
      ("help,h", "print this help and exit")
      ("version", "print the version and exit")
      ("config,c", po::value(&out.config_path)->value_name("FILE"),
       "YAML settings file; settings it leaves out keep their defaults")
      ("set,s", po::value(&out.assignments)->value_name("KEY=VALUE")->composing(),
       "override one setting, e.g. --set log.level=debug (repeatable; after --config)")
      ("print-config", "print every setting with its help and default, as YAML, and exit");
}

std::optional<int> parse(int argc, const char* const* argv, const std::string& program,
                         const std::string& summary, const po::options_description& desc,
                         const StandardOptions& options, settings::Registry& registry,
                         po::variables_map& vm, const po::positional_options_description* positional) {
  try {
    po::command_line_parser parser(argc, argv);
    parser.options(desc);
    if (positional) parser.positional(*positional);
    po::store(parser.run(), vm);
    if (vm.count("help")) {
      std::cout << "Usage: " << program << " [options]\n" << summary << "\n\n" << desc
                << "\nSettings (see --print-config for every one with its default) are read from\n"
                   "--config and then --set, in that order.\n";
      return 0;
    }
    if (vm.count("version")) {
      std::cout << program << " " << kVersion << "\n";
      return 0;
    }
    po::notify(vm);
    if (!options.config_path.empty()) registry.load_file(options.config_path);
    for (const auto& a : options.assignments) registry.set(a);
    if (vm.count("print-config")) {
      std::cout << "# " << program << " " << kVersion << " settings\n" << registry.to_yaml();
      return 0;
    }
  } catch (const po::error& e) {
    std::cerr << program << ": " << e.what() << " (try --help)\n";
    return 2;
  } catch (const settings::SettingsError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace percept::cli
