#include "bench/tachyon_scene.h"
#include "common/base/math.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace ocular::bench {

namespace {


// The world mirror that turns Tachyon's left-handed camera into Ocular's right-handed one.
Vec3d mirror(const Vec3d& v) { return Vec3d{-v.x, v.y, v.z}; }

// Reads "Label:   1.234 seconds" from Tachyon's log; -1 when absent.
double parse_timer(const std::string& log, const std::string& label) {
  size_t at = log.find(label);
  if (at == std::string::npos) return -1;
  at += label.size();
  const char* s = log.c_str() + at;
  char* end = nullptr;
  double v = std::strtod(s, &end);
  return end == s ? -1 : v;
}

}  // namespace

void write_tachyon_scene(const std::string& path, const SceneGeometry& geometry, const Camera& camera,
                         int ao_samples) {
  const int W = camera.width(), H = camera.height();
  // See the header: one extra row and column, and a plane enlarged to match, put the
  // Tachyon sample points on Ocular's pixel centers.
  double zoom;
  const char* projection;
  if (camera.projection() == Projection::Perspective) {
    const double t = std::tan(0.5 * camera.fov_deg() * kPi / 180.0);
    zoom = double(H) / (double(H + 1) * 2.0 * t);
    projection = "PERSPECTIVE";
  } else {
    zoom = double(H) / (double(H + 1) * camera.ortho_height_A());
    projection = "ORTHOGRAPHIC";
  }
  const Vec3d c = mirror(camera.eye()), v = mirror(camera.forward()), u = mirror(camera.up());

  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "BEGIN_SCENE\n");
  std::fprintf(f, "RESOLUTION %d %d\n", W + 1, H + 1);
  std::fprintf(f, "CAMERA\n  PROJECTION %s\n  ZOOM %.17g\n  ASPECTRATIO 1.0\n  ANTIALIASING 0\n  RAYDEPTH 1\n",
               projection, zoom);
  std::fprintf(f, "  CENTER %.17g %.17g %.17g\n  VIEWDIR %.17g %.17g %.17g\n  UPDIR %.17g %.17g %.17g\nEND_CAMERA\n",
               c.x, c.y, c.z, v.x, v.y, v.z, u.x, u.y, u.z);
  std::fprintf(f, "BACKGROUND 0 0 1\n");
  // AO only parses inside a shader-mode block. No lights at all: RESCALE_DIRECT only
  // scales direct lights, so it is moot; 0 anyway.
  std::fprintf(f, "SHADER_MODE FULL\n  AMBIENT_OCCLUSION\n    AMBIENT_COLOR %g %g %g\n    RESCALE_DIRECT 0.0\n"
                  "    SAMPLES %d\nEND_SHADER_MODE\n",
               kTachyonAmbientScale, kTachyonAmbientScale, kTachyonAmbientScale, ao_samples);
  std::fprintf(f, "TEXDEF aoonly AMBIENT 0 DIFFUSE 1 SPECULAR 0 OPACITY 1 COLOR 1 1 1 TEXFUNC 0\n");
  for (const SpherePrim& s : geometry.spheres) {
    const Vec3d p = mirror(s.center);
    std::fprintf(f, "SPHERE CENTER %.10g %.10g %.10g RAD %.10g aoonly\n", p.x, p.y, p.z, s.radius);
  }
  // Tachyon's FCYLINDER is open-ended like ours; the spacefill benchmark has no cylinders.
  for (const CylinderPrim& cy : geometry.cylinders) {
    const Vec3d b = mirror(cy.p0), a = mirror(cy.p1);
    std::fprintf(f, "FCYLINDER BASE %.10g %.10g %.10g APEX %.10g %.10g %.10g RAD %.10g aoonly\n", b.x, b.y, b.z,
                 a.x, a.y, a.z, cy.radius);
  }
  std::fprintf(f, "END_SCENE\n");
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

TachyonRun run_tachyon(const std::string& exe, const std::string& scene_path, const std::string& out_ppm,
                       int threads, const std::string& log_path) {
  TachyonRun run;
  std::vector<std::string> args = {exe, scene_path, "-numthreads", std::to_string(threads), "-format", "PPM48",
                                    "-o", out_ppm};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);

  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = -1;
  int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return run;
  run.started = true;
  // Poll rather than block: the child's peak RSS must be read from /proc while it runs
  // (VmHWM of its own address space). Its ru_maxrss is useless here: a child started
  // with vfork semantics (posix_spawn) or fork inherits this process's high-water mark.
  int status = 0;
  struct rusage ru {};
  const std::string status_path = "/proc/" + std::to_string(pid) + "/status";
  double hwm_kB = 0;
  for (;;) {
    pid_t w = wait4(pid, &status, WNOHANG, &ru);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) return run;
    std::ifstream st(status_path);
    for (std::string line; std::getline(st, line);)
      if (line.rfind("VmHWM:", 0) == 0) { hwm_kB = std::max(hwm_kB, std::atof(line.c_str() + 6)); break; }
    usleep(2000);
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.peak_rss_MB = hwm_kB / 1024.0;
  run.cpu_s =
      double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);

  std::ifstream in(log_path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  run.log = ss.str();
  run.parse_s = parse_timer(run.log, "Scene Parsing Time:");
  run.preprocess_s = parse_timer(run.log, "Preprocessing Time:");
  run.render_s = parse_timer(run.log, "Ray Tracing Time:");
  run.io_s = parse_timer(run.log, "Image I/O Time:");
  return run;
}

bool read_ppm(const std::string& path, PpmImage* img, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) { *error = "cannot open " + path; return false; }
  auto token = [&](std::string* t) {
    t->clear();
    int c;
    while ((c = in.get()) != EOF) {
      if (c == '#') { while ((c = in.get()) != EOF && c != '\n') {} continue; }
      if (std::isspace(c)) { if (!t->empty()) return true; continue; }
      t->push_back(char(c));
    }
    return !t->empty();
  };
  std::string magic, ws, hs, ms;
  if (!token(&magic) || magic != "P6" || !token(&ws) || !token(&hs) || !token(&ms)) {
    *error = path + ": not a binary PPM";
    return false;
  }
  img->width = std::atoi(ws.c_str());
  img->height = std::atoi(hs.c_str());
  img->maxval = std::atoi(ms.c_str());
  if (img->width <= 0 || img->height <= 0 || img->maxval <= 0 || img->maxval > 65535) {
    *error = path + ": bad PPM header";
    return false;
  }
  const size_t n = size_t(img->width) * img->height * 3;
  const int bpc = img->maxval > 255 ? 2 : 1;
  std::vector<unsigned char> raw(n * bpc);
  in.read(reinterpret_cast<char*>(raw.data()), std::streamsize(raw.size()));
  if (size_t(in.gcount()) != raw.size()) { *error = path + ": truncated PPM"; return false; }
  img->rgb.resize(n);
  const float inv = 1.0f / float(img->maxval);
  for (size_t i = 0; i < n; ++i) {
    unsigned v = bpc == 2 ? (unsigned(raw[2 * i]) << 8) | raw[2 * i + 1] : raw[i];  // big-endian
    img->rgb[i] = float(v) * inv;
  }
  return true;
}

TachyonAo decode_tachyon_ao(const PpmImage& img, int width, int height, int crop_x, int crop_y) {
  TachyonAo t;
  t.width = width;
  t.height = height;
  t.crop_x = crop_x;
  t.crop_y = crop_y;
  t.ao.assign(size_t(width) * height, std::numeric_limits<float>::quiet_NaN());
  t.covered.assign(size_t(width) * height, 0);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const int ti = i + crop_x, tj = j + crop_y;
      if (ti < 0 || tj < 0 || ti >= img.width || tj >= img.height) continue;
      const float* px = &img.rgb[3 * (size_t(tj) * img.width + ti)];
      const bool background = px[0] == 0.0f && px[1] == 0.0f && px[2] == 1.0f;
      if (background) continue;
      const size_t p = size_t(j) * width + i;
      t.covered[p] = 1;
      t.ao[p] = float(double(px[0]) / kTachyonAmbientScale);
    }
  return t;
}

double coverage_iou(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, size_t* mismatches) {
  size_t inter = 0, uni = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    inter += (a[i] && b[i]);
    uni += (a[i] || b[i]);
  }
  if (mismatches) *mismatches = uni - inter;
  return uni ? double(inter) / double(uni) : 1.0;
}

std::string find_executable(const std::string& name) {
  auto ok = [](const std::string& p) {
    struct stat st {};
    return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) return ok(name) ? name : std::string();
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::string d = dirs.substr(start, end - start);
    if (d.empty()) d = ".";
    std::string cand = d + "/" + name;
    if (ok(cand)) return cand;
    start = end + 1;
  }
  return {};
}

}  // namespace ocular::bench
