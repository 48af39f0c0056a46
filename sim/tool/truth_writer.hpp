#pragma once
// Writing labelled images: PASCAL VOC annotations (so real images can be
// brought the same way) and a JSON-lines manifest with the ground truth VOC
// has no place for.

#include <filesystem>
#include <string>

#include "render/renderer.hpp"

namespace percept::sim {

std::string kind_name(Kind k);
std::string team_name(Team t);

// Objects at least half visible and at least 8 px tall are the ones a
// detector must find; the rest are marked difficult.
bool must_find(const ObjectTruth& t);

std::string voc_xml(const std::string& folder, const std::string& filename, const RenderedFrame& f);
// One JSON object (one line): image, lux, seed, poses, IR and every object.
std::string manifest_line(const std::string& image, double lux, std::uint64_t seed, const World& w,
                          const RenderedFrame& f);

}  // namespace percept::sim
