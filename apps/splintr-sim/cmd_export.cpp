// `splintr-sim export RUN_DIR --format tum-rgbd|vpr|kitti-poses --out DIR [--tolerance-m M]`:
// a run's (or a drive's) frames and ground truth in other tools' layouts (testbed/export.h):
// the TUM RGB-D benchmark's (registered depth, optical-frame trajectory, ORB-SLAM2 settings),
// a VPR database/queries split with its ground truth, or KITTI's pose list. Bad input is one
// line and exit 2 (main).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "testbed/export.h"

void AddExportCommand(CLI::App& app) {
  struct Args {
    std::string run_dir, out;
    testbed::ExportOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("export",
                         "Export a splintr-sim run or drive output as a TUM RGB-D sequence, a VPR database/queries "
                         "split or KITTI poses, each with the testbed's ground truth (truth.json)");
  cmd->add_option("RUN_DIR", args->run_dir,
                  "a splintr-sim run output (run with --set export_frames=true for "
                  "tum-rgbd) or a splintr-sim drive output")
      ->required();
  cmd->add_option("--format", args->options.format, "tum-rgbd, vpr or kitti-poses")->required();
  cmd->add_option("--out", args->out, "output directory (written whole, then renamed into place)")->required();
  cmd->add_option("--tolerance-m", args->options.tolerance_m,
                  "vpr: database steps within this distance of a query are its ground truth, m (default 1.5)");
  cmd->callback([args] {
    const testbed::ExportResult r = testbed::ExportRun(args->run_dir, args->out, args->options);
    std::printf("export %s: %s of %d steps, %d frames", args->options.format.c_str(), r.source.c_str(), r.steps,
                r.frames);
    if (args->options.format == "vpr") std::printf(" (%d database, %d query steps)", r.database, r.queries);
    std::printf(", %.1f s -> %s\n", r.seconds, args->out.c_str());
    if (r.empty_depth > 0) {
      std::fprintf(stderr,
                   "splintr-sim export: the registered depth is empty in %d of %d frames: the depth camera sees "
                   "nothing the webcam sees within its range (the thesis rig; README \"Using our worlds in other "
                   "tools\" gives a rig for RGB-D tools)\n",
                   r.empty_depth, r.frames);
    }
  });
}
