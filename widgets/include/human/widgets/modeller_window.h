// A window with the modeller in it: the render window, its interactor with
// vtkHumanModellerStyle, and the recorder that records and replays event logs
// (vtkInteractorEventRecorder). Used by `human edit`, the tests and the benchmark.
#pragma once

#include <vtkInteractorEventRecorder.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <string>

#include "human/body.h"
#include "human/widgets/key_bindings.h"
#include "human/widgets/modeller.h"

class vtkHumanModellerStyle;

namespace human::widgets {

class ModellerWindow {
 public:
  /// Opens the modeller at width x height. An offscreen window is never mapped (tests, batch
  /// replays); an onscreen one is mapped and gets the system cursor. Renders the first frame.
  ModellerWindow(human::Body body, ModellerOptions options, KeyBindings keys, int width, int height,
                 bool offscreen);
  ~ModellerWindow();
  ModellerWindow(const ModellerWindow&) = delete;
  ModellerWindow& operator=(const ModellerWindow&) = delete;

  Modeller& modeller() { return *modeller_; }
  vtkRenderWindow* window() { return window_; }
  vtkRenderWindowInteractor* interactor() { return interactor_; }

  /// Replays a vtkInteractorEventRecorder log, from a file or from the text itself. Frames are
  /// rendered only when `renderEach` is true (a replay then costs what the user would wait).
  void play(const std::string& log, bool fromFile, bool renderEach = false);
  /// Records every event of the session into a log file from now on.
  void record(const std::string& path);
  /// Runs the event loop until the user quits (onscreen windows only).
  void run();
  /// Renders and writes the window as a PNG (atomically).
  void screenshot(const std::string& path);

 private:
  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkHumanModellerStyle> style_;
  vtkSmartPointer<vtkInteractorEventRecorder> recorder_;
  std::unique_ptr<Modeller> modeller_;
  bool offscreen_;
};

/// What `human edit` was asked to do.
struct EditOptions {
  int width = 1280, height = 800;
  std::string play;            ///< a log to replay once the window is open
  std::string record;          ///< record the session into this log
  std::string screenshot;      ///< write the window here after the replay (or on quit)
  bool exitAfterPlay = false;  ///< replay, write the screenshot and the model, then exit
  std::string saveModel;       ///< with exitAfterPlay: save the edited model here
};

/// Opens the modeller on `body` and runs it; returns when the user quits (or, with
/// exitAfterPlay, after the replay). Needs an X server (DISPLAY).
void runModeller(const human::Body& body, const ModellerOptions& modeller, const KeyBindings& keys,
                 const EditOptions& options);

}  // namespace human::widgets
