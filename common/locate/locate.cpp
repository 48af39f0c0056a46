#include "locate/locate.hpp"

#include <system_error>

namespace percept::locate {

namespace fs = std::filesystem;

std::optional<fs::path> self_exe() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec || p.empty()) return std::nullopt;
  return p;
}

std::optional<fs::path> installed_data_dir() {
  const auto exe = self_exe();
  if (!exe) return std::nullopt;
  return (exe->parent_path() / PERCEPT_BIN_TO_DATA).lexically_normal();
}

std::optional<fs::path> source_tree() {
  const auto exe = self_exe();
  if (!exe) return std::nullopt;
  // A program under the build folder is a build-tree one (/proc/self/exe has
  // no symlinks: neither may the folder compared with it).
  std::error_code ec;
  const fs::path build = fs::weakly_canonical(PERCEPT_BUILD_TREE, ec);
  if (ec) return std::nullopt;
  const fs::path rel = exe->lexically_relative(build);
  if (rel.empty() || *rel.begin() == "..") return std::nullopt;
  return fs::path(PERCEPT_SOURCE_TREE);
}

std::optional<fs::path> beside_self(const std::string& name) {
  const auto exe = self_exe();
  if (!exe) return std::nullopt;
  return exe->parent_path() / name;
}

std::string Lookup::tried_list() const {
  std::string s;
  for (const auto& p : tried) {
    if (!s.empty()) s += ", ";
    s += p.string();
  }
  return s;
}

Lookup first_existing(const std::vector<fs::path>& candidates, bool folder) {
  Lookup l;
  for (const auto& c : candidates) {
    l.tried.push_back(c);
    std::error_code ec;
    if (folder ? fs::is_directory(c, ec) : fs::is_regular_file(c, ec)) {
      l.found = c;
      break;
    }
  }
  return l;
}

Lookup find_data(const fs::path& configured, bool folder) {
  if (configured.is_absolute()) return first_existing({configured}, folder);
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  candidates.push_back(ec ? configured : cwd / configured);
  if (const auto data = installed_data_dir()) candidates.push_back(*data / configured);
  if (const auto src = source_tree()) candidates.push_back(*src / configured);
  return first_existing(candidates, folder);
}

}  // namespace percept::locate
