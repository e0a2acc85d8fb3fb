// Driving Tachyon (Debian's `tachyon`, 0.99b6) as a peer for the reference backend's AO
// benchmark: a scene file with the same spheres and the same camera, set up so that each
// pixel's value is Tachyon's ambient-occlusion factor at the pixel-center hit; running it
// under a monotonic clock; reading its 16-bit PPM back as an AO plane aligned with
// Ocular's pixels. The conventions below were established by experiment on this Tachyon
// build (and are re-checked at run time: see tachyon_calibration in render_bench.cpp).
//
//  * Handedness: Tachyon's right vector is up x view (left-handed), Ocular's is
//    forward x up. We mirror the world (x -> -x) for Tachyon: its image of the mirrored
//    scene is Ocular's image of the original, and AO is invariant under mirroring.
//  * Perspective: the image plane lies at distance 1 (FOCALLENGTH default) and is
//    1/ZOOM high and (W/H)/ASPECTRATIO/ZOOM wide, so ZOOM = 1 / (2 tan(fov/2)) with
//    ASPECTRATIO 1. Orthographic: the plane is 1/ZOOM Angstrom high.
//  * Pixel positions: Tachyon (without antialiasing) shoots pixel x (1-based) through
//    plane coordinate x * (plane width / W) from the left edge, i.e. through a pixel
//    *corner*, not its center. There is no FRUSTUM keyword in this parser, so we render
//    (W+1) x (H+1) pixels over a plane enlarged by (W+1)/W and (H+1)/H: the Tachyon
//    sample points then fall exactly on Ocular's pixel centers, plus one extra column
//    and row that are cropped away (the crop offset is found by coverage IoU).
//  * Shading: no lights, TEXDEF AMBIENT 0 DIFFUSE 1 SPECULAR 0 OPACITY 1 COLOR 1 1 1, so
//    pixel = DIFFUSE * AO contribution = AMBIENT_COLOR * (2/N) sum_i cos(theta_i) V_i
//    over N uniformly distributed hemisphere directions. That estimate lies in [0, 2];
//    Tachyon clamps pixels to [0, 1], so AMBIENT_COLOR is 0.5 (never clamped) and the
//    decoded AO = pixel / 0.5. Output is linear (no gamma) in PPM48 (16 bits a channel).
//  * Background color (0, 0, 1): surfaces are gray (R = G = B), so a fully occluded hit
//    (AO = 0, black) is still told apart from background.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/render/camera.h"
#include "common/scene/geometry.h"

namespace ocular::bench {

constexpr double kTachyonAmbientScale = 0.5;  // AMBIENT_COLOR; AO = pixel / this

// Writes the .dat scene. Throws std::runtime_error on an I/O failure.
void write_tachyon_scene(const std::string& path, const SceneGeometry& geometry, const Camera& camera,
                         int ao_samples);

struct TachyonRun {
  bool started = false;       // the process could be started
  int exit_code = -1;         // exit status (-1: killed by a signal or not started)
  double wall_s = 0;          // monotonic wall time of the whole process (+ <= 2 ms polling)
  double parse_s = -1;        // Tachyon's own timers (-1: not printed)
  double preprocess_s = -1;
  double render_s = -1;       // "Ray Tracing Time"
  double io_s = -1;
  double peak_rss_MB = 0;     // child's VmHWM (polled every 2 ms while it runs)
  double cpu_s = 0;           // child's user + system CPU time
  std::string log;            // its stdout + stderr
};

// Runs `exe scene -numthreads N -format PPM48 -o out_ppm`, stdout/stderr to log_path.
TachyonRun run_tachyon(const std::string& exe, const std::string& scene_path, const std::string& out_ppm,
                       int threads, const std::string& log_path);

struct PpmImage {
  int width = 0, height = 0, maxval = 0;
  std::vector<float> rgb;     // 3 floats a pixel, value / maxval, top row first
};
// Binary P6, 8 or 16 bits. Returns false with a message on failure.
bool read_ppm(const std::string& path, PpmImage* img, std::string* error);

// Tachyon's output turned into Ocular's pixel grid.
struct TachyonAo {
  int width = 0, height = 0;
  int crop_x = 0, crop_y = 0;  // Ocular pixel (i, j) = Tachyon pixel (i + crop_x, j + crop_y)
  std::vector<float> ao;       // decoded AO (NaN where not covered)
  std::vector<uint8_t> covered;
};
TachyonAo decode_tachyon_ao(const PpmImage& img, int width, int height, int crop_x, int crop_y);

// Intersection over union of two coverage masks of the same size (1 when both are empty).
double coverage_iou(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, size_t* mismatches = nullptr);

// Absolute path of an executable found on PATH (or the name itself when it contains a
// '/' and is executable); empty when none.
std::string find_executable(const std::string& name);

}  // namespace ocular::bench
