// human_record_logs OUTDIR [NAME...]: runs the scripted sessions of scenarios.cpp on the
// default figure with a vtkInteractorEventRecorder attached and writes OUTDIR/NAME.log and a
// screenshot OUTDIR/NAME.png of the end of each (to look at). The modeller's tests replay the
// logs committed under testing/interaction/logs.
#include <vtkInteractorEventRecorder.h>
#include <vtkNew.h>

#include <cstdio>
#include <filesystem>
#include <set>

#include "scenarios.h"

int main(int argc, char** argv) {
  using namespace human::testing;
  if (argc < 2) {
    std::fprintf(stderr, "usage: human_record_logs OUTDIR [NAME...]\n");
    return 2;
  }
  const std::string out = argv[1];
  std::filesystem::create_directories(out);
  const std::set<std::string> only(argv + 2, argv + argc);
  for (const Scenario& s : scenarios()) {
    if (!only.empty() && !only.count(s.name)) continue;
    const std::string slots = out + "/slots";
    auto w = openModeller(defaultFigure(), kWidth, kHeight, slots);
    vtkNew<vtkInteractorEventRecorder> recorder;
    recorder->SetInteractor(w->parts().interactor);
    const std::string log = out + "/" + s.name + ".log";
    recorder->SetFileName(log.c_str());
    recorder->On();
    recorder->Record();
    w->modeller().setRenderEnabled(false);
    EventScript e(w->parts().interactor);
    s.run(w->modeller(), e);
    recorder->Stop();
    recorder->Off();
    recorder->SetInteractor(nullptr);
    w->modeller().setRenderEnabled(true);
    w->screenshot(out + "/" + s.name + ".png");
    std::printf("%-22s %s\n  %s\n", s.name.c_str(), s.what.c_str(),
                w->modeller().infoText().c_str());
  }
  return 0;
}
