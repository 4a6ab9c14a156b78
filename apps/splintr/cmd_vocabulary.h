// `splintr train-vocabulary`: a visual vocabulary (splintr/slam/vocabulary.h, issue 15) trained
// on the SIFT descriptors of a set of images, extracted with the keypoint ridge's settings.
#pragma once

#include <memory>

namespace CLI { class App; }

namespace splintr::cli {

// Registers the subcommand on `app` (not owned; it must outlive this); Run() executes it and
// returns the exit code. Throws common::InputError on bad input (a missing or unreadable image,
// a bad --set, an unwritable --out).
class VocabularyCommand {
 public:
  explicit VocabularyCommand(CLI::App* app);
  ~VocabularyCommand();
  bool Parsed() const;
  int Run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace splintr::cli
