// The real-time backend ("rt"): OpenGL 4.5 glyph ray casting into a G-buffer, an AO
// approximation pass (object-space, screen-space, depth darkening, or none), local
// lighting with the shared formula (common/shading.h mirrored in GLSL), readback into
// the same Frame as the reference (common/frame.h).
#pragma once
#include <memory>
#include <string>

#include "common/camera.h"
#include "common/frame.h"
#include "common/geometry.h"
#include "common/scene.h"
#include "gpu/ao_volume.h"

namespace ocular::gpu {

struct RtStats {
  double upload_s = 0;       // primitives to GPU buffers
  double ao_volume_s = 0;    // OpenCL density volume (object-space AO only)
  double geometry_s = 0;     // glyph G-buffer pass
  double ao_pass_s = 0;      // the AO approximation pass (incl. blur)
  double shade_s = 0;        // lighting/composite pass
  double readback_s = 0;     // AOV planes back to the host
  double total_s = 0;
  std::string gl_renderer;   // GL_RENDERER string
  std::string cl_device;     // OpenCL device (object-space AO only)
};

class RtRenderer;  // owns the EGL/GL context (and the OpenCL context when needed)

}  // namespace ocular::gpu
