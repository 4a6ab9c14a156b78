// Procedural textures of the dressed build (sim/world/src/dressing.cpp): atlases of block,
// floor-tile and ceiling-tile variants, multiply decals (white = no change) and the faces of
// fixtures. Every random draw is seeded; images are 8-bit BGR. Sizes are chosen so a
// texel is about 3 mm on walls and ceilings (the webcam's 640x480 output resolves about
// 2 mm at 1 m), keeping the worlds small on disk.
#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "dressing.h"
#include "internal.h"

namespace sim::internal {
namespace {

// An RGB colour as a float BGR scalar in [0, 1].
cv::Scalar Bgr01(const cv::Vec3f& rgb, float scale = 1.0f) { return Bgr(rgb, scale) / 255.0; }

// Smooth noise in [-1, 1] over `size`, `cells` lattice cells across (not wrapping).
cv::Mat Smooth(cv::RNG& rng, cv::Size size, int cells_x, int cells_y) {
  cv::Mat grid(cells_y + 3, cells_x + 3, CV_32F);
  rng.fill(grid, cv::RNG::UNIFORM, -1.0, 1.0);
  cv::Mat big;
  cv::resize(grid, big, cv::Size(size.width * (cells_x + 3) / std::max(cells_x, 1),
                                 size.height * (cells_y + 3) / std::max(cells_y, 1)),
             0, 0, cv::INTER_CUBIC);
  const int ox = (big.cols - size.width) / 2, oy = (big.rows - size.height) / 2;
  return big(cv::Rect(ox, oy, size.width, size.height)).clone();
}

// Multiplies every channel of a float BGR image by (1 + f).
void Modulate(cv::Mat& img, const cv::Mat& f) {
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) img.at<cv::Vec3f>(y, x) *= 1.0f + f.at<float>(y, x);
}

cv::Mat Grain(cv::RNG& rng, cv::Size size, double sd, double blur) {
  cv::Mat g(size, CV_32F);
  rng.fill(g, cv::RNG::NORMAL, 0.0, sd);
  if (blur > 0) cv::GaussianBlur(g, g, cv::Size(0, 0), blur);
  return g;
}

cv::Mat Filled(cv::Size size, const cv::Vec3f& rgb) { return internal::Filled(size.width, size.height, rgb); }

// An irregular blob (a closed polygon of `n` jittered radii) filled into a CV_32F mask.
void Blob(cv::Mat& mask, cv::RNG& rng, cv::Point2f c, float r, float value, int n = 12, float jitter = 0.35f) {
  std::vector<cv::Point> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * CV_PI * i / n;
    const double rr = r * (1.0 + rng.uniform(-jitter, jitter));
    pts.emplace_back(cvRound(c.x + rr * std::cos(a)), cvRound(c.y + rr * std::sin(a)));
  }
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(value), cv::LINE_AA);
}

// Multiply factor from a darkness mask d in [0, 1]: 1 - d (1 - tint).
cv::Mat DecalFrom(const cv::Mat& darkness, const cv::Vec3f& tint) {
  cv::Mat out(darkness.size(), CV_32FC3);
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      const float d = std::clamp(darkness.at<float>(y, x), 0.0f, 1.0f);
      out.at<cv::Vec3f>(y, x) = cv::Vec3f(1 - d * (1 - tint[2]), 1 - d * (1 - tint[1]), 1 - d * (1 - tint[0]));
    }
  return out;
}

// Bold text centred at `centre` (its cap line height/2 above), at most the image width.
void Text(cv::Mat& img, const std::string& text, int height, cv::Point centre, const cv::Scalar& color) {
  CenteredText(img, text, "DejaVuSans-Bold.ttf", height, centre.x, centre.y - height / 2, color, img.cols * 9 / 10);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Atlases

cv::Rect AtlasCell(const AtlasLayout& a, int variant) {
  return {(variant % a.cols) * a.cell_w, (variant / a.cols) * a.cell_h, a.cell_w, a.cell_h};
}

AtlasLayout MakeLayout(int variants, int cell_w, int cell_h) {
  AtlasLayout a;
  a.variants = variants;
  a.cell_w = cell_w;
  a.cell_h = cell_h;
  // Near-square atlases: columns so that cols * cell_w ~ rows * cell_h.
  a.cols = std::max(1, std::min(variants, static_cast<int>(std::ceil(std::sqrt(double(variants) * cell_h / cell_w)))));
  a.rows = (variants + a.cols - 1) / a.cols;
  return a;
}

// Concrete masonry unit faces (painted or bare): sand grain, mottling, pores, slightly
// darker arrises, and on a quarter of the variants a chipped corner or edge.
cv::Mat BlockAtlas(const cv::Vec3f& rgb, const AtlasLayout& a, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat atlas(a.rows * a.cell_h, a.cols * a.cell_w, CV_32FC3, Bgr01(rgb));
  const cv::Size cs(a.cell_w, a.cell_h);
  for (int v = 0; v < a.variants; ++v) {
    cv::Mat face = Filled(cs, rgb);
    cv::Mat f = Smooth(rng, cs, 4, 2) * 0.03f + Grain(rng, cs, 0.035, 0.8) + Grain(rng, cs, 0.02, 2.0);
    // Pores the paint did not fill: small, soft, a little darker.
    cv::Mat pits(cs, CV_32F, cv::Scalar(0));
    const int npits = a.cell_w * a.cell_h / 70;
    for (int i = 0; i < npits; ++i) {
      const cv::Point2f c(rng.uniform(0.f, float(a.cell_w)), rng.uniform(0.f, float(a.cell_h)));
      cv::circle(pits, c, 1, cv::Scalar(rng.uniform(0.04, 0.14)), -1, cv::LINE_AA);
    }
    cv::GaussianBlur(pits, pits, cv::Size(0, 0), 0.6);
    f -= pits;
    // Arrises: the outer 2 px a little darker.
    for (int y = 0; y < a.cell_h; ++y)
      for (int x = 0; x < a.cell_w; ++x) {
        const int d = std::min({x, y, a.cell_w - 1 - x, a.cell_h - 1 - y});
        if (d < 2) f.at<float>(y, x) -= 0.06f * (2 - d);
      }
    // A chip on some variants: a notch at a corner or along an edge, in shadow.
    if (rng.uniform(0.0, 1.0) < 0.25) {
      cv::Mat chip(cs, CV_32F, cv::Scalar(0));
      const bool corner = rng.uniform(0.0, 1.0) < 0.6;
      const float r = rng.uniform(2.5f, 6.0f);
      cv::Point2f c = corner ? cv::Point2f(rng.uniform(0, 2) ? 0.f : float(a.cell_w), rng.uniform(0, 2) ? 0.f : float(a.cell_h))
                             : cv::Point2f(rng.uniform(0.2f, 0.8f) * a.cell_w, rng.uniform(0, 2) ? 0.f : float(a.cell_h));
      Blob(chip, rng, c, r, 0.22f, 9, 0.45f);
      f -= chip;
    }
    Modulate(face, f);
    face.copyTo(atlas(AtlasCell(a, v)));
  }
  return ToU8(atlas);
}

// Mortar: a grainy sand-cement surface.
cv::Mat MortarTexture(const cv::Vec3f& rgb, uint64_t seed, int size) {
  cv::RNG rng(seed);
  cv::Mat img = Filled(cv::Size(size, size), rgb);
  Modulate(img, Grain(rng, img.size(), 0.08, 0.6));
  return ToU8(img);
}

// Vinyl composition tile (e.g. 12 in "through-chip" VCT): a base colour with a mottle of
// irregular lighter and darker chips, each variant its own pattern.
cv::Mat FloorTileAtlas(const cv::Vec3f& rgb, const AtlasLayout& a, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat atlas(a.rows * a.cell_h, a.cols * a.cell_w, CV_32FC3, Bgr01(rgb));
  const cv::Size cs(a.cell_w, a.cell_h);
  for (int v = 0; v < a.variants; ++v) {
    cv::Mat face = Filled(cs, rgb);
    cv::Mat f = Smooth(rng, cs, 3, 3) * 0.03f + Grain(rng, cs, 0.025, 0.5);
    cv::Mat chips(cs, CV_32F, cv::Scalar(0));
    const int n = a.cell_w * a.cell_h / 60;
    for (int i = 0; i < n; ++i) {
      const cv::Point2f c(rng.uniform(0.f, float(a.cell_w)), rng.uniform(0.f, float(a.cell_h)));
      Blob(chips, rng, c, rng.uniform(0.8f, 3.0f), rng.uniform(-0.12f, 0.1f), 7, 0.5f);
    }
    cv::GaussianBlur(chips, chips, cv::Size(0, 0), 0.5);
    f += chips;
    Modulate(face, f);
    face.copyTo(atlas(AtlasCell(a, v)));
  }
  return ToU8(atlas);
}

// Mineral-fibre lay-in ceiling tiles. Variants [0, a.variants - replaced) are the fissured
// pattern (short dark worm-like fissures and pinholes); the last `replaced` ones a newer,
// whiter, finer pattern (tiles swapped in later from another product line).
cv::Mat CeilingTileAtlas(const cv::Vec3f& rgb, const AtlasLayout& a, int replaced, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat atlas(a.rows * a.cell_h, a.cols * a.cell_w, CV_32FC3, Bgr01(rgb));
  const cv::Size cs(a.cell_w, a.cell_h);
  for (int v = 0; v < a.variants; ++v) {
    const bool newer = v >= a.variants - replaced;
    cv::Mat face = Filled(cs, newer ? cv::Vec3f(std::min(1.f, rgb[0] * 1.03f), std::min(1.f, rgb[1] * 1.03f),
                                                std::min(1.f, rgb[2] * 1.035f))
                                    : rgb);
    cv::Mat f = Smooth(rng, cs, 3, 3) * (newer ? 0.01f : 0.02f) + Grain(rng, cs, newer ? 0.02 : 0.03, 0.6);
    cv::Mat marks(cs, CV_32F, cv::Scalar(0));
    if (!newer) {
      // Fissures: short random walks of 2-7 steps (3-10 mm), faint.
      const int n = a.cell_w * a.cell_h / 45;
      for (int i = 0; i < n; ++i) {
        cv::Point2f p(rng.uniform(0.f, float(a.cell_w)), rng.uniform(0.f, float(a.cell_h)));
        double ang = rng.uniform(0.0, 2 * CV_PI);
        const int steps = rng.uniform(2, 7);
        const float dark = rng.uniform(0.04f, 0.13f);
        for (int k = 0; k < steps; ++k) {
          ang += rng.uniform(-0.7, 0.7);
          const cv::Point2f q = p + cv::Point2f(float(1.6 * std::cos(ang)), float(1.6 * std::sin(ang)));
          cv::line(marks, p, q, cv::Scalar(dark), 1, cv::LINE_AA);
          p = q;
        }
      }
    }
    // Pinholes (both patterns; dense and small on the newer one).
    const int holes = a.cell_w * a.cell_h / (newer ? 25 : 120);
    for (int i = 0; i < holes; ++i) {
      const cv::Point2f c(rng.uniform(0.f, float(a.cell_w)), rng.uniform(0.f, float(a.cell_h)));
      cv::circle(marks, c, 1, cv::Scalar(newer ? 0.06 : 0.1), -1, cv::LINE_AA);
    }
    f -= marks;
    // The tile's edge beside the grid lies in the tee's shadow.
    for (int y = 0; y < a.cell_h; ++y)
      for (int x = 0; x < a.cell_w; ++x) {
        const int d = std::min({x, y, a.cell_w - 1 - x, a.cell_h - 1 - y});
        if (d < 7) f.at<float>(y, x) -= 0.035f * (7 - d);  // the outer ~12 mm lie under the tee
      }
    Modulate(face, f);
    face.copyTo(atlas(AtlasCell(a, v)));
  }
  return ToU8(atlas);
}

// ---------------------------------------------------------------------------------------
// Decals: one atlas of multiply factors (white = no change), DecalKind order, 128 px cells.

cv::Mat DecalAtlas(uint64_t seed) {
  cv::RNG rng(seed);
  constexpr int kCell = 128, kCols = 4;
  cv::Mat atlas(kCell * 4, kCell * kCols, CV_32FC3, cv::Scalar(1, 1, 1));
  const cv::Size cs(kCell, kCell);
  auto put = [&](int index, const cv::Mat& cell) { cell.copyTo(atlas(cv::Rect((index % kCols) * kCell, (index / kCols) * kCell, kCell, kCell))); };
  auto fade_edges = [&](cv::Mat& d) {
    // Zero at the cell border so filtering never shows a seam.
    for (int y = 0; y < kCell; ++y)
      for (int x = 0; x < kCell; ++x) {
        const int e = std::min({x, y, kCell - 1 - x, kCell - 1 - y});
        if (e < 6) d.at<float>(y, x) *= e / 6.0f;
      }
  };
  for (int k = 0; k < kDecalKinds; ++k) {
    const DecalKind kind = static_cast<DecalKind>(k);
    cv::Mat d(cs, CV_32F, cv::Scalar(0));
    cv::Vec3f tint(0.45f, 0.43f, 0.4f);  // greyish-brown grime
    switch (kind) {
      case DecalKind::kScuff0:
      case DecalKind::kScuff1:
      case DecalKind::kScuff2: {
        // Black rubber streaks, mostly horizontal (shoe soles, cart bumpers).
        const int n = rng.uniform(3, 9);
        for (int i = 0; i < n; ++i) {
          const cv::Point2f a(rng.uniform(10.f, 60.f), rng.uniform(30.f, 98.f));
          const cv::Point2f b(a.x + rng.uniform(20.f, 60.f), a.y + rng.uniform(-8.f, 8.f));
          cv::line(d, a, b, cv::Scalar(rng.uniform(0.25, 0.7)), rng.uniform(1, 4), cv::LINE_AA);
        }
        cv::GaussianBlur(d, d, cv::Size(0, 0), 0.8);
        tint = {0.2f, 0.2f, 0.2f};
        break;
      }
      case DecalKind::kStain0:
      case DecalKind::kStain1: {
        // A splash: blotch with a darker tide line.
        cv::Mat blob(cs, CV_32F, cv::Scalar(0));
        Blob(blob, rng, {64, 64}, rng.uniform(30.f, 45.f), 1.0f, 16, 0.3f);
        cv::GaussianBlur(blob, blob, cv::Size(0, 0), 3);
        cv::Mat ring;
        cv::Laplacian(blob, ring, CV_32F, 3);
        d = blob * 0.25f + cv::abs(ring) * 1.5f;
        for (int i = 0; i < 6; ++i) Blob(d, rng, {rng.uniform(20.f, 108.f), rng.uniform(20.f, 108.f)}, rng.uniform(2.f, 5.f), 0.3f);
        cv::GaussianBlur(d, d, cv::Size(0, 0), 1.0);
        tint = {0.6f, 0.55f, 0.45f};
        break;
      }
      case DecalKind::kWaterStain0:
      case DecalKind::kWaterStain1: {
        // Ceiling water stain: a pale brown patch bounded by thin dark tide lines, one per
        // leak, nested and off-centre.
        cv::Point2f c(64 + rng.uniform(-6.f, 6.f), 64 + rng.uniform(-6.f, 6.f));
        float r = rng.uniform(44.f, 54.f);
        const int rings = rng.uniform(1, 4);
        for (int ring = 0; ring < rings; ++ring) {
          cv::Mat blob(cs, CV_32F, cv::Scalar(0)), inner;
          Blob(blob, rng, c, r, 1.0f, 28, 0.12f);
          cv::GaussianBlur(blob, blob, cv::Size(0, 0), 1.2);
          cv::erode(blob, inner, cv::Mat(), cv::Point(-1, -1), 2);
          d = cv::max(d, blob * 0.1f);
          d += (blob - inner) * 0.55f;
          c += cv::Point2f(rng.uniform(-6.f, 6.f), rng.uniform(-6.f, 6.f));
          r *= rng.uniform(0.5f, 0.75f);
        }
        cv::GaussianBlur(d, d, cv::Size(0, 0), 0.8);
        tint = {0.7f, 0.55f, 0.33f};
        break;
      }
      case DecalKind::kDrip0:
      case DecalKind::kDrip1: {
        // Paint runs: thin vertical streaks with a bulb at the bottom.
        const int n = rng.uniform(1, 4);
        for (int i = 0; i < n; ++i) {
          const float x = rng.uniform(30.f, 98.f);
          const float y0 = rng.uniform(8.f, 30.f), y1 = rng.uniform(60.f, 118.f);
          cv::line(d, cv::Point2f(x, y0), cv::Point2f(x + rng.uniform(-1.f, 1.f), y1), cv::Scalar(0.5), rng.uniform(2, 4), cv::LINE_AA);
          cv::circle(d, cv::Point2f(x, y1), rng.uniform(2, 4), cv::Scalar(0.6), -1, cv::LINE_AA);
        }
        cv::GaussianBlur(d, d, cv::Size(0, 0), 0.7);
        tint = {0.8f, 0.79f, 0.76f};
        break;
      }
      case DecalKind::kSmudge0:
      case DecalKind::kSmudge1: {
        // Hand grime: a soft cloud of greasy spots.
        for (int i = 0; i < 30; ++i)
          Blob(d, rng, {rng.uniform(30.f, 98.f), rng.uniform(30.f, 98.f)}, rng.uniform(4.f, 14.f), rng.uniform(0.1f, 0.25f));
        cv::GaussianBlur(d, d, cv::Size(0, 0), 5);
        tint = {0.55f, 0.52f, 0.48f};
        break;
      }
      case DecalKind::kTouchup0:
      case DecalKind::kTouchup1: {
        // A repainted patch: a rectangle-ish roller patch in a slightly different shade.
        cv::rectangle(d, cv::Rect(rng.uniform(8, 24), rng.uniform(8, 24), rng.uniform(70, 100), rng.uniform(70, 100)),
                      cv::Scalar(1), -1);
        cv::GaussianBlur(d, d, cv::Size(0, 0), 4);
        cv::Mat g = Grain(rng, cs, 0.15, 2.0);
        d = d.mul(1 + g);
        tint = k == static_cast<int>(DecalKind::kTouchup0) ? cv::Vec3f(0.95f, 0.95f, 0.93f) : cv::Vec3f(0.96f, 0.94f, 0.9f);
        break;
      }
      case DecalKind::kRust: {
        // A rust bleed below a fastener or sprinkler pipe: narrow streak, orange-brown.
        cv::circle(d, {64, 24}, 5, cv::Scalar(0.8), -1, cv::LINE_AA);
        for (int i = 0; i < 5; ++i)
          cv::line(d, cv::Point2f(64 + rng.uniform(-4.f, 4.f), 26), cv::Point2f(64 + rng.uniform(-8.f, 8.f), rng.uniform(60.f, 120.f)),
                   cv::Scalar(rng.uniform(0.2, 0.45)), rng.uniform(1, 3), cv::LINE_AA);
        cv::GaussianBlur(d, d, cv::Size(0, 0), 1.5);
        tint = {0.6f, 0.35f, 0.18f};
        break;
      }
      default:
        break;
    }
    fade_edges(d);
    put(k, DecalFrom(d, tint));
  }
  return ToU8(atlas);
}

// The grime band above a wall base: darkest at the bottom, fading out upward, blotchy along
// the wall (u wraps).
cv::Mat DirtBandTexture(uint64_t seed, int w, int h) {
  cv::RNG rng(seed);
  cv::Mat d(h, w, CV_32F);
  cv::Mat along(1, w / 8, CV_32F);
  rng.fill(along, cv::RNG::UNIFORM, 0.3, 1.0);
  cv::Mat tiled;
  cv::repeat(along, 1, 3, tiled);
  cv::resize(tiled, tiled, cv::Size(w * 3, 1), 0, 0, cv::INTER_CUBIC);
  const cv::Mat a = tiled(cv::Rect(w, 0, w, 1));
  const cv::Mat g = Grain(rng, d.size(), 0.2, 1.0);
  for (int y = 0; y < h; ++y) {
    const float up = float(y) / (h - 1);  // 0 at the top row (v = 0), 1 at the bottom
    for (int x = 0; x < w; ++x) d.at<float>(y, x) = std::max(0.0f, up * up * a.at<float>(0, x) * (1 + g.at<float>(y, x)));
  }
  return ToU8(DecalFrom(d, {0.55f, 0.52f, 0.47f}));
}

// ---------------------------------------------------------------------------------------
// Fixture faces

// A troffer's lens: prismatic (a fine pyramid pattern, bright) or parabolic (a grid of
// specular louvre cells, bright at the centres, dark at the blades).
cv::Mat TrofferTexture(bool parabolic, int cells_across, int cells_along, int w, int h) {
  cv::Mat img(h, w, CV_32FC3, cv::Scalar(1, 1, 1));
  if (!parabolic) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float p = 0.93f + 0.07f * float(((x / 2) + (y / 2)) % 2);
        img.at<cv::Vec3f>(y, x) = cv::Vec3f(p * 0.96f, p * 0.99f, p);
      }
  } else {
    const float cw = float(w) / cells_across, ch = float(h) / cells_along;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float fx = std::fmod(x + 0.5f, cw) / cw - 0.5f, fy = std::fmod(y + 0.5f, ch) / ch - 0.5f;
        const float r = std::max(std::fabs(fx), std::fabs(fy)) * 2;  // 0 centre .. 1 blade
        const float v = r > 0.9f ? 0.45f : 1.0f - 0.5f * r * r;
        img.at<cv::Vec3f>(y, x) = cv::Vec3f(v * 0.95f, v * 0.98f, v);
      }
  }
  return ToU8(img);
}

// A 4-way louvred square supply diffuser: concentric square rings, shaded per side.
cv::Mat SupplyDiffuserTexture(int size) {
  cv::Mat img(size, size, CV_32FC3, cv::Scalar(0.92, 0.92, 0.92));
  const int rings = 5;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float fx = (x + 0.5f) / size - 0.5f, fy = (y + 0.5f) / size - 0.5f;
      const float r = std::max(std::fabs(fx), std::fabs(fy)) * 2;  // 0..1
      float v = 0.93f;
      if (r > 0.93f) v = 0.95f;                       // flange
      else if (r > 0.3f) {
        const float ring = std::fmod((r - 0.3f) / 0.63f * rings, 1.0f);
        const bool side = std::fabs(fx) > std::fabs(fy);
        v = ring < 0.25f ? 0.35f : (side ? 0.82f : 0.88f) - 0.1f * ring;  // slot shadow, cone face
      } else {
        v = 0.9f;                                      // centre plate
      }
      img.at<cv::Vec3f>(y, x) = cv::Vec3f(v, v, v);
    }
  return ToU8(img);
}

// A perforated-face return grille: a dark plenum behind a staggered hole pattern.
cv::Mat ReturnGrilleTexture(int size) {
  cv::Mat img(size, size, CV_32FC3, cv::Scalar(0.9, 0.9, 0.9));
  const int border = size / 16, pitch = std::max(3, size / 40);
  for (int y = border; y < size - border; y += pitch)
    for (int x = border + ((y / pitch) % 2) * pitch / 2; x < size - border; x += pitch)
      cv::circle(img, {x, y}, std::max(1, pitch / 3), cv::Scalar(0.15, 0.15, 0.15), -1, cv::LINE_AA);
  cv::rectangle(img, cv::Rect(border, border, size - 2 * border, size - 2 * border), cv::Scalar(0.75, 0.75, 0.75), 1);
  return ToU8(img);
}

// A round speaker grille (mapped on a disc: u, v across the disc's bounding square).
cv::Mat SpeakerGrilleTexture(int size) {
  cv::Mat img(size, size, CV_32FC3, cv::Scalar(0.93, 0.93, 0.93));
  const int pitch = std::max(3, size / 24);
  for (int y = size / 8; y < size * 7 / 8; y += pitch)
    for (int x = size / 8; x < size * 7 / 8; x += pitch) {
      const float dx = x - size / 2.0f, dy = y - size / 2.0f;
      if (dx * dx + dy * dy < (size * 0.36f) * (size * 0.36f))
        cv::circle(img, {x, y}, std::max(1, pitch / 3), cv::Scalar(0.25, 0.25, 0.25), -1, cv::LINE_AA);
    }
  cv::circle(img, {size / 2, size / 2}, size * 46 / 100, cv::Scalar(0.8, 0.8, 0.8), std::max(1, size / 40), cv::LINE_AA);
  return ToU8(img);
}

// The underside of a photoelectric smoke detector: vent slots in a ring, a red LED.
cv::Mat DetectorTexture(int size) {
  cv::Mat img(size, size, CV_32FC3, cv::Scalar(0.95, 0.95, 0.94));
  const cv::Point c(size / 2, size / 2);
  for (int i = 0; i < 24; ++i) {
    const double a = 2 * CV_PI * i / 24;
    cv::line(img, c + cv::Point(cvRound(size * 0.3 * std::cos(a)), cvRound(size * 0.3 * std::sin(a))),
             c + cv::Point(cvRound(size * 0.44 * std::cos(a)), cvRound(size * 0.44 * std::sin(a))),
             cv::Scalar(0.55, 0.55, 0.55), std::max(1, size / 40), cv::LINE_AA);
  }
  cv::circle(img, c, size / 5, cv::Scalar(0.9, 0.9, 0.9), -1, cv::LINE_AA);
  cv::circle(img, c + cv::Point(size / 9, 0), std::max(1, size / 30), cv::Scalar(0.1, 0.1, 0.85), -1, cv::LINE_AA);
  return ToU8(img);
}

// A steel access door: a flush panel in a frame with a cam lock.
cv::Mat AccessDoorTexture(const cv::Vec3f& rgb, int size) {
  cv::Mat img(size, size, CV_32FC3, Bgr01(rgb));
  cv::rectangle(img, cv::Rect(0, 0, size, size), Bgr01(rgb, 0.8f), std::max(1, size / 32));
  cv::rectangle(img, cv::Rect(size / 14, size / 14, size - size / 7, size - size / 7), Bgr01(rgb, 0.55f), 1, cv::LINE_AA);
  cv::circle(img, {size * 4 / 5, size / 2}, std::max(2, size / 24), Bgr01(rgb, 0.5f), -1, cv::LINE_AA);
  return ToU8(img);
}

// A fire-alarm pull station face: red with "FIRE" and a white pull handle.
cv::Mat PullStationTexture(int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(30, 30, 190));
  cv::rectangle(img, cv::Rect(0, 0, w, h), cv::Scalar(20, 20, 140), std::max(1, w / 32));
  Text(img, "FIRE", h / 6, {w / 2, h / 5}, cv::Scalar(240, 240, 240));
  cv::rectangle(img, cv::Rect(w / 5, h * 2 / 5, w * 3 / 5, h / 6), cv::Scalar(235, 235, 235), -1);
  Text(img, "PULL DOWN", h / 14, {w / 2, h * 3 / 4}, cv::Scalar(240, 240, 240));
  return img;
}

// A horn/strobe: red housing, "FIRE" below a clear lens.
cv::Mat StrobeTexture(int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(30, 30, 185));
  cv::rectangle(img, cv::Rect(w / 5, h / 10, w * 3 / 5, h * 3 / 10), cv::Scalar(235, 240, 245), -1);
  for (int x = w / 5 + 3; x < w * 4 / 5; x += 4)
    cv::line(img, {x, h / 10}, {x, h * 4 / 10}, cv::Scalar(205, 210, 215), 1);
  Text(img, "FIRE", h / 5, {w / 2, h * 7 / 10}, cv::Scalar(240, 240, 240));
  return img;
}

// A wall thermostat: beige body, a small grey display.
cv::Mat ThermostatTexture(int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(205, 220, 228));
  cv::rectangle(img, cv::Rect(w / 5, h / 5, w * 3 / 5, h / 4), cv::Scalar(120, 135, 120), -1);
  for (int i = 0; i < 3; ++i) cv::circle(img, {w * (i + 1) / 4, h * 7 / 10}, std::max(1, w / 14), cv::Scalar(150, 160, 165), -1, cv::LINE_AA);
  return img;
}

// A flush panelboard door: grey steel, a recessed latch, a directory card holder.
cv::Mat PanelDoorTexture(int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(168, 170, 170));
  cv::rectangle(img, cv::Rect(0, 0, w, h), cv::Scalar(120, 122, 122), std::max(2, w / 40));
  cv::rectangle(img, cv::Rect(w / 12, h / 12, w - w / 6, h - h / 6), cv::Scalar(140, 142, 142), 1);
  cv::rectangle(img, cv::Rect(w * 3 / 4, h * 45 / 100, w / 12, h / 10), cv::Scalar(60, 60, 60), -1);
  cv::rectangle(img, cv::Rect(w / 6, h / 7, w / 3, h / 5), cv::Scalar(230, 235, 235), -1);
  return img;
}

// An AED / first-aid wall cabinet: a white steel frame round a dark glass door (the
// defibrillator's yellow-green case behind it), a green "AED" sign band and a side handle.
cv::Mat CabinetTexture(int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(236, 238, 238));
  cv::rectangle(img, cv::Rect(0, 0, w, h), cv::Scalar(190, 194, 194), std::max(1, w / 40));
  const cv::Rect glass(w / 10, h * 22 / 100, w * 8 / 10, h * 70 / 100);
  cv::rectangle(img, glass, cv::Scalar(70, 72, 68), -1);
  cv::rectangle(img, cv::Rect(w * 3 / 10, h * 40 / 100, w * 4 / 10, h * 40 / 100), cv::Scalar(40, 150, 120), -1);
  cv::rectangle(img, glass, cv::Scalar(160, 165, 165), 1);
  cv::rectangle(img, cv::Rect(w / 10, h / 30, w * 8 / 10, h * 15 / 100), cv::Scalar(70, 150, 30), -1);
  Text(img, "AED", h / 10, {w / 2, h / 10}, cv::Scalar(245, 245, 245));
  cv::rectangle(img, cv::Rect(w * 84 / 100, h * 45 / 100, w / 20, h / 8), cv::Scalar(90, 90, 90), -1);
  return img;
}

// A single-gang wall plate: ivory, with a toggle (switch) or a duplex receptacle.
cv::Mat WallPlateTexture(bool outlet, int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(222, 236, 242));
  cv::rectangle(img, cv::Rect(0, 0, w, h), cv::Scalar(190, 205, 212), 1);
  if (outlet) {
    for (int k = 0; k < 2; ++k) {
      const int cy = h * (k ? 68 : 32) / 100;
      cv::ellipse(img, {w / 2, cy}, {w / 4, h / 9}, 0, 0, 360, cv::Scalar(200, 214, 220), -1, cv::LINE_AA);
      cv::line(img, {w / 2 - w / 9, cy - 1}, {w / 2 - w / 9, cy + 2}, cv::Scalar(40, 40, 40), 1);
      cv::line(img, {w / 2 + w / 9, cy - 1}, {w / 2 + w / 9, cy + 2}, cv::Scalar(40, 40, 40), 1);
    }
  } else {
    cv::rectangle(img, cv::Rect(w * 35 / 100, h * 30 / 100, w * 3 / 10, h * 4 / 10), cv::Scalar(200, 214, 220), -1);
  }
  cv::circle(img, {w / 2, h / 10}, 1, cv::Scalar(120, 120, 120), -1);
  cv::circle(img, {w / 2, h * 9 / 10}, 1, cv::Scalar(120, 120, 120), -1);
  return img;
}

// A proximity card reader: dark grey with a green LED.
cv::Mat CardReaderTexture(int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(48, 46, 45));
  cv::circle(img, {w / 2, h / 6}, std::max(1, w / 10), cv::Scalar(60, 200, 60), -1, cv::LINE_AA);
  cv::rectangle(img, cv::Rect(w / 4, h / 3, w / 2, h / 2), cv::Scalar(58, 56, 55), 1);
  return img;
}

// Brushed stainless steel: horizontal streaks.
cv::Mat BrushedSteelTexture(uint64_t seed, int w, int h) {
  cv::RNG rng(seed);
  cv::Mat img(h, w, CV_32FC3, cv::Scalar(0.72, 0.73, 0.74));
  cv::Mat streak(h, 1, CV_32F);
  rng.fill(streak, cv::RNG::NORMAL, 0.0, 0.05);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at<cv::Vec3f>(y, x) *= 1.0f + streak.at<float>(y, 0);
  return ToU8(img);
}

}  // namespace sim::internal
