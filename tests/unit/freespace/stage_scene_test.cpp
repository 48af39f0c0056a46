// The free-space stage on rendered scenes built for the test: a floor model
// captured by the stage itself from clear floor, then the same floor clear,
// with a ball and a robot on it, and under light that changes slowly or at once.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "freespace/free_space_stage.hpp"
#include "render/floor_truth.hpp"
#include "render/renderer.hpp"
#include "world/world_generator.hpp"

namespace percept::freespace {
namespace {

constexpr double kTilt = 36;

// Small images: the suite renders some 60 frames, and a sanitizer makes
// rendering ten to a hundred times slower.
camera::Intrinsics small() { return camera::Intrinsics{}.resized(320, 240); }

pipeline::FrameContext frame_of(const sim::RenderedFrame& f) {
  pipeline::FrameContext ctx;
  ctx.camera.image = f.image;
  ctx.head = pipeline::HeadPoseDeg{f.pan_deg, f.tilt_deg};
  return ctx;
}

class FreeSpaceScenes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    renderer_ = new sim::Renderer(small(), camera::HeadGeometry{}, sim::FieldSpec{});
    FreeSpaceConfig config;
    config.capture_frames = 6;
    config.lighting.relock_frames = 10;
    stage_ = new FreeSpaceStage(config, FloorModel{}, small(), camera::HeadGeometry{}, "");
    stage_->request_capture();
    for (std::uint64_t i = 0; i < config.capture_frames; ++i) {
      auto ctx = frame_of(renderer_->render(sim::clear_floor_world(100 + i, kTilt), {}, i));
      stage_->process(ctx);
    }
  }
  static void TearDownTestSuite() {
    delete stage_;
    delete renderer_;
  }
  void SetUp() override { stage_->reset(); }

  static std::string cells_of(const sim::World& w, sim::RenderOptions light = {}) {
    auto ctx = frame_of(renderer_->render(w, light, 5));
    stage_->process(ctx);
    return ctx.out.free_space().cells();
  }

  static sim::Renderer* renderer_;
  static FreeSpaceStage* stage_;
};

sim::Renderer* FreeSpaceScenes::renderer_ = nullptr;
FreeSpaceStage* FreeSpaceScenes::stage_ = nullptr;

TEST_F(FreeSpaceScenes, TheStageCapturedOneBankAtTheHeadsTilt) {
  EXPECT_EQ(stage_->figures().captures, 1u);
  ASSERT_EQ(stage_->model().banks.size(), 1u);
  EXPECT_EQ(stage_->model().banks[0].tilt_deg, kTilt);
}

TEST_F(FreeSpaceScenes, ClearFloorElsewhereIsFree) {
  const std::string cells = cells_of(sim::clear_floor_world(7, kTilt));
  ASSERT_EQ(cells.size(), 56u);
  int free = 0, evaluated = 0;
  for (char c : cells) {
    free += c == 1;
    evaluated += c != 2;
  }
  EXPECT_GE(evaluated, 48);
  EXPECT_GE(free, evaluated - 2);
}

TEST_F(FreeSpaceScenes, CellsUnderABallAndARobotAreOccupied) {
  sim::World w = sim::clear_floor_world(7, kTilt);
  const double h = w.self.pose.heading_deg * M_PI / 180;
  const Eigen::Vector2d ahead(std::cos(h), std::sin(h)), left(-std::sin(h), std::cos(h));
  const Eigen::Vector2d at(w.self.pose.x_cm, w.self.pose.y_cm);
  w.ball.pos_cm = at + 70 * ahead - 15 * left;
  const Eigen::Vector2d robot = at + 90 * ahead + 25 * left;
  w.robots.push_back({sim::Team::kBlue, 3, {robot.x(), robot.y(), 0}, {}});
  const sim::RenderedFrame f = renderer_->render(w, {}, 5);
  const grid::CellGrid grid(7, 8, f.image.size());
  const sim::FloorCellTruth truth = sim::floor_cell_truth(*renderer_, w, f, grid);
  auto ctx = frame_of(f);
  stage_->process(ctx);
  const std::string& cells = ctx.out.free_space().cells();
  int under = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (!truth.footprint[i]) continue;
    ++under;
    EXPECT_EQ(cells[i], 0) << "cell " << i << " is under an object";
  }
  EXPECT_GE(under, 2);
  EXPECT_GT(ctx.out.suggested_motion().speed_cm_s(), 0);  // the rest of the floor is open
}

TEST_F(FreeSpaceScenes, ASlowLightRampIsFollowedAndASuddenStepIsNotUntilItLasts) {
  const sim::World w = sim::clear_floor_world(7, kTilt);
  sim::RenderOptions light;
  std::uint64_t held = stage_->figures().lighting_held;
  for (int i = 0; i < 10; ++i) {  // 780 -> 700 lux over 10 frames
    light.lux = 780 - 8.0 * i;
    const std::string cells = cells_of(w, light);
    EXPECT_GE(std::count(cells.begin(), cells.end(), 1), 40) << "frame " << i;
  }
  EXPECT_EQ(stage_->figures().lighting_held, held);
  light.lux = 450;  // at once: 10 % darker
  const std::uint64_t relocks = stage_->figures().relocks;
  for (int i = 0; i < 5; ++i) cells_of(w, light);
  EXPECT_EQ(stage_->figures().lighting_held, held + 5);
  EXPECT_EQ(stage_->figures().relocks, relocks);
  std::string cells;
  for (int i = 0; i < 6; ++i) cells = cells_of(w, light);  // 10 frames stuck (relock_frames): taken afresh
  EXPECT_EQ(stage_->figures().relocks, relocks + 1);
  EXPECT_GE(std::count(cells.begin(), cells.end(), 1), 40);
}

TEST_F(FreeSpaceScenes, ACaptureIsSavedAndReadBack) {
  const auto path = std::filesystem::temp_directory_path() / "percept_stage_floor.percept";
  FreeSpaceConfig config;
  config.capture_frames = 2;
  FreeSpaceStage s(config, FloorModel{}, small(), camera::HeadGeometry{}, path.string());
  s.request_capture();
  for (std::uint64_t i = 0; i < 2; ++i) {
    auto ctx = frame_of(renderer_->render(sim::clear_floor_world(200 + i, 44), {}, i));
    s.process(ctx);
    EXPECT_EQ(ctx.out.free_space().cells(), std::string(56, 2));  // capturing: nothing is judged
  }
  const auto back = load_floor_model(path.string());
  std::filesystem::remove(path);
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back.value().banks.size(), 1u);
  EXPECT_EQ(back.value().banks[0].tilt_deg, 44);
}

TEST_F(FreeSpaceScenes, NoBankForTheTiltLeavesEveryCellUnknown) {
  const std::string cells = cells_of(sim::clear_floor_world(7, 55));
  EXPECT_EQ(cells, std::string(56, 2));
}

}  // namespace
}  // namespace percept::freespace
