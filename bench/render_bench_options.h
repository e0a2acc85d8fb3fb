// ocular_render_bench's command line (see bench/README.md for the flags).
#pragma once
#include <string>
#include <vector>

namespace ocular::bench {

struct Options {
  int width = 1024, height = 768;
  // AO samples per pixel (Tachyon's SAMPLES). Ocular renders them as primary_spp = S / K
  // jittered samples with K = ao_rays AO rays each (S rounded up to a multiple of K).
  std::vector<int> spp{16, 64, 256};
  int ao_rays = 8;            // K = RenderSpec::ao_rays_per_sample
  int k1_spp = 64;            // AO samples of the extra K = 1 row ("variant":"k1"); 0: none
  std::vector<std::string> structures{"scenes/structures/1crn.pdb", "scenes/structures/1af6.pdb"};
  bool skip_tachyon = false;
  bool breakdown = true;      // ref_breakdown: AoMethod::None against Ray, public API only
  int breakdown_spp = 64;     // AO samples per pixel of the breakdown renders
  bool equal_error = true;    // ref_equal_error: Ocular's AO samples for Tachyon's error
  bool calibrate = true;
  bool keep_files = false;
  bool quick = false;
  int calib_samples = 0;      // Tachyon samples of the molecule calibration case (0: default)
  int threads = 0;            // 0: hardware concurrency
  int ref_stride = 8;         // converged reference grid
  int ref_samples = 16384;    // converged reference AO samples a grid pixel
  std::string tachyon = "tachyon";
  std::string work_dir;       // Tachyon scene/image files (default: a fresh /tmp folder)
};

Options parse_options(int argc, char** argv);

// AO samples per pixel S as Ocular renders them with K AO rays a sample.
struct OcularSamples {
  int requested = 0;     // S asked for
  int primary_spp = 0;   // ceil(S / K)
  int ao_rays = 0;       // K
  int ao_spp = 0;        // primary_spp * K: the actual AO samples per pixel (>= requested)
};
OcularSamples ocular_samples(int ao_spp, int ao_rays);

// A structure path as given, else relative to the source tree.
std::string resolve_path(const std::string& p);
// "scenes/structures/1crn.pdb" -> "1crn".
std::string basename_no_ext(const std::string& p);

}  // namespace ocular::bench
