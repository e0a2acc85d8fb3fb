// Ray against sphere in single precision, written for the rt backend (the reference has
// its own double-precision intersector; the two are compared, never shared).
// Geometric form (Haines et al., Ray Tracing Gems ch. 7): the discriminant comes from
// the squared distance between the center and the ray, and the two roots from
// q = -b - sign(b) sqrt(disc) so neither suffers cancellation.
// Nearest hit with t > 0 of origin + t dir (dir unit); `normal` is the outward normal.
bool ray_sphere(vec3 origin, vec3 dir, vec3 center, float r, out float t, out vec3 normal) {
  vec3 oc = origin - center;
  float b = dot(oc, dir);
  vec3 qc = oc - b * dir;
  float disc = r * r - dot(qc, qc);
  t = 0.0;
  normal = vec3(0.0);
  if (disc < 0.0) return false;
  float h = sqrt(disc);
  float c = dot(oc, oc) - r * r;
  float q = -b - (b >= 0.0 ? h : -h);
  float t0 = q != 0.0 ? c / q : 0.0;
  float t1 = q;
  if (t0 > t1) {
    float s = t0;
    t0 = t1;
    t1 = s;
  }
  t = t0 > 0.0 ? t0 : t1;
  if (!(t > 0.0)) return false;
  normal = normalize(oc + t * dir);
  return true;
}
