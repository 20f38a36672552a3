// human_image_compare CANDIDATE BASELINE [--threshold T] [--diff DIFF.png]
// The widgets' image comparison (the one `human render --reference` uses) for images that
// other programs render: fails when the summed thresholded error exceeds T. Reads files only,
// so it needs no X server.
#include "human/widgets/image_compare.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

enum { kSame = 0, kDifferent = 1, kUsage = 2 };

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare a rendered PNG with its baseline (vtkImageDifference)",
               "human_image_compare"};
  std::string candidate, baseline, diffPath;
  double threshold = 0.15;
  app.add_option("candidate", candidate, "Image just rendered")->required();
  app.add_option("baseline", baseline, "Expected image")->required();
  app.add_option("--threshold", threshold,
                 "Largest accepted error: the sum over all pixels of the thresholded error "
                 "(0..1 a pixel), as vtkTesting compares it")
      ->capture_default_str();
  app.add_option("--diff", diffPath, "Write the thresholded difference image here");
  CLI11_PARSE(app, argc, argv);

  if (std::filesystem::exists(candidate) && !std::filesystem::exists(baseline)) {
    std::fprintf(stderr,
                 "human_image_compare: no baseline %s\n"
                 "  The candidate image is %s. Look at it; if it shows what a user should see,\n"
                 "  copy it there to make it the baseline.\n",
                 baseline.c_str(), std::filesystem::absolute(candidate).c_str());
    return kDifferent;
  }
  const human::widgets::ImageComparison c =
      human::widgets::compareImages(candidate, baseline, threshold, diffPath);
  if (!c.problem.empty()) {
    std::fprintf(stderr, "human_image_compare: %s\n", c.problem.c_str());
    return kUsage;
  }
  std::printf("human_image_compare: thresholded error %.4f (threshold %.4f): %s\n", c.error,
              threshold, c.same ? "same" : "DIFFERENT");
  if (!c.same && !diffPath.empty()) std::printf("  difference image: %s\n", diffPath.c_str());
  return c.same ? kSame : kDifferent;
}
