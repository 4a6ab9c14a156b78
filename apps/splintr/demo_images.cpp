// `splintr-demo-images OUT_DIR`: writes the synthetic scenes scripts/run uses until the
// simulator drives the main job: a place, the same place revisited (shifted, turned, noisy),
// a different place, and a logo pasted into the first place for the object ridge; and a
// loop sequence (loop/steps.txt): N distinct places, then the first three again.
// `splintr-demo-images --tum-frames DIR`: writes the frames DIR/rgb.txt lists as the hand-made
// TUM sequence tests/data/tum/loop8 has them (its README): even frames its stops (0-5 distinct
// places, 6 and 7 revisits of 0 and 1), odd frames other places.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "common/errors.h"
#include "common/process.h"
#include "common/tum.h"
#include "splintr/synthetic.h"

namespace {

// Frame k of loop8 (tests/apps/splintr_import_test.cpp maps these frames).
cv::Mat Loop8Frame(int k) {
  namespace syn = splintr::synthetic;
  const int stop = k / 2;
  if (k % 2 == 1) return syn::Place({640, 480}, 700 + k);
  if (stop >= 6) return syn::Revisit(syn::Place({640, 480}, 500 + (stop - 6)), 9, -5, 2.0, 1.02, 1.5, stop);
  return syn::Place({640, 480}, 500 + stop);
}

int TumFrames(const std::filesystem::path& dir) {
  try {
    const auto list = common::tum::ReadList((dir / "rgb.txt").string());
    for (size_t k = 0; k < list.size(); ++k) {
      const std::filesystem::path p = dir / list[k].file;
      std::error_code ec;
      std::filesystem::create_directories(p.parent_path(), ec);
      if (!cv::imwrite(p.string(), Loop8Frame(static_cast<int>(k)))) {
        std::cerr << "splintr-demo-images: " << p.string() << ": cannot write\n";
        return 2;
      }
    }
    std::cout << "wrote " << list.size() << " frames into " << dir.string() << "\n";
    return 0;
  } catch (const common::InputError& e) {
    std::cerr << "splintr-demo-images: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  common::TuneAllocator();
  if (argc == 3 && std::string(argv[1]) == "--tum-frames") return TumFrames(argv[2]);
  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << "usage: splintr-demo-images OUT_DIR | --tum-frames DIR\n"
                 "Writes place_a_left.png, place_a_right.png, revisit_a_left.png, revisit_a_right.png,\n"
                 "place_b_left.png, place_b_right.png and logo.png (deterministic).\n";
    return argc == 2 ? 0 : 2;
  }
  const std::filesystem::path out(argv[1]);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::cerr << "splintr-demo-images: " << out.string() << ": cannot create directory: " << ec.message() << "\n";
    return 2;
  }
  namespace syn = splintr::synthetic;
  const cv::Mat logo = syn::TexturedPatch({160, 120}, 42);
  cv::Mat a_left = syn::Place({640, 480}, 101), a_right = syn::Place({640, 480}, 102);
  syn::PasteWarped(a_right, logo, {420, 180}, 0, 0.9);
  const cv::Mat b_left = syn::Place({640, 480}, 201), b_right = syn::Place({640, 480}, 202);
  const struct {
    const char* name;
    cv::Mat image;
  } files[] = {{"place_a_left.png", a_left},
               {"place_a_right.png", a_right},
               {"revisit_a_left.png", syn::Revisit(a_left, 14, -8, 2.5, 1.04, 1.5, 7)},
               {"revisit_a_right.png", syn::Revisit(a_right, 10, 5, -2.0, 0.97, 1.5, 8)},
               {"place_b_left.png", b_left},
               {"place_b_right.png", b_right},
               {"logo.png", logo}};
  for (const auto& f : files) {
    if (!cv::imwrite((out / f.name).string(), f.image)) {
      std::cerr << "splintr-demo-images: " << (out / f.name).string() << ": cannot write\n";
      return 2;
    }
  }
  // The loop: 12 places left and right, then places 0, 1, 2 revisited.
  const std::filesystem::path loop = out / "loop";
  std::filesystem::create_directories(loop, ec);
  std::string steps;
  constexpr int kPlaces = 12;
  for (int i = 0; i < kPlaces + 3; ++i) {
    const int place = i % kPlaces;
    cv::Mat l = syn::Place({640, 480}, 1000 + 2 * place), r = syn::Place({640, 480}, 1001 + 2 * place);
    if (i >= kPlaces) {
      l = syn::Revisit(l, 11, -6, 2.0, 1.02, 1.5, 60 + i);
      r = syn::Revisit(r, -8, 5, -1.5, 0.98, 1.5, 80 + i);
    }
    char name[64];
    std::snprintf(name, sizeof(name), "step%02d", i);
    for (const auto& [side, img] : {std::pair<const char*, const cv::Mat&>{"left", l}, {"right", r}}) {
      const std::string file = std::string(name) + "_" + side + ".png";
      if (!cv::imwrite((loop / file).string(), img)) {
        std::cerr << "splintr-demo-images: " << (loop / file).string() << ": cannot write\n";
        return 2;
      }
      steps += file + (std::string(side) == "left" ? " " : "\n");
    }
  }
  std::ofstream(loop / "steps.txt") << steps;
  return 0;
}
