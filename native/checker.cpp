// bt_pour._native: the planner's collision checker in compiled code.
//
// A `Checker` holds a kinematic tree (revolute and prismatic joints), convex collision shapes
// attached to its joints or to the world, the pairs to test with their margins, joint limits and
// the per-shape sweep bounds. One call answers one query (a state, a straight edge, a whole
// polyline) so Python is crossed once per query, never per interpolated state.
//
// Certification (see README, "Certified motion"): along a polyline in the active joints, the
// point of shape g that moves most moves at most  sum_j |dq_j| * sweep[g][j]  (sweep[g][j] bounds
// the distance of any point of g from joint j's origin over all configurations). A pair whose
// distance lower bound at path position u is d stays apart until the two shapes' summed bounds
// have grown by d - margin, so it is re-measured only there; an edge is valid only when every
// pair's proof reaches its end.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <cstdint>
#include <queue>
#include <utility>
#include <stdexcept>
#include <string>

#include "geometry.hpp"

namespace nb = nanobind;
using namespace btp;

using Arr1 = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using Arr2 = nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu>;
using Arr3 = nb::ndarray<const double, nb::ndim<3>, nb::c_contig, nb::device::cpu>;
using IArr1 = nb::ndarray<const int64_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using IArr2 = nb::ndarray<const int64_t, nb::ndim<2>, nb::c_contig, nb::device::cpu>;

namespace {

Pose pose_from(const double* R, const double* t) {
  Pose p;
  for (int i = 0; i < 9; ++i) p.R.m[i] = R[i];
  p.t = {t[0], t[1], t[2]};
  return p;
}

template <class T>
nb::ndarray<nb::numpy, T> owned(std::vector<T>&& v, std::initializer_list<size_t> shape) {
  auto* heap = new std::vector<T>(std::move(v));
  nb::capsule owner(heap, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return nb::ndarray<nb::numpy, T>(heap->data(), shape, owner);
}

}  // namespace

struct Joint {
  int parent = 0;  // index into joints (0 = the world)
  int kind = 0;    // 0 revolute, 1 prismatic
  V3 axis;
  Pose placement;  // in the parent joint's frame
  int q = -1;      // index in the full configuration
};

struct Geom {
  Shape shape;
  int joint = 0;
  Pose placement;
};

struct Pair {
  int a, b;
  double margin;
  int row = 0;  // the pair's sweep row: joints moving a or b relative to each other
};

// An enclosing capsule of a shape (segment +-half along a local axis, radius), for cheap bounds.
// An enclosing capsule in the shape's frame: segment centre +- dir * half, radius.
struct Hull {
  V3 centre{0, 0, 0}, dir{0, 0, 1};
  double half = 0, radius = 0;
};

// A capsule enclosing a vertex set: its segment along the principal axis through the centroid.
inline Hull enclosing_capsule(const std::vector<V3>& v, double sweep_radius) {
  Hull h;
  if (v.empty()) return h;
  V3 c{0, 0, 0};
  for (const V3& p : v) c = c + p;
  c = c * (1.0 / v.size());
  double C[9] = {};
  for (const V3& p : v) {
    const double d[3] = {p.x - c.x, p.y - c.y, p.z - c.z};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) C[3 * i + j] += d[i] * d[j];
  }
  V3 a{1, 1, 1};  // power iteration for the largest principal axis
  for (int it = 0; it < 50; ++it) {
    const V3 n{C[0] * a.x + C[1] * a.y + C[2] * a.z, C[3] * a.x + C[4] * a.y + C[5] * a.z,
               C[6] * a.x + C[7] * a.y + C[8] * a.z};
    const double l = n.norm();
    if (l < 1e-15) break;
    a = n * (1.0 / l);
  }
  a = a * (1.0 / a.norm());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, r = 0;
  for (const V3& p : v) {
    const double t = (p - c).dot(a);
    lo = std::min(lo, t), hi = std::max(hi, t);
    r = std::max(r, ((p - c) - a * t).norm());
  }
  h.centre = c + a * (0.5 * (lo + hi));
  h.dir = a;
  h.half = 0.5 * (hi - lo);
  h.radius = r + sweep_radius;
  return h;
}

// Segment-segment distance (Ericson 5.1.9).
inline double segment_distance(const V3& p1, const V3& q1, const V3& p2, const V3& q2) {
  const V3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.norm2(), e = d2.norm2(), f = d2.dot(r);
  double s, t;
  if (a <= 1e-18 && e <= 1e-18) return r.norm();
  if (a <= 1e-18) {
    s = 0, t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-18) {
      t = 0, s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), den = a * e - b * b;
      s = den > 1e-18 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      else if (t > 1) t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  return ((p1 + d1 * s) - (p2 + d2 * t)).norm();
}

struct Chart {
  bool set = false;
  int wrist_joint = 3;  // joint whose frame (times A) precedes the spherical wrist
  M3 A;
  M3 r_obj_t;  // transpose of the held object's rotation in the TCP frame
  double branch = 1, q5_limit = 0;
  double q5_min = 0;  // |q5| kept at least this far from the wrist singularity (q5 = 0)
};

class Checker {
 public:
  Checker(IArr1 parents, IArr1 kinds, Arr2 axes, Arr3 jrot, Arr2 jtrans, IArr1 qidx, IArr1 gjoint, IArr1 gkind,
          Arr2 gparams, Arr3 grot, Arr2 gtrans, std::vector<Arr2> gverts, IArr2 pairs, Arr1 margins, Arr2 sweep,
          IArr1 active, Arr1 q_fixed, Arr1 lower, Arr1 upper) {
    const size_t nj = parents.shape(0);
    joints_.resize(nj);
    for (size_t i = 0; i < nj; ++i) {
      Joint& j = joints_[i];
      j.parent = static_cast<int>(parents(i));
      j.kind = static_cast<int>(kinds(i));
      j.axis = {axes(i, 0), axes(i, 1), axes(i, 2)};
      j.placement = pose_from(&jrot(i, 0, 0), &jtrans(i, 0));
      j.q = static_cast<int>(qidx(i));
      if (i > 0 && (j.parent < 0 || static_cast<size_t>(j.parent) >= i))
        throw std::invalid_argument("joints must be listed parents first");
    }
    const size_t ng = gjoint.shape(0);
    if (gverts.size() != ng) throw std::invalid_argument("one vertex array per geometry");
    geoms_.resize(ng);
    for (size_t g = 0; g < ng; ++g) {
      Geom& G = geoms_[g];
      G.joint = static_cast<int>(gjoint(g));
      G.placement = pose_from(&grot(g, 0, 0), &gtrans(g, 0));
      Shape& s = G.shape;
      s.kind = static_cast<int>(gkind(g));
      s.a = gparams(g, 0), s.b = gparams(g, 1), s.c = gparams(g, 2), s.radius = gparams(g, 3);
      for (size_t k = 0; k < gverts[g].shape(0); ++k)
        s.verts.push_back({gverts[g](k, 0), gverts[g](k, 1), gverts[g](k, 2)});
      if (s.kind == kConvex && s.verts.empty()) throw std::invalid_argument("convex geometry without vertices");
      switch (s.kind) {
        case kSphere: s.bound = s.radius; break;
        case kCapsule: s.bound = s.b + s.radius; break;
        case kCylinder: s.bound = std::hypot(s.a, s.b); break;
        case kBox: s.bound = std::sqrt(s.a * s.a + s.b * s.b + s.c * s.c); break;
        default:
          for (const V3& v : s.verts) s.bound = std::max(s.bound, v.norm());
          s.bound += s.radius;
      }
    }
    for (size_t p = 0; p < pairs.shape(0); ++p)
      pairs_.push_back({static_cast<int>(pairs(p, 0)), static_cast<int>(pairs(p, 1)), margins(p), 0});
    hulls_.resize(ng);
    for (size_t g = 0; g < ng; ++g) {
      const Shape& sh = geoms_[g].shape;
      Hull& h = hulls_[g];
      switch (sh.kind) {
        case kCapsule: h.half = sh.b, h.radius = sh.radius; break;
        case kCylinder: h.half = sh.b, h.radius = sh.a; break;
        case kBox: {
          const double e[3] = {sh.a, sh.b, sh.c};
          const int axis = static_cast<int>(std::max_element(e, e + 3) - e);
          h.dir = {axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
          h.half = e[axis];
          h.radius = std::hypot(e[(axis + 1) % 3], e[(axis + 2) % 3]);
          break;
        }
        case kConvex: {
          // The tighter of the principal-axis capsule and the sphere about the origin.
          h = enclosing_capsule(sh.verts, sh.radius);
          if (h.half + h.radius > sh.bound) h = Hull{}, h.radius = sh.bound;
          break;
        }
        default: h.half = 0, h.radius = sh.bound;
      }
    }
    centre_.resize(ng);
    ball_.resize(ng);
    for (size_t g = 0; g < ng; ++g) ball_[g] = hulls_[g].half + hulls_[g].radius;
    nq_ = q_fixed.shape(0);
    q_.assign(q_fixed.data(), q_fixed.data() + nq_);
    for (size_t k = 0; k < active.shape(0); ++k) active_.push_back(static_cast<int>(active(k)));
    na_ = active_.size();
    lower_.assign(lower.data(), lower.data() + na_);
    upper_.assign(upper.data(), upper.data() + na_);
    if (sweep.shape(0) != ng || sweep.shape(1) != na_) throw std::invalid_argument("sweep must be (geometries, active)");
    sweep_.assign(sweep.data(), sweep.data() + ng * na_);
    jpose_.resize(nj);
    gpose_.resize(ng);
    // Joints that carry both shapes of a pair move them rigidly together: only the others count.
    auto chain = [&](int joint) {
      std::vector<char> on(nj, 0);
      for (int j = joint; j > 0; j = joints_[j].parent) on[j] = 1;
      return on;
    };
    std::vector<int> active_of_joint(nj, -1);
    for (size_t i = 1; i < nj; ++i)
      for (size_t k = 0; k < na_; ++k)
        if (active_[k] == joints_[i].q) active_of_joint[i] = static_cast<int>(k);
    for (Pair& p : pairs_) {
      const auto ca = chain(geoms_[p.a].joint), cb = chain(geoms_[p.b].joint);
      std::vector<double> row(na_);
      for (size_t k = 0; k < na_; ++k) row[k] = sweep_[p.a * na_ + k] + sweep_[p.b * na_ + k];
      for (size_t i = 1; i < nj; ++i)
        if (ca[i] && cb[i] && active_of_joint[i] >= 0) row[active_of_joint[i]] = 0;
      int found = -1;
      for (size_t r = 0; r < rows_.size(); ++r)
        if (rows_[r] == row) found = static_cast<int>(r);
      if (found < 0) found = static_cast<int>(rows_.size()), rows_.push_back(row);
      p.row = found;
    }
  }

  size_t dof() const { return na_; }
  size_t pair_count() const { return pairs_.size(); }
  int64_t evaluations() const { return evals_; }
  void reset_evaluations() { evals_ = 0; }

  void set_chart(int wrist_joint, Arr2 A, Arr2 r_obj, double branch, double q5_limit, double q5_min) {
    chart_.set = true;
    chart_.wrist_joint = wrist_joint;
    for (int i = 0; i < 9; ++i) chart_.A.m[i] = A.data()[i];
    M3 r;
    for (int i = 0; i < 9; ++i) r.m[i] = r_obj.data()[i];
    chart_.r_obj_t = r.transpose();
    chart_.branch = branch >= 0 ? 1 : -1;
    chart_.q5_limit = q5_limit;
    chart_.q5_min = q5_min;
  }

  // -- states -------------------------------------------------------------------------------
  bool valid(Arr1 x) {
    check_dof(x.shape(0));
    return valid_at(x.data());
  }

  std::vector<bool> valid_many(Arr2 X) {
    check_dof(X.shape(1));
    std::vector<bool> out(X.shape(0));
    for (size_t i = 0; i < X.shape(0); ++i) out[i] = valid_at(&X(i, 0));
    return out;
  }

  // Per-pair distance lower bounds (margins not subtracted).
  nb::ndarray<nb::numpy, double> distances(Arr1 x) {
    check_dof(x.shape(0));
    fk(x.data());
    std::vector<double> d(pairs_.size());
    for (size_t p = 0; p < pairs_.size(); ++p) d[p] = exact_lb(pairs_[p]);
    return owned(std::move(d), {pairs_.size()});
  }

  // The k pairs with the smallest distance lower bounds at x, nearest first: (pair indices, bounds).
  // Pairs are measured in the order of their cheap bound, which no pair's distance is below, so
  // measuring stops once the next cheap bound exceeds the k-th distance found.
  nb::tuple closest_pairs(Arr1 x, size_t k) {
    check_dof(x.shape(0));
    fk(x.data());
    const size_t np = pairs_.size();
    k = std::min(k, np);
    if (k == 0) return nb::make_tuple(owned(std::vector<int64_t>{}, {0}), owned(std::vector<double>{}, {0}));
    std::vector<std::pair<double, int>> cheap(np);
    for (size_t p = 0; p < np; ++p) cheap[p] = {std::max(ball_lb(pairs_[p]), sphere_lb(pairs_[p])), static_cast<int>(p)};
    std::sort(cheap.begin(), cheap.end());
    std::vector<std::pair<double, int>> best;  // (distance, pair), sorted, at most k
    for (const auto& [lb, p] : cheap) {
      // GJK's bound may sit a little under the true distance (its stopping tolerance): a margin.
      if (best.size() == k && lb > best.back().first + 1e-6) break;
      const double d = exact_lb(pairs_[p]);
      best.insert(std::upper_bound(best.begin(), best.end(), std::make_pair(d, p)), {d, p});
      if (best.size() > k) best.pop_back();
    }
    std::vector<int64_t> idx;
    std::vector<double> dist;
    for (const auto& [d, p] : best) idx.push_back(p), dist.push_back(d);
    const size_t n = idx.size();
    return nb::make_tuple(owned(std::move(idx), {n}), owned(std::move(dist), {n}));
  }

  // Smallest lower bound over pairs at each row (margins not subtracted).
  nb::ndarray<nb::numpy, double> clearance_many(Arr2 X) {
    check_dof(X.shape(1));
    std::vector<double> out(X.shape(0));
    for (size_t i = 0; i < X.shape(0); ++i) {
      fk(&X(i, 0));
      double best = std::numeric_limits<double>::infinity();
      for (const Pair& pr : pairs_) best = std::min(best, exact_lb(pr));
      out[i] = best;
    }
    return owned(std::move(out), {X.shape(0)});
  }

  // -- motions ------------------------------------------------------------------------------
  bool motion_valid(Arr1 a, Arr1 b) {
    check_dof(a.shape(0));
    check_dof(b.shape(0));
    std::vector<double> Q(a.data(), a.data() + na_);
    Q.insert(Q.end(), b.data(), b.data() + na_);
    if (!within_limits(a.data()) || !within_limits(b.data())) return false;
    // Most edges a planner asks about collide: probe states along the edge first, in bisection
    // order (midpoint first), which finds a collision in a few checks. Only an edge whose probes
    // are all free is certified; the probes decide nothing on their own.
    if (!probes_free(a.data(), b.data())) return false;
    return certify_rows(Q.data(), 2, nullptr).ok;
  }

  // The edge a -> b sampled, not proven: both ends and the probes at least `clearance` beyond
  // every pair's margin. For a lazy search, whose answer is then certified edge by edge.
  bool motion_probe(Arr1 a, Arr1 b, double clearance) {
    check_dof(a.shape(0));
    check_dof(b.shape(0));
    const Clearance keep(extra_, clearance);
    return valid_at(a.data()) && valid_at(b.data()) && probes_free(a.data(), b.data());
  }

  // Spacing (max-norm, rad) of the states probed along an edge before certifying it; 0 = no probes.
  void set_probe_spacing(double spacing) { probe_ = std::max(0.0, spacing); }
  double probe_spacing() const { return probe_; }

  // Certify the polyline through the rows of X. Returns (ok, u, pair, kind, evaluations, pair_min, pair_min_u):
  // u is the path position (row index + fraction) where the proof failed, kind 0 = proven,
  // 1 = a pair within its margin at u (a collision there), 2 = not provable (clearance below
  // `resolution` of the margin or the evaluation cap hit); pair_min / pair_min_u hold each pair's
  // smallest lower bound met and where.
  nb::tuple certify(Arr2 X, double min_gap, int64_t max_evaluations) {
    check_dof(X.shape(1));
    min_gap_ = min_gap;
    max_evals_ = max_evaluations;
    std::vector<double> pmin(pairs_.size(), std::numeric_limits<double>::infinity()), pu(pairs_.size(), 0.0);
    Result r = certify_rows(X.data(), X.shape(0), &pmin, &pu);
    min_gap_ = kMinGap;
    max_evals_ = kMaxEvals;
    return nb::make_tuple(r.ok, r.u, r.pair, r.kind, r.evals, owned(std::move(pmin), {pairs_.size()}),
                          owned(std::move(pu), {pairs_.size()}));
  }

  // -- kinematics ---------------------------------------------------------------------------
  // World placement of a frame fixed to `joint` (at `placement`) for every row: (n, 4, 4).
  nb::ndarray<nb::numpy, double> frame_poses(Arr2 X, int joint, Arr2 placement) {
    check_dof(X.shape(1));
    Pose loc;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) loc.R.m[3 * i + j] = placement(i, j);
    loc.t = {placement(0, 3), placement(1, 3), placement(2, 3)};
    std::vector<double> out(X.shape(0) * 16);
    for (size_t i = 0; i < X.shape(0); ++i) {
      fk(&X(i, 0), false);
      const Pose P = jpose_[joint] * loc;
      double* o = &out[16 * i];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) o[4 * r + c] = P.R.m[3 * r + c];
      }
      o[3] = P.t.x, o[7] = P.t.y, o[11] = P.t.z, o[15] = 1;
    }
    return owned(std::move(out), {X.shape(0), 4, 4});
  }

  // Yoshikawa manipulability sqrt(det(J J^T)) of the frame's world-aligned Jacobian, per row.
  nb::ndarray<nb::numpy, double> manipulability(Arr2 X, int joint, Arr2 placement) {
    check_dof(X.shape(1));
    const V3 off{placement(0, 3), placement(1, 3), placement(2, 3)};
    std::vector<double> out(X.shape(0));
    for (size_t i = 0; i < X.shape(0); ++i) {
      fk(&X(i, 0), false);
      const V3 p = jpose_[joint].act(off);
      double J[6][16] = {};
      size_t col = 0;
      for (int j = joint; j > 0 && col < 16; j = joints_[j].parent) {
        const Joint& jt = joints_[j];
        if (!is_active(jt.q)) continue;
        const V3 a = jpose_[j].R * jt.axis;
        V3 lin, ang;
        if (jt.kind == 0) lin = a.cross(p - jpose_[j].t), ang = a;
        else lin = a, ang = {0, 0, 0};
        const double c6[6] = {lin.x, lin.y, lin.z, ang.x, ang.y, ang.z};
        for (int r = 0; r < 6; ++r) J[r][col] = c6[r];
        ++col;
      }
      double M[6][6];
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) {
          double s = 0;
          for (size_t k = 0; k < col; ++k) s += J[r][k] * J[c][k];
          M[r][c] = s;
        }
      out[i] = std::sqrt(std::max(det6(M), 0.0));
    }
    return owned(std::move(out), {X.shape(0)});
  }

  // -- the upright chart (q1, q2, q3, yaw) -> configuration -----------------------------------
  // Rows that leave the wrist's range come back as NaN with ok = false; wrist joints 4 and 6 are
  // wound to the previous row (the first to `reference`).
  nb::tuple chart_decode(Arr2 X, Arr1 reference) {
    need_chart();
    std::vector<double> Q(X.shape(0) * na_);
    std::vector<bool> ok(X.shape(0));
    std::vector<double> prev(reference.data(), reference.data() + na_);
    for (size_t i = 0; i < X.shape(0); ++i) {
      ok[i] = decode(&X(i, 0), prev.data(), &Q[i * na_]);
      if (ok[i]) prev.assign(&Q[i * na_], &Q[i * na_] + na_);
      else
        for (size_t j = 0; j < na_; ++j) Q[i * na_ + j] = std::nan("");
    }
    return nb::make_tuple(owned(std::move(Q), {X.shape(0), na_}), ok);
  }

  bool chart_valid(Arr1 x) {
    need_chart();
    std::vector<double> q(na_), ref(na_, 0.0);
    return decode(x.data(), ref.data(), q.data()) && valid_at(q.data());
  }

  // The chart edge a -> b decoded every `step` (max-norm in the chart) and certified as a polyline.
  bool chart_motion_valid(Arr1 a, Arr1 b, double step) { return chart_motion(a, b, step, true); }

  // The chart edge decoded and probed (its ends too) with `clearance` to spare, not proven: for a lazy search.
  bool chart_motion_probe(Arr1 a, Arr1 b, double step, double clearance) {
    const Clearance keep(extra_, clearance);
    return chart_motion(a, b, step, false);
  }

 private:
  bool chart_motion(Arr1 a, Arr1 b, double step, bool certified) {
    need_chart();
    double span = 0;
    for (int k = 0; k < 4; ++k) span = std::max(span, std::fabs(b(k) - a(k)));
    const int n = std::max(1, static_cast<int>(std::ceil(span / step)));
    std::vector<double> Q((n + 1) * na_), ref(na_, 0.0);
    double x[4];
    for (int i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n;
      for (int k = 0; k < 4; ++k) x[k] = a(k) + (b(k) - a(k)) * u;
      if (!decode(x, i ? &Q[(i - 1) * na_] : ref.data(), &Q[i * na_])) return false;
      if (!within_limits(&Q[i * na_])) return false;
    }
    // Probes first, as for joint-space edges: rows about `probe_` apart, in bisection order.
    if (probe_ > 0) {
      const size_t every = std::max(1, static_cast<int>(std::round(probe_ / step)));
      if (!in_bisection_order(n / every, [&](size_t i) { return valid_at(&Q[i * every * na_]); })) return false;
    }
    if (!certified) return valid_at(&Q[0]) && valid_at(&Q[static_cast<size_t>(n) * na_]);
    return certify_rows(Q.data(), n + 1, nullptr).ok;
  }

  static constexpr double kMinGap = 1e-6;
  static constexpr int64_t kMaxEvals = 200000;

  // Extra clearance a probe asks of every pair, for the duration of one call.
  struct Clearance {
    double& slot;
    Clearance(double& s, double v) : slot(s) { slot = std::max(0.0, v); }
    ~Clearance() { slot = 0.0; }
  };

  struct Result {
    bool ok = true;
    double u = 0;
    int pair = -1;
    int kind = 0;
    int64_t evals = 0;
  };

  std::vector<Joint> joints_;
  std::vector<Geom> geoms_;
  std::vector<Pair> pairs_;
  std::vector<int> active_;
  size_t nq_ = 0, na_ = 0;
  std::vector<double> q_, lower_, upper_, sweep_;
  std::vector<Pose> jpose_, gpose_;
  std::vector<std::vector<double>> rows_;
  std::vector<Hull> hulls_;
  std::vector<V3> centre_;    // each shape's enclosing sphere: its centre at the last FK
  std::vector<double> ball_;  // and its radius
  Chart chart_;
  int64_t evals_ = 0;
  double min_gap_ = kMinGap;
  double probe_ = 0.0;
  double extra_ = 0.0;  // the clearance probes ask beyond the margins (0 outside motion_probe)
  int64_t max_evals_ = kMaxEvals;

  void check_dof(size_t n) const {
    if (n != na_) throw std::invalid_argument("configuration has " + std::to_string(n) + " values, expected " +
                                              std::to_string(na_));
  }
  void need_chart() const {
    if (!chart_.set) throw std::logic_error("set_chart() first");
  }
  bool is_active(int q) const { return std::find(active_.begin(), active_.end(), q) != active_.end(); }

  bool within_limits(const double* x) const {
    for (size_t j = 0; j < na_; ++j)
      if (!(x[j] >= lower_[j] - 1e-9 && x[j] <= upper_[j] + 1e-9)) return false;
    return true;
  }

  void fk(const double* x, bool geometry = true) {
    for (size_t k = 0; k < na_; ++k) q_[active_[k]] = x[k];
    jpose_[0] = Pose{};
    for (size_t i = 1; i < joints_.size(); ++i) {
      const Joint& j = joints_[i];
      Pose m;
      const double qi = j.q >= 0 ? q_[j.q] : 0.0;
      if (j.kind == 0) m.R = axis_angle(j.axis, qi);
      else m.t = j.axis * qi;
      jpose_[i] = jpose_[j.parent] * j.placement * m;
    }
    if (!geometry) return;
    for (size_t g = 0; g < geoms_.size(); ++g) {
      gpose_[g] = jpose_[geoms_[g].joint] * geoms_[g].placement;
      centre_[g] = gpose_[g].act(hulls_[g].centre);
    }
  }

  // The cheapest valid lower bound, from spheres about the capsules' centres enclosing the shapes:
  // most pairs are far apart, and this settles them before the capsule distance is computed.
  double ball_lb(const Pair& p) const { return (centre_[p.a] - centre_[p.b]).norm() - ball_[p.a] - ball_[p.b]; }

  // A cheap valid lower bound: enclosing capsules, and a box's face planes against the other capsule.
  double sphere_lb(const Pair& p) const {
    const Hull &ha = hulls_[p.a], &hb = hulls_[p.b];
    const Pose &pa = gpose_[p.a], &pb = gpose_[p.b];
    const V3 aa = pa.R * (ha.dir * ha.half), ab = pb.R * (hb.dir * hb.half);
    const V3 ca = pa.act(ha.centre), cb = pb.act(hb.centre);
    const V3 a0 = ca - aa, a1 = ca + aa, b0 = cb - ab, b1 = cb + ab;
    double lb = segment_distance(a0, a1, b0, b1) - ha.radius - hb.radius;
    if (geoms_[p.a].shape.kind == kBox) lb = std::max(lb, box_face_lb(p.a, b0, b1, hb.radius));
    if (geoms_[p.b].shape.kind == kBox) lb = std::max(lb, box_face_lb(p.b, a0, a1, ha.radius));
    return lb;
  }
  // Separation of a capsule (segment s0-s1, radius r) from box g along the box's own axes.
  double box_face_lb(int g, const V3& s0, const V3& s1, double r) const {
    const Pose& P = gpose_[g];
    const Shape& sh = geoms_[g].shape;
    const V3 l0 = P.R.tmul(s0 - P.t), l1 = P.R.tmul(s1 - P.t);
    const double h[3] = {sh.a, sh.b, sh.c}, x0[3] = {l0.x, l0.y, l0.z}, x1[3] = {l1.x, l1.y, l1.z};
    double best = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      best = std::max(best, std::min(x0[k], x1[k]) - h[k]);
      best = std::max(best, -h[k] - std::max(x0[k], x1[k]));
    }
    return best - r;
  }
  double exact_lb(const Pair& p) {
    ++evals_;
    return distance_lower_bound(geoms_[p.a].shape, gpose_[p.a], geoms_[p.b].shape, gpose_[p.b]);
  }

  bool probes_free(const double* a, const double* b) {
    if (probe_ <= 0) return true;
    double span = 0;
    for (size_t j = 0; j < na_; ++j) span = std::max(span, std::fabs(b[j] - a[j]));
    const size_t n = static_cast<size_t>(std::ceil(span / probe_));
    std::vector<double> x(na_);
    return in_bisection_order(n, [&](size_t i) {
      const double f = static_cast<double>(i) / static_cast<double>(n);
      for (size_t j = 0; j < na_; ++j) x[j] = a[j] + f * (b[j] - a[j]);
      return valid_at(x.data());
    });
  }

  // Visit the interior points 1 .. n-1 of n equal steps in bisection order (1/2, 1/4, 3/4, 1/8, ...),
  // each once, until `visit` returns false: a collision along an edge is met in a few probes.
  template <class Visit>
  static bool in_bisection_order(size_t n, Visit&& visit) {
    if (n < 2) return true;
    std::vector<char> seen(n + 1, 0);
    size_t left = n - 1;
    for (size_t level = 2; left > 0; level *= 2)
      for (size_t k = 1; k < level && left > 0; k += 2) {
        const size_t i = std::min(n - 1, std::max<size_t>(1, (k * n + level / 2) / level));
        if (seen[i]) continue;
        seen[i] = 1, --left;
        if (!visit(i)) return false;
      }
    return true;
  }

  bool valid_at(const double* x) {
    if (!within_limits(x)) return false;
    fk(x);
    for (const Pair& p : pairs_) {
      const double m = p.margin + extra_;
      if (ball_lb(p) > m || sphere_lb(p) > m) continue;
      if (exact_lb(p) <= m) return false;
    }
    return true;
  }

  Result certify_rows(const double* Q, size_t n, std::vector<double>* pmin, std::vector<double>* pu = nullptr) {
    Result res;
    const int64_t evals0 = evals_;
    const size_t nr = rows_.size();
    // Cumulative sweep bound of every pair row at every path row.
    std::vector<double> D(nr * n, 0.0);
    std::vector<double> dq(na_);
    for (size_t k = 1; k < n; ++k) {
      for (size_t j = 0; j < na_; ++j) dq[j] = std::fabs(Q[k * na_ + j] - Q[(k - 1) * na_ + j]);
      for (size_t r = 0; r < nr; ++r) {
        double s = 0;
        const double* w = rows_[r].data();
        for (size_t j = 0; j < na_; ++j) s += dq[j] * w[j];
        D[r * n + k] = D[r * n + k - 1] + s;
      }
    }
    const double end = static_cast<double>(n - 1);
    auto cum = [&](int r, double u) {  // the summed bound of pair row r at path position u
      const size_t k = std::min(static_cast<size_t>(u), n - 1);
      if (k >= n - 1) return D[r * n + n - 1];
      const double f = u - k;
      return D[r * n + k] + f * (D[r * n + k + 1] - D[r * n + k]);
    };
    // First position past u where the pair's summed bound has grown by `budget`.
    auto horizon = [&](const Pair& p, double u, double budget) {
      const int r = p.row;
      const double target = cum(r, u) + budget;
      auto at = [&](size_t k) { return D[r * n + k]; };
      if (at(n - 1) <= target) return end + 1.0;  // proven to the end
      size_t lo = static_cast<size_t>(u), hi = n - 1;  // at(hi) > target
      while (hi - lo > 1) {
        const size_t mid = (lo + hi) / 2;
        if (at(mid) > target) hi = mid;
        else lo = mid;
      }
      const double c0 = at(lo), c1 = at(hi);
      const double f = c1 > c0 ? (target - c0) / (c1 - c0) : 0.0;
      return std::max(u, static_cast<double>(lo) + std::clamp(f, 0.0, 1.0));
    };
    // Pairs wait in a min-heap on the position where their proof runs out.
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> due;
    for (size_t i = 0; i < pairs_.size(); ++i) due.push({0.0, static_cast<int>(i)});
    std::vector<double> x(na_);
    std::vector<int> batch;
    int64_t steps = 0;
    while (!due.empty() && due.top().first <= end) {
      const double u = due.top().first;
      if (++steps > 4 * max_evals_ || evals_ - evals0 > max_evals_) {
        res.ok = false, res.u = u, res.kind = 2;
        break;
      }
      const size_t k = std::min(static_cast<size_t>(u), n - 1);
      const double f = u - k;
      for (size_t j = 0; j < na_; ++j) {
        const double q0 = Q[k * na_ + j];
        x[j] = k + 1 < n ? q0 + f * (Q[(k + 1) * na_ + j] - q0) : q0;
      }
      fk(x.data());
      // Pairs due shortly after u are re-measured here too (early is still sound): one
      // configuration serves many pairs.
      const double window = u + 0.02 * end;
      batch.clear();
      while (!due.empty() && due.top().first <= window) batch.push_back(due.top().second), due.pop();
      for (const int i : batch) {
        const Pair& p = pairs_[i];
        // The cheap bounds first: far pairs are often proven to the end by them alone.
        double d = ball_lb(p);
        double h = d > p.margin + min_gap_ ? horizon(p, u, d - p.margin) : -1.0;
        if (h <= end) {
          d = std::max(d, sphere_lb(p));
          h = d > p.margin + min_gap_ ? horizon(p, u, d - p.margin) : -1.0;
        }
        // GJK only where the cheap bound proves too little: a short horizon or none.
        if (h < 0 || (h <= end && h - u < 0.25 * (end - u))) {
          const double e = exact_lb(p);
          if (e > d) d = e, h = -1.0;
          if (pmin && d < (*pmin)[i]) (*pmin)[i] = d, (*pu)[i] = u;
          if (d <= p.margin || d - p.margin < min_gap_) {
            res.ok = false, res.u = u, res.pair = i, res.kind = d <= p.margin ? 1 : 2;
            res.evals = evals_ - evals0;
            return res;
          }
          if (h < 0) h = horizon(p, u, d - p.margin);
        } else if (pmin && d < (*pmin)[i]) {
          (*pmin)[i] = d, (*pu)[i] = u;
        }
        if (h <= end) due.push({h > u ? h : std::nextafter(u, end + 1.0), i});
      }
    }
    res.evals = evals_ - evals0;
    return res;
  }

  bool decode(const double* x, const double* reference, double* q) {
    // Joints 1-3 from the chart, the wrist from the rotation the held object must have.
    std::vector<double> full(na_, 0.0);
    full[0] = x[0], full[1] = x[1], full[2] = x[2];
    for (size_t j = 3; j < na_; ++j) full[j] = 0;
    fk(full.data(), false);
    const double cy = std::cos(x[3]), sy = std::sin(x[3]);
    M3 rz;
    rz.m[0] = cy, rz.m[1] = -sy, rz.m[2] = 0, rz.m[3] = sy, rz.m[4] = cy, rz.m[5] = 0, rz.m[6] = 0, rz.m[7] = 0,
    rz.m[8] = 1;
    const M3 target = rz * chart_.r_obj_t;
    const M3 n = (jpose_[chart_.wrist_joint].R * chart_.A).transpose() * target;
    const double s5 = chart_.branch * std::hypot(n.m[2], n.m[5]);
    const double q5 = std::atan2(s5, n.m[8]);
    if (std::fabs(q5) > chart_.q5_limit || std::fabs(q5) < chart_.q5_min || std::fabs(std::sin(q5)) < 1e-3)
      return false;
    double q4 = std::atan2(n.m[5] / s5, n.m[2] / s5);
    double q6 = std::atan2(n.m[7] / s5, -n.m[6] / s5);
    const double two_pi = 2 * M_PI;
    q4 += two_pi * std::round((reference[3] - q4) / two_pi);
    q6 += two_pi * std::round((reference[5] - q6) / two_pi);
    q[0] = x[0], q[1] = x[1], q[2] = x[2], q[3] = q4, q[4] = q5, q[5] = q6;
    return true;
  }

  static double det6(double M[6][6]) {
    double det = 1;
    for (int c = 0; c < 6; ++c) {
      int piv = c;
      for (int r = c + 1; r < 6; ++r)
        if (std::fabs(M[r][c]) > std::fabs(M[piv][c])) piv = r;
      if (std::fabs(M[piv][c]) < 1e-300) return 0;
      if (piv != c) {
        for (int k = 0; k < 6; ++k) std::swap(M[c][k], M[piv][k]);
        det = -det;
      }
      det *= M[c][c];
      for (int r = c + 1; r < 6; ++r) {
        const double f = M[r][c] / M[c][c];
        for (int k = c; k < 6; ++k) M[r][k] -= f * M[c][k];
      }
    }
    return det;
  }
};

// Distance lower bound between two posed shapes, for tests against coal and fcl.
double shape_distance(int ka, Arr1 pa, Arr1 va_flat, Arr2 Ta, int kb, Arr1 pb, Arr1 vb_flat, Arr2 Tb) {
  auto make = [](int kind, Arr1 p, Arr1 v) {
    Shape s;
    s.kind = kind, s.a = p(0), s.b = p(1), s.c = p(2), s.radius = p(3);
    for (size_t i = 0; i + 2 < v.shape(0); i += 3) s.verts.push_back({v(i), v(i + 1), v(i + 2)});
    return s;
  };
  auto pose = [](Arr2 T) {
    Pose P;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) P.R.m[3 * i + j] = T(i, j);
    P.t = {T(0, 3), T(1, 3), T(2, 3)};
    return P;
  };
  return distance_lower_bound(make(ka, pa, va_flat), pose(Ta), make(kb, pb, vb_flat), pose(Tb));
}

NB_MODULE(_native, m) {
  m.doc() = "bt_pour's compiled collision checker: convex GJK lower bounds, certified polylines, batch kinematics";
  m.def("shape_distance", &shape_distance, "Distance lower bound between two posed convex shapes.");
  nb::class_<Checker>(m, "Checker", "A robot's kinematic tree, collision shapes, pairs and limits in compiled code.")
      .def(nb::init<IArr1, IArr1, Arr2, Arr3, Arr2, IArr1, IArr1, IArr1, Arr2, Arr3, Arr2, std::vector<Arr2>, IArr2,
                    Arr1, Arr2, IArr1, Arr1, Arr1, Arr1>())
      .def_prop_ro("dof", &Checker::dof)
      .def_prop_ro("pair_count", &Checker::pair_count)
      .def_prop_ro("evaluations", &Checker::evaluations)
      .def("reset_evaluations", &Checker::reset_evaluations)
      .def("set_chart", &Checker::set_chart, nb::arg("wrist_joint"), nb::arg("A"), nb::arg("r_obj"), nb::arg("branch"),
           nb::arg("q5_limit"), nb::arg("q5_min") = 0.0)
      .def("valid", &Checker::valid)
      .def("valid_many", &Checker::valid_many)
      .def("distances", &Checker::distances)
      .def("clearance_many", &Checker::clearance_many)
      .def("closest_pairs", &Checker::closest_pairs)
      .def("motion_valid", &Checker::motion_valid)
      .def("motion_probe", &Checker::motion_probe)
      .def("set_probe_spacing", &Checker::set_probe_spacing)
      .def_prop_ro("probe_spacing", &Checker::probe_spacing)
      .def("certify", &Checker::certify)
      .def("frame_poses", &Checker::frame_poses)
      .def("manipulability", &Checker::manipulability)
      .def("chart_decode", &Checker::chart_decode)
      .def("chart_valid", &Checker::chart_valid)
      .def("chart_motion_valid", &Checker::chart_motion_valid)
      .def("chart_motion_probe", &Checker::chart_motion_probe);
}
