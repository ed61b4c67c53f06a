// Small fixed-size linear algebra, convex support functions and a GJK distance lower bound.
//
// The checker only ever needs distances between convex primitives (spheres, capsules, cylinders,
// boxes, convex vertex sets). GJK here returns a *lower bound* on the distance between the
// shapes: the separating-plane gap v.w/|v| of its last support point, which no point pair of the
// two shapes can beat. Every decision downstream (free or not, how far the arm may move) uses
// that bound, so an early stop or rounding can only make the checker more conservative.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace btp {

struct V3 {
  double x = 0, y = 0, z = 0;
  V3() = default;
  V3(double a, double b, double c) : x(a), y(b), z(c) {}
  V3 operator+(const V3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  V3 operator-(const V3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  V3 operator-() const { return {-x, -y, -z}; }
  V3 operator*(double s) const { return {x * s, y * s, z * s}; }
  double dot(const V3& o) const { return x * o.x + y * o.y + z * o.z; }
  V3 cross(const V3& o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
  double norm2() const { return dot(*this); }
  double norm() const { return std::sqrt(norm2()); }
};

// Row-major 3x3 rotation.
struct M3 {
  double m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  V3 operator*(const V3& v) const {
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
  }
  V3 tmul(const V3& v) const {  // transpose times v
    return {m[0] * v.x + m[3] * v.y + m[6] * v.z, m[1] * v.x + m[4] * v.y + m[7] * v.z,
            m[2] * v.x + m[5] * v.y + m[8] * v.z};
  }
  M3 operator*(const M3& o) const {
    M3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r.m[3 * i + j] = m[3 * i] * o.m[j] + m[3 * i + 1] * o.m[3 + j] + m[3 * i + 2] * o.m[6 + j];
    return r;
  }
  M3 transpose() const {
    M3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[3 * i + j] = m[3 * j + i];
    return r;
  }
  V3 col(int j) const { return {m[j], m[3 + j], m[6 + j]}; }
};

// Rotation by angle about a unit axis (Rodrigues).
inline M3 axis_angle(const V3& a, double q) {
  const double c = std::cos(q), s = std::sin(q), t = 1 - c;
  M3 r;
  r.m[0] = t * a.x * a.x + c;
  r.m[1] = t * a.x * a.y - s * a.z;
  r.m[2] = t * a.x * a.z + s * a.y;
  r.m[3] = t * a.x * a.y + s * a.z;
  r.m[4] = t * a.y * a.y + c;
  r.m[5] = t * a.y * a.z - s * a.x;
  r.m[6] = t * a.x * a.z - s * a.y;
  r.m[7] = t * a.y * a.z + s * a.x;
  r.m[8] = t * a.z * a.z + c;
  return r;
}

struct Pose {
  M3 R;
  V3 t;
  Pose operator*(const Pose& o) const { return {R * o.R, R * o.t + t}; }
  V3 act(const V3& p) const { return R * p + t; }
};

enum ShapeKind { kSphere = 0, kCapsule = 1, kCylinder = 2, kBox = 3, kConvex = 4 };

// A convex shape as a core (point, segment, cylinder, box or vertex hull) swept by a sphere.
struct Shape {
  int kind = kSphere;
  double a = 0, b = 0, c = 0;  // sphere/capsule: (r, half length); cylinder: (r, half length); box: half sides
  double radius = 0;           // the sweeping sphere (spheres and capsules)
  double bound = 0;            // radius of a sphere about the shape's origin that encloses it
  std::vector<V3> verts;       // convex hull vertices (kConvex)

  // Support point of the core in the shape's own frame.
  V3 support(const V3& d) const {
    switch (kind) {
      case kSphere:
        return {0, 0, 0};
      case kCapsule:
        return {0, 0, d.z >= 0 ? b : -b};
      case kCylinder: {
        const double r = std::hypot(d.x, d.y);
        const double zz = d.z >= 0 ? b : -b;
        if (r < 1e-300) return {0, 0, zz};
        return {a * d.x / r, a * d.y / r, zz};
      }
      case kBox:
        return {d.x >= 0 ? a : -a, d.y >= 0 ? b : -b, d.z >= 0 ? c : -c};
      default: {
        double best = -std::numeric_limits<double>::infinity();
        V3 out;
        for (const V3& v : verts) {
          const double s = v.dot(d);
          if (s > best) best = s, out = v;
        }
        return out;
      }
    }
  }
};

namespace detail {

struct Simplex {
  V3 w[4];
  int n = 0;
};

// Closest point of the simplex to the origin; the simplex is reduced to the smallest feature holding it.
// Returns false if the origin lies inside a tetrahedron (the cores intersect).
inline bool closest(Simplex& s, V3& v) {
  if (s.n == 1) {
    v = s.w[0];
    return true;
  }
  if (s.n == 2) {
    const V3 a = s.w[0], b = s.w[1], ab = b - a;
    const double den = ab.norm2();
    double t = den > 0 ? -a.dot(ab) / den : 0;
    if (t <= 0) {
      s.n = 1;
      v = a;
    } else if (t >= 1) {
      s.w[0] = b;
      s.n = 1;
      v = b;
    } else {
      v = a + ab * t;
    }
    return true;
  }
  if (s.n == 3) {
    // Ericson, Real-Time Collision Detection 5.1.5, with the query point at the origin.
    const V3 a = s.w[0], b = s.w[1], c = s.w[2];
    const V3 ab = b - a, ac = c - a, ap = -a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) {
      s.n = 1;
      v = a;
      return true;
    }
    const V3 bp = -b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) {
      s.w[0] = b;
      s.n = 1;
      v = b;
      return true;
    }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
      const double t = d1 / (d1 - d3);
      s.n = 2;  // a, b
      v = a + ab * t;
      return true;
    }
    const V3 cp = -c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) {
      s.w[0] = c;
      s.n = 1;
      v = c;
      return true;
    }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
      const double t = d2 / (d2 - d6);
      s.w[1] = c;
      s.n = 2;  // a, c
      v = a + ac * t;
      return true;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
      const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
      s.w[0] = b;
      s.w[1] = c;
      s.n = 2;  // b, c
      v = b + (c - b) * t;
      return true;
    }
    const double den = 1.0 / (va + vb + vc);
    v = a + ab * (vb * den) + ac * (vc * den);
    return true;
  }
  // Tetrahedron: the origin is inside unless it lies beyond one of the faces.
  const int faces[4][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}};
  double best = std::numeric_limits<double>::infinity();
  Simplex best_s;
  V3 best_v;
  bool outside_any = false;
  for (const auto& f : faces) {
    const V3 a = s.w[f[0]], b = s.w[f[1]], c = s.w[f[2]], d = s.w[f[3]];
    const V3 nrm = (b - a).cross(c - a);
    const double sp = (-a).dot(nrm), sd = (d - a).dot(nrm);
    const bool degenerate = std::fabs(sd) <= 1e-14 * (nrm.norm() * ((d - a).norm() + 1e-300) + 1e-300);
    if (!degenerate && sp * sd >= 0) continue;  // origin on the same side as the fourth vertex
    outside_any = true;
    Simplex t;
    t.w[0] = a, t.w[1] = b, t.w[2] = c, t.n = 3;
    V3 tv;
    closest(t, tv);
    const double dn = tv.norm2();
    if (dn < best) best = dn, best_s = t, best_v = tv;
  }
  if (!outside_any) return false;
  s = best_s;
  v = best_v;
  return true;
}

}  // namespace detail

// Lower bound on the distance between two posed shapes (<= 0 means they may touch or overlap).
inline double distance_lower_bound(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb,
                                   int* iterations = nullptr) {
  auto support = [&](const V3& d) {  // support of the Minkowski difference A - B in direction d
    const V3 sa = pa.act(A.support(pa.R.tmul(d)));
    const V3 sb = pb.act(B.support(pb.R.tmul(-d)));
    return sa - sb;
  };
  const double radii = A.radius + B.radius;
  V3 v = pa.t - pb.t;
  if (v.norm2() < 1e-24) v = {1, 0, 0};
  detail::Simplex s;
  s.w[0] = support(-v);
  s.n = 1;
  v = s.w[0];
  double lower = -std::numeric_limits<double>::infinity();
  int it = 0;
  for (; it < 64; ++it) {
    const double vv = v.norm2();
    if (vv < 1e-28) {
      lower = 0;
      break;
    }
    const double vn = std::sqrt(vv);
    const V3 w = support(-v);
    lower = std::max(lower, v.dot(w) / vn);
    if (vn - lower <= 1e-9 + 1e-7 * vn) break;
    bool repeated = false;
    for (int i = 0; i < s.n; ++i)
      if ((s.w[i] - w).norm2() <= 1e-24 * (1 + vv)) repeated = true;
    if (repeated) break;
    s.w[s.n++] = w;
    if (!detail::closest(s, v)) {
      lower = 0;  // the origin is inside: the cores intersect
      break;
    }
  }
  if (iterations) *iterations = it;
  return std::max(lower, 0.0) - radii;
}

}  // namespace btp
