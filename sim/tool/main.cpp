// percept-sim: labelled images from the simulated world.
//   percept-sim dataset --out DIR [--count N] [--lux 570,660,...] [--goal-views P]
//   percept-sim calibration-map --out DIR [--tilts 20,35,50,65] [--no-images]
//   percept-sim video --out DIR|FILE.avi [--scenario FILE] [--fps F] [--duration S]
//   percept-sim frame --out FILE.png [--lux L] [--random]
//   percept-sim clear-floor --out DIR [--tilts ...] [--count N] [--lux ...] [--sequence ramp|step]

#include <iostream>
#include <sstream>

#include "cli/standard_options.hpp"
#include "tool/commands.hpp"

namespace po = boost::program_options;

namespace {

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::stod(item));
  if (out.empty()) throw std::invalid_argument("empty list");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace percept::sim;
  SimSettings settings;
  percept::settings::Registry registry;
  settings.register_all(registry);
  CommandOptions o;
  std::string command, lux = "570,660,780,800,920,970", tilts = "20,35,50,65";
  percept::cli::StandardOptions standard;
  po::options_description desc("Options");
  percept::cli::add_standard_options(desc, standard);
  desc.add_options()
      ("command", po::value(&command), "dataset | calibration-map | video | frame | clear-floor")
      ("out,o", po::value(&o.out)->value_name("PATH"), "output folder (video: or a file ending in .avi)")
      ("count", po::value(&o.count)->default_value(600), "dataset: number of images; clear-floor: images per tilt")
      ("lux", po::value(&lux)->default_value(lux), "dataset: illumination levels, cycled")
      ("goal-views", po::value(&o.goal_views)->default_value(0.0),
       "dataset: share 0..1 of images whose camera faces a goal (0: goals only where the random pose shows them)")
      ("tilts", po::value(&tilts)->default_value(tilts), "calibration-map, clear-floor: head tilts in degrees")
      ("sequence", po::value(&o.sequence)->value_name("ramp|step"),
       "clear-floor: one view per tilt whose light goes from the first --lux to the last, slowly or in one step")
      ("no-images", "calibration-map: the tables only")
      ("random", "frame: the random world of --set seed=N instead of the demo world")
      ("scenario", po::value(&o.scenario)->value_name("FILE"), "video: scenario YAML (default: the built-in one)")
      ("fps", po::value(&o.fps)->default_value(30.0), "video: frames per second")
      ("duration", po::value(&o.duration_s)->default_value(0.0), "video: seconds; 0: the scenario's");
  po::variables_map vm;
  // The command is the first positional argument.
  po::positional_options_description pos;
  pos.add("command", 1);
  if (auto code = percept::cli::parse(argc, argv, "percept-sim",
                                      "Renders the simulated world: a labelled dataset (PASCAL VOC + manifest),\n"
                                      "the paper's calibration map, a scenario as a video, one frame, or\n"
                                      "images of clear floor for the free-space floor model.\n"
                                      "Usage: percept-sim COMMAND --out PATH [options]",
                                      desc, standard, registry, vm, &pos)) {
    return *code;
  }
  try {
    o.lux = parse_list(lux);
    o.tilts = parse_list(tilts);
    o.images = !vm.count("no-images");
    o.random = vm.count("random") > 0;
    if (o.out.empty()) throw std::invalid_argument("--out is required");
    if (!(o.goal_views >= 0 && o.goal_views <= 1)) throw std::invalid_argument("--goal-views must be 0..1");
    if (command == "dataset") return run_dataset(settings, o);
    if (command == "calibration-map") return run_calibration_map(settings, o);
    if (command == "video") return run_video(settings, o);
    if (command == "frame") return run_frame(settings, o);
    if (command == "clear-floor") return run_clear_floor(settings, o);
    std::cerr << "percept-sim: unknown command '" << command << "' (dataset | calibration-map | video | frame | clear-floor)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "percept-sim: " << e.what() << "\n";
    return 1;
  }
}
