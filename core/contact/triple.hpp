#pragma once
/// @file
/// A 3-vector whose components are a double or Lanes: the pair loop's value type. Member names
/// follow Eigen's, so the contact-law templates also accept Eigen::Vector3d.

#include "contact/lanes.hpp"

namespace jam::core {

/// Cartesian components x, y, z of one vector (Real = double) or of four (Real = Lanes).
template <class Real>
struct Triple {
  Real x{}, y{}, z{};

  Real dot(const Triple& b) const { return x * b.x + y * b.y + z * b.z; }
  Real squaredNorm() const { return dot(*this); }
  Triple cross(const Triple& b) const {
    return {y * b.z - z * b.y, z * b.x - x * b.z, x * b.y - y * b.x};
  }
  Triple cwiseProduct(const Triple& b) const { return {x * b.x, y * b.y, z * b.z}; }
  Triple& operator+=(const Triple& b) {
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
  Triple& operator-=(const Triple& b) {
    x -= b.x;
    y -= b.y;
    z -= b.z;
    return *this;
  }
  Triple& operator*=(Real s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

template <class Real>
inline Triple<Real> operator+(Triple<Real> a, const Triple<Real>& b) {
  return a += b;
}
template <class Real>
inline Triple<Real> operator-(Triple<Real> a, const Triple<Real>& b) {
  return a -= b;
}
template <class Real>
inline Triple<Real> operator-(const Triple<Real>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class Real>
inline Triple<Real> operator*(Real s, Triple<Real> a) {
  return a *= s;
}
template <class Real>
inline Triple<Real> operator*(Triple<Real> a, Real s) {
  return a *= s;
}
/// Element-wise choice of whole vectors.
template <class Mask, class Real>
inline Triple<Real> select(Mask mask, const Triple<Real>& a, const Triple<Real>& b) {
  return {select(mask, a.x, b.x), select(mask, a.y, b.y), select(mask, a.z, b.z)};
}

}  // namespace jam::core
