#include "human/widgets/image_compare.h"

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include "human/io.h"

namespace human::widgets {
namespace {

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

ImageComparison compareImages(const std::string& candidate, const std::string& baseline,
                              double threshold, const std::string& diffPath) {
  ImageComparison out;
  vtkSmartPointer<vtkImageData> a = readRgb(candidate);
  if (!a) {
    out.problem = candidate + ": not a readable RGB or RGBA PNG";
    return out;
  }
  vtkSmartPointer<vtkImageData> b = readRgb(baseline);
  if (!b) {
    out.problem = baseline + ": not a readable RGB or RGBA PNG (a missing baseline?)";
    return out;
  }
  const int* da = a->GetDimensions();
  const int* db = b->GetDimensions();
  if (da[0] != db[0] || da[1] != db[1]) {
    out.problem = "the image is " + std::to_string(da[0]) + "x" + std::to_string(da[1]) +
                  ", the baseline " + std::to_string(db[0]) + "x" + std::to_string(db[1]);
    return out;
  }
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(a);
  difference->SetImageData(b);
  difference->SetThreshold(105);
  difference->Update();
  out.error = difference->GetThresholdedError();
  out.same = out.error <= threshold;
  if (!out.same && !diffPath.empty()) {
    vtkNew<vtkPNGWriter> png;
    png->SetInputConnection(difference->GetOutputPort());
    png->WriteToMemoryOn();
    png->Write();
    vtkUnsignedCharArray* bytes = png->GetResult();
    if (bytes && bytes->GetNumberOfValues() > 0) {
      human::writeFileAtomically(diffPath,
                                 std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                             static_cast<size_t>(bytes->GetNumberOfValues())));
    }
  }
  return out;
}

}  // namespace human::widgets
