// The camera as the rt backend sees it (std140 block filled by rt_view.cpp): positions
// are relative to the local origin (the center of the geometry's bounds), so a molecule
// far from the world origin keeps full float precision.
#include "../../layout/view_layout.h"

bool view_is_ortho() { return view.eye.w > 0.5; }

// Camera::generate_ray (common/render/camera.cpp) for the pixel whose center is at window
// position `frag` (gl_FragCoord.xy: origin bottom-left, centers at +0.5): image rows
// count from the top, so py = height - frag.y.
void camera_ray(vec2 frag, out vec3 origin, out vec3 dir) {
  float px = frag.x;
  float py = view.image.y - frag.y;
  float sx = (2.0 * px / view.image.x - 1.0) * view.right.w;
  float sy = 1.0 - 2.0 * py / view.image.y;
  if (view_is_ortho()) {
    float h = view.up.w;
    origin = view.eye.xyz + view.right.xyz * (sx * h) + view.up.xyz * (sy * h);
    dir = view.forward.xyz;
  } else {
    float tn = view.forward.w;
    origin = view.eye.xyz;
    dir = normalize(view.forward.xyz + view.right.xyz * (sx * tn) + view.up.xyz * (sy * tn));
  }
}

// Depth along the view direction of local point p (A): the "linear depth".
float view_depth(vec3 p) { return dot(p - view.eye.xyz, view.forward.xyz); }

// Window depth in [0, 1] of a point at view depth z, the same mapping as view_proj
// (GL clip conventions, default depth range).
float window_depth(float z) {
  float n = view.image.z, f = view.image.w;
  float ndc = view_is_ortho() ? (2.0 * z - f - n) / (f - n) : (f + n) / (f - n) - 2.0 * f * n / ((f - n) * z);
  return 0.5 * ndc + 0.5;
}

// Window position (pixels, origin bottom-left) of local point p; false when p is not in
// front of the eye (perspective).
bool project_to_window(vec3 p, out vec2 win) {
  vec3 q = p - view.eye.xyz;
  float z = dot(q, view.forward.xyz);
  float x = dot(q, view.right.xyz), y = dot(q, view.up.xyz);
  float sx, sy;
  if (view_is_ortho()) {
    sx = x / view.up.w;
    sy = y / view.up.w;
  } else {
    if (!(z > 1e-6 * view.image.w)) return false;
    sx = x / (z * view.forward.w);
    sy = y / (z * view.forward.w);
  }
  win = vec2((sx / view.right.w + 1.0) * 0.5 * view.image.x, (sy + 1.0) * 0.5 * view.image.y);
  return true;
}
