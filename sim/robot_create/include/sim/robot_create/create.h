// sim::CreateSim — a Bullet-simulated iRobot Create carrying the thesis's tripod webcam and
// Kinect (thesis §5.2.6), with wheel odometry and a bump sensor. The cameras and their mounts
// on R are sim::CameraConfig (sim/camera): X_WC = X_WR() · X_RC.
//
// Model vs state: CreateOptions / OdometryOptions are the model (plain, validated, visited
// for YAML); CreateSim owns the Bullet world and the robot's state.
//
// Frames (REP-103): W world (z = 0 on the floor), R robot base (origin on the floor under the
// disc's centre, x forward, y left, z up), O odometry (coincides with W at construction; a
// kidnap moves R but not O's belief), C webcam link frame, D depth-camera link frame
// (x = viewing direction, y left, z up).
//
// Physics (see create.cpp for the why): the disc body plus payload is one Bullet rigid body on
// a planar joint over the flat floor (x, y, yaw free), colliding through its rim with the
// static world mesh (walls, doors, props). Each drive wheel is a speed-controlled motor whose
// tyre pushes the body through a Coulomb-limited traction force at its contact point, so
// wheels slip when the body is blocked (e.g. against a wall) and the encoders keep counting.
// Casters are free swivels (no planar force); fixed step 1/physics_rate_hz.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "common/options.h"
#include "sim/camera/camera.h"
#include "sim/world/load.h"

namespace sim {

// A planar pose: position (metres) and heading (radians, CCW from +x) in some frame.
struct Pose2 {
  double x = 0.0;    // metres
  double y = 0.0;    // metres
  double yaw = 0.0;  // radians, wrapped to (-π, π]
  void Visit(common::OptionsVisitor& v);  // keys x, y, yaw
};

// The 4x4 homogeneous transform of a planar pose (z = 0, rotation about +z), in float:
// the one robot base pose X_WR of the simulator (runs, drives and `splintr-sim render
// --pose` all build it here, so the same pose gives the same frames).
glm::mat4 ToMat4(const Pose2& pose);

// Wraps an angle to (-π, π].
double WrapAngle(double angle_rad);

// Dimensions and dynamics of the Create and its payload. Sources:
//  [OI]   iRobot Create Open Interface (OI) Specification, iRobot 2006: Drive / Drive Direct
//         take wheel velocities in −500…500 mm/s; sensor stream period 15 ms.
//  [URDF] AutonomyLab/create_robot, ca_description/urdf/create_1.urdf (public Create model):
//         base cylinder r = 0.16495 m, length 0.0612 m, base_link 0.017 m above the floor,
//         mass 2 kg; wheel separation 0.26 m, wheel diameter 0.072 m; front caster at
//         x = +0.13 m (a free swivel: it carries weight but exerts no planar force).
//  [T]    thesis §4.2.1 / §5.2.6: webcam on a tripod ≈ 3 ft above the robot, tilted up ≈ 45°,
//         Kinect for depth.
struct CreateOptions {
  double body_radius_m = 0.16495;      // disc radius, m, [0.05, 1]            [URDF]
  double body_height_m = 0.0612;       // disc thickness, m, [0.01, 0.5]       [URDF]
  double body_clearance_m = 0.017;     // disc bottom above floor, m, [0, 0.1] [URDF]
  double body_mass_kg = 2.0;           // Create without payload, kg, (0, 50]  [URDF]
  double wheel_base_m = 0.26;          // distance between drive wheels, m, (0, 2·radius) [URDF]
  double wheel_diameter_m = 0.072;     // drive wheel diameter, m, (0, 0.3]    [URDF]
  double max_wheel_speed_mps = 0.5;    // per-wheel speed cap, m/s, (0, 2]      [OI 500 mm/s]
  double max_wheel_accel_mps2 = 1.0;   // motor acceleration limit, m/s², (0, 20] (assumed)
  double payload_mass_kg = 1.45;       // tripod ≈ 0.8 kg + Kinect v1 ≈ 0.55 kg + C910 webcam
                                       // ≈ 0.1 kg, kg, [0, 20]
  double payload_com_height_m = 0.45;  // payload centre of mass above floor, m, [0, 2];
                                       // a tripod mast up to the webcam at ≈ 0.99 m   [T]
  double payload_radius_m = 0.05;      // payload radius of gyration about z, m, [0, 0.5]
  double tyre_friction = 0.8;          // Coulomb μ of rubber tyre on floor, [0.05, 2]
  double drive_load_fraction = 0.8;    // share of the weight on the two drive wheels, (0, 1]
  double traction_gain = 0.25;         // fraction of tyre slip velocity removed per physics
                                       // step (stiffness of the tyre model), (0, 0.5]
  double gravity_mps2 = 9.81;          // m/s², (0, 20]
  double physics_rate_hz = 240.0;      // fixed Bullet step rate, Hz, [60, 2000]
  double control_rate_hz = 60.0;       // control-loop rate, Hz, (0, physics_rate_hz], must
                                       // divide physics_rate_hz; ≈ the OI's 15 ms stream [OI]
  double bumper_half_angle_rad = 1.7453;  // bumper covers |bearing| ≤ this, rad, (0, π]
                                          // (Create: front half plus a little, 100°)
  double bumper_centre_rad = 0.2618;   // |bearing| ≤ this fires both left and right, rad,
                                       // [0, bumper_half_angle_rad] (15°)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;        // empty = ok, else "key = value: problem"
};

// Wheel odometry error model (all errors drawn from a generator seeded in CreateSim).
struct OdometryOptions {
  double left_scale_error = 0.0;       // systematic left-wheel distance error (slip, wear),
                                       // fraction, [-0.5, 0.5]
  double right_scale_error = 0.0;      // systematic right-wheel distance error, fraction,
                                       // [-0.5, 0.5]
  double wheel_base_error = 0.0;       // odometry's wheel base = true·(1 + this), [-0.5, 0.5]
  double noise_per_sqrt_m = 0.0;       // random wheel-distance error σ per √(metre rolled),
                                       // m/√m, [0, 0.2]; 0 = off
  double slip_probability = 0.0;       // chance per control tick that a wheel's increment is
                                       // lost (slip), [0, 1]
  // Defaults: a perfect odometer (ours; scenarios and drives add error explicitly).
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;        // empty = ok, else "key = value: problem"
};

// Left/right bump switches of the Create's front bumper (OI packet 7 bits 0-1).
struct BumpState {
  bool left = false;
  bool right = false;
  bool any() const { return left || right; }
};

// Wheel encoders: cumulative rotation of each drive wheel (true, before the odometry error
// model), as angle and as distance rolled by the tyre (angle · wheel_diameter_m / 2).
struct WheelEncoders {
  double left_m = 0.0;     // m
  double right_m = 0.0;    // m
  double left_rad = 0.0;   // rad
  double right_rad = 0.0;  // rad
};

class CreateSim {
 public:
  // Builds a Bullet world from `statics` (floor, walls, door leaves as posed) and places the
  // robot at `start_W`. Odometry starts at `start_W` too. All noise comes from `seed`.
  // Throws std::invalid_argument if an options struct is invalid or the mesh is malformed.
  CreateSim(const CollisionTriangles& statics, const CreateOptions& options,
            const OdometryOptions& odometry, const Pose2& start_W, uint64_t seed);
  ~CreateSim();
  CreateSim(const CreateSim&) = delete;
  CreateSim& operator=(const CreateSim&) = delete;

  // Commands: body speed v (m/s, +forward) and turn rate ω (rad/s, +CCW). Wheel speeds are
  // v ∓ ω·b/2, scaled down together to the per-wheel cap so the curvature is kept.
  void Drive(double v_mps, double omega_radps);
  void DriveWheels(double left_mps, double right_mps);
  void Stop() { DriveWheels(0.0, 0.0); }

  // Advances one control tick (physics_rate_hz / control_rate_hz fixed Bullet steps).
  void Step();
  // Advances whole ticks covering at least `seconds`.
  void Run(double seconds);

  // Sensors (what the robot knows).
  const Pose2& OdometryPose() const;        // X_OR integrated from the encoders, O = W at start
  const WheelEncoders& Encoders() const;    // true tyre rotation, m (no error model)
  BumpState Bump() const;                   // bumper state during the last control tick
  double Time() const;                      // simulated seconds since construction

  // Ground truth — for scoring and for placing the cameras, never a sensor.
  Pose2 TruePose_W() const;
  glm::mat4 X_WR() const;
  double TrueSpeed() const;                 // |planar velocity| of the base, m/s
  double TrueTurnRate() const;              // yaw rate, rad/s
  // The cameras' motion at this instant (TrueSpeed, TrueTurnRate, Time), for a capture.
  CaptureMotion CameraMotion() const;

  // Kidnap: teleports the robot (at rest) to `pose_W`. Odometry is not told.
  void Teleport(const Pose2& pose_W);
  // Replaces the static world (a door opened or closed, a prop moved). Same checks as the
  // constructor; the robot keeps its pose and velocity.
  void SetStatics(const CollisionTriangles& statics);

  int64_t PhysicsSteps() const;             // Bullet steps taken so far
  const CreateOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
