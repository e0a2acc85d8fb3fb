#version 450 core
// Triangle meshes (the Gaussian surface) into the glyphs' G-buffer: positions local
// (relative to the view's local origin, computed in double on the host), world normals,
// linear colors, and per vertex the atom id and the primitive index of its atom's
// object-AO proxy (gpu/raster/rt_mesh_pass.h).
#include "view.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
layout(location = 3) in ivec2 a_ids;

out vec3 v_position;
out vec3 v_normal;
out vec3 v_color;
flat out ivec2 v_ids;

void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_color = a_color;
  v_ids = a_ids;
  gl_Position = view.view_proj * vec4(a_position, 1.0);
}
