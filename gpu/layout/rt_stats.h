// What one real-time frame cost, stage by stage (filled by gpu/raster/rt_renderer.h and
// gpu/rt_backend.h). Plain data: the public face of rt hands it out.
#pragma once
#include <cstddef>
#include <string>

namespace ocular::rt {

struct RtStats {
  double upload_s = 0;       // primitives to GPU buffers
  double ao_volume_s = 0;    // OpenCL density volume (object-space AO only)
  double geometry_s = 0;     // glyph G-buffer pass
  double ao_pass_s = 0;      // the AO approximation pass (incl. blur)
  double shade_s = 0;        // lighting/composite pass
  double readback_s = 0;     // AOV planes back to the host
  double density_s = 0;      // Gaussian surfaces: OpenCL density maps (rt_backend)
  double mc_s = 0;           // Gaussian surfaces: OpenCL marching cubes incl. readback (rt_backend)
  double ses_build_s = 0;    // solvent excluded surfaces: OpenCL Contour-Buildup incl. readback (rt_backend)
  size_t mesh_triangles = 0; // triangles drawn by the mesh pass
  size_t ses_convex = 0;     // SES pass: convex patches (non-buried atoms), saddle arcs (tori), fixed probes
  size_t ses_tori = 0;
  size_t ses_probes = 0;
  // Kept from the previous frame because their input did not change (common/base/last_built.h).
  size_t gaussian_reused = 0;    // Gaussian meshes
  size_t ses_reused = 0;         // SES patch sets
  bool ao_volume_reused = false; // the object-space AO volume
  double total_s = 0;
  std::string gl_renderer;   // GL_RENDERER string
  std::string cl_device;     // OpenCL device (object-space AO only)
};

}  // namespace ocular::rt
