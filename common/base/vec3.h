// Small 3-vector used by the shared scene and both backends' host code.
// Lengths are in Angstrom unless a name says otherwise.
#pragma once
#include <cmath>

namespace ocular {

template <typename T>
struct Vec3T {
  T x = 0, y = 0, z = 0;
  constexpr Vec3T() = default;
  constexpr Vec3T(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
  template <typename U>
  constexpr explicit Vec3T(const Vec3T<U>& o) : x(T(o.x)), y(T(o.y)), z(T(o.z)) {}

  constexpr T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr Vec3T operator+(const Vec3T& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3T operator-(const Vec3T& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3T operator-() const { return {-x, -y, -z}; }
  constexpr Vec3T operator*(T s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3T operator/(T s) const { return {x / s, y / s, z / s}; }
  constexpr Vec3T operator*(const Vec3T& o) const { return {x * o.x, y * o.y, z * o.z}; }
  Vec3T& operator+=(const Vec3T& o) { x += o.x; y += o.y; z += o.z; return *this; }
  Vec3T& operator-=(const Vec3T& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  Vec3T& operator*=(T s) { x *= s; y *= s; z *= s; return *this; }
  constexpr bool operator==(const Vec3T& o) const { return x == o.x && y == o.y && z == o.z; }
  constexpr bool operator!=(const Vec3T& o) const { return !(*this == o); }
};

template <typename T> constexpr Vec3T<T> operator*(T s, const Vec3T<T>& v) { return v * s; }
template <typename T>
constexpr T dot(const Vec3T<T>& a, const Vec3T<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T> constexpr Vec3T<T> cross(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <typename T> T length(const Vec3T<T>& a) { return std::sqrt(dot(a, a)); }
template <typename T> constexpr T length2(const Vec3T<T>& a) { return dot(a, a); }
template <typename T> Vec3T<T> normalize(const Vec3T<T>& a) { return a / length(a); }
// Component-wise min/max (plain comparisons, inlined; inputs are finite by contract).
template <typename T> constexpr Vec3T<T> vmin(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.z < b.z ? a.z : b.z};
}
template <typename T> constexpr Vec3T<T> vmax(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y, a.z > b.z ? a.z : b.z};
}
template <typename T> bool is_finite(const Vec3T<T>& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

using Vec3d = Vec3T<double>;
using Vec3f = Vec3T<float>;

// Axis-aligned box; empty() until something is added.
struct Bounds3d {
  Vec3d lo{HUGE_VAL, HUGE_VAL, HUGE_VAL};
  Vec3d hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  bool empty() const { return lo.x > hi.x; }
  void add(const Vec3d& p) { lo = vmin(lo, p); hi = vmax(hi, p); }
  void add_sphere(const Vec3d& c, double r) { add(c - Vec3d{r, r, r}); add(c + Vec3d{r, r, r}); }
  void add(const Bounds3d& b) { if (!b.empty()) { add(b.lo); add(b.hi); } }
  Vec3d center() const { return (lo + hi) * 0.5; }
  Vec3d extent() const { return hi - lo; }
};

}  // namespace ocular
