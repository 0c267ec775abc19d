#pragma once
// The pair sum of eq. 4, sum over ordered pairs of |x_i - x_j|, and its gradient, in near-linear
// time for large N: the exact sum (chord_sum.h) costs N^2 per evaluation, which is most of an
// hour per bake at N = 16384. A dual-tree sum on the sphere: the cube's six faces, each a
// quadtree in gnomonic coordinates (a, b); pairs of cells that are close are summed exactly,
// pairs that are far apart interact through Chebyshev interpolation of the kernel on a
// nodes x nodes grid in (a, b) of each cell (the kernel is smooth away from x = y).
//
// The structure (cells, which points each holds, which cell pairs are near or far) is built
// once from a set of points and then evaluated at any nearby positions: with it fixed, the
// approximate sum is a smooth function of the points and the gradient returned is its exact
// gradient, which is what a line search needs. Rebuild it once the points have moved about a
// spacing (fast_energy_descent does). docs/scaling.md measures error and cost.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "simulation/chord_sum.h"

namespace sbn {

struct FastChordSettings {
  uint32_t nodes = 8;       // Chebyshev nodes per cell axis (interpolation degree + 1), 2..16
  double theta = 0.9;       // cells A, B are far when r_A + r_B < theta |c_A - c_B|; (0, 1)
  uint32_t leaf_size = 64;  // a cell with more points than this is split
};

struct FastChordStats {
  size_t cells = 0, leaves = 0;
  size_t near_pairs = 0;    // cell pairs summed exactly
  size_t far_pairs = 0;     // cell pairs summed through interpolation
  double point_pairs = 0;   // exact point pairs evaluated (unordered)
  double kernel_evals = 0;  // point pairs + interpolation node pairs: the cost per evaluation
  size_t block_bytes = 0;   // memory of the far pairs' kernel blocks (computed at build)
};

class FastChordSum {
 public:
  // Builds the structure from `points` (unit vectors). Throws std::invalid_argument for bad
  // settings.
  FastChordSum(const Soa& points, const FastChordSettings& settings);

  // sum_ij |x_i - x_j| over ordered pairs and its gradient (as chord_sum_and_gradient), at
  // positions `p` (unit vectors, same count and order as at build). Deterministic: the same
  // bytes for any thread count.
  double sum_and_gradient(const Soa& p, Soa& grad) const;

  const FastChordStats& stats() const { return stats_; }

 private:
  struct Cell {
    int face = 0;
    double a0 = 0, b0 = 0, side = 0;  // gnomonic square [a0, a0 + side] x [b0, b0 + side]
    uint32_t begin = 0, end = 0;      // its points: order_[begin, end)
    int child[4] = {-1, -1, -1, -1};  // quadrant (low/high a) + 2 (low/high b); -1: none
    bool leaf = true;
    double cx = 0, cy = 0, cz = 0, radius = 0;  // centre (unit vector) and chord radius
  };
  // Build steps, in order.
  void build_basis(const std::vector<double>& t);
  void build_cells(const Soa& p);
  void place_nodes(const std::vector<double>& t);
  void visit(int a, int b);
  void build_far_blocks();
  void cut_work();
  // Evaluation steps, on the positions in cell order.
  using Column = std::vector<double>;
  std::vector<double> upward(const Column& x, const Column& y, const Column& z) const;
  double interact(const Column& x, const Column& y, const Column& z, const std::vector<double>& w,
                  std::vector<double>& phi, std::vector<double>& g) const;
  void downward(std::vector<double>& phi) const;
  void leaf_gradients(const Column& x, const Column& y, const Column& z, const std::vector<double>& phi, double* gx,
                      double* gy, double* gz) const;

  FastChordSettings s_;
  size_t n_ = 0;
  std::vector<uint32_t> order_;   // point indices, grouped by cell
  std::vector<uint8_t> face_;     // per point (in original order): its cube face
  std::vector<Cell> cells_;       // roots first (the six faces), children after parents
  std::vector<double> node_xyz_;  // per cell, nodes^2 interpolation nodes as unit vectors
  std::vector<std::pair<int, int>> near_, far_;
  std::vector<size_t> near_cut_, far_cut_;  // chunk boundaries in near_ / far_, of equal cost
  std::vector<double> blocks_;              // per far pair, the nodes^2 x nodes^2 kernel between its cells' nodes
  std::vector<double> basis_;               // C[k][m] = c_m T_m(t_k): L_k(t) = sum_m C[k][m] T_m(t)
  std::vector<double> m2m_[2];              // per half (low, high): T[k][l] = L_k(child node l in parent)
  FastChordStats stats_;
};

}  // namespace sbn
