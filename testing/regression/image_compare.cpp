// human_image_compare CANDIDATE BASELINE [--threshold T] [--diff DIFF.png]
// Compares two PNGs the way VTK's regression tests do (vtkImageDifference: per-channel
// threshold, 2-pixel shift allowed, 3x3 averaging) and fails when the summed thresholded error
// exceeds T. Reads files only, so it needs no X server.
#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

enum { kSame = 0, kDifferent = 1, kUsage = 2 };

// The image as RGB (the difference filter wants exactly three components), or null.
vtkSmartPointer<vtkImageData> readRgb(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str())) return nullptr;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  const int components = image->GetNumberOfScalarComponents();
  if (components == 3) return image;
  if (components < 3) return nullptr;
  vtkNew<vtkImageExtractComponents> rgb;
  rgb->SetInputData(image);
  rgb->SetComponents(0, 1, 2);
  rgb->Update();
  return rgb->GetOutput();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare a rendered PNG with its baseline (vtkImageDifference)",
               "human_image_compare"};
  std::string candidate, baseline, diffPath;
  double threshold = 0.15;
  int pixelThreshold = 105;
  app.add_option("candidate", candidate, "Image just rendered")->required();
  app.add_option("baseline", baseline, "Expected image")->required();
  app.add_option("--threshold", threshold,
                 "Largest accepted error: the sum over all pixels of the thresholded error "
                 "(0..1 a pixel), as vtkTesting compares it")
      ->capture_default_str();
  app.add_option("--pixel-threshold", pixelThreshold,
                 "Per-channel difference (0..255) that a pixel may have without counting")
      ->capture_default_str();
  app.add_option("--diff", diffPath, "Write the thresholded difference image here");
  CLI11_PARSE(app, argc, argv);

  vtkSmartPointer<vtkImageData> a = readRgb(candidate);
  if (!a) {
    std::fprintf(stderr, "human_image_compare: %s: not a readable RGB or RGBA PNG\n",
                 candidate.c_str());
    return kUsage;
  }
  if (!std::filesystem::exists(baseline)) {
    std::fprintf(stderr,
                 "human_image_compare: no baseline %s\n"
                 "  The candidate image is %s. Look at it; if it shows what a user should see,\n"
                 "  copy it there to make it the baseline.\n",
                 baseline.c_str(), std::filesystem::absolute(candidate).c_str());
    return kDifferent;
  }
  vtkSmartPointer<vtkImageData> b = readRgb(baseline);
  if (!b) {
    std::fprintf(stderr, "human_image_compare: %s: not a readable RGB or RGBA PNG\n",
                 baseline.c_str());
    return kUsage;
  }
  const int* da = a->GetDimensions();
  const int* db = b->GetDimensions();
  if (da[0] != db[0] || da[1] != db[1]) {
    std::fprintf(stderr, "human_image_compare: size %dx%d, baseline %dx%d\n", da[0], da[1], db[0],
                 db[1]);
    return kDifferent;
  }

  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(a);
  difference->SetImageData(b);
  difference->SetThreshold(pixelThreshold);
  difference->Update();
  const double error = difference->GetThresholdedError();
  const bool same = error <= threshold;
  std::printf("human_image_compare: thresholded error %.4f (threshold %.4f): %s\n", error,
              threshold, same ? "same" : "DIFFERENT");

  if (!diffPath.empty()) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(diffPath.c_str());
    writer->SetInputConnection(difference->GetOutputPort());
    writer->Write();
    if (!same) std::printf("  difference image: %s\n", diffPath.c_str());
  }
  return same ? kSame : kDifferent;
}
