// LDR-FLIP (Andersson et al., "FLIP: A Difference Evaluator for Alternating Images",
// HPG 2020), implemented from the paper's text. Section/equation references below are to
// that paper. All internal arithmetic is in double so that uniform images give results that
// match a hand computation to ~1e-12 (the normalized kernels then sum to 1 / 0 exactly
// enough that the feature pipeline reports ~0 on flat regions).
#include "validate/metrics/flip.h"
#include "common/base/math.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/base/error.h"
#include <string>

namespace ocular::validate {
namespace {


// ---- colour spaces -------------------------------------------------------------------

// sRGB transfer function (IEC 61966-2-1), used for the paper's sRGB input convention.
double linear_to_srgb(double c) {
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

struct V3 {
  double x, y, z;
};

// Linear sRGB (D65) <-> CIE XYZ, the standard sRGB primaries matrix (IEC 61966-2-1).
V3 rgb_to_xyz(V3 c) {
  return {0.4124564 * c.x + 0.3575761 * c.y + 0.1804375 * c.z,
          0.2126729 * c.x + 0.7151522 * c.y + 0.0721750 * c.z,
          0.0193339 * c.x + 0.1191920 * c.y + 0.9503041 * c.z};
}
V3 xyz_to_rgb(V3 c) {
  return {3.2404542 * c.x - 1.5371385 * c.y - 0.4985314 * c.z,
          -0.9692660 * c.x + 1.8760108 * c.y + 0.0415560 * c.z,
          0.0556434 * c.x - 0.2040259 * c.y + 1.0572252 * c.z};
}

// Reference white: XYZ of linear RGB (1,1,1), i.e. D65 with Y = 1 (the paper normalizes by
// the white point of the display, Section 4.1).
const V3& white() {
  static const V3 w = rgb_to_xyz({1.0, 1.0, 1.0});
  return w;
}

// YyCxCz opponent space (Section 4.1, after Flohr/Kolpatzik/Edmonds and Johnson/Fairchild):
// Yy = 116 Y/Yn - 16, Cx = 500 (X/Xn - Y/Yn), Cz = 200 (Y/Yn - Z/Zn). Linear in XYZ,
// so filtering in it is well defined; Yy is achromatic, Cx red-green, Cz blue-yellow.
V3 xyz_to_ycxcz(V3 c) {
  const V3& w = white();
  const double xr = c.x / w.x, yr = c.y / w.y, zr = c.z / w.z;
  return {116.0 * yr - 16.0, 500.0 * (xr - yr), 200.0 * (yr - zr)};
}
V3 ycxcz_to_xyz(V3 c) {
  const V3& w = white();
  const double yr = (c.x + 16.0) / 116.0;
  const double xr = yr + c.y / 500.0;
  const double zr = yr - c.z / 200.0;
  return {xr * w.x, yr * w.y, zr * w.z};
}

// CIELab (CIE 1976) with the same reference white.
double lab_f(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}
V3 xyz_to_lab(V3 c) {
  const V3& w = white();
  const double fx = lab_f(c.x / w.x), fy = lab_f(c.y / w.y), fz = lab_f(c.z / w.z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

// Hunt effect adjustment (Section 4.1): a*_H = 0.01 L* a*, b*_H = 0.01 L* b*.
V3 hunt(V3 lab) { return {lab.x, 0.01 * lab.x * lab.y, 0.01 * lab.x * lab.z}; }

V3 linear_rgb_to_hunt_lab(V3 rgb) { return hunt(xyz_to_lab(rgb_to_xyz(rgb))); }

// HyAB distance (Abasi et al., used in Section 4.1): |dL| + sqrt(da^2 + db^2).
double hyab(V3 p, V3 q) {
  const double da = p.y - q.y, db = p.z - q.z;
  return std::abs(p.x - q.x) + std::sqrt(da * da + db * db);
}

// ---- constants from the paper -----------------------------------------------------------

// Table 1 / Eq. (2): CSF as a sum of Gaussians, spatial domain
//   s(x) = a1 sqrt(pi/b1) exp(-pi^2 x^2 / b1) + a2 sqrt(pi/b2) exp(-pi^2 x^2 / b2),
// x in degrees of visual angle.
struct CsfParams {
  double a1, b1, a2, b2;
};
constexpr CsfParams kCsfA{1.0, 0.0047, 0.0, 1e-5};    // achromatic (Yy)
constexpr CsfParams kCsfRG{1.0, 0.0053, 0.0, 1e-5};   // red-green (Cx)
constexpr CsfParams kCsfBY{34.1, 0.04, 13.5, 0.025};  // blue-yellow (Cz)
constexpr double kBMax = 0.04;                         // widest Gaussian over all channels

// Section 4.1: colour-difference compression. q_c: exponent on HyAB; p_c, p_t: the knee
// (the lowest p_c fraction of the range is mapped to [0, p_t], the rest to [p_t, 1]).
constexpr double kQc = 0.7;
constexpr double kPc = 0.4;
constexpr double kPt = 0.95;

// Section 4.2: feature detection. w = 0.082 degrees (edge/point width), sigma = 0.5 w ppd
// pixels, kernel radius ceil(3 sigma); q_f exponent on the feature difference.
constexpr double kFeatureW = 0.082;
constexpr double kQf = 0.5;

// ---- separable convolution with clamped borders ------------------------------------------

// kernel index k in [0, 2r] corresponds to offset k - r.
std::vector<double> convolve_separable(const std::vector<double>& src, int w, int h,
                                       const std::vector<double>& kx,
                                       const std::vector<double>& ky) {
  const int rx = static_cast<int>(kx.size() / 2), ry = static_cast<int>(ky.size() / 2);
  std::vector<double> tmp(src.size()), dst(src.size());
  for (int y = 0; y < h; ++y) {
    const double* row = &src[static_cast<size_t>(y) * w];
    for (int x = 0; x < w; ++x) {
      double s = 0.0;
      for (int k = -rx; k <= rx; ++k) s += kx[k + rx] * row[std::clamp(x + k, 0, w - 1)];
      tmp[static_cast<size_t>(y) * w + x] = s;
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double s = 0.0;
      for (int k = -ry; k <= ry; ++k)
        s += ky[k + ry] * tmp[static_cast<size_t>(std::clamp(y + k, 0, h - 1)) * w + x];
      dst[static_cast<size_t>(y) * w + x] = s;
    }
  }
  return dst;
}

// Spatial CSF filter for one channel (Section 4.1). The 2D kernel
//   K(x,y) = sum_i a_i sqrt(pi/b_i) exp(-pi^2 (x^2+y^2)/b_i),  x,y = pixel offset / ppd,
// over a (2r+1)^2 window, r = ceil(3 sqrt(b_max / (2 pi^2)) ppd), normalized to sum 1.
// Each Gaussian term is separable, so K*I = (sum_i A_i (g_i x g_i) * I) / sum(K).
std::vector<double> csf_filter(const std::vector<double>& src, int w, int h, double ppd,
                               const CsfParams& p) {
  const int r = static_cast<int>(std::ceil(3.0 * std::sqrt(kBMax / (2.0 * kPi * kPi)) * ppd));
  const double as[2] = {p.a1, p.a2}, bs[2] = {p.b1, p.b2};
  std::vector<double> out(src.size(), 0.0);
  double total = 0.0;
  for (int i = 0; i < 2; ++i) {
    if (as[i] == 0.0) continue;
    const double amp = as[i] * std::sqrt(kPi / bs[i]);
    std::vector<double> g(2 * r + 1);
    double gsum = 0.0;
    for (int k = -r; k <= r; ++k) {
      const double xd = k / ppd;
      g[k + r] = std::exp(-kPi * kPi * xd * xd / bs[i]);
      gsum += g[k + r];
    }
    const double weight = amp * gsum * gsum;  // this term's share of sum(K)
    total += weight;
    for (double& v : g) v /= gsum;            // unit-sum 1D factor
    const std::vector<double> part = convolve_separable(src, w, h, g, g);
    for (size_t j = 0; j < out.size(); ++j) out[j] += weight * part[j];
  }
  for (double& v : out) v /= total;
  return out;
}

// Feature kernels (Section 4.2). Gaussian g(x) = exp(-x^2 / (2 sigma^2)), x in pixels.
// Edge detector: first derivative dg/dx ~ -x g(x) (times g(y)); point detector: second
// derivative ~ (x^2/sigma^2 - 1) g(x) (times g(y)). As in the paper, the positive weights
// are normalized to sum to 1 and the negative weights to sum to -1. Since the sign depends
// only on x, the kernels stay separable: a signed 1D factor in x times a unit-sum g(y).
struct FeatureKernels {
  std::vector<double> gauss, edge, point;
};
FeatureKernels feature_kernels(double ppd) {
  const double sigma = 0.5 * kFeatureW * ppd;
  const int r = static_cast<int>(std::ceil(3.0 * sigma));
  FeatureKernels k;
  k.gauss.resize(2 * r + 1);
  k.edge.resize(2 * r + 1);
  k.point.resize(2 * r + 1);
  double gs = 0.0, ep = 0.0, en = 0.0, pp = 0.0, pn = 0.0;
  for (int i = -r; i <= r; ++i) {
    const double x = i;
    const double g = std::exp(-(x * x) / (2.0 * sigma * sigma));
    const double e = -x * g;
    const double p = (x * x / (sigma * sigma) - 1.0) * g;
    k.gauss[i + r] = g;
    k.edge[i + r] = e;
    k.point[i + r] = p;
    gs += g;
    (e > 0 ? ep : en) += e;
    (p > 0 ? pp : pn) += p;
  }
  for (double& v : k.gauss) v /= gs;
  for (double& v : k.edge) v = v > 0 ? v / ep : (v < 0 ? v / -en : 0.0);
  for (double& v : k.point) v = v > 0 ? v / pp : (v < 0 ? v / -pn : 0.0);
  return k;
}

struct Features {
  std::vector<double> edge, point;  // gradient magnitudes sqrt(fx^2 + fy^2)
};
Features detect_features(const std::vector<double>& achrom, int w, int h, const FeatureKernels& k) {
  const auto ex = convolve_separable(achrom, w, h, k.edge, k.gauss);
  const auto ey = convolve_separable(achrom, w, h, k.gauss, k.edge);
  const auto px = convolve_separable(achrom, w, h, k.point, k.gauss);
  const auto py = convolve_separable(achrom, w, h, k.gauss, k.point);
  Features f;
  f.edge.resize(achrom.size());
  f.point.resize(achrom.size());
  for (size_t i = 0; i < achrom.size(); ++i) {
    f.edge[i] = std::hypot(ex[i], ey[i]);
    f.point[i] = std::hypot(px[i], py[i]);
  }
  return f;
}

struct Prepared {
  std::vector<V3> hunt_lab;      // colour pipeline output per pixel
  std::vector<double> achrom;    // normalized achromatic channel for features
};

Prepared prepare(const std::vector<float>& lin, int w, int h, double ppd) {
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<double> yy(n), cx(n), cz(n);
  Prepared out;
  out.achrom.resize(n);
  for (size_t i = 0; i < n; ++i) {
    V3 c{lin[3 * i], lin[3 * i + 1], lin[3 * i + 2]};
    // Inputs are linear; LDR-FLIP takes sRGB in [0,1]: clamp, encode, then (as the paper's
    // pipeline begins) decode sRGB -> linear RGB.
    c.x = srgb_to_linear(linear_to_srgb(std::clamp(c.x, 0.0, 1.0)));
    c.y = srgb_to_linear(linear_to_srgb(std::clamp(c.y, 0.0, 1.0)));
    c.z = srgb_to_linear(linear_to_srgb(std::clamp(c.z, 0.0, 1.0)));
    const V3 o = xyz_to_ycxcz(rgb_to_xyz(c));
    yy[i] = o.x;
    cx[i] = o.y;
    cz[i] = o.z;
    // Section 4.2: features on the achromatic channel of the (unfiltered) YyCxCz image,
    // normalized to [0,1] as (Yy + 16) / 116 (= Y / Yn).
    out.achrom[i] = (o.x + 16.0) / 116.0;
  }
  // Section 4.1: spatial filtering per opponent channel with its CSF.
  yy = csf_filter(yy, w, h, ppd, kCsfA);
  cx = csf_filter(cx, w, h, ppd, kCsfRG);
  cz = csf_filter(cz, w, h, ppd, kCsfBY);
  out.hunt_lab.resize(n);
  for (size_t i = 0; i < n; ++i) {
    V3 rgb = xyz_to_rgb(ycxcz_to_xyz({yy[i], cx[i], cz[i]}));
    // Back to linear RGB, clamped to [0,1] (Section 4.1), then CIELab + Hunt.
    rgb.x = std::clamp(rgb.x, 0.0, 1.0);
    rgb.y = std::clamp(rgb.y, 0.0, 1.0);
    rgb.z = std::clamp(rgb.z, 0.0, 1.0);
    out.hunt_lab[i] = linear_rgb_to_hunt_lab(rgb);
  }
  return out;
}

}  // namespace

FlipResult compute_flip(const std::vector<float>& a_linear_rgb, const std::vector<float>& b_linear_rgb,
                        int width, int height, double ppd) {
  if (width <= 0 || height <= 0) throw InputError("compute_flip: width and height must be positive");
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  if (a_linear_rgb.size() != 3 * n || b_linear_rgb.size() != 3 * n)
    throw InputError("compute_flip: images must hold width*height*3 floats each (got " +
                                std::to_string(a_linear_rgb.size()) + " and " +
                                std::to_string(b_linear_rgb.size()) + ", expected " +
                                std::to_string(3 * n) + ")");
  if (!(ppd > 0.0) || !std::isfinite(ppd)) throw InputError("compute_flip: ppd must be positive and finite");

  const Prepared pa = prepare(a_linear_rgb, width, height, ppd);
  const Prepared pb = prepare(b_linear_rgb, width, height, ppd);

  // Section 4.1: maximum colour difference = HyAB between Hunt-adjusted pure green and
  // pure blue, raised to q_c.
  const double cmax = std::pow(hyab(linear_rgb_to_hunt_lab({0, 1, 0}), linear_rgb_to_hunt_lab({0, 0, 1})), kQc);
  const double knee = kPc * cmax;

  const FeatureKernels fk = feature_kernels(ppd);
  const Features fa = detect_features(pa.achrom, width, height, fk);
  const Features fb = detect_features(pb.achrom, width, height, fk);

  FlipResult res;
  res.width = width;
  res.height = height;
  res.error_map.resize(n);
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    // Colour difference, compressed (Section 4.1).
    const double d = std::pow(hyab(pa.hunt_lab[i], pb.hunt_lab[i]), kQc);
    double dc = d < knee ? (kPt / knee) * d : kPt + (d - knee) / (cmax - knee) * (1.0 - kPt);
    // Green-blue is the paper's maximum for in-gamut colours; guard against rounding.
    dc = std::min(dc, 1.0);
    // Feature difference (Section 4.2): (max(|d edge|, |d point|) / sqrt(2))^q_f.
    const double fd = std::max(std::abs(fa.edge[i] - fb.edge[i]), std::abs(fa.point[i] - fb.point[i]));
    const double df = std::clamp(std::pow(fd / std::sqrt(2.0), kQf), 0.0, 1.0);
    // Combined error (Section 4.3): dE = dE_c^(1 - dE_f).
    const double e = std::pow(dc, 1.0 - df);
    res.error_map[i] = static_cast<float>(e);
    sum += e;
  }
  res.mean = sum / static_cast<double>(n);
  return res;
}

namespace {
std::vector<float> rgb_of(const Frame& f) {
  std::vector<float> rgb(f.pixel_count() * 3);
  for (size_t p = 0; p < f.pixel_count(); ++p)
    for (size_t c = 0; c < 3; ++c) rgb[3 * p + c] = f.rgba[4 * p + c];
  return rgb;
}
}  // namespace

FlipResult compute_flip(const Frame& a, const Frame& b, double ppd) {
  if (a.width != b.width || a.height != b.height) throw InputError("compute_flip: the frames differ in size");
  if (a.rgba.size() != 4 * a.pixel_count() || b.rgba.size() != 4 * b.pixel_count())
    throw InputError("compute_flip: a frame's rgba plane has the wrong size");
  return compute_flip(rgb_of(a), rgb_of(b), a.width, a.height, ppd);
}

}  // namespace ocular::validate
