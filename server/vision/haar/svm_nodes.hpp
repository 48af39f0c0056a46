#pragma once
// What a model file must hold before OpenCV's readers of an SVM or a
// matrix see it.

#include <string>

#include <opencv2/core.hpp>

namespace percept::vision {

// Every map among `root`'s children with rows or cols (a matrix, tagged
// !!opencv-matrix or not: cv::read takes either) has whole rows and cols
// of 0 or more, and no more rows x cols x channels than its data holds:
// OpenCV makes the matrix before it counts the data. Throws
// std::runtime_error "<origin>: the matrix <name> holds less than its
// rows and cols say" otherwise. check_svm_nodes asks it too.
void check_matrix_nodes(const cv::FileNode& root, const std::string& origin);

// Checks an SVM's nodes as cv::ml::SVM::write left them (`root`: the
// file's root) before cv::ml::SVM::read sees them, which trusts their
// counts and indices: `var_count` features (what the model's reader
// computes), 2..kMaxSvmClasses classes, 1..kMaxSupportVectors support
// vectors, each of var_count numbers, and each of the class pairs'
// decision functions naming sv_count of them by index, with as many
// finite weights. Throws std::runtime_error "<origin>: ..." otherwise, so
// that a broken file cannot make the reader allocate without bound or
// read past what it holds (cv::ml::SVM::predict reads support vectors by
// those indices).
// A regression SVM (`regression`: an EPS_SVR or NU_SVR) has no class_count
// and one decision function.
constexpr int kMaxSvmClasses = 16, kMaxSupportVectors = 200'000;
void check_svm_nodes(const cv::FileNode& root, int var_count, const std::string& origin, bool regression = false);

}  // namespace percept::vision
