// Renderer options: validation, YAML loading, camera mounts and pose helpers.
#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <yaml-cpp/yaml.h>

#include "sim/render/renderer.h"

namespace sim {
namespace {

// "field = value is outside [lo, hi]" or empty.
template <typename T>
std::string Range(const char* field, T v, T lo, T hi) {
  if (v >= lo && v <= hi) return "";
  std::ostringstream os;
  os << field << " = " << v << " is outside [" << lo << ", " << hi << "]";
  return os.str();
}

std::string First(std::initializer_list<std::string> errors) {
  for (const auto& e : errors)
    if (!e.empty()) return e;
  return "";
}

// Rotation taking REP-103 link axes pitched up by `pitch_up` (about -y).
glm::mat4 Pitched(glm::vec3 p, float pitch_up) {
  glm::mat4 X = glm::translate(glm::mat4(1.0f), p);
  return glm::rotate(X, -pitch_up, glm::vec3(0, 1, 0));
}

}  // namespace

std::string WebcamOptions::Validate() const {
  return First({Range("webcam.width_hi", width_hi, 16, 4096), Range("webcam.height_hi", height_hi, 16, 4096),
                Range("webcam.width", width, 16, width_hi), Range("webcam.height", height, 16, height_hi),
                Range("webcam.hfov_rad", hfov_rad, 0.1, 2.8), Range("webcam.exposure", exposure, 0.05f, 10.0f),
                Range("webcam.gain", gain, 0.05f, 10.0f), Range("webcam.noise_sigma", noise_sigma, 0.0, 50.0),
                Range("webcam.near_m", near_m, 1e-3f, far_m), Range("webcam.far_m", far_m, near_m, 1000.0f)});
}

std::string DepthCameraOptions::Validate() const {
  return First({Range("depth.width", width, 16, 4096), Range("depth.height", height, 16, 4096),
                Range("depth.hfov_rad", hfov_rad, 0.1, 2.8), Range("depth.vfov_rad", vfov_rad, 0.1, 2.8),
                Range("depth.min_m", min_m, 0.05f, max_m), Range("depth.max_m", max_m, min_m, 60.0f),
                Range("depth.axial_a", axial_a, 0.0, 1.0), Range("depth.axial_b", axial_b, 0.0, 1.0),
                Range("depth.axial_c", axial_c, 0.0, 10.0), Range("depth.lateral_sigma_px", lateral_sigma_px, 0.0, 5.0),
                Range("depth.baseline_m", baseline_m, 0.01, 1.0),
                Range("depth.disparity_focal_px", disparity_focal_px, 10.0, 10000.0),
                Range("depth.disparity_step_px", disparity_step_px, 1e-3, 1.0),
                Range("depth.edge_jump_m", edge_jump_m, 0.0, 10.0),
                Range("depth.grazing_max_rad", grazing_max_rad, 0.01, M_PI / 2)});
}

std::string MountOptions::Validate() const {
  return First({Range("mount.webcam_pitch_up_rad", webcam_pitch_up_rad, -float(M_PI) / 2, float(M_PI) / 2),
                Range("mount.depth_pitch_up_rad", depth_pitch_up_rad, -float(M_PI) / 2, float(M_PI) / 2),
                Range("mount.p_BC.z", p_BC.z, 0.0f, 5.0f), Range("mount.p_BD.z", p_BD.z, 0.0f, 5.0f)});
}

glm::mat4 MountOptions::X_BC() const { return Pitched(p_BC, webcam_pitch_up_rad); }
glm::mat4 MountOptions::X_BD() const { return Pitched(p_BD, depth_pitch_up_rad); }

std::string RendererOptions::Validate() const {
  return First({webcam.Validate(), depth.Validate(), mount.Validate(),
                Range("mipmap_anisotropy", mipmap_anisotropy, 1, 16),
                Range("light_sample_m", light_sample_m, 0.1f, 100.0f)});
}

glm::mat4 BasePose(double x, double y, double yaw) {
  glm::mat4 X = glm::translate(glm::mat4(1.0f), glm::vec3(x, y, 0.0f));
  return glm::rotate(X, static_cast<float>(yaw), glm::vec3(0, 0, 1));
}

glm::mat4 PropPose(const Prop& prop) {
  glm::mat4 X = glm::translate(glm::mat4(1.0f), prop.p_W);
  return glm::rotate(X, prop.yaw, glm::vec3(0, 0, 1));
}

// YAML: same keys as the members; unknown keys are errors.
RendererOptions RendererOptionsFromYaml(const YAML::Node& node) {
  RendererOptions o;
  auto fail = [](const std::string& field, const std::string& problem, const YAML::Node& v) {
    YAML::Emitter e;
    e << YAML::Flow << v;
    throw std::runtime_error("renderer options: " + field + ": " + problem + " (" + e.c_str() + ")");
  };
  auto get = [&](const YAML::Node& map, const std::string& section, const std::string& key, auto* out) {
    try {
      *out = map[key].as<std::decay_t<decltype(*out)>>();
    } catch (const YAML::Exception&) {
      fail(section + "." + key, "wrong type", map[key]);
    }
  };
  auto vec3 = [&](const YAML::Node& map, const std::string& section, const std::string& key, glm::vec3* out) {
    std::vector<float> v;
    get(map, section, key, &v);
    if (v.size() != 3) fail(section + "." + key, "expected [x, y, z]", map[key]);
    *out = {v[0], v[1], v[2]};
  };
  if (!node || node.IsNull()) return o;
  if (!node.IsMap()) fail("(root)", "expected a map", node);
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    if (k == "mipmap_anisotropy") { get(node, "", k, &o.mipmap_anisotropy); continue; }
    if (k == "light_sample_m") { get(node, "", k, &o.light_sample_m); continue; }
    if (k != "webcam" && k != "depth" && k != "mount") fail(k, "unknown key", kv.second);
    for (const auto& f : kv.second) {
      const std::string m = f.first.as<std::string>();
      const YAML::Node& s = kv.second;
      if (k == "webcam") {
        auto& w = o.webcam;
        if (m == "width_hi") get(s, k, m, &w.width_hi);
        else if (m == "height_hi") get(s, k, m, &w.height_hi);
        else if (m == "width") get(s, k, m, &w.width);
        else if (m == "height") get(s, k, m, &w.height);
        else if (m == "hfov_rad") get(s, k, m, &w.hfov_rad);
        else if (m == "high_res") get(s, k, m, &w.high_res);
        else if (m == "exposure") get(s, k, m, &w.exposure);
        else if (m == "gain") get(s, k, m, &w.gain);
        else if (m == "noise_sigma") get(s, k, m, &w.noise_sigma);
        else if (m == "near_m") get(s, k, m, &w.near_m);
        else if (m == "far_m") get(s, k, m, &w.far_m);
        else fail(k + "." + m, "unknown key", f.second);
      } else if (k == "depth") {
        auto& d = o.depth;
        if (m == "width") get(s, k, m, &d.width);
        else if (m == "height") get(s, k, m, &d.height);
        else if (m == "hfov_rad") get(s, k, m, &d.hfov_rad);
        else if (m == "vfov_rad") get(s, k, m, &d.vfov_rad);
        else if (m == "min_m") get(s, k, m, &d.min_m);
        else if (m == "max_m") get(s, k, m, &d.max_m);
        else if (m == "noise") get(s, k, m, &d.noise);
        else if (m == "quantise") get(s, k, m, &d.quantise);
        else if (m == "dropout") get(s, k, m, &d.dropout);
        else if (m == "axial_a") get(s, k, m, &d.axial_a);
        else if (m == "axial_b") get(s, k, m, &d.axial_b);
        else if (m == "axial_c") get(s, k, m, &d.axial_c);
        else if (m == "lateral_sigma_px") get(s, k, m, &d.lateral_sigma_px);
        else if (m == "baseline_m") get(s, k, m, &d.baseline_m);
        else if (m == "disparity_focal_px") get(s, k, m, &d.disparity_focal_px);
        else if (m == "disparity_step_px") get(s, k, m, &d.disparity_step_px);
        else if (m == "edge_jump_m") get(s, k, m, &d.edge_jump_m);
        else if (m == "grazing_max_rad") get(s, k, m, &d.grazing_max_rad);
        else fail(k + "." + m, "unknown key", f.second);
      } else {
        auto& mo = o.mount;
        if (m == "p_BC") vec3(s, k, m, &mo.p_BC);
        else if (m == "p_BD") vec3(s, k, m, &mo.p_BD);
        else if (m == "webcam_pitch_up_rad") get(s, k, m, &mo.webcam_pitch_up_rad);
        else if (m == "depth_pitch_up_rad") get(s, k, m, &mo.depth_pitch_up_rad);
        else fail(k + "." + m, "unknown key", f.second);
      }
    }
  }
  if (const std::string err = o.Validate(); !err.empty())
    throw std::runtime_error("renderer options: " + err);
  return o;
}

}  // namespace sim
