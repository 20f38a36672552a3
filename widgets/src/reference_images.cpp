#include "reference_images.h"

#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "human/errors.h"

namespace human::widgets {
namespace {

vtkSmartPointer<vtkImageActor> readPhotograph(const std::string& path) {
  if (path.empty()) return nullptr;
  if (!std::filesystem::is_regular_file(path)) {
    throw human::ParseError(path + ":1:1: no such file (a reference photograph)");
  }
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(path.c_str()));
  if (!reader) {
    throw human::ParseError(path +
                            ":1:1: not an image this program reads (a PNG or JPEG photograph)");
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2) throw human::ParseError(path + ":1:1: the image is empty");
  auto actor = vtkSmartPointer<vtkImageActor>::New();
  actor->SetInputData(image);
  actor->PickableOff();  // picking sees the figure only
  actor->GetProperty()->SetInterpolationTypeToLinear();
  return actor;
}

}  // namespace

ReferenceImages::ReferenceImages(ViewLayout& layout, const std::string& front,
                                 const std::string& side, double height, double opacity)
    : front_(readPhotograph(front)), side_(readPhotograph(side)), height_(height) {
  if (front_) layout.renderer(View::Front)->AddViewProp(front_);
  if (side_) layout.renderer(View::Side)->AddViewProp(side_);
  setOpacity(opacity);
}

void ReferenceImages::place(const double b[6]) {
  const double figure = b[5] - b[4];
  const double height = height_ > 0 ? height_ : figure;
  const double behind = 0.5 * std::max(b[1] - b[0], b[3] - b[2]) + 0.3;
  auto put = [&](vtkImageActor* a, bool front) {
    if (!a) return;
    int dims[3];
    vtkImageData::SafeDownCast(a->GetInput())->GetDimensions(dims);
    const double s = height / (dims[1] - 1), w = s * (dims[0] - 1);
    // The image's x runs to the viewer's right and its y up: FRONT looks along -y (its right
    // is -x), SIDE along -x (its right is +y). The photograph stands behind the figure.
    vtkNew<vtkTransform> t;
    t->PostMultiply();
    t->Scale(s, s, 1);
    t->Translate(-w / 2, 0, 0);
    t->RotateX(90);  // image y -> world z
    if (front) {
      t->RotateZ(180);  // image x -> world -x, its face towards +y
      t->Translate((b[0] + b[1]) / 2, (b[2] + b[3]) / 2 - behind, b[4]);
    } else {
      t->RotateZ(90);  // image x -> world +y, its face towards +x
      t->Translate((b[0] + b[1]) / 2 - behind, (b[2] + b[3]) / 2, b[4]);
    }
    a->SetUserTransform(t);
  };
  put(front_, true);
  put(side_, false);
}

void ReferenceImages::setOpacity(double opacity) {
  opacity_ = std::clamp(opacity, 0.0, 1.0);
  for (vtkImageActor* a : {front_.Get(), side_.Get()}) {
    if (!a) continue;
    a->SetOpacity(opacity_);
    a->SetVisibility(opacity_ > 0);
  }
}

double ReferenceImages::nextOpacity() {
  const double next = opacity_ <= 0 ? 0.25 : opacity_ < 0.5 ? 0.5 : opacity_ < 0.75 ? 0.75 : 0;
  setOpacity(next);
  return next;
}

}  // namespace human::widgets
