#include "surface.h"

#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

namespace human::widgets {

vtkSmartPointer<vtkActor> makeSurfaceActor(vtkPolyData* surface) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();  // colour by material; "segment" is there for picking

  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetInterpolationToPhong();
  // A warm skin tone, dark enough that white skeleton lines and the light green
  // background both stand out against it.
  p->SetColor(0.86, 0.63, 0.50);
  p->SetAmbient(0.12);
  p->SetDiffuse(0.80);
  p->SetSpecular(0.25);
  p->SetSpecularPower(24);
  p->SetSpecularColor(1.0, 0.97, 0.92);
  return actor;
}

}  // namespace human::widgets
