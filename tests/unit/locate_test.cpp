// locate: a relative data path is the working folder's when it is there,
// else (for this build-tree program) the source tree's; an absolute one is
// taken as it is; a miss names every place tried.
#include "locate/locate.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace percept::locate {
namespace {

namespace fs = std::filesystem;

// Runs in a fresh empty folder, and goes back where it was after.
class InFreshFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    before_ = fs::current_path();
    dir_ = fs::temp_directory_path() / ("percept-locate-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(before_);
    fs::remove_all(dir_);
  }
  fs::path before_, dir_;
};

TEST_F(InFreshFolder, TheWorkingFoldersCopyComesFirst) {
  fs::create_directories(dir_ / "models");
  const auto l = find_data("models", true);
  ASSERT_TRUE(l.found);
  EXPECT_EQ(*l.found, dir_ / "models");
}

TEST_F(InFreshFolder, ABuildTreeProgramFallsBackOnTheSourceTree) {
  ASSERT_EQ(source_tree(), fs::path(PERCEPT_SOURCE_DIR));
  const auto l = find_data("models", true);
  ASSERT_TRUE(l.found);
  EXPECT_EQ(*l.found, fs::path(PERCEPT_SOURCE_DIR) / "models");
  EXPECT_EQ(l.tried.front(), dir_ / "models");
}

TEST_F(InFreshFolder, AMissNamesEveryPlaceTried) {
  const auto l = find_data("no-such-models", true);
  EXPECT_FALSE(l.found);
  ASSERT_EQ(l.tried.size(), 3u);  // the working folder, the installed data folder, the source tree
  EXPECT_NE(l.tried_list().find((dir_ / "no-such-models").string()), std::string::npos);
  EXPECT_NE(l.tried_list().find((*installed_data_dir() / "no-such-models").string()), std::string::npos);
}

TEST_F(InFreshFolder, AFileIsNotAFolder) {
  { std::ofstream(dir_ / "models") << "not a folder"; }
  const auto l = find_data(dir_ / "models", true);
  EXPECT_FALSE(l.found);
  EXPECT_TRUE(find_data(dir_ / "models", false).found);
}

TEST(Locate, TheInstalledDataFolderIsBesideTheProgramsFolder) {
  const auto exe = self_exe();
  ASSERT_TRUE(exe);
  const auto data = installed_data_dir();
  ASSERT_TRUE(data);
  EXPECT_EQ(*data, (exe->parent_path() / ".." / "share" / "percept").lexically_normal());
}

}  // namespace
}  // namespace percept::locate
