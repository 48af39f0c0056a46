#include "frame_text/names.hpp"

#include <array>
#include <utility>

#include "frame_text/frame_text.hpp"

namespace percept::frame_text {
namespace {

constexpr std::array<std::pair<v1::ObjectKind, std::string_view>, 6> kKinds{{
    {v1::OBJECT_KIND_UNSPECIFIED, "unknown"},
    {v1::BALL, "ball"},
    {v1::TEAMMATE, "teammate"},
    {v1::OPPONENT, "opponent"},
    {v1::GOAL, "goal"},
    {v1::OBSTACLE, "obstacle"},
}};

constexpr std::array<std::pair<v1::Source, std::string_view>, 4> kSources{{
    {v1::SOURCE_UNSPECIFIED, "unknown"},
    {v1::CAMERA, "camera"},
    {v1::IR, "ir"},
    {v1::FUSED, "fused"},
}};

template <class Table, class Enum>
std::string_view name_of(const Table& table, Enum value) {
  for (const auto& [v, name] : table) {
    if (v == value) return name;
  }
  return table.front().second;
}

template <class Table>
auto value_of(const Table& table, std::string_view name) {
  for (const auto& [v, n] : table) {
    if (n == name) return v;
  }
  return table.front().first;
}

}  // namespace

std::string_view kind_name(v1::ObjectKind kind) { return name_of(kKinds, kind); }
v1::ObjectKind kind_from_name(std::string_view name) { return value_of(kKinds, name); }
std::string_view source_name(v1::Source source) { return name_of(kSources, source); }
v1::Source source_from_name(std::string_view name) { return value_of(kSources, name); }

std::optional<Dialect> dialect_from_name(std::string_view name) {
  if (name == "grouped") return Dialect::kGrouped;
  if (name == "literal") return Dialect::kLiteral;
  return std::nullopt;
}

std::string_view dialect_name(Dialect dialect) {
  return dialect == Dialect::kGrouped ? "grouped" : "literal";
}

}  // namespace percept::frame_text
