// Real-time backend frame times per stage, steady state (after a warm-up frame that
// creates contexts, compiles kernels and shaders and allocates buffers), as JSON lines:
//   {"bench":"rt_frame","structure":..,"atoms":..,"repr":..,"ao":..,"width":..,"height":..,
//    "frames":..,"upload_s":..,"ao_volume_s":..,"geometry_s":..,"ao_pass_s":..,"shade_s":..,
//    "readback_s":..,"total_s":..,"gl_renderer":..,"cl_device":..}
// Each time is the median over `--frames` frames. Targets (PoCL + llvmpipe):
// 1AF6 spacefill with object-space AO <= 100 ms a frame; cost linear in atoms.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/scene/default_scene.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "gpu/raster/egl_context.h"
#include "gpu/rt_backend.h"

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string name_of(const std::string& path) {
  size_t s = path.find_last_of('/');
  std::string n = s == std::string::npos ? path : path.substr(s + 1);
  return n.substr(0, n.find('.'));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ocular;
  std::vector<std::string> structures = {"scenes/structures/1crn.pdb", "scenes/structures/1af6.pdb",
                                         "scenes/structures/1aon.pdb.gz"};
  std::vector<AoMethod> methods = {AoMethod::Object, AoMethod::Screen, AoMethod::Darkening, AoMethod::None};
  int width = 1024, height = 768, frames = 7;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "missing value after %s\n", a.c_str()); std::exit(2); }
      return argv[++i];
    };
    if (a == "--quick") { structures = {"scenes/structures/1crn.pdb"}; width = 256; height = 192; frames = 2; }
    else if (a == "--frames") frames = std::max(1, std::atoi(next().c_str()));
    else if (a == "--size") { std::string s = next(); std::sscanf(s.c_str(), "%dx%d", &width, &height); }
    else if (a == "--structures") {
      structures.clear();
      std::string s = next();
      for (size_t p = 0; p != std::string::npos;) {
        size_t q = s.find(',', p);
        structures.push_back(s.substr(p, q == std::string::npos ? q : q - p));
        p = q == std::string::npos ? q : q + 1;
      }
    } else {
      std::fprintf(stderr, "usage: ocular_rt_frame_bench [--quick] [--frames N] [--size WxH] [--structures a,b]\n");
      return 2;
    }
  }
  std::string why;
  if (!rt::EglContext::available(&why)) {
    std::fprintf(stderr, "note: no EGL/OpenGL 4.5 (%s): skipping the real-time benchmark\n", why.c_str());
    return 0;
  }
  try {
    rt::Backend backend;
    for (const std::string& path : structures) {
      Scene scene = scene_for_structure(path, ReprType::Spacefill);
      scene.image.width = width;
      scene.image.height = height;
      load_scene_structures(scene);
      SceneGeometry g = build_geometry(scene);
      Camera cam = make_camera(scene, g);
      for (AoMethod m : methods) {
        rt::RtStats warm;
        scene.ao.method = m;
        backend.render(g, cam, scene, scene.render, &warm);  // setup: contexts, programs, buffers
        std::vector<double> up, vol, geo, ao, sh, rb, tot;
        rt::RtStats st;
        for (int f = 0; f < frames; ++f) {
          backend.clear_kept();  // every frame builds its AO volume (new coordinates, as in a trajectory)
          backend.render(g, cam, scene, scene.render, &st);
          up.push_back(st.upload_s); vol.push_back(st.ao_volume_s); geo.push_back(st.geometry_s);
          ao.push_back(st.ao_pass_s); sh.push_back(st.shade_s); rb.push_back(st.readback_s); tot.push_back(st.total_s);
        }
        nlohmann::json j;
        j["bench"] = "rt_frame";
        j["structure"] = name_of(path);
        j["atoms"] = scene.structures[0].data->atom_count();
        j["repr"] = "spacefill";
        j["ao"] = to_string(m);
        j["width"] = width;
        j["height"] = height;
        j["frames"] = frames;
        j["setup_frame_s"] = warm.total_s;
        j["upload_s"] = median(up);
        j["ao_volume_s"] = median(vol);
        j["geometry_s"] = median(geo);
        j["ao_pass_s"] = median(ao);
        j["shade_s"] = median(sh);
        j["readback_s"] = median(rb);
        j["total_s"] = median(tot);
        j["gl_renderer"] = st.gl_renderer;
        j["cl_device"] = st.cl_device;
        std::printf("%s\n", j.dump().c_str());
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ocular_rt_frame_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
