#pragma once
// Where a percept program finds what it ships with (models, the firmware
// ELF, percept-avrsim), wherever it is started from: installed, relative to
// its own file (/proc/self/exe: <prefix>/bin -> <prefix>/share/percept);
// in the build tree, the source tree's files.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace percept::locate {

// The running program's file; nullopt if /proc/self/exe cannot be read.
std::optional<std::filesystem::path> self_exe();

// <prefix>/share/percept for the prefix the running program is installed
// in (whether or not it exists).
std::optional<std::filesystem::path> installed_data_dir();

// The source tree, for a program run from the build tree it was built in;
// nullopt for any other (an installed one).
std::optional<std::filesystem::path> source_tree();

// The running program's folder / `name`.
std::optional<std::filesystem::path> beside_self(const std::string& name);

// The first candidate that exists (a folder when `folder`, else a file),
// and every one tried, for the message when none does.
struct Lookup {
  std::optional<std::filesystem::path> found;
  std::vector<std::filesystem::path> tried;

  // "a, b, c": the places tried.
  std::string tried_list() const;
};
Lookup first_existing(const std::vector<std::filesystem::path>& candidates, bool folder);

// A data folder or file named by `configured`: as given when absolute;
// when relative, the working folder's, else the installed data dir's
// (<prefix>/share/percept/<configured>), else the source tree's (build-tree
// programs only).
Lookup find_data(const std::filesystem::path& configured, bool folder);

}  // namespace percept::locate
