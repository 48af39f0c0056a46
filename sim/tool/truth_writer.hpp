#pragma once
// Writing labelled images: PASCAL VOC annotations (so real images can be
// brought the same way) and a JSON-lines manifest with the ground truth VOC
// has no place for.

#include <filesystem>
#include <string>

#include "render/floor_truth.hpp"
#include "render/renderer.hpp"

namespace percept::sim {

std::string kind_name(Kind k);
std::string team_name(Team t);

// Objects at least half visible and at least 8 px tall are the ones a
// detector must find; the rest are marked difficult.
bool must_find(const ObjectTruth& t);

std::string voc_xml(const std::string& folder, const std::string& filename, const RenderedFrame& f);
// One JSON object (one line): image, lux, seed, poses, IR and every object.
// With `floor`: also the free-space truth per grid cell ("free_space": rows,
// cols, each cell's clear share and "footprint" as a digit per cell).
std::string manifest_line(const std::string& image, double lux, std::uint64_t seed, const World& w,
                          const RenderedFrame& f, const FloorCellTruth* floor = nullptr);

}  // namespace percept::sim
