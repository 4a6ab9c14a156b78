#include "dataset_import.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "common/format.h"
#include "common/tum.h"

namespace splintr::cli {
namespace {

namespace fs = std::filesystem;
using common::InputError;

bool IsFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// `p` relative to `base` when it was given so, else as written.
fs::path Resolve(const fs::path& base, const std::string& written) {
  const fs::path p(written);
  return p.is_absolute() ? p : base / p;
}

const char* SelectName(Select s) {
  switch (s) {
    case Select::kAuto: return "auto";
    case Select::kDistance: return "distance";
    case Select::kStride: return "stride";
    case Select::kAll: return "all";
  }
  return "?";
}

// Groups of views_per_step frames (already checked to divide the frames), then the steps the
// selection keeps. `positions[g]` is group g's position (absent without a pose).
struct Frame {
  std::string image, hi, written, where;
  int line = 0;
  double timestamp = 0;
  bool has_timestamp = false;
};

void PickSteps(const std::vector<Frame>& frames, const std::vector<std::optional<common::tum::Pose>>& poses,
            const ImportOptions& o, const std::string& trajectory, InputSequence* seq) {
  const int n = o.views_per_step;
  const int groups = static_cast<int>(frames.size()) / n;
  Select mode = o.select;
  if (mode == Select::kAuto) mode = trajectory.empty() ? Select::kStride : Select::kDistance;
  if (mode == Select::kDistance && trajectory.empty()) {
    throw InputError(seq->path, "import.select", "distance", "needs a trajectory (groundtruth.txt or --poses)");
  }
  std::optional<common::tum::Pose> last;
  for (int g = 0; g < groups; ++g) {
    if (mode == Select::kStride && g % o.stride != 0) continue;
    if (mode == Select::kDistance) {
      const auto& p = poses[static_cast<size_t>(g)];
      if (!p) {
        ++seq->without_pose;
        continue;
      }
      if (last && std::hypot(std::hypot(p->t[0] - last->t[0], p->t[1] - last->t[1]), p->t[2] - last->t[2]) <
                      o.min_distance_m) {
        continue;
      }
      last = p;
    }
    InputStep step;
    for (int k = 0; k < n; ++k) {
      const Frame& f = frames[static_cast<size_t>(g * n + k)];
      step.images.push_back(f.image);
      if (!f.hi.empty()) step.hi_images.push_back(f.hi);
      step.written.push_back(f.written);
    }
    const Frame& first = frames[static_cast<size_t>(g * n)];
    step.where = first.where;
    step.line = first.line;
    if (first.has_timestamp) step.timestamp = first.timestamp;
    seq->steps.push_back(std::move(step));
  }
  seq->selection = std::string(SelectName(mode)) +
                   (mode == Select::kDistance ? " (" + common::FormatShortest(o.min_distance_m) + " m along " +
                                                    trajectory + ")"
                    : mode == Select::kStride ? " (every " + std::to_string(o.stride) + ")"
                                              : "") +
                   ": " + std::to_string(seq->steps.size()) + " of " + std::to_string(groups) + " steps of " +
                   std::to_string(n) + " frame" + (n == 1 ? "" : "s");
  if (seq->steps.empty()) {
    throw InputError(trajectory.empty() ? seq->path : trajectory, "import.select", SelectName(mode),
                     "no step selected (no frame has a pose within import.max_pose_gap_s?)");
  }
}

void CheckGrouping(size_t frames, const ImportOptions& o, const std::string& where) {
  if (frames % static_cast<size_t>(o.views_per_step) != 0) {
    throw InputError(where, "frames", std::to_string(frames),
                     "not a multiple of import.views_per_step = " + std::to_string(o.views_per_step) +
                         " (mismatched counts)");
  }
}

// Each group's pose on `trajectory` at its first frame's timestamp.
std::vector<std::optional<common::tum::Pose>> GroupPoses(const std::vector<Frame>& frames,
                                                         const std::vector<common::tum::Pose>& trajectory,
                                                         const ImportOptions& o) {
  std::vector<std::optional<common::tum::Pose>> out;
  for (size_t g = 0; g * static_cast<size_t>(o.views_per_step) < frames.size(); ++g) {
    common::tum::Pose p;
    const Frame& f = frames[g * static_cast<size_t>(o.views_per_step)];
    if (!trajectory.empty() && common::tum::Interpolate(trajectory, f.timestamp, o.max_pose_gap_s, &p)) {
      out.emplace_back(p);
    } else {
      out.emplace_back(std::nullopt);
    }
  }
  return out;
}

void CheckDir(const std::string& dir, const char* flag) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, flag, dir, "no such directory");
}

// The number a whole file stem spells, if it does.
std::optional<double> StemNumber(const std::string& stem) {
  if (stem.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(stem.c_str(), &end);
  if (end == stem.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

void ImportOptions::Visit(common::OptionsVisitor& v) {
  v.Field("views_per_step", &views_per_step,
          "consecutive frames fused into one step, left to right, [1, 8] (an exported run: its views per step)");
  common::VisitEnum(v, "select", &select, {"auto", "distance", "stride", "all"},
                    "which steps to map: auto (distance with a trajectory, else stride) | distance | stride | all");
  v.Field("min_distance_m", &min_distance_m,
          "distance: a step once the camera moved this far from the last step, m, (0, 100] (thesis 5.2.6: 1 m)");
  v.Field("stride", &stride, "stride: every this many steps, [1, 100000] (30: one a second at TUM's 30 Hz)");
  v.Field("max_pose_gap_s", &max_pose_gap_s,
          "a frame's pose is interpolated between trajectory poses at most this far apart, s, (0, 60]");
  v.Field("companions", &companions, "use rgb_hi.txt's high-resolution companions when present");
}

std::string ImportOptions::Validate() const {
  return common::FirstError({common::CheckRange("views_per_step", views_per_step, 1, 8),
                             min_distance_m > 0 ? common::CheckRange("min_distance_m", min_distance_m, 0, 100)
                                                : "min_distance_m = " + common::FormatShortest(min_distance_m) +
                                                      ": must be in (0, 100]",
                             common::CheckRange("stride", stride, 1, 100000),
                             max_pose_gap_s > 0 ? common::CheckRange("max_pose_gap_s", max_pose_gap_s, 0, 60)
                                                : "max_pose_gap_s = " + common::FormatShortest(max_pose_gap_s) +
                                                      ": must be in (0, 60]"});
}

InputSequence ReadStepsFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "", "cannot open steps file");
  const fs::path base = fs::path(path).parent_path();
  InputSequence seq;
  seq.source = "steps";
  seq.path = path;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    InputStep step;
    step.line = number;
    step.where = path + ":" + std::to_string(number);
    for (std::string w; words >> w;) {
      const fs::path p = Resolve(base, w);
      if (!IsFile(p)) throw InputError(step.where, "image", w, "no such image file");
      step.images.push_back(p.string());
      step.written.push_back(w);
    }
    if (!step.images.empty()) {
      seq.frames += static_cast<int>(step.images.size());
      seq.steps.push_back(std::move(step));
    }
  }
  if (seq.steps.empty()) throw InputError(path, "", "", "no steps (each line lists one step's images)");
  seq.selection = "all: " + std::to_string(seq.steps.size()) + " steps of the steps file";
  return seq;
}

InputSequence ReadTumSequence(const std::string& dir, const ImportOptions& o) {
  common::ThrowIfInvalid(o.Validate(), "<arguments>", "import");
  CheckDir(dir, "--tum");
  const fs::path base(dir);
  const std::string rgb_txt = (base / "rgb.txt").string();
  if (!IsFile(rgb_txt)) throw InputError(rgb_txt, "", "", "missing: a TUM RGB-D sequence lists its frames in rgb.txt");
  const auto rgb = common::tum::ReadList(rgb_txt);
  std::vector<common::tum::ListEntry> hi;
  const std::string hi_txt = (base / "rgb_hi.txt").string();
  if (o.companions && IsFile(hi_txt)) {
    hi = common::tum::ReadList(hi_txt);
    if (hi.size() != rgb.size()) {
      throw InputError(hi_txt, "entries", std::to_string(hi.size()),
                       "rgb.txt lists " + std::to_string(rgb.size()) + " frames (mismatched counts)");
    }
  }
  InputSequence seq;
  seq.source = "tum";
  seq.path = dir;
  std::vector<Frame> frames;
  for (size_t i = 0; i < rgb.size(); ++i) {
    Frame f;
    f.where = rgb_txt + ":" + std::to_string(rgb[i].line);
    f.line = rgb[i].line;
    f.timestamp = rgb[i].timestamp;
    f.has_timestamp = true;
    f.written = rgb[i].file;
    const fs::path p = Resolve(base, rgb[i].file);
    if (!IsFile(p)) throw InputError(f.where, "filename", rgb[i].file, "missing frame: no such image file");
    f.image = p.string();
    if (!hi.empty()) {
      const std::string where = hi_txt + ":" + std::to_string(hi[i].line);
      if (hi[i].stamp != rgb[i].stamp) {
        throw InputError(where, "timestamp", hi[i].stamp,
                         "differs from rgb.txt's entry " + std::to_string(i + 1) + " (" + rgb[i].stamp + ")");
      }
      const fs::path q = Resolve(base, hi[i].file);
      if (!IsFile(q)) throw InputError(where, "filename", hi[i].file, "missing frame: no such image file");
      f.hi = q.string();
    }
    frames.push_back(std::move(f));
  }
  seq.frames = static_cast<int>(frames.size());
  CheckGrouping(frames.size(), o, rgb_txt);
  std::vector<common::tum::Pose> trajectory;
  const std::string gt = (base / "groundtruth.txt").string();
  if (IsFile(gt)) {
    trajectory = common::tum::ReadTrajectory(gt);
    seq.trajectory = gt;
  }
  PickSteps(frames, GroupPoses(frames, trajectory, o), o, seq.trajectory, &seq);
  return seq;
}

InputSequence ReadImageFolder(const std::string& dir, const std::string& poses, const ImportOptions& o) {
  common::ThrowIfInvalid(o.Validate(), "<arguments>", "import");
  CheckDir(dir, "--images");
  static const std::vector<std::string> kExtensions = {".png", ".jpg", ".jpeg", ".bmp", ".ppm",
                                                       ".pgm", ".tif", ".tiff", ".webp"};
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (IsFile(e.path()) && std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end()) {
      files.push_back(e.path());
    }
  }
  if (files.empty()) throw InputError(dir, "--images", dir, "no image files (png, jpg, bmp, ppm, pgm, tif, webp)");
  // Timestamps from the stems when every stem is a number, else the order of the names.
  bool numeric = true;
  for (const fs::path& f : files) numeric = numeric && StemNumber(f.stem().string()).has_value();
  std::vector<Frame> frames;
  for (const fs::path& f : files) {
    Frame fr;
    fr.image = f.string();
    fr.written = f.filename().string();
    fr.where = f.string();
    if (numeric) {
      fr.timestamp = *StemNumber(f.stem().string());
      fr.has_timestamp = true;
    }
    frames.push_back(std::move(fr));
  }
  std::sort(frames.begin(), frames.end(), [numeric](const Frame& a, const Frame& b) {
    return numeric && a.timestamp != b.timestamp ? a.timestamp < b.timestamp : a.written < b.written;
  });
  for (size_t i = 0; i < frames.size(); ++i) {
    if (!numeric) frames[i].timestamp = static_cast<double>(i);
    if (i > 0 && numeric && frames[i].timestamp == frames[i - 1].timestamp) {
      throw InputError(frames[i].image, "timestamp", common::tum::FormatTimestamp(frames[i].timestamp),
                       "the same timestamp as " + frames[i - 1].written);
    }
  }
  InputSequence seq;
  seq.source = "images";
  seq.path = dir;
  seq.frames = static_cast<int>(frames.size());
  CheckGrouping(frames.size(), o, dir);
  std::vector<common::tum::Pose> trajectory;
  if (!poses.empty()) {
    if (!numeric) {
      throw InputError(poses, "--poses", poses,
                       "the images' names are not timestamps (e.g. 1305031102.175304.png), so no pose can be matched");
    }
    trajectory = common::tum::ReadTrajectory(poses);
    seq.trajectory = poses;
  }
  PickSteps(frames, GroupPoses(frames, trajectory, o), o, seq.trajectory, &seq);
  return seq;
}

}  // namespace splintr::cli
