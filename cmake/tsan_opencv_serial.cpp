// Linked into every program and test that uses OpenCV, in TSan builds only
// (cmake/PerceptDependencies.cmake). Debian's OpenCV 4.6 runs parallel_for_
// on a TBB pool that TSan cannot see into (TBB is not instrumented, so its
// hand-offs look like races); with no threads OpenCV runs every loop on the
// thread that called it, and TSan checks only our own threads. The
// OPENCV_FOR_THREADS_NUM variable does not do this: the TBB pool stays.
#include <opencv2/core/utility.hpp>

namespace {

struct OpenCvSerial {
  OpenCvSerial() { cv::setNumThreads(0); }
};
const OpenCvSerial opencv_serial;

}  // namespace
