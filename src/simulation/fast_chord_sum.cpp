#include "simulation/fast_chord_sum.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sbn {
namespace {

// Chunks per kind of work (near pairs, far pairs), each with its own accumulators, added in a
// fixed order: the result does not depend on the thread count.
constexpr int kChunks = 8;
constexpr int kMaxDepth = 24;
// Only cells of at most this gnomonic side interact through their nodes: y(a, b) =
// (a, b, 1) / sqrt(1 + a^2 + b^2) is singular at imaginary |a|, |b| ~ 1, which limits the
// interpolation on large cells (a quarter face, side 1: 1e-5 with 8 nodes; side 0.5: 7e-8).
constexpr double kMaxFarSide = 0.5;
// Each cell interpolates over its square widened by this share of its side on every edge, so
// points that move a little out of their cell after the build are interpolated, not
// extrapolated (a polynomial extrapolated is unbounded, which misleads a line search).
constexpr double kMargin = 0.25;

// Face f of the cube: axis f / 2, side +1 or -1 (f % 2). A point's face coordinates are
// (u, v, w) = its components along axis + 1, axis + 2, and sign * axis; gnomonic (a, b) = (u, v) / w.
struct Face {
  int axis, u, v;
  double sign;
  explicit Face(int f) : axis(f / 2), u((f / 2 + 1) % 3), v((f / 2 + 2) % 3), sign(f % 2 ? -1.0 : 1.0) {}
};

int face_of(double x, double y, double z) {
  double ax = std::abs(x), ay = std::abs(y), az = std::abs(z);
  if (ax >= ay && ax >= az) return x >= 0 ? 0 : 1;
  if (ay >= az) return y >= 0 ? 2 : 3;
  return z >= 0 ? 4 : 5;
}

void gnomonic(const Face& f, const double c[3], double& a, double& b) {
  double w = f.sign * c[f.axis];
  a = c[f.u] / w;
  b = c[f.v] / w;
}

void unit_from_gnomonic(const Face& f, double a, double b, double out[3]) {
  double w = 1.0 / std::sqrt(1.0 + a * a + b * b);
  out[f.axis] = f.sign * w;
  out[f.u] = a * w;
  out[f.v] = b * w;
}

double chord(const double p[3], const double q[3]) {
  double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// L_k(t) and dL_k/dt for k < q from the Chebyshev form L_k(t) = sum_m C[k][m] T_m(t).
void lagrange(const std::vector<double>& C, int q, double t, double* L, double* dL) {
  double T[16], dT[16];
  T[0] = 1, dT[0] = 0;
  if (q > 1) T[1] = t, dT[1] = 1;
  for (int m = 1; m + 1 < q; ++m) {
    T[m + 1] = 2 * t * T[m] - T[m - 1];
    dT[m + 1] = 2 * T[m] + 2 * t * dT[m] - dT[m - 1];
  }
  for (int k = 0; k < q; ++k) {
    double s = 0, ds = 0;
    for (int m = 0; m < q; ++m) s += C[k * q + m] * T[m], ds += C[k * q + m] * dT[m];
    L[k] = s;
    if (dL) dL[k] = ds;
  }
}

// Exact pairs between the sorted ranges [a0, a1) and [b0, b1) (b0 == a0: within one cell,
// each pair once). Adds the gradient of the unordered sum into g and returns the sum.
double direct(const double* x, const double* y, const double* z, long a0, long a1, long b0, long b1, double* gx,
              double* gy, double* gz) {
  const bool self = a0 == b0;
  double s = 0;
  for (long i = a0; i < a1; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i];
    double si = 0, sx = 0, sy = 0, sz = 0;
    const long js = self ? i + 1 : b0;
#pragma omp simd reduction(+ : si, sx, sy, sz)
    for (long j = js; j < b1; ++j) {
      double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
      double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      double inv = r > 0 ? 1.0 / r : 0.0;
      si += r;
      sx += dx * inv, sy += dy * inv, sz += dz * inv;
      gx[j] -= dx * inv, gy[j] -= dy * inv, gz[j] -= dz * inv;
    }
    s += si;
    gx[i] += sx, gy[i] += sy, gz[i] += sz;
  }
  return s;
}

// One far pair of cells through their nodes: returns w_a^T K w_b and adds K w_b to the
// potential pa, K^T w_a to pb. Two explicit lanes, not an omp simd reduction: GCC 12 left that
// one scalar once the chunk sum around it was compensated (+7% instructions per evaluation at
// N = 16384 with 12 nodes); this form vectorizes, and its order of additions is the source's
// whatever the target's vector width.
double far_pair(const double* __restrict K, const double* __restrict wa, const double* __restrict wb,
                double* __restrict pa, double* __restrict pb, int q2) {
  double s = 0;
  for (int k = 0; k < q2; ++k) {
    const double* row = K + size_t(k) * q2;
    const double wk = wa[k];
    double acc0 = 0, acc1 = 0;  // two lanes (q2 is even for even node counts)
    int l = 0;
    for (; l + 1 < q2; l += 2) {
      acc0 += row[l] * wb[l];
      acc1 += row[l + 1] * wb[l + 1];
      pb[l] += row[l] * wk;
      pb[l + 1] += row[l + 1] * wk;
    }
    if (l < q2) acc0 += row[l] * wb[l], pb[l] += row[l] * wk;
    const double acc = acc0 + acc1;
    pa[k] += acc;
    s += wk * acc;
  }
  return s;
}

// Cuts `cost` (one entry per pair) into kChunks runs of about equal total.
std::vector<size_t> equal_cost_cuts(const std::vector<double>& cost) {
  double total = 0;
  for (double c : cost) total += c;
  std::vector<size_t> cuts(kChunks + 1, cost.size());
  cuts[0] = 0;
  double acc = 0;
  int next = 1;
  for (size_t i = 0; i < cost.size() && next < kChunks; ++i) {
    acc += cost[i];
    while (next < kChunks && acc >= total * next / kChunks) cuts[next++] = i + 1;
  }
  return cuts;
}

void kahan_add(double& sum, double& comp, double v) {
  double y = v - comp, t = sum + y;
  comp = (t - sum) - y;
  sum = t;
}

}  // namespace

FastChordSum::FastChordSum(const Soa& p, const FastChordSettings& s) : s_(s), n_(p.x.size()) {
  if (s.nodes < 2 || s.nodes > 16) throw std::invalid_argument("fast chord sum: nodes must be 2..16");
  if (!(s.theta > 0 && s.theta < 1)) throw std::invalid_argument("fast chord sum: theta must be in (0, 1)");
  if (s.leaf_size < 1) throw std::invalid_argument("fast chord sum: leaf_size must be at least 1");
  // Chebyshev nodes of the first kind.
  const int q = int(s.nodes);
  std::vector<double> t(q);
  for (int k = 0; k < q; ++k) t[k] = std::cos((2 * k + 1) * std::numbers::pi / (2 * q));
  build_basis(t);
  build_cells(p);
  place_nodes(t);
  for (int a = 0; a < 6; ++a)
    for (int b = a; b < 6; ++b)
      if (cells_[a].end > cells_[a].begin && cells_[b].end > cells_[b].begin) visit(a, b);
  build_far_blocks();
  cut_work();
}

// The interpolation basis, and the child-to-parent transforms of each half.
void FastChordSum::build_basis(const std::vector<double>& t) {
  const int q = int(s_.nodes);
  basis_.assign(size_t(q) * q, 0);
  for (int k = 0; k < q; ++k)
    for (int m = 0; m < q; ++m)
      basis_[k * q + m] = (m == 0 ? 1.0 : 2.0) / q * std::cos(m * (2 * k + 1) * std::numbers::pi / (2 * q));
  for (int h = 0; h < 2; ++h) {
    m2m_[h].assign(size_t(q) * q, 0);
    std::vector<double> L(q);
    for (int l = 0; l < q; ++l) {
      lagrange(basis_, q, t[l] / 2 + (h ? 1.0 : -1.0) / (2 * (1 + 2 * kMargin)), L.data(), nullptr);
      for (int k = 0; k < q; ++k) m2m_[h][k * q + l] = L[k];
    }
  }
}

// Faces, then quadtrees in (a, b) at the build positions.
void FastChordSum::build_cells(const Soa& p) {
  face_.resize(n_);
  std::vector<double> pa(n_), pb(n_);
  std::vector<uint32_t> count(6, 0);
  for (size_t i = 0; i < n_; ++i) {
    double c[3] = {p.x[i], p.y[i], p.z[i]};
    int f = face_of(c[0], c[1], c[2]);
    face_[i] = uint8_t(f);
    gnomonic(Face(f), c, pa[i], pb[i]);
    ++count[f];
  }
  order_.resize(n_);
  std::vector<uint32_t> at(7, 0);
  for (int f = 0; f < 6; ++f) at[f + 1] = at[f] + count[f];
  for (int f = 0; f < 6; ++f) {
    Cell c;
    c.face = f, c.a0 = -1, c.b0 = -1, c.side = 2, c.begin = at[f], c.end = at[f + 1];
    cells_.push_back(c);
  }
  {
    std::vector<uint32_t> fill(at.begin(), at.begin() + 6);
    for (size_t i = 0; i < n_; ++i) order_[fill[face_[i]]++] = uint32_t(i);
  }
  // Cells split in creation order, so children always come after their parent.
  std::vector<int> depth(6, 0);
  for (size_t ci = 0; ci < cells_.size(); ++ci) {
    Cell c = cells_[ci];
    if (c.end - c.begin <= s_.leaf_size || depth[ci] >= kMaxDepth) continue;
    const double ha = c.a0 + c.side / 2, hb = c.b0 + c.side / 2;
    auto quadrant = [&](uint32_t i) { return (pa[i] >= ha ? 1 : 0) + (pb[i] >= hb ? 2 : 0); };
    std::stable_sort(order_.begin() + c.begin, order_.begin() + c.end,
                     [&](uint32_t x, uint32_t y) { return quadrant(x) < quadrant(y); });
    uint32_t pos = c.begin;
    cells_[ci].leaf = false;
    for (int k = 0; k < 4; ++k) {
      uint32_t end = pos;
      while (end < c.end && quadrant(order_[end]) == k) ++end;
      if (end > pos) {
        Cell child;
        child.face = c.face;
        child.side = c.side / 2;
        child.a0 = c.a0 + (k & 1 ? child.side : 0);
        child.b0 = c.b0 + (k & 2 ? child.side : 0);
        child.begin = pos, child.end = end;
        cells_[ci].child[k] = int(cells_.size());
        cells_.push_back(child);
        depth.push_back(depth[ci] + 1);
      }
      pos = end;
    }
  }
}

// Centres, radii (the farthest of the corners and edge midpoints) and interpolation nodes.
void FastChordSum::place_nodes(const std::vector<double>& t) {
  const int q = int(s_.nodes);
  node_xyz_.resize(cells_.size() * size_t(q) * q * 3);
  for (size_t ci = 0; ci < cells_.size(); ++ci) {
    Cell& c = cells_[ci];
    Face f(c.face);
    double centre[3], edge[3];
    const double h = c.side / 2, H = h * (1 + 2 * kMargin);  // half-widths of the cell and of its box
    unit_from_gnomonic(f, c.a0 + h, c.b0 + h, centre);
    c.cx = centre[0], c.cy = centre[1], c.cz = centre[2];
    c.radius = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (i == 1 && j == 1) continue;
        unit_from_gnomonic(f, c.a0 + h + (i - 1) * H, c.b0 + h + (j - 1) * H, edge);
        c.radius = std::max(c.radius, chord(centre, edge));
      }
    double* nx = &node_xyz_[ci * size_t(q) * q * 3];
    for (int k = 0; k < q; ++k)
      for (int m = 0; m < q; ++m) unit_from_gnomonic(f, c.a0 + h + H * t[k], c.b0 + h + H * t[m], nx + 3 * (k * q + m));
    if (c.leaf) ++stats_.leaves;
  }
  stats_.cells = cells_.size();
}

// The kernel between the nodes of each far pair: the nodes are fixed by the cells, so the
// blocks hold for every evaluation of this structure.
void FastChordSum::build_far_blocks() {
  const size_t q2 = size_t(s_.nodes) * s_.nodes;
  blocks_.resize(far_.size() * q2 * q2);
#pragma omp parallel for schedule(dynamic, 16) if (n_ >= 4096)
  for (long e = 0; e < long(far_.size()); ++e) {
    const double *na = &node_xyz_[size_t(far_[e].first) * q2 * 3], *nb = &node_xyz_[size_t(far_[e].second) * q2 * 3];
    double* K = &blocks_[size_t(e) * q2 * q2];
    for (size_t k = 0; k < q2; ++k)
      for (size_t l = 0; l < q2; ++l) K[k * q2 + l] = chord(na + 3 * k, nb + 3 * l);
  }
  stats_.block_bytes = blocks_.size() * sizeof(double);
}

// Chunks of equal cost for the threads, and the counts.
void FastChordSum::cut_work() {
  const size_t q2 = size_t(s_.nodes) * s_.nodes;
  const double q4 = double(q2) * double(q2);
  std::vector<double> near_cost, far_cost;
  for (auto [a, b] : near_) {
    double na = cells_[a].end - cells_[a].begin, nb = cells_[b].end - cells_[b].begin;
    near_cost.push_back(a == b ? na * (na - 1) / 2 : na * nb);
  }
  far_cost.assign(far_.size(), q4);
  near_cut_ = equal_cost_cuts(near_cost);
  far_cut_ = equal_cost_cuts(far_cost);
  stats_.near_pairs = near_.size();
  stats_.far_pairs = far_.size();
  for (double c : near_cost) stats_.point_pairs += c;
  stats_.kernel_evals = stats_.point_pairs + q4 * double(far_.size());
}

// Dual-tree walk: a far pair interacts through both cells' nodes unless its points are fewer
// than the node pairs; a near pair of leaves is summed exactly; otherwise the larger cell is split.
void FastChordSum::visit(int a, int b) {
  const Cell &A = cells_[a], &B = cells_[b];
  if (a == b) {
    if (A.leaf) {
      near_.push_back({a, a});
      return;
    }
    for (int i = 0; i < 4; ++i)
      for (int j = i; j < 4; ++j)
        if (A.child[i] >= 0 && A.child[j] >= 0) visit(A.child[i], A.child[j]);
    return;
  }
  double dx = A.cx - B.cx, dy = A.cy - B.cy, dz = A.cz - B.cz;
  double d = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (A.radius + B.radius < s_.theta * d && A.side <= kMaxFarSide && B.side <= kMaxFarSide) {
    const double q2 = double(s_.nodes) * s_.nodes;
    double na = A.end - A.begin, nb = B.end - B.begin;
    (na * nb <= q2 * q2 ? near_ : far_).push_back({a, b});
    return;
  }
  if (A.leaf && B.leaf) {
    near_.push_back({a, b});
    return;
  }
  if (!A.leaf && (B.leaf || A.side > B.side || (A.side == B.side && A.radius >= B.radius))) {
    for (int c : A.child)
      if (c >= 0) visit(c, b);
  } else {
    for (int c : B.child)
      if (c >= 0) visit(a, c);
  }
}

double FastChordSum::sum_and_gradient(const Soa& p, Soa& grad) const {
  if (p.x.size() != n_) throw std::invalid_argument("fast chord sum: point count differs from the build's");
  const int q = int(s_.nodes), q2 = q * q;
  const long n = long(n_);
  const size_t nc = cells_.size();
  std::vector<double> x(n), y(n), z(n);
  for (long k = 0; k < n; ++k) {
    uint32_t i = order_[k];
    x[k] = p.x[i], y[k] = p.y[i], z[k] = p.z[i];
  }

  std::vector<double> w = upward(x, y, z), phi(nc * q2, 0.0), g(3 * size_t(n), 0.0);
  const double total = interact(x, y, z, w, phi, g);
  downward(phi);
  double *gx = g.data(), *gy = gx + n, *gz = gy + n;
  leaf_gradients(x, y, z, phi, gx, gy, gz);
  for (long k = 0; k < n; ++k) {
    uint32_t i = order_[k];
    grad.x[i] = 2 * gx[k], grad.y[i] = 2 * gy[k], grad.z[i] = 2 * gz[k];  // 2: both orders of each pair
  }
  return 2 * total;
}

// Upward: each leaf's node weights from its points, then parents from children (exact:
// a parent's basis is a polynomial of the children's degree on each child).
std::vector<double> FastChordSum::upward(const std::vector<double>& x, const std::vector<double>& y,
                                         const std::vector<double>& z) const {
  const int q = int(s_.nodes), q2 = q * q;
  const long n = long(n_);
  const size_t nc = cells_.size();
  std::vector<double> w(nc * q2, 0.0);
#pragma omp parallel for schedule(dynamic, 8) if (n >= 4096)
  for (long ci = 0; ci < long(nc); ++ci) {
    const Cell& c = cells_[ci];
    if (!c.leaf) continue;
    Face f(c.face);
    double La[16], Lb[16];
    double* wc = &w[ci * q2];
    const double ha = c.a0 + c.side / 2, hb = c.b0 + c.side / 2, scale = 2 / (c.side * (1 + 2 * kMargin));
    for (uint32_t k = c.begin; k < c.end; ++k) {
      double pt[3] = {x[k], y[k], z[k]}, a, b;
      gnomonic(f, pt, a, b);
      lagrange(basis_, q, (a - ha) * scale, La, nullptr);
      lagrange(basis_, q, (b - hb) * scale, Lb, nullptr);
      for (int i = 0; i < q; ++i)
        for (int j = 0; j < q; ++j) wc[i * q + j] += La[i] * Lb[j];
    }
  }
  std::vector<double> tmp(q2);
  for (long ci = long(nc) - 1; ci >= 0; --ci) {
    const Cell& c = cells_[ci];
    for (int k = 0; k < 4; ++k) {
      if (c.child[k] < 0) continue;
      const double *Ta = m2m_[k & 1].data(), *Tb = m2m_[(k >> 1) & 1].data(), *wch = &w[c.child[k] * size_t(q2)];
      double* wp = &w[ci * q2];
      for (int i = 0; i < q; ++i)
        for (int nn = 0; nn < q; ++nn) {
          double s = 0;
          for (int l = 0; l < q; ++l) s += Ta[i * q + l] * wch[l * q + nn];
          tmp[i * q + nn] = s;
        }
      for (int i = 0; i < q; ++i)
        for (int m = 0; m < q; ++m) {
          double s = 0;
          for (int nn = 0; nn < q; ++nn) s += Tb[m * q + nn] * tmp[i * q + nn];
          wp[i * q + m] += s;
        }
    }
  }
  return w;
}

// Near pairs exactly and far pairs through the nodes, in chunks with their own accumulators
// added in a fixed order. Adds the far pairs' potential at the nodes to phi and the near
// pairs' gradient to g (x, y, z blocks); returns half the ordered-pair sum.
double FastChordSum::interact(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                              const std::vector<double>& w, std::vector<double>& phi, std::vector<double>& g) const {
  const int q2 = int(s_.nodes * s_.nodes);
  const long n = long(n_);
  const size_t nc = cells_.size();
  std::vector<double> gbuf(size_t(kChunks) * 3 * n, 0.0), phibuf(size_t(kChunks) * nc * q2, 0.0);
  std::vector<double> sums(2 * kChunks, 0.0);
#pragma omp parallel for schedule(dynamic, 1) if (n >= 4096)
  for (int task = 0; task < 2 * kChunks; ++task) {
    const int ch = task % kChunks;
    if (task < kChunks) {
      double *gx = &gbuf[size_t(ch) * 3 * n], *gy = gx + n, *gz = gy + n;
      // Compensated: a chunk adds thousands of small cell-pair sums into one of ~1e6. Plain
      // adds put up to ~20 ulps of noise on F = 2 - S / N^2 (the exact sum: ~1), which
      // near the minimum (E^2 ~ 3e-6 at N = 4096) hides the decrease the line search must see.
      double s = 0, comp = 0;
      for (size_t e = near_cut_[ch]; e < near_cut_[ch + 1]; ++e) {
        const Cell &A = cells_[near_[e].first], &B = cells_[near_[e].second];
        kahan_add(s, comp, direct(x.data(), y.data(), z.data(), A.begin, A.end, B.begin, B.end, gx, gy, gz));
      }
      sums[task] = s;
    } else {
      double* phi = &phibuf[size_t(ch) * nc * q2];
      double s = 0, comp = 0;
      for (size_t e = far_cut_[ch]; e < far_cut_[ch + 1]; ++e) {
        const int a = far_[e].first, b = far_[e].second;
        const double* K = &blocks_[e * size_t(q2) * q2];
        kahan_add(s, comp,
                  far_pair(K, &w[size_t(a) * q2], &w[size_t(b) * q2], &phi[size_t(a) * q2], &phi[size_t(b) * q2], q2));
      }
      sums[task] = s;
    }
  }
  double total = 0, comp = 0;
  for (double v : sums) kahan_add(total, comp, v);
  for (int ch = 0; ch < kChunks; ++ch) {
    const double* src = &phibuf[size_t(ch) * nc * q2];
    for (size_t i = 0; i < phi.size(); ++i) phi[i] += src[i];
    const double* gs = &gbuf[size_t(ch) * 3 * n];
    for (size_t i = 0; i < g.size(); ++i) g[i] += gs[i];
  }
  return total;
}

// Downward: children take their parent's potential at their nodes (the transpose of the
// upward step).
void FastChordSum::downward(std::vector<double>& phi) const {
  const int q = int(s_.nodes), q2 = q * q;
  const size_t nc = cells_.size();
  std::vector<double> tmp(q2);
  for (size_t ci = 0; ci < nc; ++ci) {
    const Cell& c = cells_[ci];
    for (int k = 0; k < 4; ++k) {
      if (c.child[k] < 0) continue;
      const double *Ta = m2m_[k & 1].data(), *Tb = m2m_[(k >> 1) & 1].data(), *pp = &phi[ci * q2];
      double* pc = &phi[c.child[k] * size_t(q2)];
      for (int l = 0; l < q; ++l)
        for (int m = 0; m < q; ++m) {
          double s = 0;
          for (int i = 0; i < q; ++i) s += Ta[i * q + l] * pp[i * q + m];
          tmp[l * q + m] = s;
        }
      for (int l = 0; l < q; ++l)
        for (int nn = 0; nn < q; ++nn) {
          double s = 0;
          for (int m = 0; m < q; ++m) s += Tb[m * q + nn] * tmp[l * q + m];
          pc[l * q + nn] += s;
        }
    }
  }
}

// Each leaf's points take the gradient of the interpolated potential.
void FastChordSum::leaf_gradients(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& z, const std::vector<double>& phi, double* gx, double* gy,
                                  double* gz) const {
  const int q = int(s_.nodes), q2 = q * q;
  const long n = long(n_);
  const size_t nc = cells_.size();
#pragma omp parallel for schedule(dynamic, 8) if (n >= 4096)
  for (long ci = 0; ci < long(nc); ++ci) {
    const Cell& c = cells_[ci];
    if (!c.leaf) continue;
    Face f(c.face);
    double La[16], Lb[16], dLa[16], dLb[16];
    const double* pc = &phi[ci * q2];
    const double ha = c.a0 + c.side / 2, hb = c.b0 + c.side / 2, scale = 2 / (c.side * (1 + 2 * kMargin));
    for (uint32_t k = c.begin; k < c.end; ++k) {
      double pt[3] = {x[k], y[k], z[k]}, a, b;
      gnomonic(f, pt, a, b);
      lagrange(basis_, q, (a - ha) * scale, La, dLa);
      lagrange(basis_, q, (b - hb) * scale, Lb, dLb);
      double ea = 0, eb = 0;
      for (int i = 0; i < q; ++i) {
        double ra = 0, rb = 0;
        for (int j = 0; j < q; ++j) ra += pc[i * q + j] * Lb[j], rb += pc[i * q + j] * dLb[j];
        ea += dLa[i] * ra, eb += La[i] * rb;
      }
      ea *= scale, eb *= scale;  // d/da and d/db of the potential
      // a = u / w, b = v / w.
      const double wv = f.sign * pt[f.axis], gu = ea / wv, gv = eb / wv,
                   gw = -(ea * pt[f.u] + eb * pt[f.v]) / (wv * wv);
      double gp[3];
      gp[f.u] = gu, gp[f.v] = gv, gp[f.axis] = f.sign * gw;
      gx[k] += gp[0], gy[k] += gp[1], gz[k] += gp[2];
    }
  }
}

}  // namespace sbn
