#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <algorithm>
#include <iterator>
#include <set>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "vision/haar/cascade_xml.hpp"
#include "vision/haar/compiled_cascade.hpp"

namespace percept::vision {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("percept-" + std::to_string(::getpid()) + "-" + name)).string();
}

// Images with structure (blobs and edges) so windows differ in contrast.
cv::Mat test_image(unsigned seed) {
  cv::RNG rng(seed);
  cv::Mat m(120, 160, CV_8UC1);
  rng.fill(m, cv::RNG::UNIFORM, 60, 120);
  for (int i = 0; i < 25; ++i) {
    cv::circle(m, {rng.uniform(0, 160), rng.uniform(0, 120)}, rng.uniform(3, 15), cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
    cv::rectangle(m, cv::Rect(rng.uniform(0, 150), rng.uniform(0, 110), rng.uniform(4, 30), rng.uniform(4, 30)),
                  cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
  }
  cv::GaussianBlur(m, m, {3, 3}, 0.8);
  return m;
}

// A random cascade: a few stages of a few stumps on random features, with
// thresholds where the features' values actually fall.
Cascade random_cascade(unsigned seed) {
  std::mt19937 rng(seed);
  Cascade c;
  c.window = {20, 20};
  const auto all = enumerate_haar(c.window, all_haar_kinds());
  const cv::Mat img = test_image(seed + 100);
  const IntegralImage ii(img);
  for (int s = 0; s < 3; ++s) {
    Stage st;
    for (int k = 0; k < 3; ++k) {
      c.features.push_back(all[rng() % all.size()]);
      const int fi = static_cast<int>(c.features.size()) - 1;
      std::vector<float> values;
      for (int y = 0; y + 20 <= img.rows; y += 7) {
        for (int x = 0; x + 20 <= img.cols; x += 7) {
          const float n = c.norm_factor(ii, {x, y});
          if (n > 0) values.push_back(c.feature_value(fi, ii, {x, y}, n));
        }
      }
      std::sort(values.begin(), values.end());
      const float thr = values[values.size() / 2 + rng() % (values.size() / 4)];
      const float l = std::uniform_real_distribution<float>(-1, 1)(rng);
      st.stumps.push_back({fi, thr, l, -l});
    }
    st.threshold = -0.6f;
    c.stages.push_back(st);
  }
  return c;
}

TEST(Cascade, OurXmlLoadsInOpenCvAndMakesTheSameDecisions) {
  int total_accepted = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Cascade c = random_cascade(seed);
    const std::string path = temp_path("cascade.xml");
    write_cascade_xml(c, path);
    cv::CascadeClassifier cv_cascade;
    ASSERT_TRUE(cv_cascade.load(path)) << "cv::CascadeClassifier cannot load our XML";
    const Cascade back = read_cascade_xml(path);
    ASSERT_EQ(back.stages.size(), c.stages.size());
    ASSERT_EQ(back.features.size(), c.features.size());
    for (unsigned im = 0; im < 3; ++im) {
      const cv::Mat img = test_image(seed * 10 + im);
      std::vector<cv::Rect> theirs;
      cv_cascade.detectMultiScale(img, theirs, 1.1, 0, 0, c.window, c.window);
      std::set<std::pair<int, int>> their_set;
      for (const auto& r : theirs) their_set.insert({r.x, r.y});
      const IntegralImage ii(img), wide(img, img.cols + 17);  // the scan's tables are as wide as its widest band
      const CompiledCascade compiled(back, ii.stride()), compiled_wide(back, wide.stride());  // the scan's evaluator
      std::set<std::pair<int, int>> ours;
      // OpenCV's scan at scale 1 (found by experiment): every second pixel,
      // x up to cols - width, y below rows - height, and the window after
      // one that fails the first stage is skipped. Every window it evaluates must get our
      // decision.
      for (int y = 0; y < img.rows - c.window.height; y += 2) {
        for (int x = 0; x <= img.cols - c.window.width; x += 2) {
          const int passed = back.stages_passed(ii, {x, y});
          if (const float norm = back.norm_factor(ii, {x, y}); norm != 0) {
            ASSERT_EQ(compiled.stages_passed(ii, {x, y}, norm), passed) << "compiled cascade at " << x << "," << y;
            ASSERT_EQ(compiled_wide.stages_passed(wide, {x, y}, norm), passed) << "wider tables at " << x << "," << y;
          }
          if (passed == static_cast<int>(back.stages.size())) ours.insert({x, y});
          if (passed == 0) x += 2;
        }
      }
      std::vector<std::pair<int, int>> only_ours, only_theirs;
      std::set_difference(ours.begin(), ours.end(), their_set.begin(), their_set.end(), std::back_inserter(only_ours));
      std::set_difference(their_set.begin(), their_set.end(), ours.begin(), ours.end(), std::back_inserter(only_theirs));
      EXPECT_TRUE(only_ours.empty() && only_theirs.empty())
          << "seed " << seed << " image " << im << ": " << only_ours.size() << " only ours (first "
          << (only_ours.empty() ? -1 : only_ours[0].first) << "," << (only_ours.empty() ? -1 : only_ours[0].second)
          << "), " << only_theirs.size() << " only OpenCV's (first " << (only_theirs.empty() ? -1 : only_theirs[0].first)
          << "," << (only_theirs.empty() ? -1 : only_theirs[0].second) << ") of " << ours.size();
      total_accepted += static_cast<int>(ours.size());
    }
    std::filesystem::remove(path);
  }
  EXPECT_GT(total_accepted, 20) << "the comparison must cover accepted windows too";
}

TEST(CompiledCascade, BlocksOfWindowsGetEachWindowsOwnDecision) {
  // Every block a scan can ask for (step 1 and 2, 1 to kBlock windows, up
  // to the row's last window) on both paths, against Cascade's decision
  // for each window on its own. Thresholds are lowered so that windows
  // pass the first stages and the lockstep runs past them.
  int decided[3] = {0, 0, 0};  // flat, rejected, accepted
  for (unsigned seed = 1; seed <= 3; ++seed) {
    Cascade c = random_cascade(seed);
    for (Stage& st : c.stages) st.threshold = -1.2f;
    const cv::Mat img = test_image(seed * 31);
    const IntegralImage ii(img, img.cols + 9);
    const CompiledCascade lockstep(c, ii.stride()), one_by_one(c, ii.stride(), false);
    const int columns = img.cols - c.window.width + 1;
    for (int y = 0; y + c.window.height <= img.rows; y += 3) {
      for (const int step : {1, 2}) {
        for (int count = 1; count <= CompiledCascade::kBlock; ++count) {
          for (int x = 0; x + step * (count - 1) < columns; x += 5) {
            int a[CompiledCascade::kBlock], b[CompiledCascade::kBlock];
            lockstep.stages_passed_block(ii, {x, y}, step, count, a);
            one_by_one.stages_passed_block(ii, {x, y}, step, count, b);
            for (int j = 0; j < count; ++j) {
              const int want = c.stages_passed(ii, {x + step * j, y});
              ASSERT_EQ(a[j], want) << "lockstep, step " << step << " count " << count << " at " << x + step * j << "," << y;
              ASSERT_EQ(b[j], want) << "one by one, step " << step << " count " << count << " at " << x + step * j << "," << y;
              ++decided[want < 0 ? 0 : want < static_cast<int>(c.stages.size()) ? 1 : 2];
            }
          }
        }
      }
    }
  }
  for (const int n : decided) EXPECT_GT(n, 1000) << "flat, rejected and accepted windows must all be covered";
}

TEST(CascadeXml, BadFilesGiveErrorsNamingTheFile) {
  const std::string missing = temp_path("missing.xml");
  try {
    read_cascade_xml(missing);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  const Cascade c = random_cascade(9);
  const std::string good = temp_path("good.xml"), cut = temp_path("cut.xml");
  write_cascade_xml(c, good);
  std::ifstream in(good);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(cut) << text.substr(0, text.size() / 2);
  EXPECT_THROW(read_cascade_xml(cut), std::runtime_error);
  std::ofstream(cut) << "<?xml version=\"1.0\"?>\n<opencv_storage><cascade><stageType>BOOST</stageType>"
                        "<featureType>LBP</featureType></cascade></opencv_storage>\n";
  EXPECT_THROW(read_cascade_xml(cut), std::runtime_error);
  std::filesystem::remove(good);
  std::filesystem::remove(cut);
}

}  // namespace
}  // namespace percept::vision
