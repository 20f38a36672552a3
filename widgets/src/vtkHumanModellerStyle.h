// The modeller's interactor style: turns VTK's events into calls on human::widgets::Modeller
// and does nothing else. It serves all four views (no DefaultRenderer: PLATFORM.md) and turns
// the base class's key handling off.
#pragma once

#include <vtkInteractorStyle.h>

namespace human::widgets {
class Modeller;
}

class vtkHumanModellerStyle : public vtkInteractorStyle {
 public:
  static vtkHumanModellerStyle* New();
  vtkTypeMacro(vtkHumanModellerStyle, vtkInteractorStyle);

  /// The controller that receives the events; not owned.
  void SetModeller(human::widgets::Modeller* modeller) { this->Modeller = modeller; }

  void OnMouseMove() override;
  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMiddleButtonDown() override;
  void OnMiddleButtonUp() override;
  void OnRightButtonDown() override;
  void OnRightButtonUp() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;
  void OnKeyPress() override;
  void OnChar() override {}  // the base class's w, s, 3, p, f, r, u, q, e ... stay off
  void OnTimer() override;
  void OnConfigure() override;

 protected:
  vtkHumanModellerStyle() = default;
  ~vtkHumanModellerStyle() override = default;

 private:
  vtkHumanModellerStyle(const vtkHumanModellerStyle&) = delete;
  void operator=(const vtkHumanModellerStyle&) = delete;

  human::widgets::Modeller* Modeller = nullptr;
};
