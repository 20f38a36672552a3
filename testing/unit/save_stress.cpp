// human_save_stress MODEL PATH RUN: saves MODEL to PATH over and over (each version named
// "stress RUN.N", with its posture changed), printing N after each save, until killed; with
// RUN "once", saves it once and stops. The model is saved without its standard shapes (their
// paths are relative to the model's folder). The test
// kill_writer_keeps_file_whole.sh kills it at random moments and checks that PATH and PATH.bak are
// always whole models.
#include <cstdio>
#include <string>

#include "human/io.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: human_save_stress MODEL PATH RUN\n");
    return 2;
  }
  human::Body body = human::loadBody(argv[1]);
  body.jointShapes.clear();
  if (std::string(argv[3]) == "once") {
    human::saveBody(body, argv[2]);
    return 0;
  }
  for (long i = 0;; ++i) {
    body.name = "stress " + std::string(argv[3]) + "." + std::to_string(i);
    body.segment(static_cast<int>(i % body.size())).pose.z() = 1e-3 * static_cast<double>(i % 97);
    human::saveBody(body, argv[2]);
    std::printf("%ld\n", i);
    std::fflush(stdout);
  }
}
