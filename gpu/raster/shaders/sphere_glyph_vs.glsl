#version 450 core
// Sphere glyphs: one screen-aligned quad per sphere (instanced triangle strip of 4
// vertices, no vertex attributes) that covers the projected sphere. Perspective: the
// quad lies in the plane through the center perpendicular to the eye->center line, with
// half size r d / sqrt(d^2 - r^2): exactly the silhouette cone's section there — moved
// to the sphere's front (the plane tangent at its nearest point, half size
// r sqrt((d - r)/(d + r))), so the quad's depth never exceeds the surface's and the
// fragment shader may declare depth_greater (early depth rejection). Orthographic:
// perpendicular to the view at the sphere's front, half size r. The fragment shader ray casts.
#include "view.glsl"
#include "primitives.glsl"
#include "sphere_quad.glsl"

flat out vec4 v_center_radius;
flat out vec3 v_color;
flat out int v_atom_id;
flat out int v_prim;

void main() {
  SphereGpu s = spheres[gl_InstanceID];
  vec3 c = s.center_radius.xyz;
  float r = s.center_radius.w;
  v_center_radius = s.center_radius;
  v_color = s.color.rgb;
  v_atom_id = s.ids.x;
  v_prim = gl_InstanceID;
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  gl_Position = sphere_quad_position(c, r, corner);
}
