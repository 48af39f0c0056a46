#include "calibration/placement.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace percept::calibration {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

class Row {
 public:
  Row(const std::map<std::string, std::size_t>& columns, std::vector<std::string> cells, std::string where)
      : columns_(columns), cells_(std::move(cells)), where_(std::move(where)) {}

  std::optional<double> number(const std::string& name) const {
    const auto c = columns_.find(name);
    if (c == columns_.end() || c->second >= cells_.size() || cells_[c->second].empty()) return std::nullopt;
    const std::string& text = cells_[c->second];
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !std::isfinite(v)) throw std::runtime_error(where_ + ": " + name + " '" + text + "' is not a number");
    return v;
  }
  double required(const std::string& name) const {
    const auto v = number(name);
    if (!v) throw std::runtime_error(where_ + ": no " + name);
    return *v;
  }
  std::string text(const std::string& name) const {
    const auto c = columns_.find(name);
    return c == columns_.end() || c->second >= cells_.size() ? "" : cells_[c->second];
  }
  const std::string& where() const { return where_; }

 private:
  const std::map<std::string, std::size_t>& columns_;
  std::vector<std::string> cells_;
  std::string where_;
};

Placement placement_of(const Row& r) {
  Placement p;
  p.seen.tilt_deg = r.required("tilt_deg");
  p.seen.pan_deg = r.number("pan_deg").value_or(0.0);
  p.truth = {r.required("angle_deg"), r.required("dist_cm")};
  p.seen.box = {r.required("box_x_px"), r.required("box_y_px"), r.required("box_w_px"), r.required("box_h_px")};
  if (!(p.seen.box.width > 0 && p.seen.box.height > 0)) throw std::runtime_error(r.where() + ": the box is empty");
  if (!(p.truth.range_cm > 0)) throw std::runtime_error(r.where() + ": dist_cm must be positive");
  p.seen.centroid = {r.number("centroid_x_px").value_or(p.seen.box.x + p.seen.box.width / 2),
                     r.number("centroid_y_px").value_or(p.seen.box.y + p.seen.box.height / 2)};
  p.image = r.text("image");
  return p;
}

}  // namespace

std::vector<Placement> parse_placements(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(origin + ": empty (a header line is required)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::map<std::string, std::size_t> columns;
  const auto names = split(line);
  for (std::size_t i = 0; i < names.size(); ++i) columns[names[i]] = i;
  std::vector<Placement> out;
  for (int n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    out.push_back(placement_of(Row(columns, split(line), origin + ":" + std::to_string(n))));
  }
  return out;
}

std::vector<Placement> read_placements(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream all;
  all << in.rdbuf();
  return parse_placements(all.str(), path);
}

}  // namespace percept::calibration
