#include "vision/haar/svm_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "vision/haar/model_file.hpp"

namespace percept::vision {

void check_matrix_nodes(const cv::FileNode& root, const std::string& origin) {
  if (!root.isMap()) return;
  for (const auto& n : root) {
    if (!n.isMap() || (n["rows"].empty() && n["cols"].empty())) continue;
    const cv::FileNode rows = n["rows"], cols = n["cols"], dt = n["dt"];
    const std::string type = dt.isString() ? static_cast<std::string>(dt) : std::string();
    const int channels = std::max(1, std::atoi(type.c_str()));
    if (!rows.isInt() || !cols.isInt() || static_cast<int>(rows) < 0 || static_cast<int>(cols) < 0 ||
        static_cast<double>(static_cast<int>(rows)) * static_cast<int>(cols) * channels > static_cast<double>(n["data"].size())) {
      throw std::runtime_error(origin + ": the matrix " + n.name() + " holds less than its rows and cols say");
    }
  }
}

void check_svm_nodes(const cv::FileNode& root, int var_count, const std::string& origin, bool regression) {
  const auto fail = [&](const std::string& why) { return std::runtime_error(origin + ": " + why); };
  if (!root.isMap()) throw fail("not an SVM");
  check_matrix_nodes(root, origin);
  // Node `n`, a whole number in [lo, hi] named `name`; `not_whole` when
  // it is not a whole number at all.
  const auto whole = [&](const cv::FileNode& n, int lo, int hi, const std::string& name, const std::string& not_whole) {
    if (!n.isInt()) throw fail(not_whole);
    return whole_number_in(static_cast<double>(static_cast<int>(n)), lo, hi, origin, name);
  };
  const auto count = [&](const char* name, int lo, int hi) {
    return whole(root[name], lo, hi, name, std::string("not an SVM: no whole number ") + name);
  };
  if (count("var_count", 1, 1 << 20) != var_count) {
    throw fail("an SVM of " + std::to_string(static_cast<int>(root["var_count"])) + " features where " +
               std::to_string(var_count) + " are read");
  }
  const int functions = regression ? 1 : [&] {
    const int classes = count("class_count", 2, kMaxSvmClasses);
    return classes * (classes - 1) / 2;
  }();
  const int total = count("sv_total", 1, kMaxSupportVectors);
  // A list of n numbers (a single number stands for a list of one).
  const auto numbers = [&](const cv::FileNode& n, int size, const std::string& what) {
    if (size == 1 && n.isReal()) return;
    if (size == 1 && n.isInt()) return;
    if (!n.isSeq() || static_cast<int>(n.size()) != size) throw fail(what + " is not a list of " + std::to_string(size));
    for (const auto& v : n) {
      if (!v.isReal() && !v.isInt()) throw fail(what + " holds something other than numbers");
    }
  };
  const cv::FileNode sv = root["support_vectors"];
  if (!sv.isSeq() || static_cast<int>(sv.size()) != total) throw fail("support_vectors is not a list of sv_total vectors");
  for (const auto& v : sv) numbers(v, var_count, "a support vector");
  const cv::FileNode df = root["decision_functions"];
  if (!df.isSeq() || static_cast<int>(df.size()) != functions) {
    throw fail(regression ? "decision_functions is not one function" : "decision_functions is not one for each pair of classes");
  }
  for (const auto& f : df) {
    if (!f.isMap()) throw fail("a decision function is not a map");
    const int used =
        whole(f["sv_count"], 1, total, "a decision function's sv_count", "a decision function without sv_count");
    numbers(f["alpha"], used, "a decision function's alpha");
    for (const auto& a : f["alpha"]) {
      if (!std::isfinite(static_cast<double>(a))) throw fail("a decision function's alpha is not finite");
    }
    if (!f["rho"].isReal() && !f["rho"].isInt()) throw fail("a decision function without rho");
    if (!std::isfinite(static_cast<double>(f["rho"]))) throw fail("a decision function's rho is not finite");
    const cv::FileNode index = f["index"];
    if (index.empty()) {
      if (used != total) throw fail("a decision function without index uses only some support vectors");
      continue;
    }
    numbers(index, used, "a decision function's index");
    for (const auto& i : index) {
      whole(i, 0, total - 1, "a decision function's index",
            "a decision function's index holds something other than whole numbers");
    }
  }
}

}  // namespace percept::vision
