// Primitive buffers of the glyph passes (records: gpu/layout/glyph_layout.h, shared with
// the host). Positions are local (see view.glsl).
#include "../../layout/glyph_layout.h"
layout(std430, binding = 0) readonly buffer Spheres { SphereGpu spheres[]; };
layout(std430, binding = 1) readonly buffer Cylinders { CylinderGpu cylinders[]; };
