#include "d455_artifacts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "common/check.h"
#include "common/rng.h"

namespace busboy {
namespace {

// Per-pixel random draws from a hash of (seed, salt, index): the same frame seed gives the same
// artefacts whatever order the passes run in, and a draw costs a few multiplications.
class PixelDraws {
 public:
  PixelDraws(std::uint64_t seed, std::uint64_t salt) : key_(mixSeed(seed, salt)) {
    std::uint64_t s = key_;
    offset_u_ = static_cast<int>(splitMix64(s) % 64);
    offset_v_ = static_cast<int>(splitMix64(s) % 64);
  }
  double uniform(std::size_t i) const { return unit(hash(key_ ^ (i * 0x9e3779b97f4a7c15ULL))); }
  // One value per square blob of `size` pixels, the blobs' grid shifted per frame.
  double blob(int u, int v, int size) const {
    const auto bu = static_cast<std::uint64_t>((u + offset_u_) / size);
    const auto bv = static_cast<std::uint64_t>((v + offset_v_) / size);
    return unit(hash(key_ ^ (bu * 0xd1b54a32d192ed03ULL) ^ (bv * 0xabc98388fb8fac03ULL)));
  }

 private:
  static std::uint64_t hash(std::uint64_t x) {
    x ^= x >> 31;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  }
  static double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }
  std::uint64_t key_;
  int offset_u_ = 0;
  int offset_v_ = 0;
};

// Standard normal samples drawn once; a pixel's noise is the entry its hash picks.
const std::vector<float>& normalTable() {
  static const std::vector<float> table = [] {
    Rng rng(0xd455'0ff5e7ULL);
    std::vector<float> t(std::size_t{1} << 16);
    for (float& n : t) n = static_cast<float>(rng.normal());
    return t;
  }();
  return table;
}

struct Image {
  int width;
  int height;
  std::size_t at(int u, int v) const {
    return static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(u);
  }
};

// Metal parts narrower than `width` pixels in some direction: what an opening with a square of
// that side removes.
std::vector<std::uint8_t> thinMetal(const std::vector<std::uint8_t>& metal, const Image& im,
                                    int width) {
  std::vector<std::uint8_t> thin(metal.size(), 0);
  if (width <= 1) return thin;
  const cv::Mat m(im.height, im.width, CV_8UC1, const_cast<std::uint8_t*>(metal.data()));
  cv::Mat opened;
  cv::morphologyEx(m, opened, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(width, width)));
  for (std::size_t i = 0; i < thin.size(); ++i) thin[i] = metal[i] && !opened.data[i];
  return thin;
}

// Pixels the right imager (baseline to the right) cannot see: a pixel at u maps to u - d(u) in
// the right image; a nearer point to its right that maps at or left of that position hides it.
std::vector<std::uint8_t> occludedInRight(const std::vector<float>& z, const Image& im,
                                          double fx_baseline) {
  std::vector<std::uint8_t> hidden(z.size(), 0);
  for (int v = 0; v < im.height; ++v) {
    double nearest_left = std::numeric_limits<double>::infinity();  // min over u' > u of u' - d(u')
    for (int u = im.width - 1; u >= 0; --u) {
      const float zu = z[im.at(u, v)];
      if (!(zu > 0.0f)) continue;
      const double mapped = u - fx_baseline / zu;
      if (nearest_left < mapped - 0.5) hidden[im.at(u, v)] = 1;
      nearest_left = std::min(nearest_left, mapped);
    }
  }
  return hidden;
}

// The angle (rad) between the surface normal and the view ray at each pixel, from the
// back-projected neighbours; 0 where a neighbour is missing or across an edge.
double incidenceAt(const std::vector<float>& z, const Image& im, const CameraIntrinsics& k, int u,
                   int v, double edge) {
  if (u <= 0 || v <= 0 || u >= im.width - 1 || v >= im.height - 1) return 0.0;
  const auto point = [&](int pu, int pv) {
    const double d = z[im.at(pu, pv)];
    return Eigen::Vector3d((pu - k.cx) * d / k.fx, (pv - k.cy) * d / k.fy, d);
  };
  const double c = z[im.at(u, v)];
  for (const auto& [du, dv] :
       {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
    const double n = z[im.at(u + du, v + dv)];
    if (!(n > 0.0) || std::abs(n - c) > edge) return 0.0;
  }
  const Eigen::Vector3d normal =
      (point(u + 1, v) - point(u - 1, v)).cross(point(u, v + 1) - point(u, v - 1));
  const Eigen::Vector3d ray = point(u, v);
  const double cosine = std::abs(normal.dot(ray)) / (normal.norm() * ray.norm());
  return std::acos(std::clamp(cosine, 0.0, 1.0));
}

// The largest depth step to a 4-neighbour (signed: the neighbour's depth less this one's).
float edgeStep(const std::vector<float>& z, const Image& im, int u, int v) {
  float step = 0.0f;
  const float c = z[im.at(u, v)];
  for (const auto& [du, dv] :
       {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
    const int nu = u + du;
    const int nv = v + dv;
    if (nu < 0 || nv < 0 || nu >= im.width || nv >= im.height) continue;
    const float n = z[im.at(nu, nv)];
    if (n > 0.0f && std::abs(n - c) > std::abs(step)) step = n - c;
  }
  return step;
}

// rs2::align: every depth pixel's extent, shifted by the colour camera's offset, covers the
// colour pixels whose centres it spans; where several do, the nearest wins.
std::vector<float> alignToColour(const std::vector<float>& z, const Image& im, double fx_offset) {
  std::vector<float> out(z.size(), 0.0f);
  for (int v = 0; v < im.height; ++v) {
    for (int u = 0; u < im.width; ++u) {
      const float zu = z[im.at(u, v)];
      if (!(zu > 0.0f)) continue;
      const double shift = -fx_offset / zu;
      const int first = std::max(0, static_cast<int>(std::ceil(u - 0.5 + shift)));
      const int last = std::min(im.width - 1, static_cast<int>(std::ceil(u + 0.5 + shift)) - 1);
      for (int c = first; c <= last; ++c) {
        float& o = out[im.at(c, v)];
        if (o == 0.0f || zu < o) o = zu;
      }
    }
  }
  return out;
}

}  // namespace

std::span<const std::string_view> d455ArtifactNames() {
  static constexpr std::array<std::string_view, 8> kNames{
      "occlusion", "align", "quantisation", "flying", "metal", "dark", "steep", "thin"};
  return kNames;
}

void switchOff(D455Artifacts& a, std::string_view name) {
  if (name == "occlusion")
    a.occlusion = false;
  else if (name == "align")
    a.align_to_colour = false;
  else if (name == "quantisation")
    a.subpixel_step = 0.0;
  else if (name == "flying")
    a.flying_rate = 0.0;
  else if (name == "metal")
    a.metal_dropout = 0.0;
  else if (name == "dark")
    a.dark_dropout = 0.0;
  else if (name == "steep")
    a.steep_start = a.steep_full = 10.0;
  else if (name == "thin")
    a.thin_width = 0;
  else
    throw std::invalid_argument("no D455 artefact '" + std::string(name) + "'");
}

std::vector<std::uint16_t> applyD455Artifacts(const D455Artifacts& a, StereoViews views,
                                              double disparity_sigma, std::uint64_t seed) {
  const CameraIntrinsics& k = views.intrinsics;
  const Image im{k.width, k.height};
  const std::size_t pixels = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  BUSBOY_CHECK(views.depth_z.size() == pixels && views.metal.size() == pixels,
               "D455 views of the wrong size");
  BUSBOY_CHECK(!views.colour || views.colour->size() == 3 * pixels,
               "D455 colour view of the wrong size");
  const std::vector<float>& z0 = views.depth_z;
  const double fx_baseline = k.fx * a.baseline;

  const std::vector<std::uint8_t> thin = thinMetal(views.metal, im, a.thin_width);
  const std::vector<std::uint8_t> hidden =
      a.occlusion ? occludedInRight(z0, im, fx_baseline) : std::vector<std::uint8_t>(pixels, 0);
  const PixelDraws flying(seed, 1);
  const PixelDraws metal(seed, 2);
  const PixelDraws steep(seed, 3);
  const PixelDraws dark(seed, 4);
  const PixelDraws noise(seed, 5);
  const std::vector<float>& normals = normalTable();

  std::vector<float> z(pixels, 0.0f);
  for (int v = 0; v < im.height; ++v) {
    for (int u = 0; u < im.width; ++u) {
      const std::size_t i = im.at(u, v);
      float d = z0[i];
      if (!(d > 0.0f) || thin[i] || hidden[i]) continue;
      if (views.metal[i] && metal.blob(u, v, a.blob_size) < a.metal_dropout) continue;
      const double angle = incidenceAt(z0, im, k, u, v, a.edge_jump);
      if (angle > a.steep_start) {
        const double p = std::clamp(
            (angle - a.steep_start) / std::max(1e-9, a.steep_full - a.steep_start), 0.0, 1.0);
        if (steep.uniform(i) < p) continue;
      }
      const float step = edgeStep(z0, im, u, v);
      if (std::abs(step) > a.edge_jump && flying.uniform(i) < a.flying_rate) {
        d += static_cast<float>(flying.uniform(i + pixels)) * step;
      }
      // Matching finds a disparity with subpixel noise, reported in whole subpixel steps.
      double disparity = fx_baseline / d;
      if (disparity_sigma > 0.0)
        disparity += disparity_sigma *
                     normals[static_cast<std::size_t>(noise.uniform(i) * 65536.0) & 0xffff];
      if (a.subpixel_step > 0.0)
        disparity = std::round(disparity / a.subpixel_step) * a.subpixel_step;
      z[i] = disparity > 0.0 ? static_cast<float>(fx_baseline / disparity) : 0.0f;
    }
  }
  if (a.align_to_colour) z = alignToColour(z, im, k.fx * a.colour_offset_x);

  std::vector<std::uint16_t> mm(pixels, 0);
  const std::vector<std::uint8_t>* rgb = views.colour;
  for (int v = 0; v < im.height; ++v) {
    for (int u = 0; u < im.width; ++u) {
      const std::size_t i = im.at(u, v);
      if (!(z[i] > 0.0f)) continue;
      if (rgb && a.dark_dropout > 0.0) {
        if (rec601Luma(&(*rgb)[3 * i]) < a.dark_level &&
            dark.blob(u, v, a.blob_size) < a.dark_dropout)
          continue;
      }
      mm[i] = static_cast<std::uint16_t>(std::clamp(z[i] * 1000.0 + 0.5, 0.0, 65535.0));
    }
  }
  return mm;
}

}  // namespace busboy
