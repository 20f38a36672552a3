// The VTK objects behind ModellerWindow, for the tests and benchmarks that drive them.
#pragma once

#include <vtkInteractorEventRecorder.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

#include <memory>

#include "human/widgets/modeller_window.h"
#include "modeller.h"
#include "vtkHumanModellerStyle.h"

namespace human::widgets {

struct ModellerWindow::Parts {
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderWindowInteractor> interactor;
  vtkSmartPointer<vtkHumanModellerStyle> style;
  vtkSmartPointer<vtkInteractorEventRecorder> recorder;
  std::unique_ptr<Modeller> modeller;
  bool offscreen = false;
};

}  // namespace human::widgets
