// Exporting a run to other tools' formats (issue 19, docs/datasets.md §2): `splintr-sim export
// RUN_DIR --format tum-rgbd|vpr|kitti-poses --out DIR`. RUN_DIR is a `splintr-sim run` output
// (scenario.yaml + views.jsonl + truth.jsonl + frames/) or a `splintr-sim drive` output
// (drive.yaml + poses.json + stop_NNN/). Every format also writes truth.json, the testbed's
// ground truth of the exported steps.
//
// Frames (REP-103): W world, R robot base, C the webcam's link frame (x forward, y left, z up),
// C_opt its optical frame (z forward, x right, y down), D the depth camera's link frame. Poses
// written are X_W,C_opt = X_WR · X_RC · X_C,Copt.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "common/options.h"
#include "sim/camera/camera.h"
#include "testbed/scenario.h"

namespace testbed {

struct ExportOptions {
  std::string format = "tum-rgbd";  // tum-rgbd, vpr or kitti-poses (ExportFormats())
  double tolerance_m = 1.5;         // vpr ground truth: database steps this close to a query
                                    // (ground-truth positions), m, (0, 100]; ScoreOptions's default
  double depth_factor = 5000.0;     // tum-rgbd depth PNG units per metre, [1, 1e5] (TUM: 5000)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

const std::vector<std::string>& ExportFormats();

// What an export wrote.
struct ExportResult {
  std::string source;  // "run" or "drive"
  int frames = 0;      // exported views (tum-rgbd, kitti-poses: one per line)
  int steps = 0;       // exported steps (truth.json)
  int database = 0;    // vpr: database steps (first visits of a place)
  int queries = 0;     // vpr: query steps (later visits)
  int empty_depth = 0; // tum-rgbd: frames whose registered depth has no valid pixel (the thesis
                       // rig's Kinect and webcam views do not overlap within the Kinect's range)
  double seconds = 0;  // wall time of the export
};

// Exports `run_dir` into `out_dir` (written into a temporary sibling, renamed at the end; an
// earlier export there, recognised by its truth.json, is replaced). Throws common::InputError
// naming the file, field and value on bad input: no such directory, neither a run nor a drive,
// a missing frame file, a run without depth frames (tum-rgbd: export_frames off), an unknown
// format, or an existing non-export `out_dir`.
ExportResult ExportRun(const std::string& run_dir, const std::string& out_dir, const ExportOptions& options);

// The pose X_W,C_opt of the webcam's optical frame for the robot base pose X_WR (planar, as
// sim::ToMat4) and the webcam's mount.
Eigen::Isometry3d OpticalPose_W(const Pose2D& X_WR, const sim::CameraConfig& webcam);

// A unit quaternion of a rotation, with w >= 0.
Eigen::Quaterniond UnitQuaternion(const Eigen::Matrix3d& R);

// The depth camera's image (CV_16UC1 millimetres along its optical axis, 0 = invalid, of
// `depth_camera`'s output intrinsics) registered to the webcam: each valid pixel's centre
// back-projected to a point p_D, moved into the webcam's frame by X_CD = X_RC⁻¹ · X_RD (the two
// mounts), projected through the webcam's output intrinsics; each webcam pixel keeps its
// nearest point's depth along the webcam's optical axis, times `depth_factor` (rounded;
// 0 = nothing seen, or beyond 65535 units). Returns CV_16UC1 of the webcam's output size.
cv::Mat RegisterDepth(const cv::Mat& depth_mm, const sim::CameraConfig& depth_camera, const sim::CameraConfig& webcam,
                      double depth_factor = 5000.0);

}  // namespace testbed
