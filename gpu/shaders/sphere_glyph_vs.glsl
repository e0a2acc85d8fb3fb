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

flat out vec4 v_center_radius;
flat out vec3 v_color;
flat out int v_atom_id;
flat out int v_prim;

const float MARGIN = 1.001;  // float safety: the quad may be a little too large, never too small

void main() {
  Sphere s = spheres[gl_InstanceID];
  vec3 c = s.center_radius.xyz;
  float r = s.center_radius.w;
  v_center_radius = s.center_radius;
  v_color = s.color.rgb;
  v_atom_id = s.ids.x;
  v_prim = gl_InstanceID;
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  if (view_is_ortho()) {
    vec3 p = c - view.forward.xyz * r + (view.right.xyz * corner.x + view.up.xyz * corner.y) * (r * MARGIN);
    gl_Position = view.view_proj * vec4(p, 1.0);
    return;
  }
  vec3 w = c - view.eye.xyz;
  float d = length(w);
  if (dot(w, view.forward.xyz) < -r) {  // entirely behind the eye: cull
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  if (d <= r * 1.0001) {  // eye inside (or on) the sphere: cover the whole image
    gl_Position = vec4(corner, -1.0, 1.0);  // at the near plane: never behind the surface
    return;
  }
  vec3 wn = w / d;
  vec3 e1 = cross(wn, view.up.xyz);
  if (dot(e1, e1) < 1e-8) e1 = cross(wn, view.right.xyz);
  e1 = normalize(e1);
  vec3 e2 = cross(e1, wn);
  float h = r * sqrt((d - r) / (d + r)) * MARGIN;
  vec3 p = c - wn * r + (e1 * corner.x + e2 * corner.y) * h;
  gl_Position = view.view_proj * vec4(p, 1.0);
}
