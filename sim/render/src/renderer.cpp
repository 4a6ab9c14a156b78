// OSMesa off-screen renderer. One GL 4.5 core context per Renderer; meshes and textures
// are uploaded once and stay resident; each capture renders into framebuffer objects and
// reads back with glReadPixels straight into cv::Mat storage (projection flipped in y so
// GL's first row is the image's top row).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <opencv2/imgproc.hpp>

#include "normal_stream.h"
#include "sim/render/renderer.h"
#include "sim/render/webcam_model.h"
#include "sim/world/load.h"

namespace sim {
namespace internal {
namespace {

const char* kVertex = R"(#version 450 core
layout(location = 0) in vec3 a_p;
layout(location = 1) in vec3 a_n;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_VP;
uniform mat4 u_M;
out vec3 v_pW;
out vec3 v_nW;
out vec2 v_uv;
void main() {
  vec4 pW = u_M * vec4(a_p, 1.0);
  v_pW = pW.xyz;
  v_nW = mat3(u_M) * a_n;
  v_uv = a_uv;
  gl_Position = u_VP * pW;
}
)";

// Colour + label pass. Lighting is static (fixed lights, fixed geometry; the light
// level only scales it), so it is baked per vertex at upload (meshes are subdivided to
// <= light_sample_m so the Gouraud interpolation is smooth) and scaled here by u_level.
const char* kColorVertex = R"(#version 450 core
layout(location = 0) in vec3 a_p;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec3 a_light;
uniform mat4 u_VP;
uniform mat4 u_M;
uniform float u_level;
out vec3 v_light;
out vec2 v_uv;
void main() {
  v_light = a_light * u_level;
  v_uv = a_uv;
  gl_Position = u_VP * (u_M * vec4(a_p, 1.0));
}
)";

// Albedo (texture or colour) times the interpolated light (which carries the vertex tint);
// emissive materials add their own. Also writes the prop label and the surface class.
// The colour and specular fragment shaders' shared inputs, outputs and uniforms.
#define SPLINTR_LIT_FRAGMENT_PRELUDE \
  "#version 450 core\n" \
  "in vec3 v_light;\n" \
  "in vec2 v_uv;\n" \
  "layout(location = 0) out vec4 o_color;\n" \
  "layout(location = 1) out uint o_label;\n" \
  "layout(location = 2) out uint o_surface;\n" \
  "uniform sampler2D u_tex;\n" \
  "uniform int u_has_tex;\n" \
  "uniform vec3 u_color;\n" \
  "uniform float u_level;\n" \
  "uniform float u_scale;\n" \
  "uniform uint u_label;\n" \
  "uniform uint u_surface;\n"

const char* kColorFragment = SPLINTR_LIT_FRAGMENT_PRELUDE R"(
uniform float u_emissive;
void main() {
  vec3 albedo = u_has_tex != 0 ? texture(u_tex, v_uv).rgb : u_color;
  vec3 c = albedo * (v_light * (1.0 - u_emissive) + vec3(u_emissive * u_level));
  o_color = vec4(clamp(c * u_scale, 0.0, 1.0), 1.0);
  o_label = u_label;
  o_surface = u_surface;
}
)";

// Specular materials (waxed floors, steel): the colour pass plus a per-pixel, view-dependent
// reflection of the ceiling lights with Schlick's Fresnel F = F0 + (1 - F0)(1 - n.v)^5
// (F0 = Material::specular; polymer floor finishes, n ~ 1.5, have F0 ~ 0.04). A light with a
// panel (Light::size) is reflected as that panel: where the mirror ray meets the panel's
// plane inside the panel, blurred by the roughness (1 / sqrt(shininess) rad of spread), the
// panel's emitted radiance times F; a point light as a normalised Blinn-Phong lobe,
// F (s + 8) / 8 (n.h)^s (n.l) E with the irradiance E = I / (1 + 0.2 d^2) of BakedLight
// (Akenine-Moller, Haines & Hoffman, Real-Time Rendering, 3rd ed., 7.5-7.6).
const char* kSpecularVertex = R"(#version 450 core
layout(location = 0) in vec3 a_p;
layout(location = 1) in vec3 a_n;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec3 a_light;
uniform mat4 u_VP;
uniform mat4 u_M;
uniform float u_level;
out vec3 v_light;
out vec2 v_uv;
out vec3 v_pW;
out vec3 v_nW;
void main() {
  vec4 pW = u_M * vec4(a_p, 1.0);
  v_light = a_light * u_level;
  v_uv = a_uv;
  v_pW = pW.xyz;
  v_nW = mat3(u_M) * a_n;
  gl_Position = u_VP * pW;
}
)";

const char* kSpecularFragment = SPLINTR_LIT_FRAGMENT_PRELUDE R"(
in vec3 v_pW;
in vec3 v_nW;
uniform vec3 u_cam;
uniform float u_ks;
uniform float u_shininess;
uniform int u_nlights;
uniform vec4 u_lights[64];       // xyz position, w intensity
uniform vec3 u_light_colors[64];
uniform vec4 u_light_panels[64]; // half length, half width, yaw, panel z (half length 0 = a point)
// A lit panel's radiance relative to a white diffuse surface at the baked light level 1 (what the
// colour pass shows, clamped at 1): a lensed troffer seen at 60-80 deg off nadir (the angles a
// floor reflection samples) is ~1000-2000 cd/m^2 (IES RP-1 limits luminance above 55 deg to
// 850 cd/m^2 only for screen offices), a white wall under ~300 lx ~75 cd/m^2 (L = rho E / pi).
const float kPanelLuminance = 15.0;
void main() {
  vec3 albedo = u_has_tex != 0 ? texture(u_tex, v_uv).rgb : u_color;
  vec3 c = albedo * v_light;
  vec3 n = normalize(v_nW);
  vec3 v = normalize(u_cam - v_pW);
  float fresnel = u_ks + (1.0 - u_ks) * pow(1.0 - max(dot(n, v), 0.0), 5.0);
  vec3 r = reflect(-v, n);
  float spread = inversesqrt(u_shininess);
  vec3 spec = vec3(0.0);
  for (int i = 0; i < u_nlights; ++i) {
    vec4 panel = u_light_panels[i];
    if (panel.x > 0.0) {
      float t = (panel.w - v_pW.z) / r.z;
      if (r.z <= 1e-4 || t <= 0.0) continue;
      vec2 d = v_pW.xy + r.xy * t - u_lights[i].xy;
      float cy = cos(panel.z), sy = sin(panel.z);
      vec2 q = abs(vec2(cy * d.x + sy * d.y, -sy * d.x + cy * d.y));
      float blur = 0.01 + t * spread;
      float inside = (1.0 - smoothstep(panel.x - blur, panel.x + blur, q.x)) *
                     (1.0 - smoothstep(panel.y - blur, panel.y + blur, q.y));
      spec += u_light_colors[i] * (kPanelLuminance * inside * fresnel);
    } else {
      vec3 d = u_lights[i].xyz - v_pW;
      float d2 = dot(d, d);
      vec3 l = d * inversesqrt(d2);
      float nl = dot(n, l);
      if (nl <= 0.0) continue;
      float nh = max(dot(n, normalize(l + v)), 0.0);
      spec += u_light_colors[i] * (u_lights[i].w * nl * pow(nh, u_shininess) / (1.0 + 0.2 * d2) *
                                   fresnel * (u_shininess + 8.0) / 8.0);
    }
  }
  c += spec * u_level;
  o_color = vec4(clamp(c * u_scale, 0.0, 1.0), 1.0);
  o_label = u_label;
  o_surface = u_surface;
}
)";

// Multiply-blended decals (stains, scuffs, glass): the texture itself is the factor.
const char* kDecalFragment = R"(#version 450 core
in vec3 v_light;
in vec2 v_uv;
layout(location = 0) out vec4 o_color;
uniform sampler2D u_tex;
uniform int u_has_tex;
uniform vec3 u_color;
void main() {
  o_color = vec4(u_has_tex != 0 ? texture(u_tex, v_uv).rgb : u_color, 1.0);
}
)";

// Depth pass: z along the optical axis and the cosine of incidence.
const char* kDepthFragment = R"(#version 450 core
in vec3 v_pW;
in vec3 v_nW;
in vec2 v_uv;
layout(location = 0) out vec2 o_zc;
uniform vec3 u_cam;
uniform vec3 u_fwd;
void main() {
  vec3 v = u_cam - v_pW;
  float z = -dot(v, u_fwd);
  vec3 n = normalize(v_nW);
  o_zc = vec2(z, abs(dot(n, normalize(v))));
}
)";

GLuint Compile(GLenum type, const char* src) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("sim::Renderer: shader compile failed: ") + log);
  }
  return s;
}

GLuint Link(const char* vs, const char* fs) {
  GLuint p = glCreateProgram();
  GLuint v = Compile(GL_VERTEX_SHADER, vs), f = Compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("sim::Renderer: shader link failed: ") + log);
  }
  glDeleteShader(v);
  glDeleteShader(f);
  return p;
}

// Column-major GL projection from pinhole intrinsics, y flipped so row 0 of the read-back
// is the top of the image: x_ndc = 2u/w - 1 and y_ndc = 2v/h - 1 for the pixel (u, v) of
// Intrinsics::Project (a centred principal point leaves the third column's x, y at 0).
glm::mat4 Projection(const Intrinsics& k, float n, float f) {
  glm::mat4 P(0.0f);
  P[0][0] = static_cast<float>(2.0 * k.fx / k.width);
  P[1][1] = -static_cast<float>(2.0 * k.fy / k.height);
  P[2][0] = static_cast<float>(1.0 - 2.0 * k.cx / k.width);
  P[2][1] = static_cast<float>(1.0 - 2.0 * k.cy / k.height);
  P[2][2] = -(f + n) / (f - n);
  P[2][3] = -1.0f;
  P[3][2] = -2.0f * f * n / (f - n);
  return P;
}

// GL eye frame from a REP-103 link frame: x_gl = -y, y_gl = z, z_gl = -x.
glm::mat4 ViewFromLink(const glm::mat4& X_WC) {
  glm::mat4 R_glC(0.0f);
  R_glC[1][0] = -1.0f;  // column y_C -> -x_gl
  R_glC[2][1] = 1.0f;   // column z_C -> y_gl
  R_glC[0][2] = -1.0f;  // column x_C -> -z_gl
  R_glC[3][3] = 1.0f;
  return R_glC * glm::inverse(X_WC);
}

// Splits triangles (longest edge first) until no edge exceeds max_edge metres, so
// per-vertex lighting is smooth over large walls. Attributes are interpolated linearly.
struct Vertex { glm::vec3 p, n; glm::vec2 uv; glm::vec3 tint{1.0f}; glm::vec3 light{0.0f}; };
void Subdivide(std::vector<Vertex>& v, std::vector<uint32_t>& idx, float max_edge) {
  std::vector<uint32_t> out;
  std::vector<std::array<uint32_t, 3>> stack;
  for (size_t t = 0; t + 2 < idx.size(); t += 3) stack.push_back({idx[t], idx[t + 1], idx[t + 2]});
  while (!stack.empty()) {
    const auto tri = stack.back();
    stack.pop_back();
    int longest = -1;
    float best = max_edge;
    for (int e = 0; e < 3; ++e) {
      const float len = glm::length(v[tri[e]].p - v[tri[(e + 1) % 3]].p);
      if (len > best) best = len, longest = e;
    }
    if (longest < 0) {
      out.insert(out.end(), tri.begin(), tri.end());
      continue;
    }
    const uint32_t a = tri[longest], b = tri[(longest + 1) % 3], c = tri[(longest + 2) % 3];
    const Vertex& va = v[a];
    const Vertex& vb = v[b];
    v.push_back({0.5f * (va.p + vb.p), glm::normalize(va.n + vb.n + glm::vec3(1e-9f)), 0.5f * (va.uv + vb.uv),
                 0.5f * (va.tint + vb.tint)});
    const uint32_t m = static_cast<uint32_t>(v.size()) - 1;
    stack.push_back({a, m, c});
    stack.push_back({m, b, c});
  }
  idx.swap(out);
}


// Irradiance at a vertex (as built, in W): ambient with a crude bounce term for
// downward-facing surfaces (the ceiling sees the lit floor), plus every ceiling light,
// diffuse with attenuation 1 / (1 + 0.2 d²). No shadows.
glm::vec3 BakedLight(const World& world, glm::vec3 p_W, glm::vec3 n_W) {
  glm::vec3 L(world.ambient * (0.85f + 0.6f * std::max(-n_W.z, 0.0f)));
  for (const Light& l : world.lights) {
    const glm::vec3 d = l.p_W - p_W;
    const float d2 = glm::dot(d, d);
    if (d2 < 1e-8f) continue;
    L += l.color * l.intensity * std::max(glm::dot(n_W, d / std::sqrt(d2)), 0.0f) / (1.0f + 0.2f * d2);
  }
  return L;
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;     // subdivided triangles (colour pass)
  GLuint vao_coarse = 0, ebo_coarse = 0;  // original triangles, same vertices (depth pass)
  GLsizei count = 0, count_coarse = 0;
  int mesh = 0;
  glm::vec3 centre_M{0.0f};             // bounding sphere in the mesh frame
  float radius = 0.0f;
};

// The six frustum planes of a view-projection matrix (Gribb & Hartmann), normalised so
// dot(plane.xyz, p) + plane.w is a signed distance.
std::array<glm::vec4, 6> FrustumPlanes(const glm::mat4& VP) {
  const glm::mat4 T = glm::transpose(VP);
  std::array<glm::vec4, 6> planes = {T[3] + T[0], T[3] - T[0], T[3] + T[1], T[3] - T[1], T[3] + T[2], T[3] - T[2]};
  for (auto& p : planes) p /= glm::length(glm::vec3(p));
  return planes;
}

// Conservative: false only when the sphere lies wholly outside one plane.
bool SphereVisible(const std::array<glm::vec4, 6>& planes, glm::vec3 c, float r) {
  for (const auto& p : planes)
    if (glm::dot(glm::vec3(p), c) + p.w < -r) return false;
  return true;
}

struct Target {
  GLuint fbo = 0, color = 0, label = 0, surface = 0, depth = 0;
  int w = 0, h = 0;
  bool hdr = false;  // RGBA32F colour (the webcam model's headroom) instead of RGBA8
};

}  // namespace
}  // namespace internal

namespace {
double Ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

struct Renderer::Impl {
  const World& world;
  RenderTimings timings;
  std::chrono::steady_clock::time_point draw_start;
  CameraConfig webcam, depth_camera;
  RendererOptions options;
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> dummy;  // the context's (unused) default framebuffer
  GLuint color_prog = 0, spec_prog = 0, decal_prog = 0, depth_prog = 0;
  std::vector<internal::GpuMesh> meshes;
  std::vector<GLuint> textures;  // per material, 0 = none
  internal::Target hi, lo, depth;
  std::unique_ptr<WebcamModel> model;  // the webcam beyond the pinhole; null when ideal
  // Prop poses, by label, for moved props.
  std::vector<glm::mat4> prop_pose;
  // Uniform locations.
  struct { GLint VP, M, tex, has_tex, color, emissive, level, scale, label, surface; } cu{};
  struct { GLint VP, M, tex, has_tex, color, level, scale, label, surface, cam, ks, shininess, nlights, lights, light_colors, light_panels; } su{};
  struct { GLint VP, M, tex, has_tex, color; } decu{};
  struct { GLint VP, M, cam, fwd; } du{};

  Impl(const World& w, const CameraConfig& c, const CameraConfig& d, const RendererOptions& o)
      : world(w), webcam(c), depth_camera(d), options(o) {}

  void MakeCurrent() {
    if (!OSMesaMakeCurrent(ctx, dummy.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw std::runtime_error("sim::Renderer: OSMesaMakeCurrent failed");
  }

  // An FBO with an RGBA8 (RGBA32F when hdr, RG32F for depth) colour, for the webcam an R16UI
  // label and an R8UI surface class, and a depth buffer.
  internal::Target MakeTarget(int w, int h, bool depth_camera, bool hdr = false) {
    internal::Target t;
    t.w = w;
    t.h = h;
    t.hdr = hdr;
    glGenFramebuffers(1, &t.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glGenRenderbuffers(1, &t.color);
    glBindRenderbuffer(GL_RENDERBUFFER, t.color);
    glRenderbufferStorage(GL_RENDERBUFFER, depth_camera ? GL_RG32F : hdr ? GL_RGBA32F : GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color);
    if (!depth_camera) {
      glGenRenderbuffers(1, &t.label);
      glBindRenderbuffer(GL_RENDERBUFFER, t.label);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_R16UI, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, t.label);
      glGenRenderbuffers(1, &t.surface);
      glBindRenderbuffer(GL_RENDERBUFFER, t.surface);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_R8UI, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_RENDERBUFFER, t.surface);
    }
    glGenRenderbuffers(1, &t.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("sim::Renderer: incomplete framebuffer");
    return t;
  }

  void Init() {
    // Context: GL 4.5 core profile, rendering only into FBOs.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
                           OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) throw std::runtime_error("sim::Renderer: cannot create an OSMesa GL 4.5 core context");
    dummy.assign(4, 0);
    MakeCurrent();
    color_prog = internal::Link(internal::kColorVertex, internal::kColorFragment);
    depth_prog = internal::Link(internal::kVertex, internal::kDepthFragment);
    auto loc = [](GLuint p, const char* n) { return glGetUniformLocation(p, n); };
    cu = {loc(color_prog, "u_VP"), loc(color_prog, "u_M"), loc(color_prog, "u_tex"),
          loc(color_prog, "u_has_tex"), loc(color_prog, "u_color"), loc(color_prog, "u_emissive"),
          loc(color_prog, "u_level"), loc(color_prog, "u_scale"), loc(color_prog, "u_label"),
          loc(color_prog, "u_surface")};
    spec_prog = internal::Link(internal::kSpecularVertex, internal::kSpecularFragment);
    su = {loc(spec_prog, "u_VP"),      loc(spec_prog, "u_M"),         loc(spec_prog, "u_tex"),
          loc(spec_prog, "u_has_tex"), loc(spec_prog, "u_color"),     loc(spec_prog, "u_level"),
          loc(spec_prog, "u_scale"),   loc(spec_prog, "u_label"),     loc(spec_prog, "u_surface"),
          loc(spec_prog, "u_cam"),     loc(spec_prog, "u_ks"),        loc(spec_prog, "u_shininess"),
          loc(spec_prog, "u_nlights"), loc(spec_prog, "u_lights[0]"), loc(spec_prog, "u_light_colors[0]"),
          loc(spec_prog, "u_light_panels[0]")};
    decal_prog = internal::Link(internal::kColorVertex, internal::kDecalFragment);
    decu = {loc(decal_prog, "u_VP"), loc(decal_prog, "u_M"), loc(decal_prog, "u_tex"), loc(decal_prog, "u_has_tex"),
            loc(decal_prog, "u_color")};
    du = {loc(depth_prog, "u_VP"), loc(depth_prog, "u_M"), loc(depth_prog, "u_cam"), loc(depth_prog, "u_fwd")};
    // Textures with mipmaps (BGR rows uploaded top first: uv (0,0) = top-left, as glTF).
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (const Material& m : world.materials) {
      GLuint t = 0;
      if (!m.texture_bgr.empty()) {
        cv::Mat img = m.texture_bgr.isContinuous() ? m.texture_bgr : m.texture_bgr.clone();
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, img.cols, img.rows, 0, GL_BGR, GL_UNSIGNED_BYTE, img.data);
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        if (options.mipmap_anisotropy > 1)
          glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, float(options.mipmap_anisotropy));
      }
      textures.push_back(t);
    }
    // Meshes: interleaved position, normal, uv.
    for (size_t mi = 0; mi < world.meshes.size(); ++mi) {
      const Mesh& m = world.meshes[mi];
      if (m.indices.empty() || !m.visible) continue;  // collision-only proxies are not drawn
      std::vector<internal::Vertex> verts;
      for (size_t i = 0; i < m.positions.size(); ++i)
        verts.push_back({m.positions[i], i < m.normals.size() ? m.normals[i] : glm::vec3(0, 0, 1),
                         i < m.uvs.size() ? m.uvs[i] : glm::vec2(0),
                         i < m.colors.size() ? m.colors[i] : glm::vec3(1.0f)});
      std::vector<uint32_t> indices = m.indices;
      internal::Subdivide(verts, indices, options.light_sample_m);
      const glm::mat3 R_WM(m.X_WM);
      for (auto& x : verts) {
        const glm::vec3 n_W = glm::length(x.n) > 0 ? glm::normalize(R_WM * x.n) : glm::vec3(0, 0, 1);
        // The vertex tint multiplies the albedo, so it is baked into the light (exact for
        // the untinted: x * 1.0f == x).
        x.light = internal::BakedLight(world, glm::vec3(m.X_WM * glm::vec4(x.p, 1.0f)), n_W) * x.tint;
      }
      std::vector<float> v;
      v.reserve(verts.size() * 11);
      for (const auto& x : verts)
        v.insert(v.end(), {x.p.x, x.p.y, x.p.z, x.n.x, x.n.y, x.n.z, x.uv.x, x.uv.y, x.light.x, x.light.y, x.light.z});
      internal::GpuMesh g;
      g.mesh = static_cast<int>(mi);
      g.count = static_cast<GLsizei>(indices.size());
      glGenVertexArrays(1, &g.vao);
      glBindVertexArray(g.vao);
      glGenBuffers(1, &g.vbo);
      glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
      glBufferData(GL_ARRAY_BUFFER, v.size() * sizeof(float), v.data(), GL_STATIC_DRAW);
      glGenBuffers(1, &g.ebo);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * 4, indices.data(), GL_STATIC_DRAW);
      for (int a = 0; a < 4; ++a) glEnableVertexAttribArray(a);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 44, reinterpret_cast<void*>(0));
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 44, reinterpret_cast<void*>(12));
      glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 44, reinterpret_cast<void*>(24));
      glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 44, reinterpret_cast<void*>(32));
      // Coarse index buffer over the same vertices (Subdivide only appends vertices).
      glGenVertexArrays(1, &g.vao_coarse);
      glBindVertexArray(g.vao_coarse);
      glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
      glGenBuffers(1, &g.ebo_coarse);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo_coarse);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, m.indices.size() * 4, m.indices.data(), GL_STATIC_DRAW);
      for (int a = 0; a < 4; ++a) glEnableVertexAttribArray(a);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 44, reinterpret_cast<void*>(0));
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 44, reinterpret_cast<void*>(12));
      glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 44, reinterpret_cast<void*>(24));
      glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 44, reinterpret_cast<void*>(32));
      g.count_coarse = static_cast<GLsizei>(m.indices.size());
      // Bounding sphere (box centre, farthest vertex).
      glm::vec3 lo(1e30f), hi(-1e30f);
      for (const auto& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
      g.centre_M = 0.5f * (lo + hi);
      for (const auto& p : m.positions) g.radius = std::max(g.radius, glm::length(p - g.centre_M));
      g.radius += 1e-3f;
      meshes.push_back(g);
    }
    glBindVertexArray(0);
    // Render targets, kept for the renderer's lifetime.
    if (!webcam.color.sensor_model.ideal) model = std::make_unique<WebcamModel>(webcam);
    if (webcam.color.high_res) hi = MakeTarget(webcam.RenderWidth(), webcam.RenderHeight(), false, model != nullptr);
    lo = MakeTarget(webcam.width, webcam.height, false, model != nullptr);
    depth = MakeTarget(depth_camera.width, depth_camera.height, true);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    // Prop poses by label.
    for (const Prop& p : world.truth.props) {
      if (p.label >= static_cast<int>(prop_pose.size())) prop_pose.resize(p.label + 1, glm::mat4(1.0f));
      prop_pose[p.label] = PropPose(p);
    }
    if (glGetError() != GL_NO_ERROR) throw std::runtime_error("sim::Renderer: GL error during set-up");
  }

  // Pose of a mesh under a world state: doors by state, moved props rigidly.
  bool MeshPose(const Mesh& m, const WorldState& s, glm::mat4* X) const {
    *X = m.X_WM;
    if (m.label > 0 && std::find(s.hidden_labels.begin(), s.hidden_labels.end(), m.label) != s.hidden_labels.end())
      return false;
    if (m.door >= 0) {
      const DoorState ds = s.doors.empty() ? world.doors[m.door].state : s.doors.at(m.door);
      *X = DoorLeafPose(world, m, ds);
    }
    if (m.label > 0)
      for (const auto& [label, X_WP] : s.moved_props)
        if (label == m.label && label < static_cast<int>(prop_pose.size()))
          *X = X_WP * glm::inverse(prop_pose[label]) * *X;
    return true;
  }

  void CheckState(const WorldState& s) const {
    if (!s.doors.empty() && s.doors.size() != world.doors.size())
      throw std::invalid_argument("WorldState.doors has " + std::to_string(s.doors.size()) +
                                  " entries, world has " + std::to_string(world.doors.size()) + " doors");
    if (!(s.light_level >= 0.0f && s.light_level <= 4.0f))
      throw std::invalid_argument("WorldState.light_level = " + std::to_string(s.light_level) +
                                  " is outside [0, 4]");
  }

  // Which of the three colour-pass programs draws a mesh's material.
  enum class Pass { kColor, kSpecular, kDecal };
  Pass PassOf(const Mesh& m) const {
    if (m.material < 0) return Pass::kColor;
    const Material& mat = world.materials[m.material];
    if (mat.blend == Material::Blend::kMultiply) return Pass::kDecal;
    return mat.specular > 0 && mat.emissive <= 0 ? Pass::kSpecular : Pass::kColor;
  }

  // Colour + label + surface pass into target t from X_WC: opaque meshes (plain, then
  // specular), then the multiply-blended decals over them without depth or id writes.
  void DrawColor(const internal::Target& t, const glm::mat4& X_WC, const WorldState& s) {
    draw_start = std::chrono::steady_clock::now();
    const Intrinsics K = model ? model->PinholeIntrinsics(t.w, t.h) : webcam.IntrinsicsAt(t.w, t.h);
    const glm::mat4 VP = internal::Projection(K, webcam.near_m, webcam.far_m) * internal::ViewFromLink(X_WC);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    const GLenum bufs[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(3, bufs);
    glViewport(0, 0, t.w, t.h);
    const float black[4] = {0, 0, 0, 1};
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearBufferfv(GL_COLOR, 0, black);
    glClearBufferuiv(GL_COLOR, 1, zero);
    glClearBufferuiv(GL_COLOR, 2, zero);
    glClear(GL_DEPTH_BUFFER_BIT);
    glActiveTexture(GL_TEXTURE0);
    const auto planes = internal::FrustumPlanes(VP);
    // The visible meshes of each pass, in world order.
    std::vector<std::pair<const internal::GpuMesh*, glm::mat4>> pass[3];
    for (const auto& g : meshes) {
      const Mesh& m = world.meshes[g.mesh];
      glm::mat4 X;
      if (!MeshPose(m, s, &X)) continue;
      if (!internal::SphereVisible(planes, glm::vec3(X * glm::vec4(g.centre_M, 1.0f)), g.radius)) continue;
      pass[static_cast<int>(PassOf(m))].emplace_back(&g, X);
    }
    // With the webcam model the pass renders linear radiance with headroom above white (the
    // model exposes it); without, the ideal camera's exposure x gain.
    const float scale = model ? 1.0f / WebcamModel::kHeadroom : static_cast<float>(webcam.color.exposure * webcam.color.gain);
    auto bind_material = [&](const Mesh& m, GLint has_tex, GLint color) {
      const GLuint tex = m.material >= 0 ? textures[m.material] : 0;
      glUniform1i(has_tex, tex != 0);
      if (tex) glBindTexture(GL_TEXTURE_2D, tex);
      const glm::vec3 col = m.material >= 0 ? world.materials[m.material].color : glm::vec3(0.8f);
      glUniform3fv(color, 1, glm::value_ptr(col));
    };
    auto ids = [](const Mesh& m, GLint label, GLint surface) {
      glUniform1ui(label, static_cast<GLuint>(std::clamp(m.label, 0, 65535)));
      glUniform1ui(surface, static_cast<GLuint>(m.surface));
    };
    // Plain lit (and emissive) meshes.
    glUseProgram(color_prog);
    glUniformMatrix4fv(cu.VP, 1, GL_FALSE, glm::value_ptr(VP));
    glUniform1f(cu.level, s.light_level);
    glUniform1f(cu.scale, scale);
    glUniform1i(cu.tex, 0);
    for (const auto& [g, X] : pass[static_cast<int>(Pass::kColor)]) {
      const Mesh& m = world.meshes[g->mesh];
      glUniformMatrix4fv(cu.M, 1, GL_FALSE, glm::value_ptr(X));
      bind_material(m, cu.has_tex, cu.color);
      glUniform1f(cu.emissive, m.material >= 0 ? world.materials[m.material].emissive : 0.0f);
      ids(m, cu.label, cu.surface);
      glBindVertexArray(g->vao);
      glDrawElements(GL_TRIANGLES, g->count, GL_UNSIGNED_INT, nullptr);
    }
    // Specular meshes, lit by the 64 lights nearest the camera (ties by index).
    if (!pass[static_cast<int>(Pass::kSpecular)].empty()) {
      const glm::vec3 cam(X_WC[3]);
      std::vector<int> order(world.lights.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
      auto d2 = [&](int i) { const glm::vec3 d = world.lights[i].p_W - cam; return glm::dot(d, d); };
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d2(a) < d2(b); });
      order.resize(std::min<size_t>(order.size(), 64));
      std::vector<glm::vec4> pos, panel;
      std::vector<glm::vec3> col;
      for (int i : order) {
        const Light& l = world.lights[i];
        pos.emplace_back(l.p_W, l.intensity);
        col.push_back(l.color);
        panel.emplace_back(l.size.x / 2, l.size.y / 2, l.yaw, l.panel_z);
      }
      glUseProgram(spec_prog);
      glUniformMatrix4fv(su.VP, 1, GL_FALSE, glm::value_ptr(VP));
      glUniform1f(su.level, s.light_level);
      glUniform1f(su.scale, scale);
      glUniform1i(su.tex, 0);
      glUniform3fv(su.cam, 1, glm::value_ptr(cam));
      glUniform1i(su.nlights, static_cast<GLint>(pos.size()));
      if (!pos.empty()) {
        glUniform4fv(su.lights, static_cast<GLsizei>(pos.size()), glm::value_ptr(pos[0]));
        glUniform3fv(su.light_colors, static_cast<GLsizei>(col.size()), glm::value_ptr(col[0]));
        glUniform4fv(su.light_panels, static_cast<GLsizei>(panel.size()), glm::value_ptr(panel[0]));
      }
      for (const auto& [g, X] : pass[static_cast<int>(Pass::kSpecular)]) {
        const Mesh& m = world.meshes[g->mesh];
        const Material& mat = world.materials[m.material];
        glUniformMatrix4fv(su.M, 1, GL_FALSE, glm::value_ptr(X));
        bind_material(m, su.has_tex, su.color);
        glUniform1f(su.ks, mat.specular);
        glUniform1f(su.shininess, mat.shininess);
        ids(m, su.label, su.surface);
        glBindVertexArray(g->vao);
        glDrawElements(GL_TRIANGLES, g->count, GL_UNSIGNED_INT, nullptr);
      }
    }
    // Decals: colour = colour below x texture; no depth, label or surface writes.
    if (!pass[static_cast<int>(Pass::kDecal)].empty()) {
      glUseProgram(decal_prog);
      glUniformMatrix4fv(decu.VP, 1, GL_FALSE, glm::value_ptr(VP));
      glUniform1i(decu.tex, 0);
      glEnablei(GL_BLEND, 0);
      glBlendFunci(0, GL_DST_COLOR, GL_ZERO);
      glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glColorMaski(2, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glDepthMask(GL_FALSE);
      glDepthFunc(GL_LEQUAL);
      for (const auto& [g, X] : pass[static_cast<int>(Pass::kDecal)]) {
        const Mesh& m = world.meshes[g->mesh];
        glUniformMatrix4fv(decu.M, 1, GL_FALSE, glm::value_ptr(X));
        bind_material(m, decu.has_tex, decu.color);
        glBindVertexArray(g->vao);
        glDrawElements(GL_TRIANGLES, g->count, GL_UNSIGNED_INT, nullptr);
      }
      glDisablei(GL_BLEND, 0);
      glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glColorMaski(2, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glDepthMask(GL_TRUE);
      glDepthFunc(GL_LESS);
    }
  }

  void ReadColor(const internal::Target& t, cv::Mat* bgr, cv::Mat* labels, cv::Mat* surface) {
    glFinish();
    timings.color_draw_ms = Ms(draw_start);
    auto t0 = std::chrono::steady_clock::now();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
    if (bgr) {
      // 8-bit BGR, or the floating-point target as stored (RGBA: no conversion on read).
      bgr->create(t.h, t.w, t.hdr ? CV_32FC4 : CV_8UC3);
      glReadBuffer(GL_COLOR_ATTACHMENT0);
      glReadPixels(0, 0, t.w, t.h, t.hdr ? GL_RGBA : GL_BGR, t.hdr ? GL_FLOAT : GL_UNSIGNED_BYTE, bgr->data);
    }
    if (labels) {
      labels->create(t.h, t.w, CV_16UC1);
      glReadBuffer(GL_COLOR_ATTACHMENT1);
      glReadPixels(0, 0, t.w, t.h, GL_RED_INTEGER, GL_UNSIGNED_SHORT, labels->data);
    }
    if (surface) {
      surface->create(t.h, t.w, CV_8UC1);
      glReadBuffer(GL_COLOR_ATTACHMENT2);
      glReadPixels(0, 0, t.w, t.h, GL_RED_INTEGER, GL_UNSIGNED_BYTE, surface->data);
    }
    timings.color_read_ms = Ms(t0);
  }

  // Depth pass, then the Kinect model on the CPU.
  cv::Mat Depth(const glm::mat4& X_WD, const WorldState& s, uint64_t seed) {
    draw_start = std::chrono::steady_clock::now();
    const CameraConfig& d = depth_camera;
    const glm::mat4 VP = internal::Projection(d.OutputIntrinsics(), d.near_m, d.far_m) * internal::ViewFromLink(X_WD);
    const glm::vec3 cam(X_WD[3]);
    const glm::vec3 fwd = glm::normalize(glm::vec3(X_WD[0]));  // viewing direction x_D in W
    glBindFramebuffer(GL_FRAMEBUFFER, depth.fbo);
    const GLenum buf = GL_COLOR_ATTACHMENT0;
    glDrawBuffers(1, &buf);
    glViewport(0, 0, d.width, d.height);
    const float zero[4] = {0, 0, 0, 0};
    glClearBufferfv(GL_COLOR, 0, zero);
    glClear(GL_DEPTH_BUFFER_BIT);
    glUseProgram(depth_prog);
    glUniformMatrix4fv(du.VP, 1, GL_FALSE, glm::value_ptr(VP));
    glUniform3fv(du.cam, 1, glm::value_ptr(cam));
    glUniform3fv(du.fwd, 1, glm::value_ptr(fwd));
    const auto planes = internal::FrustumPlanes(VP);
    for (const auto& g : meshes) {
      glm::mat4 X;
      // Decals and glass are not depth surfaces (glass is transparent to the Kinect's IR).
      if (PassOf(world.meshes[g.mesh]) == Pass::kDecal) continue;
      if (!MeshPose(world.meshes[g.mesh], s, &X)) continue;
      if (!internal::SphereVisible(planes, glm::vec3(X * glm::vec4(g.centre_M, 1.0f)), g.radius)) continue;
      glUniformMatrix4fv(du.M, 1, GL_FALSE, glm::value_ptr(X));
      glBindVertexArray(g.vao_coarse);
      glDrawElements(GL_TRIANGLES, g.count_coarse, GL_UNSIGNED_INT, nullptr);
    }
    glFinish();
    timings.depth_draw_ms = Ms(draw_start);
    auto t0 = std::chrono::steady_clock::now();
    cv::Mat zc(d.height, d.width, CV_32FC2);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, depth.fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, d.width, d.height, GL_RG, GL_FLOAT, zc.data);
    timings.depth_read_ms = Ms(t0);
    t0 = std::chrono::steady_clock::now();
    cv::Mat out = KinectModel(zc, seed);
    timings.kinect_ms = Ms(t0);
    return out;
  }

  // Nguyen, Izadi & Lovell 2012: lateral jitter, axial σz(z), disparity quantisation,
  // edge and grazing-angle dropout, valid range.
  cv::Mat KinectModel(const cv::Mat& zc, uint64_t seed) const {
    const DepthSensor& d = depth_camera.depth;
    const int W = zc.cols, H = zc.rows;
    cv::Mat out(H, W, CV_16UC1, cv::Scalar(0));
    const float cos_min = static_cast<float>(std::cos(d.grazing_max_rad));
    const double fb = d.disparity_focal_px * d.baseline_m;
    const float lateral = static_cast<float>(d.lateral_sigma_px);
    const auto* zc_data = zc.ptr<cv::Vec2f>(0);
    auto z_at = [&](int x, int y) { return zc_data[y * W + x][0]; };
    // Rows in parallel, each with its own stream seeded by (seed, row): the result does
    // not depend on the thread count.
    cv::parallel_for_(cv::Range(0, H), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      internal::NormalStream normal((seed ^ 0xD1B54A32D192ED03ull) + 0x9E3779B97F4A7C15ull * static_cast<uint64_t>(y + 1));
      uint16_t* row = out.ptr<uint16_t>(y);
      for (int x = 0; x < W; ++x) {
        // Lateral noise: sample a jittered neighbour (three draws per pixel, always taken
        // so the stream does not depend on the scene).
        int sx = x, sy = y;
        float axial = 0.0f;
        if (d.noise) {
          sx = std::clamp(x + cvRound(lateral * normal.Next()), 0, W - 1);
          sy = std::clamp(y + cvRound(lateral * normal.Next()), 0, H - 1);
          axial = normal.Next();
        }
        const cv::Vec2f v = zc_data[sy * W + sx];
        const float z0 = v[0];
        if (z0 <= 0.0f || z0 < d.min_m - 0.1f || z0 > d.max_m + 0.1f) continue;
        // Dropout at depth discontinuities and grazing incidence.
        if (d.dropout) {
          if (v[1] < cos_min) continue;
          const float jump = static_cast<float>(d.edge_jump_m) * z0 * z0;
          if ((sx > 0 && std::fabs(z_at(sx - 1, sy) - z0) > jump) ||
              (sx < W - 1 && std::fabs(z_at(sx + 1, sy) - z0) > jump) ||
              (sy > 0 && std::fabs(z_at(sx, sy - 1) - z0) > jump) ||
              (sy < H - 1 && std::fabs(z_at(sx, sy + 1) - z0) > jump))
            continue;
        }
        double z = z0;
        if (z < d.min_m || z > d.max_m) continue;
        // Axial noise σz = a + b (z − c)².
        if (d.noise) z += (d.axial_a + d.axial_b * (z - d.axial_c) * (z - d.axial_c)) * axial;
        // Disparity quantisation: d = f b / z in steps of disparity_step_px.
        if (d.quantise) {
          const double disp = cvRound(fb / z / d.disparity_step_px) * d.disparity_step_px;
          z = disp > 0 ? fb / disp : 0.0;
        }
        row[x] = cv::saturate_cast<uint16_t>(z * 1000.0);  // rounds to nearest
      }
    }
    });
    return out;
  }

  // Seeded Gaussian sensor noise on an 8-bit image, per channel.
  void AddNoise(cv::Mat& img, uint64_t seed) const {
    if (webcam.color.noise_sigma <= 0) return;
    const float sigma = static_cast<float>(webcam.color.noise_sigma);
    const int rows = img.rows, cols = img.cols * img.channels();
    cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& r) {
      for (int y = r.start; y < r.end; ++y) {
        internal::NormalStream normal((seed ^ 0x94D049BB133111EBull) + 0x9E3779B97F4A7C15ull * static_cast<uint64_t>(y + 1));
        uint8_t* p = img.ptr<uint8_t>(y);
        for (int i = 0; i < cols; ++i) p[i] = cv::saturate_cast<uint8_t>(p[i] + sigma * normal.Next());  // rounds
      }
    });
  }
};

Renderer::Renderer(const World& world, const CameraConfig& webcam, const CameraConfig& depth,
                   const RendererOptions& options)
    : impl_(std::make_unique<Impl>(world, webcam, depth, options)) {
  // Configurations from files are validated where they are loaded (with the file and line);
  // here an invalid one is a programming error.
  if (webcam.kind != CameraConfig::Kind::kColor) throw std::invalid_argument("sim::Renderer: the webcam is not a colour camera");
  if (depth.kind != CameraConfig::Kind::kDepth) throw std::invalid_argument("sim::Renderer: the depth camera is not a depth camera");
  const std::string err = common::FirstError({common::Prefixed("webcam", webcam.Validate()),
                                              common::Prefixed("depth", depth.Validate()),
                                              common::Prefixed("renderer", options.Validate())});
  if (!err.empty()) throw std::invalid_argument("sim::Renderer: invalid configuration: " + err);
  impl_->Init();
}

Renderer::~Renderer() {
  if (impl_ && impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

const CameraConfig& Renderer::webcam() const { return impl_->webcam; }
const CameraConfig& Renderer::depth() const { return impl_->depth_camera; }
const RendererOptions& Renderer::options() const { return impl_->options; }
const RenderTimings& Renderer::last_timings() const { return impl_->timings; }

Views Renderer::Capture(const glm::mat4& X_WC, const glm::mat4& X_WD, const WorldState& state,
                        uint64_t noise_seed, const CaptureMotion& motion) {
  Views v = CaptureWebcam(X_WC, state, noise_seed, motion);
  v.depth_mm = impl_->Depth(X_WD, state, noise_seed);
  return v;
}

Views Renderer::CaptureWebcam(const glm::mat4& X_WC, const WorldState& state, uint64_t noise_seed,
                              const CaptureMotion& motion) {
  impl_->CheckState(state);
  impl_->timings.depth_draw_ms = impl_->timings.depth_read_ms = impl_->timings.kinect_ms = 0;
  impl_->MakeCurrent();
  Views v;
  const CameraConfig& wc = impl_->webcam;
  if (impl_->model) {
    // The webcam model: the pinhole render with headroom, developed as the C910 would.
    const internal::Target& t = wc.color.high_res ? impl_->hi : impl_->lo;
    impl_->DrawColor(t, X_WC, state);
    cv::Mat render, labels, surface;
    impl_->ReadColor(t, &render, &labels, &surface);
    const auto t0 = std::chrono::steady_clock::now();
    WebcamFrame f = impl_->model->Capture(render, labels, motion, noise_seed);
    v.rgb_hi = std::move(f.rgb_hi);
    v.rgb = std::move(f.rgb);
    v.labels = std::move(f.labels);
    v.surface = impl_->model->Geometry(surface);
    impl_->timings.downsample_ms = Ms(t0);
  } else if (wc.color.high_res) {
    // High resolution, then INTER_AREA down; labels by nearest (centre-exact) sampling.
    impl_->DrawColor(impl_->hi, X_WC, state);
    cv::Mat labels_hi, surface_hi;
    impl_->ReadColor(impl_->hi, &v.rgb_hi, &labels_hi, &surface_hi);
    const auto t0 = std::chrono::steady_clock::now();
    impl_->AddNoise(v.rgb_hi, noise_seed);
    cv::resize(v.rgb_hi, v.rgb, cv::Size(wc.width, wc.height), 0, 0, cv::INTER_AREA);
    cv::resize(labels_hi, v.labels, cv::Size(wc.width, wc.height), 0, 0, cv::INTER_NEAREST_EXACT);
    cv::resize(surface_hi, v.surface, cv::Size(wc.width, wc.height), 0, 0, cv::INTER_NEAREST_EXACT);
    impl_->timings.downsample_ms = Ms(t0);
  } else {
    impl_->DrawColor(impl_->lo, X_WC, state);
    impl_->ReadColor(impl_->lo, &v.rgb, &v.labels, &v.surface);
    const auto t0 = std::chrono::steady_clock::now();
    impl_->AddNoise(v.rgb, noise_seed);
    impl_->timings.downsample_ms = Ms(t0);
  }
  return v;
}

cv::Mat Renderer::RenderDepth(const glm::mat4& X_WD, const WorldState& state, uint64_t noise_seed) {
  impl_->CheckState(state);
  impl_->MakeCurrent();
  return impl_->Depth(X_WD, state, noise_seed);
}

Views Renderer::CaptureAt(const glm::mat4& X_WR, const WorldState& state, uint64_t noise_seed,
                          const CaptureMotion& motion) {
  return Capture(X_WR * impl_->webcam.X_RC(), X_WR * impl_->depth_camera.X_RC(), state, noise_seed, motion);
}

WebcamState Renderer::webcam_state() const { return impl_->model ? impl_->model->state() : WebcamState{}; }

void Renderer::SetWebcamState(const WebcamState& s) {
  if (impl_->model) impl_->model->set_state(s);
}

void Renderer::ResetWebcam() {
  if (impl_->model) impl_->model->Reset();
}

Views Renderer::CaptureWebcamAt(const glm::mat4& X_WR, const WorldState& state, uint64_t noise_seed,
                                const CaptureMotion& motion) {
  return CaptureWebcam(X_WR * impl_->webcam.X_RC(), state, noise_seed, motion);
}

cv::Mat Renderer::RenderDepthAt(const glm::mat4& X_WR, const WorldState& state, uint64_t noise_seed) {
  return RenderDepth(X_WR * impl_->depth_camera.X_RC(), state, noise_seed);
}

}  // namespace sim
