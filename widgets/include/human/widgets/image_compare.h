// Comparing a rendered PNG with a baseline the way VTK's regression tests do.
#pragma once

#include <string>

namespace human::widgets {

struct ImageComparison {
  bool same = false;
  double error = 0;     ///< vtkImageDifference's thresholded error (summed over the pixels)
  std::string problem;  ///< why no comparison was possible (unreadable file, other size)
};

/// Compares with vtkImageDifference (per-channel threshold 105, 2-pixel shift, averaging) and
/// writes the difference image to `diffPath` when the images differ (and it is not empty).
/// Needs no X server.
ImageComparison compareImages(const std::string& candidate, const std::string& baseline,
                              double threshold, const std::string& diffPath);

}  // namespace human::widgets
