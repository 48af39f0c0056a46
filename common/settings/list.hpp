#pragma once
// List-valued settings and options ("ball,robot,goal"): split at commas,
// empty items dropped (a trailing or doubled comma means nothing).

#include <string>
#include <vector>

namespace percept::settings {

std::vector<std::string> split_list(const std::string& comma_separated);

}  // namespace percept::settings
