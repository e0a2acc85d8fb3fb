#version 450 core
// Cylinder glyphs: the cylinder's oriented bounding box (axis x 2r x 2r) as one
// instanced 14-vertex triangle strip; drawn with back faces culled, so every covered
// pixel runs the ray caster once. When the eye is inside the box (perspective) the
// strip becomes a full-image quad instead.
#include "view.glsl"
#include "primitives.glsl"

uniform int prim_base;  // primitive index of cylinder 0 (= number of spheres)

flat out int v_cyl;

const float MARGIN = 1.001;

void main() {
  CylinderGpu c = cylinders[gl_InstanceID];
  v_cyl = gl_InstanceID;
  vec3 p0 = c.p0_radius.xyz, p1 = c.p1.xyz;
  float r = c.p0_radius.w;
  vec3 mid = 0.5 * (p0 + p1);
  vec3 axis = p1 - p0;
  float len = length(axis);
  if (!(len > 0.0) || !(r > 0.0)) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  vec3 a = axis / len;
  vec3 e1 = abs(a.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  e1 = normalize(e1 - a * dot(e1, a));
  vec3 e2 = cross(a, e1);  // (a, e1, e2) right-handed: the strip's faces stay counter-clockwise outside
  float hl = 0.5 * len * MARGIN + 1e-4 * r, rr = r * MARGIN;
  if (!view_is_ortho()) {
    vec3 rel = view.eye.xyz - mid;
    if (abs(dot(rel, a)) <= hl * 1.01 && abs(dot(rel, e1)) <= rr * 1.01 && abs(dot(rel, e2)) <= rr * 1.01) {
      vec2 q = gl_VertexID < 4 ? vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) : vec2(1.0);
      gl_Position = vec4(q * 2.0 - 1.0, -1.0, 1.0);  // near plane: never behind the surface
      return;
    }
  }
  // 14-vertex cube strip from the vertex id; all 12 triangles counter-clockwise seen
  // from outside the unit cube [0,1]^3.
  int b = 1 << gl_VertexID;
  vec3 u = vec3((0x287a & b) != 0, (0x02af & b) != 0, (0x31e3 & b) != 0) * 2.0 - 1.0;
  vec3 p = mid + a * (u.x * hl) + e1 * (u.y * rr) + e2 * (u.z * rr);
  gl_Position = view.view_proj * vec4(p, 1.0);
}
