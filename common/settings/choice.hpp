#pragma once
// One of a fixed set of names mapped to its value ("sphere" -> a shape),
// for settings and manifest keys that take a word.

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>

namespace percept::settings {

// The value of `name` in `choices`; anything else throws
// std::invalid_argument "unknown <what> '<name>' (a | b | ...)".
template <typename T>
T parse_choice(const std::string& name, std::initializer_list<std::pair<const char*, T>> choices, const std::string& what) {
  std::string known;
  for (const auto& [n, value] : choices) {
    if (name == n) return value;
    known += (known.empty() ? "" : " | ") + std::string(n);
  }
  throw std::invalid_argument("unknown " + what + " '" + name + "' (" + known + ")");
}

}  // namespace percept::settings
