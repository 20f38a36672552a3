#include "human/widgets/modeller_window.h"

#include <vtkNew.h>

#include "human/editor.h"
#include "human/io.h"
#include "png_output.h"
#include "human/widgets/vtkHumanModellerStyle.h"

namespace human::widgets {

ModellerWindow::ModellerWindow(human::Body body, ModellerOptions options, KeyBindings keys,
                               int width, int height, bool offscreen)
    : offscreen_(offscreen) {
  window_ = vtkSmartPointer<vtkRenderWindow>::New();
  window_->SetSize(width, height);
  window_->SetMultiSamples(0);  // the same pixels on every run
  window_->SetWindowName("human edit");
  if (offscreen) window_->SetOffScreenRendering(1);
  modeller_ =
      std::make_unique<Modeller>(window_, std::move(body), std::move(options), std::move(keys));
  interactor_ = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(window_);
  style_ = vtkSmartPointer<vtkHumanModellerStyle>::New();
  style_->SetModeller(modeller_.get());
  interactor_->SetInteractorStyle(style_);
  if (!offscreen) interactor_->Initialize();
  modeller_->setInteractor(interactor_, !offscreen);
  // The first frame sets every renderer's aspect, which picking needs.
  window_->Render();
}

ModellerWindow::~ModellerWindow() {
  if (recorder_) {
    recorder_->Stop();
    recorder_->SetInteractor(nullptr);
  }
  interactor_->SetInteractorStyle(nullptr);
  style_->SetModeller(nullptr);
}

void ModellerWindow::play(const std::string& log, bool fromFile, bool renderEach) {
  vtkNew<vtkInteractorEventRecorder> player;
  player->SetInteractor(interactor_);
  if (fromFile) {
    player->SetFileName(log.c_str());
  } else {
    player->ReadFromInputStringOn();
    player->SetInputString(log.c_str());
  }
  modeller_->setRenderEnabled(renderEach);
  player->Play();
  player->Stop();
  player->SetInteractor(nullptr);
  modeller_->setRenderEnabled(true);
  modeller_->render();
}

void ModellerWindow::record(const std::string& path) {
  recorder_ = vtkSmartPointer<vtkInteractorEventRecorder>::New();
  recorder_->SetInteractor(interactor_);
  recorder_->SetFileName(path.c_str());
  recorder_->On();
  recorder_->Record();
}

void ModellerWindow::run() {
  if (offscreen_) return;
  interactor_->Start();
}

void ModellerWindow::screenshot(const std::string& path) {
  modeller_->render();
  writePng(window_, path);
}

void runModeller(const human::Body& body, const ModellerOptions& modeller, const KeyBindings& keys,
                 const EditOptions& options) {
  ModellerWindow w(body, modeller, keys, options.width, options.height, options.exitAfterPlay);
  if (!options.record.empty()) w.record(options.record);
  if (!options.play.empty()) w.play(options.play, true, !options.exitAfterPlay);
  if (!options.exitAfterPlay && !w.modeller().quitRequested()) w.run();
  if (!options.screenshot.empty()) w.screenshot(options.screenshot);
  if (options.exitAfterPlay && !options.saveModel.empty()) {
    const std::string& from = modeller.sourcePath.empty() ? options.saveModel : modeller.sourcePath;
    human::saveBody(human::relocatedModel(w.modeller().editor().body(), from, options.saveModel),
                    options.saveModel);
  }
}

}  // namespace human::widgets
