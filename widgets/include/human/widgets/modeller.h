// The interactive modeller of thesis chapter 3 and 5.2: the modes, the pop-up menus, picking,
// the information and button-help strips, cursor feedback. Input arrives as calls from the
// interactor style (vtkHumanModellerStyle); every change of the body goes through
// human::Editor as an undoable command.
#pragma once

#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <optional>
#include <string>

#include "human/editor.h"
#include "human/widgets/hud.h"
#include "human/widgets/key_bindings.h"
#include "human/widgets/modeller_scene.h"
#include "human/widgets/modes.h"
#include "human/widgets/popup_menu.h"
#include "human/widgets/scene_picker.h"
#include "human/widgets/view_layout.h"

namespace human::widgets {

enum class Button { Left, Middle, Right };

struct ModellerOptions {
  std::string modelPath;   ///< where file.save writes ("" refuses to save)
  std::string sourcePath;  ///< the file the model was read from (its references are relative to it)
  std::string slotDirectory;      ///< the numbered POSTURE I/O and SHAPE I/O files
  double menuDwellSeconds = 0.4;  ///< how long the button is held on an item to choose it
  int samples = 9;                ///< surface samples per patch edge
  /// While dragging, the views that keep the shaded surface; the others show the grid.
  std::vector<View> dragSurfaceViews{View::Global};
  human::Editor::ShapeHook shapeHook;  ///< SHAPE(orientation) after a joint turns (issue 3)
};

class Modeller {
 public:
  /// Builds the four-view screen in `window` for `body`. Nothing is rendered yet.
  Modeller(vtkRenderWindow* window, human::Body body, ModellerOptions options, KeyBindings keys);
  ~Modeller();
  Modeller(const Modeller&) = delete;
  Modeller& operator=(const Modeller&) = delete;

  /// Connects the interactor: the menu's dwell timer, and (when `live`, a mapped window) the
  /// system cursor and the pointer's return to the picked point.
  void setInteractor(vtkRenderWindowInteractor* interactor, bool live);

  // --- input, in display pixels (origin at the bottom left), from the interactor style -----
  void press(Button button, int x, int y, bool shift, bool ctrl);
  void release(Button button, int x, int y);
  void move(int x, int y, bool shift, bool ctrl);
  void wheel(int steps, int x, int y);
  void key(const std::string& keysym, bool ctrl, bool shift, bool alt, int x, int y);
  /// The menu's dwell time has passed (a TimerEvent): the highlighted item is chosen.
  void timer();
  /// The window changed size.
  void resized();
  /// Runs a command of commandTable() as its key would, with the cursor at (x, y).
  bool execute(const std::string& command, int x, int y);

  // --- state ----------------------------------------------------------------------------
  human::Editor& editor() { return editor_; }
  const human::Editor& editor() const { return editor_; }
  Mode mode() const { return mode_; }
  const Selection& selection() const { return selection_; }
  const PopupMenu& menu() const { return *menu_; }
  ModellerScene& scene() { return *scene_; }
  ViewLayout& layout() { return *layout_; }
  ScenePicker& picker() { return *picker_; }
  const KeyBindings& keys() const { return keys_; }
  const std::string& infoText() const { return info_; }
  const std::string& buttonText() const { return buttons_; }
  const std::string& message() const { return message_; }
  CursorGlyph::Shape cursorShape() const { return glyph_->shape(); }
  bool helpShown() const { return help_->visible(); }
  bool mirrorPosture() const { return editor_.mirrorPosture(); }
  int currentSlot() const { return slot_; }
  bool quitRequested() const { return quit_; }
  bool unsavedChanges() const { return editor_.revision() != savedRevision_; }
  /// The text of the HELP screen: every mode, button and key.
  std::string helpScreenText() const;

  /// The view whose viewport holds display position (x, y), if any.
  std::optional<View> viewAt(int x, int y) const;
  /// Display position of a world point in a view.
  Eigen::Vector2d toDisplay(View view, const Eigen::Vector3d& p) const;

  /// With rendering off (replays, tests) render() only notes that a frame is due.
  void setRenderEnabled(bool on) { renderEnabled_ = on; }
  void render();
  /// Time the last render() took, seconds.
  double lastFrameSeconds() const { return frameSeconds_; }

 private:
  enum Action { kInsertRing = 1, kDeleteRing, kHideCurve, kUnpick, kModeBase = 100 };

  void openMenu(int x, int y);
  void choose(int item);
  bool enterMode(Mode mode, bool fromKey, int x, int y);
  void finishMode(bool commit);
  void drive(int dx, int dy, bool shift);
  void third(int sign);
  bool perform(int action);
  void select(const Selection& s, View view);
  void unpick();
  void afterEdit();
  void afterCamera();
  void updateStatus();
  void updateCursor();
  void startDwell();
  void stopDwell();
  void warpPointerToSelection();
  void zoom(View view, double factor);
  double pixelSize(View view, const Eigen::Vector3d& at) const;
  void viewBasis(View view, Eigen::Vector3d& right, Eigen::Vector3d& up,
                 Eigen::Vector3d& towardEye) const;
  bool atBoundary(int x, int y) const;
  void refreshSlots();
  void loadSlot();
  void saveSlot();
  void fitViews();
  template <class F>
  void busy(F&& work);

  vtkRenderWindow* window_;
  vtkRenderWindowInteractor* interactor_ = nullptr;
  bool live_ = false;
  ModellerOptions options_;
  KeyBindings keys_;
  human::Editor editor_;
  std::unique_ptr<ViewLayout> layout_;
  vtkSmartPointer<vtkRenderer> hud_;
  std::unique_ptr<ModellerScene> scene_;
  std::unique_ptr<ScenePicker> picker_;
  std::unique_ptr<PopupMenu> menu_;
  std::unique_ptr<CursorGlyph> glyph_;
  std::unique_ptr<HelpPanel> help_;
  std::unique_ptr<SlotBar> slots_;

  Mode mode_ = Mode::Pick;
  bool fromKey_ = false;  // the mode was entered with a key: motion without a button drives it
  bool leftHeld_ = false;
  bool menuMoved_ = false;  // the pointer moved to the highlighted item after the menu opened
  bool busy_ = false;
  Selection selection_;
  View pickView_ = View::Front, activeView_ = View::Front;
  int lastX_ = 0, lastY_ = 0;
  int dwellTimer_ = -1;
  Eigen::Vector3d pivot_ = Eigen::Vector3d::Zero();  // MOVE OBJECT turns about it
  int slot_ = 0;
  std::vector<bool> slotReadable_;
  uint64_t sceneRevision_ = 0, sceneTopology_ = 0, savedRevision_ = 0;
  bool quit_ = false, quitAsked_ = false;
  bool renderEnabled_ = true;
  double frameSeconds_ = 0;
  std::string info_, buttons_, message_;
};

}  // namespace human::widgets
