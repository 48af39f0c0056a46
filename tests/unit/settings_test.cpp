#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "perceptd/config.hpp"
#include "settings/list.hpp"
#include "settings/registry.hpp"

namespace percept::settings {
namespace {

struct Sample {
  bool flag = true;
  std::int64_t offset = -5;
  std::uint32_t count = 3;
  double rate_hz = 50.0;
  std::string name = "robot";
  std::string mode = "fast";

  void register_all(Registry& r) {
    r.add("link.flag", &flag, "a flag");
    r.add("link.offset", &offset, "an offset");
    r.add("count", &count, "a count");
    r.add("link.rate.hz", &rate_hz, "a rate");
    r.add("name", &name, "a name");
    r.add_choice("mode", &mode, {"fast", "slow"}, "a mode");
  }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SettingsError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Settings, YamlOverridesOnlyWhatItNames) {
  Sample s;
  Registry r;
  s.register_all(r);
  r.load_string("link:\n  offset: 12\n  rate:\n    hz: 12.5\nmode: slow\n");
  EXPECT_EQ(s.offset, 12);
  EXPECT_DOUBLE_EQ(s.rate_hz, 12.5);
  EXPECT_EQ(s.mode, "slow");
  EXPECT_TRUE(s.flag);
  EXPECT_EQ(s.count, 3u);
  r.load_string("");  // empty: nothing changes
  EXPECT_EQ(s.offset, 12);
}

TEST(Settings, CommandLineAssignments) {
  Sample s;
  Registry r;
  s.register_all(r);
  r.set("link.flag=false");
  r.set("name=two words");
  r.set("count=7");
  EXPECT_FALSE(s.flag);
  EXPECT_EQ(s.name, "two words");
  EXPECT_EQ(s.count, 7u);
  EXPECT_NE(error_of([&] { r.set("count"); }).find("KEY=VALUE"), std::string::npos);
}

TEST(Settings, ErrorsNameTheFileLineAndKey) {
  Sample s;
  Registry r;
  s.register_all(r);
  const auto unknown = error_of([&] { r.load_string("count: 1\nlink:\n  flagg: true\n", "x.yaml"); });
  EXPECT_NE(unknown.find("x.yaml:3"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("link.flagg"), std::string::npos) << unknown;
  const auto bad = error_of([&] { r.load_string("count: many\n", "y.yaml"); });
  EXPECT_NE(bad.find("y.yaml:1"), std::string::npos) << bad;
  EXPECT_NE(bad.find("'count'"), std::string::npos) << bad;
  EXPECT_NE(error_of([&] { r.load_string("count: -1\n"); }), "no error");
  EXPECT_NE(error_of([&] { r.load_string("count: 99999999999\n"); }), "no error");
  EXPECT_NE(error_of([&] { r.load_string("mode: medium\n"); }).find("fast|slow"), std::string::npos);
  EXPECT_NE(error_of([&] { r.load_string("name: [a, b]\n"); }), "no error");
  EXPECT_NE(error_of([&] { r.load_string("- a\n- b\n"); }), "no error");
  EXPECT_NE(error_of([&] { r.load_string("? [x, y]\n: 3\n", "k.yaml"); }).find("k.yaml"), std::string::npos)
      << "a key that is a list";
  EXPECT_NE(error_of([&] { r.load_string("a: [unclosed\n"); }).find("not valid YAML"), std::string::npos);
  EXPECT_NE(error_of([&] { r.load_file("/nonexistent/percept.yaml"); }).find("cannot open"),
            std::string::npos);
}

TEST(Settings, PrintedYamlLoadsBackToTheSameValues) {
  Sample a;
  Registry ra;
  a.register_all(ra);
  ra.set("link.offset=42");
  ra.set("name=with: colon");
  ra.set("link.rate.hz=0.1");
  const std::string yaml = ra.to_yaml();
  EXPECT_NE(yaml.find("# an offset [integer, default -5]"), std::string::npos) << yaml;

  Sample b;
  Registry rb;
  b.register_all(rb);
  rb.load_string(yaml);
  EXPECT_EQ(b.offset, 42);
  EXPECT_EQ(b.name, "with: colon");
  EXPECT_DOUBLE_EQ(b.rate_hz, 0.1);
  EXPECT_EQ(rb.to_yaml(), yaml);
}

TEST(Settings, ShippedPerceptdConfigIsTheDocumentedDefault) {
  perceptd::Config config;
  Registry r;
  config.register_all(r);
  std::ifstream in(PERCEPT_SOURCE_DIR "/server/perceptd/perceptd.yaml");
  ASSERT_TRUE(in) << "server/perceptd/perceptd.yaml is missing";
  std::stringstream ss;
  ss << in.rdbuf();
  std::string shipped = ss.str();
  // The file starts with one comment line naming program and version.
  ASSERT_EQ(shipped.rfind("# perceptd ", 0), 0u);
  shipped.erase(0, shipped.find('\n') + 1);
  EXPECT_EQ(shipped, r.to_yaml())
      << "regenerate it: perceptd --print-config > server/perceptd/perceptd.yaml";
}

TEST(SplitList, SplitsAtCommasAndDropsEmptyItems) {
  EXPECT_EQ(split_list("ball,robot,goal"), (std::vector<std::string>{"ball", "robot", "goal"}));
  EXPECT_EQ(split_list(",ball,,robot,"), (std::vector<std::string>{"ball", "robot"}));
  EXPECT_TRUE(split_list("").empty());
}

}  // namespace
}  // namespace percept::settings
