// Helpers of the report tests: a fresh temporary folder and pixel counting.
#pragma once

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

namespace imitfilm::report::test {

// A new empty folder under the system temp dir, named after the running test and the process (so
// the release and sanitizer builds can run side by side), removed at the end of the test unless
// IMITFILM_KEEP_TEST_OUTPUT is set.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = std::filesystem::temp_directory_path() /
           (std::string("imitfilm_report_") + info->test_suite_name() + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    if (std::getenv("IMITFILM_KEEP_TEST_OUTPUT") != nullptr) return;
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

// Pixels of `roi` in a BGR image within `tol` (per channel) of `bgr`.
inline int count_near(const cv::Mat& img, cv::Rect roi, const cv::Scalar& bgr, int tol) {
  roi &= cv::Rect(0, 0, img.cols, img.rows);
  int n = 0;
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    const auto* row = img.ptr<cv::Vec3b>(y);
    for (int x = roi.x; x < roi.x + roi.width; ++x) {
      const cv::Vec3b p = row[x];
      if (std::abs(p[0] - static_cast<int>(bgr[0])) <= tol && std::abs(p[1] - static_cast<int>(bgr[1])) <= tol &&
          std::abs(p[2] - static_cast<int>(bgr[2])) <= tol)
        ++n;
    }
  }
  return n;
}

inline int count_not_white(const cv::Mat& img, cv::Rect roi) {
  roi &= cv::Rect(0, 0, img.cols, img.rows);
  int n = 0;
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    const auto* row = img.ptr<cv::Vec3b>(y);
    for (int x = roi.x; x < roi.x + roi.width; ++x) {
      if (row[x] != cv::Vec3b(255, 255, 255)) ++n;
    }
  }
  return n;
}

}  // namespace imitfilm::report::test
