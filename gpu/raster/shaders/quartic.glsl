// Real roots of monic cubics and quartics in single precision, for ray-torus tests (the
// SES saddle patches, ses_saddle_fs.glsl). The quartic follows the Ferrari-Lagrange
// scheme of Herbison-Evans ("Solving quartics and cubics for graphics", Graphics Gems V,
// 1995): the largest real root y of the resolvent cubic factors
//   x^4 + a x^3 + b x^2 + c x + d = (x^2 + a x / 2 + y / 2)^2 - (e x + f)^2,
//   e^2 = a^2 / 4 - b + y,  f^2 = y^2 / 4 - d,  e f = a y / 4 - c / 2,
// stabilized by taking the square root of the larger of e^2, f^2 and dividing the
// product e f by it (the smaller one's square root loses all its digits when it is near
// zero); the two quadratics are solved without cancellation; each root gets Newton steps
// on the quartic itself. Callers keep the coefficients O(1) (unit-scale frame).

// Largest real root of y^3 + p2 y^2 + p1 y + p0 (one always exists), polished by Newton.
float cubic_largest_root(float p2, float p1, float p0) {
  float q = (p2 * p2 - 3.0 * p1) / 9.0;
  float r = (2.0 * p2 * p2 * p2 - 9.0 * p2 * p1 + 27.0 * p0) / 54.0;
  float q3 = q * q * q;
  float y;
  if (r * r < q3) {
    float th = acos(clamp(r / sqrt(q3), -1.0, 1.0));
    y = -2.0 * sqrt(q) * cos((th + 6.28318530717959) / 3.0) - p2 / 3.0;
  } else {
    float A = -sign(r) * pow(abs(r) + sqrt(r * r - q3), 1.0 / 3.0);
    float B = A != 0.0 ? q / A : 0.0;
    y = A + B - p2 / 3.0;
  }
  for (int k = 0; k < 2; ++k) {
    float f = ((y + p2) * y + p1) * y + p0;
    float df = (3.0 * y + 2.0 * p2) * y + p1;
    if (df != 0.0) y -= f / df;
  }
  return y;
}

// Real roots of x^2 + B x + C, appended to roots[n...]; returns the new count.
int quadratic_roots(float B, float C, inout float roots[4], int n) {
  float disc = B * B - 4.0 * C;
  if (disc < 0.0) return n;
  float s = sqrt(disc);
  float q = -0.5 * (B + (B >= 0.0 ? s : -s));
  roots[n++] = q;
  roots[n++] = q != 0.0 ? C / q : 0.0;
  return n;
}

float quartic_value(float x, float a, float b, float c, float d) { return (((x + a) * x + b) * x + c) * x + d; }

// Real roots of x^4 + a x^3 + b x^2 + c x + d in increasing order; returns their count.
int solve_quartic(float a, float b, float c, float d, out float roots[4]) {
  roots[0] = roots[1] = roots[2] = roots[3] = 0.0;
  float y = cubic_largest_root(-b, a * c - 4.0 * d, -(a * a * d - 4.0 * b * d + c * c));
  float e2 = max(0.25 * a * a - b + y, 0.0);
  float f2 = max(0.25 * y * y - d, 0.0);
  float ef = 0.25 * a * y - 0.5 * c;
  float e, f;
  if (e2 >= f2) {
    e = sqrt(e2);
    f = e > 0.0 ? ef / e : 0.0;
  } else {
    f = sqrt(f2);
    e = ef / f;
  }
  int n = quadratic_roots(0.5 * a + e, 0.5 * y + f, roots, 0);
  n = quadratic_roots(0.5 * a - e, 0.5 * y - f, roots, n);
  for (int i = 0; i < n; ++i) {
    float x = roots[i];
    for (int k = 0; k < 2; ++k) {
      float fx = quartic_value(x, a, b, c, d);
      float dfx = ((4.0 * x + 3.0 * a) * x + 2.0 * b) * x + c;
      if (dfx != 0.0) {
        float xn = x - fx / dfx;
        if (abs(quartic_value(xn, a, b, c, d)) <= abs(fx)) x = xn;
      }
    }
    roots[i] = x;
  }
  for (int i = 1; i < n; ++i)  // insertion sort (at most 4)
    for (int j = i; j > 0 && roots[j - 1] > roots[j]; --j) {
      float s = roots[j - 1];
      roots[j - 1] = roots[j];
      roots[j] = s;
    }
  return n;
}
