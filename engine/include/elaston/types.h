// Basic value types shared by the whole engine.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace elaston {

/// A plain 3-vector. Particle state is stored as packed arrays of these (x0 y0 z0 x1 y1 z1 ...), so an
/// array of Vec3 maps onto an Eigen::Matrix3Xd without copying (see eigenMap in state.h).
struct Vec3 {
  double x = 0, y = 0, z = 0;

  double& operator[](int a) { return a == 0 ? x : (a == 1 ? y : z); }
  double operator[](int a) const { return a == 0 ? x : (a == 1 ? y : z); }
  Vec3& operator+=(const Vec3& o) {
    x += o.x, y += o.y, z += o.z;
    return *this;
  }
  Vec3& operator-=(const Vec3& o) {
    x -= o.x, y -= o.y, z -= o.z;
    return *this;
  }
  Vec3& operator*=(double s) {
    x *= s, y *= s, z *= s;
    return *this;
  }
  friend Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
  friend Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
  friend Vec3 operator*(Vec3 a, double s) { return a *= s; }
  friend Vec3 operator*(double s, Vec3 a) { return a *= s; }
  friend Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

inline double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm2(const Vec3& a) {
  return dot(a, a);
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}

/// Axis-aligned box [lo, hi].
struct Box {
  Vec3 lo, hi;
  Vec3 size() const { return hi - lo; }
  double volume() const { return (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z); }
};

/// Thrown for a parameter outside its accepted range. The message names the parameter, the value
/// and the accepted range, e.g. "material.kn = -1 is out of range: accepted (0, inf)".
class InvalidParameter : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Wall ids as they appear in elastons (sphere ids are >= 0).
enum WallId : std::int64_t {
  kWallXLo = -1,
  kWallXHi = -2,
  kWallYLo = -3,
  kWallYHi = -4,
  kWallZLo = -5,
  kWallZHi = -6
};
inline constexpr std::int64_t wallElastonId(int wall) {
  return -1 - wall;
}
/// wall index 0..5 = x-, x+, y-, y+, z-, z+; axis = wall / 2, side = wall % 2 (0 low, 1 high).
inline constexpr int wallAxis(int wall) {
  return wall / 2;
}
inline constexpr bool wallIsHigh(int wall) {
  return (wall % 2) == 1;
}
const char* wallName(int wall);

}  // namespace elaston
