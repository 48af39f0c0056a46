#include "settings/registry.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace percept::settings {
namespace {

template <class T>
std::string scalar_text(const T& v) {
  YAML::Emitter e;
  if constexpr (std::is_same_v<T, bool>) {
    e << YAML::TrueFalseBool << v;
  } else if constexpr (std::is_same_v<T, double>) {
    e.SetDoublePrecision(15);
    e << v;
  } else {
    e << v;
  }
  return e.c_str();
}

std::string where_of(const YAML::Node& node, const std::string& origin) {
  const auto mark = node.Mark();
  if (mark.line < 0) return origin;
  return origin + ":" + std::to_string(mark.line + 1);
}

}  // namespace

template <class T>
void Registry::add_typed(std::string key, T* field, std::string help, std::string type) {
  if (find(key)) throw std::logic_error("setting registered twice: " + key);
  Entry e;
  e.key = std::move(key);
  e.help = std::move(help);
  e.type = type;
  e.default_text = scalar_text(*field);
  e.parse = [field, type](const YAML::Node& node) {
    if (!node.IsScalar()) throw SettingsError("expects a " + type + ", not a list or map");
    try {
      *field = node.as<T>();
    } catch (const YAML::BadConversion&) {
      throw SettingsError("expects a " + type + ", got '" + node.Scalar() + "'");
    }
  };
  e.show = [field] { return scalar_text(*field); };
  entries_.push_back(std::move(e));
}

void Registry::add(std::string key, bool* f, std::string help) { add_typed(std::move(key), f, std::move(help), "boolean"); }
void Registry::add(std::string key, std::int64_t* f, std::string help) { add_typed(std::move(key), f, std::move(help), "integer"); }
void Registry::add(std::string key, std::uint32_t* f, std::string help) { add_typed(std::move(key), f, std::move(help), "non-negative integer"); }
void Registry::add(std::string key, double* f, std::string help) { add_typed(std::move(key), f, std::move(help), "number"); }
void Registry::add(std::string key, std::string* f, std::string help) { add_typed(std::move(key), f, std::move(help), "string"); }

void Registry::add_choice(std::string key, std::string* field, std::vector<std::string> choices,
                          std::string help) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
  add_typed(std::move(key), field, help + " (" + list + ")", "string");
  auto& e = entries_.back();
  e.parse = [field, choices, list](const YAML::Node& node) {
    const std::string v = node.IsScalar() ? node.Scalar() : "";
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
      throw SettingsError("must be one of " + list + ", got '" + v + "'");
    }
    *field = v;
  };
}

Registry::Entry* Registry::find(std::string_view key) {
  for (auto& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

void Registry::apply(const std::string& key, const YAML::Node& node, const std::string& where) {
  Entry* e = find(key);
  if (!e) throw SettingsError(where + ": unknown setting '" + key + "' (see --print-config for all)");
  try {
    e->parse(node);
  } catch (const SettingsError& err) {
    throw SettingsError(where + ": setting '" + key + "' " + err.what());
  }
}

void Registry::load_node(const YAML::Node& node, const std::string& prefix, const std::string& origin) {
  for (const auto& kv : node) {
    const std::string name = kv.first.as<std::string>();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (kv.second.IsMap()) {
      load_node(kv.second, key, origin);
    } else {
      apply(key, kv.second, where_of(kv.first, origin));
    }
  }
}

void Registry::load_string(const std::string& yaml, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw SettingsError(origin + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (root.IsNull()) return;  // empty file: all defaults
  if (!root.IsMap()) throw SettingsError(origin + ": expected a map of settings at the top level");
  try {
    load_node(root, "", origin);
  } catch (const YAML::Exception& e) {  // e.g. a key that is itself a list or a map
    throw SettingsError(origin + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

void Registry::load_file(const std::string& path) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SettingsError(path + ": cannot open the config file");
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  load_string(text, path);
}

void Registry::set(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw SettingsError("--set expects KEY=VALUE, got '" + std::string(assignment) + "'");
  }
  const std::string key(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  // The value is taken as one scalar, exactly as typed (no YAML parsing, so
  // "a: b" or "[x]" stay strings).
  apply(key, YAML::Node(value), "--set " + key);
}

std::vector<std::string> Registry::keys() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.key);
  return out;
}

std::string Registry::to_yaml() const {
  // Group keys by their dotted path, keeping first-registration order.
  struct Group {
    std::vector<std::pair<std::string, const Entry*>> leaves;  // in order, mixed with groups
    std::vector<std::string> order;
    std::map<std::string, Group> groups;
  };
  Group root;
  for (const auto& e : entries_) {
    Group* g = &root;
    std::string_view rest = e.key;
    for (auto dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      const std::string part(rest.substr(0, dot));
      if (!g->groups.count(part)) g->order.push_back("g:" + part);
      g = &g->groups[part];
      rest.remove_prefix(dot + 1);
    }
    g->order.push_back("l:" + std::string(rest));
    g->leaves.emplace_back(std::string(rest), &e);
  }
  std::ostringstream out;
  const std::function<void(const Group&, int)> emit = [&](const Group& g, int depth) {
    const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
    for (const auto& item : g.order) {
      const std::string name = item.substr(2);
      if (item[0] == 'g') {
        out << indent << name << ":\n";
        emit(g.groups.at(name), depth + 1);
        continue;
      }
      const auto it = std::find_if(g.leaves.begin(), g.leaves.end(),
                                   [&](const auto& l) { return l.first == name; });
      const Entry& e = *it->second;
      out << indent << "# " << e.help << " [" << e.type << ", default " << e.default_text << "]\n";
      out << indent << name << ": " << e.show() << "\n";
    }
  };
  emit(root, 0);
  return out.str();
}

}  // namespace percept::settings
