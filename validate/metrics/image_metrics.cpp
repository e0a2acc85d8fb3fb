#include "validate/metrics/image_metrics.h"
#include "common/base/math.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "common/base/color.h"
#include "common/base/error.h"

namespace ocular::validate {

namespace {

constexpr double PI = kPi;

void check_plane(const char* frame_name, const char* plane, size_t size, size_t expected) {
  if (size != 0 && size != expected)
    throw InputError(std::string("compare: the ") + frame_name + " frame's " + plane +
                     " plane has " + std::to_string(size) + " values, expected " +
                     std::to_string(expected));
}

void check_frame(const Frame& f, const char* name) {
  if (f.width < 0 || f.height < 0)
    throw InputError(std::string("compare: the ") + name + " frame has a negative size");
  const size_t n = f.pixel_count();
  if (f.rgba.size() != 4 * n)
    throw InputError(std::string("compare: the ") + name + " frame's rgba plane has " +
                     std::to_string(f.rgba.size()) + " values, expected " + std::to_string(4 * n));
  check_plane(name, "Z", f.z.size(), n);
  check_plane(name, "N", f.normal.size(), 3 * n);
  check_plane(name, "AO", f.ao.size(), n);
  check_plane(name, "AO_stderr", f.ao_stderr.size(), n);
  check_plane(name, "albedo", f.albedo.size(), 3 * n);
  check_plane(name, "atom_id", f.atom_id.size(), n);
}

void check_pair(const Frame& a, const Frame& b) {
  check_frame(a, "reference");
  check_frame(b, "test");
  if (a.width != b.width || a.height != b.height)
    throw InputError("compare: the frames differ in size (" + std::to_string(a.width) + "x" +
                     std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                     std::to_string(b.height) + ")");
}

// 1 where the (2r+1)² square around the pixel (clipped) holds both values of `cov`.
void mark_band(const std::vector<uint8_t>& cov, int w, int h, int r, std::vector<uint8_t>& band) {
  if (r <= 0 || w == 0 || h == 0) return;
  // Summed-area table of coverage: the square is mixed when 0 < count < area.
  std::vector<int64_t> sat(size_t(w + 1) * size_t(h + 1), 0);
  auto at = [&](int x, int y) -> int64_t& { return sat[size_t(y) * size_t(w + 1) + size_t(x)]; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      at(x + 1, y + 1) = cov[size_t(y) * w + x] + at(x, y + 1) + at(x + 1, y) - at(x, y);
  for (int y = 0; y < h; ++y) {
    const int y0 = std::max(0, y - r), y1 = std::min(h, y + r + 1);
    for (int x = 0; x < w; ++x) {
      const int x0 = std::max(0, x - r), x1 = std::min(w, x + r + 1);
      const int64_t count = at(x1, y1) - at(x0, y1) - at(x1, y0) + at(x0, y0);
      const int64_t area = int64_t(x1 - x0) * (y1 - y0);
      if (count > 0 && count < area) band[size_t(y) * w + x] = 1;
    }
  }
}

// Linear interpolation between order statistics at position q·(n−1); v sorted, non-empty.
double percentile_sorted(const std::vector<double>& v, double q) {
  const double pos = q * double(v.size() - 1);
  const size_t i = size_t(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  const double t = pos - double(i);
  return v[i] + t * (v[i + 1] - v[i]);
}

float clamp01(float c) { return c > 0.f ? (c < 1.f ? c : 1.f) : 0.f; }  // NaN -> 0

double psnr(const Frame& a, const Frame& b) {
  const size_t n = a.pixel_count();
  if (n == 0) return PSNR_CAP_DB;
  double sum = 0;
  for (size_t p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c) {
      const double d = double(clamp01(a.rgba[4 * p + c])) - double(clamp01(b.rgba[4 * p + c]));
      sum += d * d;
    }
  const double mse = sum / double(3 * n);
  if (mse <= 0) return PSNR_CAP_DB;
  return std::min(PSNR_CAP_DB, -10.0 * std::log10(mse));
}

std::vector<double> srgb_luminance(const Frame& f) {
  const size_t n = f.pixel_count();
  std::vector<double> y(n);
  for (size_t p = 0; p < n; ++p) {
    const double r = linear_to_srgb(clamp01(f.rgba[4 * p + 0]));
    const double g = linear_to_srgb(clamp01(f.rgba[4 * p + 1]));
    const double b = linear_to_srgb(clamp01(f.rgba[4 * p + 2]));
    y[p] = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  }
  return y;
}

// Separable "valid" Gaussian filter: output (w−10)×(h−10).
std::vector<double> filter_valid(const std::vector<double>& img, int w, int h, const double* k) {
  const int ow = w - 10, oh = h - 10;
  std::vector<double> tmp(size_t(ow) * h), out(size_t(ow) * oh);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int t = 0; t < 11; ++t) s += k[t] * img[size_t(y) * w + x + t];
      tmp[size_t(y) * ow + x] = s;
    }
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int t = 0; t < 11; ++t) s += k[t] * tmp[size_t(y + t) * ow + x];
      out[size_t(y) * ow + x] = s;
    }
  return out;
}

std::optional<double> ssim(const Frame& a, const Frame& b) {
  const int w = a.width, h = a.height;
  if (w < 11 || h < 11) return std::nullopt;
  double k[11], ksum = 0;
  for (int t = 0; t < 11; ++t) {
    const double d = t - 5;
    k[t] = std::exp(-d * d / (2 * 1.5 * 1.5));
    ksum += k[t];
  }
  for (double& v : k) v /= ksum;
  const std::vector<double> x = srgb_luminance(a), y = srgb_luminance(b);
  std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
  for (size_t p = 0; p < x.size(); ++p) {
    xx[p] = x[p] * x[p];
    yy[p] = y[p] * y[p];
    xy[p] = x[p] * y[p];
  }
  const auto mx = filter_valid(x, w, h, k), my = filter_valid(y, w, h, k);
  const auto exx = filter_valid(xx, w, h, k), eyy = filter_valid(yy, w, h, k),
             exy = filter_valid(xy, w, h, k);
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;  // (K·L)², L = 1
  double sum = 0;
  for (size_t p = 0; p < mx.size(); ++p) {
    const double sx = exx[p] - mx[p] * mx[p], sy = eyy[p] - my[p] * my[p],
                 sxy = exy[p] - mx[p] * my[p];
    sum += ((2 * mx[p] * my[p] + c1) * (2 * sxy + c2)) /
           ((mx[p] * mx[p] + my[p] * my[p] + c1) * (sx + sy + c2));
  }
  return sum / double(mx.size());
}

// Benjamini–Hochberg: how many of the p-values are rejected at level alpha.
size_t benjamini_hochberg_rejections(std::vector<double> p, double alpha) {
  std::sort(p.begin(), p.end());
  const double m = double(p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i)
    if (p[i] <= double(i + 1) * alpha / m) k = i + 1;
  return k;
}

}  // namespace

namespace {

void artifact_counts(const Frame& ref, const Frame& test, const std::vector<uint8_t>& ca,
                     const std::vector<uint8_t>& cb, const DifferenceMaps& maps, const CompareOptions& opt,
                     ImageMetrics* m) {
  if (!(opt.speckle_depth_A > 0)) throw InputError("compare: speckle_depth_A must be > 0");
  const int w = ref.width, h = ref.height, r = opt.silhouette_band_px + 1;
  // Reference interior: the whole (2r+1)^2 square covered (summed-area table of coverage).
  std::vector<int64_t> sat(size_t(w + 1) * size_t(h + 1), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      sat[size_t(y + 1) * size_t(w + 1) + size_t(x + 1)] = ca[size_t(y) * size_t(w) + size_t(x)] +
                                                           sat[size_t(y) * size_t(w + 1) + size_t(x + 1)] +
                                                           sat[size_t(y + 1) * size_t(w + 1) + size_t(x)] -
                                                           sat[size_t(y) * size_t(w + 1) + size_t(x)];
  size_t holes = 0, speckles = 0, nonfinite = 0;
  const bool depth = !maps.depth_abs_A.empty();
  auto outlier = [&](size_t p) {
    return maps.compared[p] && depth && !(maps.depth_abs_A[p] <= float(opt.speckle_depth_A));
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t p = size_t(y) * size_t(w) + size_t(x);
      if (cb[p]) {
        bool bad = !test.z.empty() && !std::isfinite(test.z[p]);
        if (!test.normal.empty())
          for (int c = 0; c < 3; ++c) bad = bad || !std::isfinite(test.normal[3 * p + size_t(c)]);
        nonfinite += bad;
      }
      if (!cb[p] && ca[p] && x - r >= 0 && y - r >= 0 && x + r < w && y + r < h) {
        const int64_t s = sat[size_t(y + r + 1) * size_t(w + 1) + size_t(x + r + 1)] -
                          sat[size_t(y - r) * size_t(w + 1) + size_t(x + r + 1)] -
                          sat[size_t(y + r + 1) * size_t(w + 1) + size_t(x - r)] +
                          sat[size_t(y - r) * size_t(w + 1) + size_t(x - r)];
        holes += s == int64_t(2 * r + 1) * (2 * r + 1);
      }
      if (outlier(p)) {
        bool isolated = true;
        for (int dy = -1; dy <= 1 && isolated; ++dy)
          for (int dx = -1; dx <= 1 && isolated; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if ((dx || dy) && xx >= 0 && yy >= 0 && xx < w && yy < h)
              isolated = !outlier(size_t(yy) * size_t(w) + size_t(xx));
          }
        speckles += isolated;
      }
    }
  m->holes_px = double(holes);
  m->speckles_px = double(speckles);
  m->nonfinite_px = double(nonfinite);
}

}  // namespace

std::vector<uint8_t> coverage(const Frame& f) {
  const size_t n = f.pixel_count();
  std::vector<uint8_t> cov(n, 0);
  if (f.atom_id.size() == n && n > 0) {
    for (size_t p = 0; p < n; ++p) cov[p] = f.atom_id[p] >= 0;
  } else {
    if (f.rgba.size() != 4 * n) throw InputError("coverage: the frame's rgba plane has the wrong size");
    for (size_t p = 0; p < n; ++p) cov[p] = f.rgba[4 * p + 3] > 0.5f;
  }
  return cov;
}

std::vector<uint8_t> silhouette_band(const Frame& a, const Frame& b, int band_px) {
  check_pair(a, b);
  if (band_px < 0) throw InputError("compare: silhouette band must be >= 0 pixels");
  std::vector<uint8_t> band(a.pixel_count(), 0);
  mark_band(coverage(a), a.width, a.height, band_px, band);
  mark_band(coverage(b), b.width, b.height, band_px, band);
  return band;
}

DifferenceMaps difference_maps(const Frame& ref, const Frame& test, int band_px) {
  const std::vector<uint8_t> band = silhouette_band(ref, test, band_px);
  const size_t n = ref.pixel_count();
  const std::vector<uint8_t> ca = coverage(ref), cb = coverage(test);
  DifferenceMaps d;
  d.width = ref.width;
  d.height = ref.height;
  d.compared.assign(n, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const bool depth = !ref.z.empty() && !test.z.empty();
  const bool normals = !ref.normal.empty() && !test.normal.empty();
  const bool ao = !ref.ao.empty() && !test.ao.empty();
  if (depth) d.depth_abs_A.assign(n, nan);
  if (normals) d.normal_deg.assign(n, nan);
  if (ao) d.ao_diff.assign(n, nan);
  for (size_t p = 0; p < n; ++p) {
    if (band[p] || !ca[p] || !cb[p]) continue;
    d.compared[p] = 1;
    if (depth && std::isfinite(ref.z[p]) && std::isfinite(test.z[p]))
      d.depth_abs_A[p] = float(std::abs(double(test.z[p]) - double(ref.z[p])));
    if (normals) {
      const double ax = ref.normal[3 * p], ay = ref.normal[3 * p + 1], az = ref.normal[3 * p + 2];
      const double bx = test.normal[3 * p], by = test.normal[3 * p + 1], bz = test.normal[3 * p + 2];
      const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
      d.normal_deg[p] = float(std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz) *
                              180.0 / PI);
    }
    if (ao) d.ao_diff[p] = float(double(test.ao[p]) - double(ref.ao[p]));
  }
  return d;
}

ImageMetrics compare_frames(const Frame& ref, const Frame& test, const CompareOptions& opt) {
  check_pair(ref, test);
  if (opt.silhouette_band_px < 0) throw InputError("compare: silhouette band must be >= 0 pixels");
  if (!(opt.z_alpha > 0 && opt.z_alpha < 1)) throw InputError("compare: z_alpha must lie in (0, 1)");
  const size_t n = ref.pixel_count();
  const std::vector<uint8_t> ca = coverage(ref), cb = coverage(test);
  std::vector<uint8_t> band(n, 0);
  mark_band(ca, ref.width, ref.height, opt.silhouette_band_px, band);
  mark_band(cb, ref.width, ref.height, opt.silhouette_band_px, band);

  ImageMetrics m;
  size_t both = 0, either = 0, only_ref = 0, only_test = 0;
  std::vector<size_t> compared;
  for (size_t p = 0; p < n; ++p) {
    if (ca[p] && !cb[p]) ++only_ref;
    if (!ca[p] && cb[p]) ++only_test;
    if (ca[p] && cb[p]) ++m.shared_px;
    if (band[p]) continue;
    if (ca[p] || cb[p]) ++either;
    if (ca[p] && cb[p]) {
      ++both;
      compared.push_back(p);
    }
  }
  m.compared_px = compared.size();
  m.coverage_iou = either == 0 ? 1.0 : double(both) / double(either);
  m.only_in_ref_px = double(only_ref);
  m.only_in_test_px = double(only_test);

  // Per-pixel differences (depth to 1e-7 relative in float: far below any tolerance).
  const DifferenceMaps maps = difference_maps(ref, test, opt.silhouette_band_px);
  if (!maps.depth_abs_A.empty()) {
    std::vector<double> d;
    d.reserve(compared.size());
    for (size_t p : compared)
      if (std::isfinite(maps.depth_abs_A[p])) d.push_back(maps.depth_abs_A[p]);
    if (!d.empty()) {
      std::sort(d.begin(), d.end());
      m.depth_mae_A = std::accumulate(d.begin(), d.end(), 0.0) / double(d.size());
      m.depth_max_A = d.back();
      m.depth_p50_A = percentile_sorted(d, 0.50);
      m.depth_p95_A = percentile_sorted(d, 0.95);
      m.depth_p99_A = percentile_sorted(d, 0.99);
    }
  }

  if (!maps.normal_deg.empty() && !compared.empty()) {
    std::vector<double> ang;
    ang.reserve(compared.size());
    for (size_t p : compared) ang.push_back(maps.normal_deg[p]);
    m.normal_mean_deg = std::accumulate(ang.begin(), ang.end(), 0.0) / double(ang.size());
    std::sort(ang.begin(), ang.end());
    m.normal_p99_deg = percentile_sorted(ang, 0.99);
  }

  if (!maps.ao_diff.empty() && !compared.empty()) {
    const double cnt = double(compared.size());
    double sum_abs = 0, sum_sq = 0, sum_d = 0, mean_a = 0, mean_b = 0;
    for (size_t p : compared) {
      const double d = double(test.ao[p]) - double(ref.ao[p]);
      sum_abs += std::abs(d);
      sum_sq += d * d;
      sum_d += d;
      mean_a += ref.ao[p];
      mean_b += test.ao[p];
    }
    mean_a /= cnt;
    mean_b /= cnt;
    m.ao_mae = sum_abs / cnt;
    m.ao_rmse = std::sqrt(sum_sq / cnt);
    m.ao_bias = sum_d / cnt;
    double vaa = 0, vbb = 0, vab = 0;
    for (size_t p : compared) {
      const double da = ref.ao[p] - mean_a, db = test.ao[p] - mean_b;
      vaa += da * da;
      vbb += db * db;
      vab += da * db;
    }
    if (vaa > 0 && vbb > 0) m.ao_pearson = vab / std::sqrt(vaa * vbb);

    std::vector<double> pvalues;
    pvalues.reserve(compared.size());
    for (size_t p : compared) {
      const double d = double(test.ao[p]) - double(ref.ao[p]);
      const double sa = ref.ao_stderr.empty() ? 0.0 : double(ref.ao_stderr[p]);
      const double sb = test.ao_stderr.empty() ? 0.0 : double(test.ao_stderr[p]);
      const double se = std::sqrt(sa * sa + sb * sb);
      if (!(se > 0)) {
        pvalues.push_back(std::abs(d) > 1e-6 ? 0.0 : 1.0);
      } else {
        const double z = d / se;
        pvalues.push_back(std::erfc(std::abs(z) / std::sqrt(2.0)));
      }
    }
    m.ao_z_reject_fraction = double(benjamini_hochberg_rejections(pvalues, opt.z_alpha)) / cnt;
  }

  artifact_counts(ref, test, ca, cb, maps, opt, &m);
  m.psnr_db = psnr(ref, test);
  m.ssim = ssim(ref, test);
  return m;
}

}  // namespace ocular::validate
