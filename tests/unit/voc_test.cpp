#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "vision/dataset/voc.hpp"

namespace percept::vision {
namespace {

namespace fs = std::filesystem;

class VocFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("percept-voc-" + std::to_string(::getpid()));
    fs::create_directories(root_ / "Annotations");
    fs::create_directories(root_ / "JPEGImages");
  }
  void TearDown() override { fs::remove_all(root_); }
  void write(const std::string& name, const std::string& xml) { std::ofstream(root_ / "Annotations" / name) << xml; }
  fs::path root_;
};

TEST_F(VocFolder, ReadsBoxesZeroBasedWithFlags) {
  write("a.xml",
        "<annotation><folder>JPEGImages</folder><filename>a.png</filename>"
        "<size><width>640</width><height>480</height><depth>3</depth></size>"
        "<object><name>ball</name><difficult>0</difficult><bndbox><xmin>11</xmin><ymin>21</ymin>"
        "<xmax>30</xmax><ymax>40</ymax></bndbox></object>"
        "<object><name>opponent</name><truncated>1</truncated><difficult>1</difficult><bndbox><xmin>1</xmin>"
        "<ymin>1</ymin><xmax>1</xmax><ymax>2</ymax></bndbox></object></annotation>");
  const auto v = read_voc(root_.string());
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].size, cv::Size(640, 480));
  EXPECT_EQ(v[0].image_path, (root_ / "JPEGImages" / "a.png").string());
  ASSERT_EQ(v[0].objects.size(), 2u);
  EXPECT_EQ(v[0].objects[0].name, "ball");
  EXPECT_EQ(v[0].objects[0].box, cv::Rect(10, 20, 20, 20));
  EXPECT_FALSE(v[0].objects[0].difficult);
  EXPECT_TRUE(v[0].objects[1].difficult);
  EXPECT_TRUE(v[0].objects[1].truncated);
  EXPECT_EQ(v[0].objects[1].box, cv::Rect(0, 0, 1, 2));
  EXPECT_EQ(v[0].objects[1].marker_px, -1) << "not counted";
}

TEST_F(VocFolder, TheTeamIsVisibleWhereTheMarkerShows) {
  const auto robot = [](const std::string& extra) {
    return "<object><name>opponent</name>" + extra + "<bndbox><xmin>1</xmin><ymin>1</ymin><xmax>9</xmax><ymax>9</ymax></bndbox></object>";
  };
  write("a.xml", "<annotation><filename>a.png</filename>" + robot("<team>blue</team><marker_px>0</marker_px>") +
                     robot("<team>blue</team><marker_px>" + std::to_string(kMinMarkerPixels) + "</marker_px>") +
                     robot("<team>blue</team>") + robot("") + "</annotation>");
  const auto v = read_voc(root_.string());
  ASSERT_EQ(v.at(0).objects.size(), 4u);
  EXPECT_EQ(v[0].objects[0].marker_px, 0);
  EXPECT_FALSE(team_visible(v[0].objects[0]));
  EXPECT_TRUE(team_visible(v[0].objects[1]));
  EXPECT_TRUE(team_visible(v[0].objects[2])) << "a labelled team without a pixel count is taken as seen";
  EXPECT_FALSE(team_visible(v[0].objects[3])) << "no team";
  write("a.xml", "<annotation><filename>a.png</filename>" + robot("<team>blue</team><marker_px>many</marker_px>") + "</annotation>");
  try {
    read_voc(root_.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("marker_px"), std::string::npos) << e.what();
  }
}

TEST_F(VocFolder, ErrorsNameTheFile) {
  write("bad.xml", "<annotation><filename>b.png</filename><object><name>ball</name></object></annotation>");
  try {
    read_voc(root_.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.xml"), std::string::npos) << e.what();
  }
  write("bad.xml", "<annotation><filename>b.png</filename");
  EXPECT_THROW(read_voc(root_.string()), std::runtime_error);
  EXPECT_THROW(read_voc((root_ / "nothing").string()), std::runtime_error);
}

}  // namespace
}  // namespace percept::vision
