#pragma once
// Registry: every setting of a program, by dotted key ("log.level"), with its
// type, its default (the field's value when registered) and a line of help.
// Values come from a YAML file (nested maps) and from `key=value` overrides on
// the command line; to_yaml() prints the current values with their help and
// defaults, which is how each program's documented default config is made.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace YAML {
class Node;
}

namespace percept::settings {

// A bad file, key or value; the message names the file, line and key.
class SettingsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Registry {
 public:
  void add(std::string key, bool* field, std::string help);
  void add(std::string key, std::int64_t* field, std::string help);
  void add(std::string key, std::uint32_t* field, std::string help);
  void add(std::string key, double* field, std::string help);
  void add(std::string key, std::string* field, std::string help);
  // A string limited to `choices`.
  void add_choice(std::string key, std::string* field, std::vector<std::string> choices,
                  std::string help);

  void load_file(const std::string& path);
  void load_string(const std::string& yaml, const std::string& origin = "<string>");
  // "key=value"; the value is one scalar, as typed.
  void set(std::string_view assignment);

  std::string to_yaml() const;
  std::vector<std::string> keys() const;

 private:
  struct Entry {
    std::string key;
    std::string help;
    std::string type;
    std::string default_text;
    std::function<void(const YAML::Node&)> parse;  // throws on a bad value
    std::function<std::string()> show;             // YAML scalar text
  };
  template <class T>
  void add_typed(std::string key, T* field, std::string help, std::string type);
  Entry* find(std::string_view key);
  void apply(const std::string& key, const YAML::Node& node, const std::string& where);
  void load_node(const YAML::Node& node, const std::string& prefix, const std::string& origin);

  std::vector<Entry> entries_;
};

}  // namespace percept::settings
