// CreateSim: Bullet dynamics, tyre model, encoders, odometry and bump sensor.
//
// Why this drive model: a Create's drive wheels are speed-controlled motors under a light,
// low, round body on flat hallway floors. Wheel bodies on hinge motors, or wheel/caster
// spheres resting on the world mesh, make Bullet's contacts the weak point: where a sphere
// crosses the internal edge between two coplanar floor triangles its contact normal tilts
// (we measured 2-3° of yaw slip per 90° turn across the diagonal of a hallway's 2 x 11 m
// floor quad). So the body is a disc on a planar joint (x, y, yaw free; height, roll and
// pitch held by the flat floor, which also carries its weight) and collides with the world
// mesh only through its rim: walls, door leaves and props stop it and fire the bumper. Each
// motor-driven wheel acts through a tyre force at its contact point, proportional to the
// tyre's slip velocity (wheel surface speed minus ground speed of that point) and
// Coulomb-limited by μ·N (N from the weight on the drive wheels). On free floor the wheels
// roll (slip → 0); against a wall the force saturates, the tyres spin and the encoders
// over-count, as on the real robot. The casters are free swivel casters: no planar force.
#include "sim/robot_create/create.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>

namespace sim {

namespace {
constexpr double kPi = 3.14159265358979323846;

}  // namespace

// ---------------------------------------------------------------------------------------
// Pose helpers

double WrapAngle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

void Pose2::Visit(common::OptionsVisitor& v) {
  v.Field("x", &x, "m");
  v.Field("y", &y, "m");
  v.Field("yaw", &yaw, "rad, counter-clockwise from +x");
}

glm::mat4 ToMat4(const Pose2& p) {
  glm::mat4 X(1.0f);
  const float c = static_cast<float>(std::cos(p.yaw)), s = static_cast<float>(std::sin(p.yaw));
  X[0] = glm::vec4(c, s, 0.0f, 0.0f);   // column 0: R's x axis in W
  X[1] = glm::vec4(-s, c, 0.0f, 0.0f);  // column 1: R's y axis in W
  X[3] = glm::vec4(static_cast<float>(p.x), static_cast<float>(p.y), 0.0f, 1.0f);
  return X;
}

// ---------------------------------------------------------------------------------------
// Options

void CreateOptions::Visit(common::OptionsVisitor& v) {
  v.Field("body_radius_m", &body_radius_m, "disc radius, m, [0.05, 1] (AutonomyLab create_1.urdf: 0.16495)");
  v.Field("body_height_m", &body_height_m, "disc thickness, m, [0.01, 0.5] (URDF: 0.0612)");
  v.Field("body_clearance_m", &body_clearance_m, "disc bottom above the floor, m, [0, 0.1] (URDF: 0.017)");
  v.Field("body_mass_kg", &body_mass_kg, "Create without payload, kg, (0, 50] (URDF: 2)");
  v.Field("wheel_base_m", &wheel_base_m, "distance between the drive wheels, m, (0, 2 body_radius_m) (URDF: 0.26)");
  v.Field("wheel_diameter_m", &wheel_diameter_m, "drive wheel diameter, m, (0, 0.3] (URDF: 0.072)");
  v.Field("max_wheel_speed_mps", &max_wheel_speed_mps, "per-wheel speed cap, m/s, (0, 2] (Open Interface: 500 mm/s)");
  v.Field("max_wheel_accel_mps2", &max_wheel_accel_mps2, "motor acceleration limit, m/s^2, (0, 20] (assumed)");
  v.Field("payload_mass_kg", &payload_mass_kg,
          "tripod 0.8 + Kinect v1 0.55 + C910 webcam 0.1, kg, [0, 20]");
  v.Field("payload_com_height_m", &payload_com_height_m,
          "payload centre of mass above the floor, m, [0, 2] (a mast up to the webcam, thesis 4.2.1)");
  v.Field("payload_radius_m", &payload_radius_m, "payload radius of gyration about z, m, [0, 0.5]");
  v.Field("tyre_friction", &tyre_friction, "Coulomb mu of the rubber tyre on the floor, [0.05, 2]");
  v.Field("drive_load_fraction", &drive_load_fraction, "share of the weight on the two drive wheels, (0, 1]");
  v.Field("traction_gain", &traction_gain, "fraction of tyre slip velocity removed per physics step, (0, 0.5]");
  v.Field("gravity_mps2", &gravity_mps2, "m/s^2, (0, 20]");
  v.Field("physics_rate_hz", &physics_rate_hz, "fixed Bullet step rate, Hz, [60, 2000]");
  v.Field("control_rate_hz", &control_rate_hz,
          "control-loop rate, Hz, (0, physics_rate_hz], divides physics_rate_hz (Open Interface: 15 ms stream)");
  v.Field("bumper_half_angle_rad", &bumper_half_angle_rad, "bumper covers |bearing| <= this, rad, (0, pi] (100 deg)");
  v.Field("bumper_centre_rad", &bumper_centre_rad,
          "|bearing| <= this fires both switches, rad, [0, bumper_half_angle_rad] (15 deg)");
}

std::string CreateOptions::Validate() const {
  using common::CheckRange;
  const std::string e = common::FirstError({
      CheckRange("body_radius_m", body_radius_m, 0.05, 1.0),
      CheckRange("body_height_m", body_height_m, 0.01, 0.5),
      CheckRange("body_clearance_m", body_clearance_m, 0.0, 0.1),
      CheckRange("body_mass_kg", body_mass_kg, 1e-3, 50.0),
      CheckRange("wheel_base_m", wheel_base_m, 1e-3, 2.0 * body_radius_m),
      CheckRange("wheel_diameter_m", wheel_diameter_m, 1e-3, 0.3),
      CheckRange("max_wheel_speed_mps", max_wheel_speed_mps, 1e-3, 2.0),
      CheckRange("max_wheel_accel_mps2", max_wheel_accel_mps2, 1e-3, 20.0),
      CheckRange("payload_mass_kg", payload_mass_kg, 0.0, 20.0),
      CheckRange("payload_com_height_m", payload_com_height_m, 0.0, 2.0),
      CheckRange("payload_radius_m", payload_radius_m, 0.0, 0.5),
      CheckRange("tyre_friction", tyre_friction, 0.05, 2.0),
      CheckRange("drive_load_fraction", drive_load_fraction, 1e-3, 1.0),
      CheckRange("traction_gain", traction_gain, 1e-3, 0.5),
      CheckRange("gravity_mps2", gravity_mps2, 1e-3, 20.0),
      CheckRange("physics_rate_hz", physics_rate_hz, 60.0, 2000.0),
      CheckRange("control_rate_hz", control_rate_hz, 1e-3, physics_rate_hz),
      CheckRange("bumper_half_angle_rad", bumper_half_angle_rad, 1e-3, kPi),
      CheckRange("bumper_centre_rad", bumper_centre_rad, 0.0, bumper_half_angle_rad),
  });
  if (!e.empty()) return e;
  const double ratio = physics_rate_hz / control_rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9) {
    std::ostringstream s;
    s << "control_rate_hz = " << control_rate_hz << ": must divide physics_rate_hz = " << physics_rate_hz;
    return s.str();
  }
  return "";
}

void OdometryOptions::Visit(common::OptionsVisitor& v) {
  v.Field("left_scale_error", &left_scale_error, "systematic left-wheel distance error (slip, wear), fraction, [-0.5, 0.5]");
  v.Field("right_scale_error", &right_scale_error, "systematic right-wheel distance error, fraction, [-0.5, 0.5]");
  v.Field("wheel_base_error", &wheel_base_error, "odometry's wheel base = true (1 + this), [-0.5, 0.5]");
  v.Field("noise_per_sqrt_m", &noise_per_sqrt_m, "random wheel-distance error sigma per sqrt(m rolled), m/sqrt(m), [0, 0.2]");
  v.Field("slip_probability", &slip_probability, "chance per control tick that a wheel's increment is lost, [0, 1]");
}

std::string OdometryOptions::Validate() const {
  using common::CheckRange;
  return common::FirstError({CheckRange("left_scale_error", left_scale_error, -0.5, 0.5),
                             CheckRange("right_scale_error", right_scale_error, -0.5, 0.5),
                             CheckRange("wheel_base_error", wheel_base_error, -0.5, 0.5),
                             CheckRange("noise_per_sqrt_m", noise_per_sqrt_m, 0.0, 0.2),
                             CheckRange("slip_probability", slip_probability, 0.0, 1.0)});
}

// ---------------------------------------------------------------------------------------
// The simulation

struct CreateSim::Impl {
  CreateOptions opt;
  OdometryOptions odo;
  std::mt19937_64 rng;

  // Bullet world. Declaration order = construction order; ~Impl removes bodies first.
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> mesh;
  std::unique_ptr<btBvhTriangleMeshShape> static_shape;
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::unique_ptr<btRigidBody> static_body;
  std::vector<std::unique_ptr<btCollisionShape>> robot_children;
  std::unique_ptr<btCompoundShape> robot_shape;
  std::unique_ptr<btRigidBody> robot;

  // Derived constants.
  double dt = 1.0 / 240.0;     // physics step, s
  int steps_per_tick = 4;      // physics steps per control tick
  double mass = 0.0;           // body + payload, kg
  double com_height = 0.0;     // centre of mass above floor, m
  double izz = 0.0;            // yaw inertia about the COM, kg·m²

  // State.
  double cmd_left = 0.0, cmd_right = 0.0;      // commanded tyre speeds, m/s
  double wheel_left = 0.0, wheel_right = 0.0;  // actual tyre surface speeds, m/s
  WheelEncoders encoders;
  WheelEncoders encoders_at_last_odometry;
  Pose2 odometry;
  BumpState bump;
  double time = 0.0;
  int64_t physics_steps = 0;

  ~Impl() {
    if (world) {
      if (robot) world->removeRigidBody(robot.get());
      if (static_body) world->removeRigidBody(static_body.get());
    }
  }

  // Builds the static triangle mesh body.
  void BuildStatics(const CollisionTriangles& statics) {
    // Checked before anything changes, so a bad replacement leaves the old world intact.
    if (statics.indices.empty() || statics.indices.size() % 3 != 0)
      throw std::invalid_argument("CreateSim: static collision has " +
                                  std::to_string(statics.indices.size()) +
                                  " indices (need a positive multiple of 3)");
    for (uint32_t i : statics.indices) {
      if (i >= statics.vertices_W.size())
        throw std::invalid_argument("CreateSim: static collision index " + std::to_string(i) +
                                    " >= vertex count " +
                                    std::to_string(statics.vertices_W.size()));
    }
    if (static_body) {  // replacing: the old body leaves the world first
      world->removeRigidBody(static_body.get());
      static_body.reset();
      static_shape.reset();
      mesh.reset();
    }
    vertices.clear();
    indices.clear();
    vertices.reserve(statics.vertices_W.size() * 3);
    for (const glm::vec3& p : statics.vertices_W) {
      vertices.push_back(p.x);
      vertices.push_back(p.y);
      vertices.push_back(p.z);
    }
    indices.reserve(statics.indices.size());
    for (uint32_t i : statics.indices) indices.push_back(static_cast<int>(i));
    mesh = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(indices.size() / 3), indices.data(), 3 * static_cast<int>(sizeof(int)),
        static_cast<int>(statics.vertices_W.size()), vertices.data(),
        3 * static_cast<int>(sizeof(btScalar)));
    static_shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, static_shape.get());
    info.m_friction = 1.0;
    info.m_restitution = 0.0;
    static_body = std::make_unique<btRigidBody>(info);
    world->addRigidBody(static_body.get());
  }

  // Builds the robot: the disc, mass and inertia of disc and payload, the planar joint.
  void BuildRobot(const Pose2& start) {
    const double zb = opt.body_clearance_m + 0.5 * opt.body_height_m;  // disc centre height
    mass = opt.body_mass_kg + opt.payload_mass_kg;
    com_height = (opt.body_mass_kg * zb + opt.payload_mass_kg * opt.payload_com_height_m) / mass;
    const double r = opt.body_radius_m, h = opt.body_height_m;
    // Inertia about the COM: solid disc + payload (radius of gyration about z; a point mass
    // at its height for roll/pitch), parallel-axis shifted.
    izz = 0.5 * opt.body_mass_kg * r * r +
          opt.payload_mass_kg * opt.payload_radius_m * opt.payload_radius_m;
    const double dzb = zb - com_height, dzp = opt.payload_com_height_m - com_height;
    const double ixx = opt.body_mass_kg * (3.0 * r * r + h * h) / 12.0 +
                       opt.body_mass_kg * dzb * dzb + opt.payload_mass_kg * dzp * dzp +
                       0.5 * opt.payload_mass_kg * opt.payload_radius_m * opt.payload_radius_m;

    // One child shape in the COM frame: the disc, its bottom body_clearance_m above the floor.
    // The wheels and casters are not collision shapes: the floor's support is the planar
    // constraint below (see the file comment), the wheels act through ApplyTyreForces.
    robot_shape = std::make_unique<btCompoundShape>();
    auto disc = std::make_unique<btCylinderShapeZ>(btVector3(r, r, 0.5 * h));
    disc->setMargin(0.002);
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(0.0, 0.0, zb - com_height));
    robot_shape->addChildShape(t, disc.get());
    robot_children.push_back(std::move(disc));

    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, robot_shape.get(),
                                                  btVector3(ixx, ixx, izz));
    info.m_friction = 0.0;  // tyre forces are applied explicitly; rim slides on walls
    info.m_rollingFriction = 0.0;
    info.m_restitution = 0.0;
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    robot = std::make_unique<btRigidBody>(info);
    // Planar joint: x, y and yaw free; height, roll and pitch held by the floor.
    robot->setLinearFactor(btVector3(1.0, 1.0, 0.0));
    robot->setAngularFactor(btVector3(0.0, 0.0, 1.0));
    robot->setActivationState(DISABLE_DEACTIVATION);
    world->addRigidBody(robot.get());
    robot->setGravity(btVector3(0.0, 0.0, 0.0));  // weight carried by the floor (in f_max)
    Place(start);
  }

  // Puts the robot at rest at `p` (wheels touching the floor at z = 0).
  void Place(const Pose2& p) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(p.x, p.y, com_height));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), p.yaw));
    robot->setWorldTransform(t);
    robot->setInterpolationWorldTransform(t);
    robot->setLinearVelocity(btVector3(0, 0, 0));
    robot->setAngularVelocity(btVector3(0, 0, 0));
    robot->clearForces();
    world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
        robot->getBroadphaseHandle(), dispatcher.get());
    world->updateSingleAabb(robot.get());
    cmd_left = cmd_right = wheel_left = wheel_right = 0.0;
  }

  double Yaw() const {
    const btMatrix3x3& b = robot->getWorldTransform().getBasis();
    return std::atan2(b[1][0], b[0][0]);
  }

  // Tyre forces at the two drive-wheel contacts for one physics step.
  void ApplyTyreForces() {
    const double yaw = Yaw();
    const btVector3 f(std::cos(yaw), std::sin(yaw), 0.0);   // forward in W
    const btVector3 l(-std::sin(yaw), std::cos(yaw), 0.0);  // left in W
    btVector3 v = robot->getLinearVelocity();
    v.setZ(0.0);
    const btVector3 w(0.0, 0.0, robot->getAngularVelocity().z());
    const double half_b = 0.5 * opt.wheel_base_m;
    // Effective mass of the body at a wheel contact along f (translation + yaw), and along l.
    const double m_long = 1.0 / (1.0 / mass + half_b * half_b / izz);
    const double m_lat = mass;
    const double f_max = opt.tyre_friction * opt.drive_load_fraction * mass * opt.gravity_mps2 / 2;
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? 1.0 : -1.0;  // left wheel at +y
      const double tyre_speed = side == 0 ? wheel_left : wheel_right;
      const btVector3 r = l * (s * half_b);     // contact relative to COM (horizontal)
      const btVector3 vc = v + w.cross(r);      // ground speed of the contact point
      const double slip_long = tyre_speed - vc.dot(f);
      const double slip_lat = -vc.dot(l);
      double fl = opt.traction_gain * m_long * slip_long / dt;
      double ft = opt.traction_gain * m_lat * slip_lat / dt;
      // Friction circle: |F| <= μ N.
      const double mag = std::hypot(fl, ft);
      if (mag > f_max) {
        fl *= f_max / mag;
        ft *= f_max / mag;
      }
      robot->applyForce(f * fl + l * ft, r);
    }
  }

  // Motors: ramp the tyre speeds toward their commands at the acceleration limit.
  void StepMotors() {
    const double dv = opt.max_wheel_accel_mps2 * dt;
    wheel_left += std::clamp(cmd_left - wheel_left, -dv, dv);
    wheel_right += std::clamp(cmd_right - wheel_right, -dv, dv);
    encoders.left_m += wheel_left * dt;
    encoders.right_m += wheel_right * dt;
    const double radius = 0.5 * opt.wheel_diameter_m;
    encoders.left_rad = encoders.left_m / radius;
    encoders.right_rad = encoders.right_m / radius;
  }

  // Bumper: any contact on the disc's rim within the bumper's arc.
  void SenseBump() {
    const int n = dispatcher->getNumManifolds();
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
      const bool robot_is_a = m->getBody0() == robot.get();
      if (!robot_is_a && m->getBody1() != robot.get()) continue;
      for (int j = 0; j < m->getNumContacts(); ++j) {
        const btManifoldPoint& pt = m->getContactPoint(j);
        if (pt.getDistance() > 1e-3) continue;
        if (std::abs(pt.m_normalWorldOnB.z()) > 0.5) continue;  // floor, not a wall
        const btVector3 p = robot_is_a ? pt.m_localPointA : pt.m_localPointB;  // COM frame
        if (std::hypot(p.x(), p.y()) < 0.5 * opt.body_radius_m) continue;
        const double bearing = std::atan2(p.y(), p.x());
        if (std::abs(bearing) > opt.bumper_half_angle_rad) continue;
        if (bearing >= -opt.bumper_centre_rad) bump.left = true;
        if (bearing <= opt.bumper_centre_rad) bump.right = true;
      }
    }
  }

  // Odometry from encoder increments through the error model, integrated at the midpoint
  // heading (standard differential-drive dead reckoning).
  void UpdateOdometry() {
    double dl = encoders.left_m - encoders_at_last_odometry.left_m;
    double dr = encoders.right_m - encoders_at_last_odometry.right_m;
    encoders_at_last_odometry = encoders;
    dl *= 1.0 + odo.left_scale_error;
    dr *= 1.0 + odo.right_scale_error;
    if (odo.noise_per_sqrt_m > 0.0) {
      std::normal_distribution<double> n01(0.0, 1.0);
      dl += odo.noise_per_sqrt_m * std::sqrt(std::abs(dl)) * n01(rng);
      dr += odo.noise_per_sqrt_m * std::sqrt(std::abs(dr)) * n01(rng);
    }
    if (odo.slip_probability > 0.0) {
      std::uniform_real_distribution<double> u01(0.0, 1.0);
      if (u01(rng) < odo.slip_probability) dl = 0.0;
      if (u01(rng) < odo.slip_probability) dr = 0.0;
    }
    const double d = 0.5 * (dl + dr);
    const double dyaw = (dr - dl) / (opt.wheel_base_m * (1.0 + odo.wheel_base_error));
    const double mid = odometry.yaw + 0.5 * dyaw;
    odometry.x += d * std::cos(mid);
    odometry.y += d * std::sin(mid);
    odometry.yaw = WrapAngle(odometry.yaw + dyaw);
  }
};

CreateSim::CreateSim(const CollisionTriangles& statics, const CreateOptions& options,
                     const OdometryOptions& odometry, const Pose2& start_W, uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  if (const std::string e = options.Validate(); !e.empty())
    throw std::invalid_argument("CreateOptions: " + e);
  if (const std::string e = odometry.Validate(); !e.empty())
    throw std::invalid_argument("OdometryOptions: " + e);
  Impl& s = *impl_;
  s.opt = options;
  s.odo = odometry;
  s.rng.seed(seed);
  s.dt = 1.0 / options.physics_rate_hz;
  s.steps_per_tick = static_cast<int>(std::lround(options.physics_rate_hz / options.control_rate_hz));

  // Bullet world with gravity −z.
  s.config = std::make_unique<btDefaultCollisionConfiguration>();
  s.dispatcher = std::make_unique<btCollisionDispatcher>(s.config.get());
  s.broadphase = std::make_unique<btDbvtBroadphase>();
  s.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  s.world = std::make_unique<btDiscreteDynamicsWorld>(s.dispatcher.get(), s.broadphase.get(),
                                                      s.solver.get(), s.config.get());
  s.world->setGravity(btVector3(0.0, 0.0, -options.gravity_mps2));

  s.BuildStatics(statics);
  s.BuildRobot(start_W);
  s.odometry = Pose2{start_W.x, start_W.y, WrapAngle(start_W.yaw)};
}

CreateSim::~CreateSim() = default;

void CreateSim::SetStatics(const CollisionTriangles& statics) {
  Impl& s = *impl_;
  s.BuildStatics(statics);
  // Contacts cached against the old mesh are stale.
  s.world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(s.robot->getBroadphaseHandle(),
                                                                          s.dispatcher.get());
  s.bump = BumpState{};  // a reading of the old world
}

void CreateSim::DriveWheels(double left, double right) {
  // Scale both wheels together to the cap so the commanded curvature is kept.
  const double cap = impl_->opt.max_wheel_speed_mps;
  const double peak = std::max(std::abs(left), std::abs(right));
  if (peak > cap) {
    left *= cap / peak;
    right *= cap / peak;
  }
  impl_->cmd_left = left;
  impl_->cmd_right = right;
}

void CreateSim::Drive(double v, double omega) {
  const double half_b = 0.5 * impl_->opt.wheel_base_m;
  DriveWheels(v - omega * half_b, v + omega * half_b);
}

void CreateSim::Step() {
  Impl& s = *impl_;
  s.bump = BumpState{};
  for (int i = 0; i < s.steps_per_tick; ++i) {
    s.StepMotors();
    s.ApplyTyreForces();
    // maxSubSteps = 0: exactly one internal step of dt (no interpolation).
    s.world->stepSimulation(s.dt, 0, s.dt);
    s.SenseBump();
    ++s.physics_steps;
  }
  s.time += s.dt * s.steps_per_tick;
  s.UpdateOdometry();
}

void CreateSim::Run(double seconds) {
  const double tick = 1.0 / impl_->opt.control_rate_hz;
  const int64_t n = static_cast<int64_t>(std::ceil(seconds / tick - 1e-9));
  for (int64_t i = 0; i < n; ++i) Step();
}

const Pose2& CreateSim::OdometryPose() const { return impl_->odometry; }
const WheelEncoders& CreateSim::Encoders() const { return impl_->encoders; }
BumpState CreateSim::Bump() const { return impl_->bump; }
double CreateSim::Time() const { return impl_->time; }
int64_t CreateSim::PhysicsSteps() const { return impl_->physics_steps; }
const CreateOptions& CreateSim::options() const { return impl_->opt; }

Pose2 CreateSim::TruePose_W() const {
  const btVector3& o = impl_->robot->getWorldTransform().getOrigin();
  return Pose2{o.x(), o.y(), impl_->Yaw()};
}

glm::mat4 CreateSim::X_WR() const { return ToMat4(TruePose_W()); }

double CreateSim::TrueSpeed() const {
  const btVector3 v = impl_->robot->getLinearVelocity();
  return std::hypot(v.x(), v.y());
}

double CreateSim::TrueTurnRate() const { return impl_->robot->getAngularVelocity().z(); }

CaptureMotion CreateSim::CameraMotion() const { return CaptureMotion{TrueSpeed(), TrueTurnRate(), Time()}; }

void CreateSim::Teleport(const Pose2& pose_W) { impl_->Place(pose_W); }

}  // namespace sim
