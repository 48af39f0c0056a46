#include "avrsim/ir_scenario.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace percept::sim {

IrScenario::IrScenario(double cm) {
  Key k{0, {}};
  k.d.fill(cm);
  keys_.push_back(k);
}

IrScenario IrScenario::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the scenario");
  IrScenario s;
  s.keys_.clear();
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    double t = 0;
    if (!(ls >> t)) continue;  // blank or comment
    Key k{static_cast<std::int64_t>(t * 1e6), {}};
    for (auto& d : k.d) {
      if (!(ls >> d) || d < 0) {
        throw std::runtime_error(path + ":" + std::to_string(n) + ": expected `t_s d1 d2 d3 d4 d5` (cm >= 0)");
      }
    }
    if (!s.keys_.empty() && k.t_us < s.keys_.back().t_us) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": keyframes must be in time order");
    }
    s.keys_.push_back(k);
  }
  if (s.keys_.empty()) throw std::runtime_error(path + ": no keyframes");
  return s;
}

IrScenario::Distances IrScenario::at(std::int64_t t) const {
  Distances d = keys_.back().d;
  if (t <= keys_.front().t_us) {
    d = keys_.front().d;
  } else {
    for (std::size_t i = 1; i < keys_.size(); ++i) {
      if (t < keys_[i].t_us) {
        const auto& a = keys_[i - 1];
        const auto& b = keys_[i];
        const double f = static_cast<double>(t - a.t_us) / static_cast<double>(b.t_us - a.t_us);
        for (int s = 0; s < kSensors; ++s) d[s] = a.d[s] + f * (b.d[s] - a.d[s]);
        break;
      }
    }
  }
  for (int s = 0; s < kSensors; ++s) {
    if (overridden_[s]) d[s] = override_[s];
  }
  return d;
}

void IrScenario::override_sensor(int index, double cm) {
  override_.at(static_cast<std::size_t>(index)) = cm;
  overridden_.at(static_cast<std::size_t>(index)) = true;
}

}  // namespace percept::sim
