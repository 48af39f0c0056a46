#pragma once
// The team view as text for a person (a short table, a block of lines per
// view) or as one JSON object a line for tools (clients/README.md).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "team/team_view.hpp"

namespace percept::team {

enum class ViewFormat { kTable, kJson };

std::optional<ViewFormat> view_format_from_name(std::string_view name);  // table | json

// The view numbered `number` (1, 2, ...); the table ends in a blank line,
// the JSON object in none.
std::string format_view(const TeamView& view, std::uint64_t number, ViewFormat format);

}  // namespace percept::team
