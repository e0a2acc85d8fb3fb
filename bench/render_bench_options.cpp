#include "bench/render_bench_options.h"

#include "bench/bench_util.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <thread>

#ifndef OCULAR_SOURCE_DIR
#define OCULAR_SOURCE_DIR "."
#endif

namespace ocular::bench {

namespace {

[[noreturn]] void usage(int code) {
  std::fprintf(code ? stderr : stdout,
               "usage: ocular_render_bench [--size WxH] [--spp-list 16,64,256] [--ao-rays K] [--k1-spp S]\n"
               "         [--structures a.pdb,b.pdb] [--skip-tachyon] [--quick] [--threads N]\n"
               "         [--ref-stride S] [--ref-samples N] [--no-breakdown] [--breakdown-spp S]\n"
               "         [--no-equal-error] [--no-calibration] [--calib-samples N]\n"
               "         [--tachyon PATH] [--work-dir DIR] [--keep-files]\n"
               "--spp-list and the other sample counts are AO samples per pixel (Tachyon's SAMPLES);\n"
               "Ocular renders S / K jittered samples with K AO rays each.\n"
               "JSON lines on stdout, notes on stderr. See bench/README.md.\n");
  std::exit(code);
}

// A positive integer (or >= 0 when zero_ok).
int to_int(const std::string& s, const char* what, bool zero_ok = false) {
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0' || v < (zero_ok ? 0 : 1) || v > 1000000) {
    std::fprintf(stderr, "bad %s: '%s'\n", what, s.c_str());
    std::exit(2);
  }
  return int(v);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

Options parse_options(int argc, char** argv) {
  Options o;
  bool quick = false, size_set = false, spp_set = false, structures_set = false, stride_set = false,
       samples_set = false, k1_set = false, bspp_set = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", a.c_str()); std::exit(2); }
      return argv[++i];
    };
    if (a == "-h" || a == "--help") usage(0);
    else if (a == "--size") {
      std::string v = value();
      size_t x = v.find_first_of("xX");
      if (x == std::string::npos) { std::fprintf(stderr, "bad --size '%s' (WxH)\n", v.c_str()); std::exit(2); }
      o.width = to_int(v.substr(0, x), "width");
      o.height = to_int(v.substr(x + 1), "height");
      size_set = true;
    } else if (a == "--spp-list") {
      o.spp.clear();
      for (auto& s : split(value(), ',')) o.spp.push_back(to_int(s, "spp"));
      if (o.spp.empty()) usage(2);
      spp_set = true;
    } else if (a == "--ao-rays") {
      o.ao_rays = to_int(value(), "ao rays");
      if (o.ao_rays > 4096) { std::fprintf(stderr, "--ao-rays must be in 1..4096\n"); std::exit(2); }
    } else if (a == "--k1-spp") { o.k1_spp = to_int(value(), "k1 spp", true); k1_set = true; }
    else if (a == "--structures") {
      o.structures = split(value(), ',');
      if (o.structures.empty()) usage(2);
      structures_set = true;
    } else if (a == "--skip-tachyon") o.skip_tachyon = true;
    else if (a == "--quick") quick = true;
    else if (a == "--threads") o.threads = to_int(value(), "threads");
    else if (a == "--ref-stride") { o.ref_stride = to_int(value(), "ref stride"); stride_set = true; }
    else if (a == "--ref-samples") { o.ref_samples = to_int(value(), "ref samples"); samples_set = true; }
    else if (a == "--no-breakdown") o.breakdown = false;
    else if (a == "--breakdown-spp") { o.breakdown_spp = to_int(value(), "breakdown spp"); bspp_set = true; }
    else if (a == "--no-equal-error") o.equal_error = false;
    else if (a == "--no-calibration") o.calibrate = false;
    else if (a == "--calib-samples") o.calib_samples = to_int(value(), "calibration samples");
    else if (a == "--tachyon") o.tachyon = value();
    else if (a == "--work-dir") o.work_dir = value();
    else if (a == "--keep-files") o.keep_files = true;
    else { std::fprintf(stderr, "unknown option '%s'\n", a.c_str()); usage(2); }
  }
  o.quick = quick;
  if (quick) {  // a CI smoke run: seconds, not minutes; explicit flags still win
    if (!size_set) { o.width = 128; o.height = 96; }
    if (!spp_set) o.spp = {8, 32};
    if (!k1_set) o.k1_spp = 32;
    if (!bspp_set) o.breakdown_spp = 32;
    if (!structures_set) o.structures = {"scenes/structures/1crn.pdb"};
    if (!stride_set) o.ref_stride = 2;
    if (!samples_set) o.ref_samples = 1024;
  }
  if (o.threads == 0) o.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  return o;
}

OcularSamples ocular_samples(int ao_spp, int ao_rays) {
  OcularSamples s;
  s.requested = ao_spp;
  s.ao_rays = std::max(1, ao_rays);
  s.primary_spp = std::max(1, (ao_spp + s.ao_rays - 1) / s.ao_rays);
  s.ao_spp = s.primary_spp * s.ao_rays;
  return s;
}

std::string resolve_path(const std::string& p) { return resolve_source_path(p, OCULAR_SOURCE_DIR); }

std::string basename_no_ext(const std::string& p) {
  std::string b = p.substr(p.find_last_of('/') == std::string::npos ? 0 : p.find_last_of('/') + 1);
  size_t dot = b.find('.');
  return dot == std::string::npos ? b : b.substr(0, dot);
}

}  // namespace ocular::bench
