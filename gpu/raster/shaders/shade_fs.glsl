#version 450 core
// Shading pass: the shared local lighting model times the AO factor, composited over
// the background (A = 1 where a glyph was hit, 0 elsewhere), linear RGB.
#include "view.glsl"
#include "gbuffer_in.glsl"
#include "shading.glsl"

layout(binding = 3) uniform sampler2D ao_in;
uniform int light_count;
uniform vec4 material;
uniform vec3 background;

layout(location = 0) out vec4 out_color;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  Surface s = surface_at(px);
  if (!s.covered) {
    out_color = vec4(background, 0.0);
    return;
  }
  vec3 albedo = texelFetch(g_albedo, px, 0).rgb;
  float ao = texelFetch(ao_in, px, 0).r;
  out_color = vec4(shade_local(albedo, s.normal, -s.dir, light_count, material, ao), 1.0);
}
