// Fuzzes the settings loader (config files): any input either loads or
// fails with a SettingsError that names the problem; nothing else escapes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "settings/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bool flag = false;
  std::int64_t i64 = 0;
  std::uint32_t u32 = 0;
  double d = 0;
  std::string s, choice = "a";
  percept::settings::Registry r;
  r.add("a.flag", &flag, "");
  r.add("a.b.i64", &i64, "");
  r.add("u32", &u32, "");
  r.add("d", &d, "");
  r.add("s", &s, "");
  r.add_choice("c", &choice, {"a", "b"}, "");
  try {
    r.load_string(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const percept::settings::SettingsError& e) {
    if (std::string(e.what()).find("fuzz.yaml") == std::string::npos) std::abort();  // must name the file
  }
  return 0;
}
