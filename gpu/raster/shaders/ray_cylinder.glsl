// Ray against a finite cylinder in single precision (rt backend; independent of the
// reference's intersector). Axis from p0 to p1, radius r; `caps` bit 0 closes the p0
// end with a flat disk, bit 1 the p1 end; an open end lets a ray in, to hit the inside
// of the wall. Everything is computed relative to the cylinder's midpoint.
// Nearest hit with t > 0; `normal` is the outward normal of the part hit (the caller
// turns it towards the viewer).
bool ray_cylinder(vec3 origin, vec3 dir, vec3 p0, vec3 p1, float r, int caps, out float t, out vec3 normal) {
  vec3 mid = 0.5 * (p0 + p1);
  vec3 axis = p1 - p0;
  float len = length(axis);
  t = 0.0;
  normal = vec3(0.0);
  if (!(len > 0.0) || !(r > 0.0)) return false;
  vec3 a = axis / len;
  float hl = 0.5 * len;
  vec3 rel = origin - mid;
  float ra = dot(rel, a), da = dot(dir, a);
  vec3 op = rel - a * ra;   // parts perpendicular to the axis
  vec3 dp = dir - a * da;
  const float NO_HIT = 3.0e38;
  float best = NO_HIT;
  vec3 best_n = vec3(0.0);

  // Side: |op + t dp|^2 = r^2.
  float qa = dot(dp, dp);
  if (qa > 0.0) {
    float qb = dot(op, dp);
    vec3 closest = op - dp * (qb / qa);  // the projected line's closest point to the axis
    float disc = qa * (r * r - dot(closest, closest));
    if (disc >= 0.0) {
      float qc = dot(op, op) - r * r;
      float q = -qb - (qb >= 0.0 ? sqrt(disc) : -sqrt(disc));
      float roots[2];
      roots[0] = q != 0.0 ? q / qa : 0.0;
      roots[1] = q != 0.0 ? qc / q : 0.0;
      for (int k = 0; k < 2; ++k) {
        float tk = roots[k];
        if (!(tk > 0.0 && tk < best)) continue;
        float s = ra + tk * da;  // axial coordinate, 0 at the midpoint
        if (abs(s) > hl) continue;
        vec3 n = op + dp * tk;
        float nl = length(n);
        if (!(nl > 0.0)) continue;
        best = tk;
        best_n = n / nl;
      }
    }
  }
  // Caps: the planes s = -hl (p0, outward -a) and s = +hl (p1, outward +a).
  if (da != 0.0) {
    for (int k = 0; k < 2; ++k) {
      if ((caps & (1 << k)) == 0) continue;
      float sc = k == 0 ? -hl : hl;
      float tk = (sc - ra) / da;
      if (!(tk > 0.0 && tk < best)) continue;
      vec3 radial = op + dp * tk;
      if (dot(radial, radial) > r * r) continue;
      best = tk;
      best_n = k == 0 ? -a : a;
    }
  }
  if (!(best < NO_HIT)) return false;
  t = best;
  normal = best_n;
  return true;
}
