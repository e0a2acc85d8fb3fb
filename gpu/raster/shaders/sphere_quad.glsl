// The clip-space corner of a screen-aligned quad that covers the projected sphere (c, r)
// (sphere_glyph_vs.glsl explains the construction): perspective, in the plane tangent to
// the sphere at its nearest point, half size r sqrt((d - r)/(d + r)) (the silhouette
// cone's section there); orthographic, perpendicular to the view at the sphere's front,
// half size r. So the quad's depth never exceeds the surface's (depth_greater holds).
// A sphere entirely behind the eye is culled; with the eye inside it the quad covers the
// whole image at the near plane. `corner` in {-1, 1}^2.
const float SPHERE_QUAD_MARGIN = 1.001;  // float safety: a little too large, never too small

vec4 sphere_quad_position(vec3 c, float r, vec2 corner) {
  if (view_is_ortho()) {
    vec3 p = c - view.forward.xyz * r + (view.right.xyz * corner.x + view.up.xyz * corner.y) * (r * SPHERE_QUAD_MARGIN);
    return view.view_proj * vec4(p, 1.0);
  }
  vec3 w = c - view.eye.xyz;
  float d = length(w);
  if (dot(w, view.forward.xyz) < -r) return vec4(2.0, 2.0, 2.0, 1.0);  // behind the eye: cull
  if (d <= r * 1.0001) return vec4(corner, -1.0, 1.0);  // eye inside: near plane, never behind the surface
  vec3 wn = w / d;
  vec3 e1 = cross(wn, view.up.xyz);
  if (dot(e1, e1) < 1e-8) e1 = cross(wn, view.right.xyz);
  e1 = normalize(e1);
  vec3 e2 = cross(e1, wn);
  float h = r * sqrt((d - r) / (d + r)) * SPHERE_QUAD_MARGIN;
  vec3 p = c - wn * r + (e1 * corner.x + e2 * corner.y) * h;
  return view.view_proj * vec4(p, 1.0);
}
