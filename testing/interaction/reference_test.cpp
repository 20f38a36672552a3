// The reference photographs behind FRONT and SIDE (thesis 7.3): placed behind the figure at
// the subject's height from its floor, not picked, their opacity stepped by ctrl+r; a file that
// is not an image stops the modeller with a message naming it.
#include <gtest/gtest.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <fstream>
#include <memory>
#include <string>

#include "human/errors.h"
#include "modeller.h"
#include "scenarios.h"

namespace {

namespace ht = human::testing;
namespace hw = human::widgets;

// A "photograph": a light background and a dark upright figure, 300 x 900 pixels.
std::string photograph(const std::string& path) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(300, 900, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int y = 0; y < 900; ++y) {
    for (int x = 0; x < 300; ++x) {
      const bool subject =
          (x >= 110 && x <= 190 && y <= 880) || (x >= 60 && x <= 240 && y >= 520 && y <= 700);
      auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      p[0] = subject ? 60 : 200;
      p[1] = subject ? 40 : 200;
      p[2] = subject ? 30 : 190;
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  return path;
}

std::unique_ptr<hw::ModellerWindow> openWith(const hw::ModellerOptions& extra,
                                             const std::string& dir) {
  ht::ensureXServer();
  hw::ModellerOptions options = extra;
  options.slotDirectory = dir;
  const std::string source = ht::copyOfDefaultFigure(dir + "/model");
  return std::make_unique<hw::ModellerWindow>(
      human::Document(ht::defaultFigure(), "", source, ht::defaultJointShapes()), options,
      hw::KeyBindings::defaults(), ht::kWidth, ht::kHeight, true);
}

}  // namespace

TEST(ReferencePhotographs, StandBehindTheFigureAtTheSubjectsHeight) {
  const std::string dir = ht::scratchDirectory("reference");
  hw::ModellerOptions options;
  options.referenceFront = photograph(dir + "/front.png");
  options.referenceSide = photograph(dir + "/side.png");
  options.referenceHeight = 1.8;
  std::unique_ptr<hw::ModellerWindow> w = openWith(options, dir);
  hw::Modeller& m = w->modeller();
  ASSERT_NE(m.referenceImages(), nullptr);
  double figure[6], front[6], side[6];
  m.scene().bounds(figure);
  m.referenceImages()->actor(hw::View::Front)->GetBounds(front);
  m.referenceImages()->actor(hw::View::Side)->GetBounds(side);
  for (const double* b : {front, side}) {
    EXPECT_NEAR(b[4], figure[4], 1e-9) << "on the figure's floor";
    EXPECT_NEAR(b[5] - b[4], 1.8, 1e-9) << "the subject's height";
  }
  EXPECT_LT(front[3], figure[2]) << "FRONT's photograph is behind the figure (it faces +y)";
  EXPECT_NEAR((front[0] + front[1]) / 2, (figure[0] + figure[1]) / 2, 1e-9);
  EXPECT_NEAR(front[1] - front[0], 1.8 * 299 / 899, 1e-9) << "the picture's proportions";
  EXPECT_LT(side[1], figure[0]) << "SIDE's photograph is behind the figure (seen from +x)";
  EXPECT_FALSE(m.referenceImages()->actor(hw::View::Front)->GetPickable());
  EXPECT_TRUE(ht::matchesBaseline(*w, "reference_photographs"));

  EXPECT_DOUBLE_EQ(m.referenceImages()->opacity(), 0.5);
  ASSERT_TRUE(m.execute("view.reference", 10, 10));
  EXPECT_EQ(m.message(), "reference photographs at 75 % opacity");
  ASSERT_TRUE(m.execute("view.reference", 10, 10));
  EXPECT_EQ(m.message(), "reference photographs hidden");
  EXPECT_FALSE(m.referenceImages()->actor(hw::View::Side)->GetVisibility());
  ASSERT_TRUE(m.execute("view.reference", 10, 10));
  EXPECT_EQ(m.message(), "reference photographs at 25 % opacity");
  EXPECT_TRUE(m.referenceImages()->actor(hw::View::Side)->GetVisibility());
  // The view's menu has the same step: press on empty space in FRONT, hold on "photographs".
  ht::EventScript e(w->parts().interactor);
  const double* vp = m.layout().renderer(hw::View::Front)->GetViewport();
  const int* size = w->parts().window->GetSize();
  e.move(static_cast<int>((vp[0] + 0.1 * (vp[2] - vp[0])) * size[0]),
         static_cast<int>((vp[1] + 0.5 * (vp[3] - vp[1])) * size[1]));
  e.press(hw::Button::Left);
  ASSERT_TRUE(m.menu().isOpen());
  int item = -1;
  for (int k = 0; k < m.menu().size(); ++k) {
    if (m.menu().item(k).label == "photographs") item = k;
  }
  ASSERT_GE(item, 0) << "the view's menu offers the photographs";
}

TEST(ReferencePhotographs, AFileThatIsNotAnImageIsNamed) {
  const std::string dir = ht::scratchDirectory("reference_bad");
  std::ofstream(dir + "/notes.txt") << "not a picture\n";
  hw::ModellerOptions options;
  options.referenceFront = dir + "/notes.txt";
  try {
    openWith(options, dir);
    ADD_FAILURE() << "opened";
  } catch (const human::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("notes.txt:1:1: not an image"), std::string::npos)
        << e.what();
  }
  options.referenceFront = dir + "/missing.png";
  EXPECT_THROW(openWith(options, dir), human::ParseError);
}

TEST(ReferencePhotographs, WithoutThemTheKeySaysHowToGiveThem) {
  const std::string dir = ht::scratchDirectory("reference_none");
  std::unique_ptr<hw::ModellerWindow> w = openWith({}, dir);
  EXPECT_EQ(w->modeller().referenceImages(), nullptr);
  ASSERT_TRUE(w->modeller().execute("view.reference", 10, 10));
  EXPECT_NE(w->modeller().message().find("--reference-front"), std::string::npos);
}
