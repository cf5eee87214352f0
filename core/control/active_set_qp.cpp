#include "control/active_set_qp.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pronk::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A new normal counts as linearly dependent on the active ones when the part of
// J^T n_p outside the active span is below this fraction of the whole (squared): the
// primal step would then be meaningless and the method takes a pure dual step instead.
constexpr double kDependentRatioSquared = 1e-20;

// The method keeps J = L^{-T} Q (H = L L^T, Q orthogonal) and an upper triangular R with
// J^T N = [R; 0], N the active normals. Both changes of the active set are Givens
// rotations of these factors, so no refactorisation is ever needed.

void rotate_columns(QpMatrix& m, int a, int b, double c, double s, int rows) {
  for (int i = 0; i < rows; ++i) {
    const double x = m(i, a), y = m(i, b);
    m(i, a) = c * x + s * y;
    m(i, b) = -s * x + c * y;
  }
}

// Appends the normal with d = J^T n_p: rotates J's columns q..n-1 so that d's tail
// collapses into d(q), which becomes R's new diagonal entry.
void add_to_active_set(QpMatrix& J, QpMatrix& R, QpVector& d, int& q, int n) {
  for (int j = n - 1; j > q; --j) {
    const double a = d(j - 1), b = d(j);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);
    const double c = a / h, s = b / h;
    d(j - 1) = h;
    d(j) = 0.0;
    rotate_columns(J, j - 1, j, c, s, n);
  }
  for (int i = 0; i <= q; ++i) R(i, q) = d(i);
  for (int i = q + 1; i < n; ++i) R(i, q) = 0.0;
  ++q;
}

// Removes the k-th active normal: R loses column k and the resulting Hessenberg part is
// made triangular again by row rotations, mirrored on J's columns.
void drop_from_active_set(QpMatrix& J, QpMatrix& R, int k, int& q, int n) {
  for (int j = k; j < q - 1; ++j)
    for (int i = 0; i <= j + 1; ++i) R(i, j) = R(i, j + 1);
  for (int j = k; j < q - 1; ++j) {
    const double a = R(j, j), b = R(j + 1, j);
    const double h = std::sqrt(a * a + b * b);
    if (h == 0.0) continue;
    const double c = a / h, s = b / h;
    R(j, j) = h;
    R(j + 1, j) = 0.0;
    for (int col = j + 1; col < q - 1; ++col) {
      const double x = R(j, col), y = R(j + 1, col);
      R(j, col) = c * x + s * y;
      R(j + 1, col) = -s * x + c * y;
    }
    rotate_columns(J, j, j + 1, c, s, n);
  }
  for (int i = 0; i < n; ++i) R(i, q - 1) = 0.0;
  --q;
}

// NaN and inf both turn v * 0 into NaN: one branch-free pass instead of Eigen's
// allFinite() with its early exits.
template <typename M>
bool all_finite(const M& m) {
  double acc = 0.0;
  const double* v = m.data();
  for (Eigen::Index i = 0, size = m.size(); i < size; ++i) acc += v[i] * 0.0;
  return acc == 0.0;
}

bool sizes_valid(const DenseQp& qp) {
  const Eigen::Index n = qp.hessian.rows(), m = qp.c.rows();
  if (n <= 0 || n > kQpMaxVariables || m > kQpMaxConstraints) return false;
  if (qp.hessian.cols() != n || qp.gradient.size() != n || qp.d.size() != m) return false;
  return m == 0 || qp.c.cols() == n;
}

// The kernels below are plain loops: at these sizes (n <= 12) Eigen's general dynamic
// product and triangular solve paths cost more in dispatch than in arithmetic.

// J = L^{-T} for the Cholesky factor L (upper triangular, column by column).
void inverse_transpose(const QpMatrix& L, QpMatrix& J, int n) {
  J.setZero(n, n);
  for (int k = 0; k < n; ++k) {
    J(k, k) = 1.0 / L(k, k);
    for (int i = k - 1; i >= 0; --i) {
      double sum = 0.0;
      for (int l = i + 1; l <= k; ++l) sum += L(l, i) * J(l, k);
      J(i, k) = -sum / L(i, i);
    }
  }
}

// out = J^T v for v nonzero only in [first, last].
void transpose_times(const QpMatrix& J, const double* v, int first, int last, QpVector& out, int n) {
  for (int k = 0; k < n; ++k) {
    double sum = 0.0;
    for (int i = first; i <= last; ++i) sum += J(i, k) * v[i];
    out(k) = sum;
  }
}

// out = J(:, first..n-1) * v(first..n-1).
void times_tail(const QpMatrix& J, const QpVector& v, int first, QpVector& out, int n) {
  for (int i = 0; i < n; ++i) out(i) = 0.0;
  for (int k = first; k < n; ++k) {
    const double vk = v(k);
    for (int i = 0; i < n; ++i) out(i) += J(i, k) * vk;
  }
}

// Solves R(0..q, 0..q) r = d(0..q) by back substitution (R upper triangular).
void back_substitute(const QpMatrix& R, const QpVector& d, QpVector& r, int q) {
  for (int j = q - 1; j >= 0; --j) {
    double sum = d(j);
    for (int l = j + 1; l < q; ++l) sum -= R(j, l) * r(l);
    r(j) = sum / R(j, j);
  }
}

}  // namespace

QpSolution solve_dense_qp(const DenseQp& qp, const QpSettings& settings) {
  QpSolution sol;
  if (!sizes_valid(qp) || !all_finite(qp.hessian) || !all_finite(qp.gradient) || !all_finite(qp.c) ||
      !all_finite(qp.d)) {
    sol.status = QpStatus::InvalidInput;
    return sol;
  }
  const int n = static_cast<int>(qp.hessian.rows());
  const int m = static_cast<int>(qp.c.rows());
  sol.x.setZero(n);
  sol.multipliers.setZero(m);

  const Eigen::LLT<QpMatrix> llt(qp.hessian);
  if (llt.info() != Eigen::Success) {
    sol.status = QpStatus::NotConvex;
    return sol;
  }
  QpMatrix J(n, n);
  inverse_transpose(llt.matrixLLT(), J, n);
  QpMatrix R = QpMatrix::Zero(n, n);
  QpVector& x = sol.x;
  QpVector d(n), z(n), r(n);
  transpose_times(J, qp.gradient.data(), 0, n - 1, d, n);
  times_tail(J, d, 0, x, n);
  x = -x;                          // unconstrained minimum -H^{-1} g

  std::array<int, kQpMaxVariables> active{};     // constraint index of each active slot
  std::array<double, kQpMaxVariables> u{};       // its multiplier
  std::array<bool, kQpMaxConstraints> is_active{};
  int q = 0;
  // The nonzero span of each row: constraints that touch few variables (one foot's
  // force in the force distribution) then cost only that many products per use.
  std::array<signed char, kQpMaxConstraints> first{}, last{};
  for (int j = 0; j < m; ++j) {
    const double* row = qp.c.data() + static_cast<Eigen::Index>(j) * n;
    int a = 0, b = n - 1;
    while (a < n - 1 && row[a] == 0.0) ++a;
    while (b > a && row[b] == 0.0) --b;
    first[j] = static_cast<signed char>(a);
    last[j] = static_cast<signed char>(b);
  }

  auto finish = [&](QpStatus status) {
    sol.status = status;
    sol.active_constraints = q;
    if (status == QpStatus::Optimal)
      for (int k = 0; k < q; ++k) sol.multipliers(active[k]) = u[k];
    return sol;
  };
  auto drop = [&](int k) {
    is_active[active[k]] = false;
    for (int j = k; j < q - 1; ++j) {
      active[j] = active[j + 1];
      u[j] = u[j + 1];
    }
    drop_from_active_set(J, R, k, q, n);
  };

  for (;;) {
    // Step 1: the most violated constraint, or done.
    int p = -1;
    double worst = -settings.violation_tolerance;
    for (int j = 0; j < m; ++j) {
      if (is_active[j]) continue;
      const double* row = qp.c.data() + static_cast<Eigen::Index>(j) * n;   // row-major
      double slack = -qp.d(j);
      for (int i = first[j]; i <= last[j]; ++i) slack += row[i] * x(i);
      if (slack < worst) {
        worst = slack;
        p = j;
      }
    }
    if (p < 0) return finish(QpStatus::Optimal);

    // Step 2: move primal and dual variables until p is satisfied (then it joins the
    // active set) or an active constraint's multiplier reaches zero (it leaves).
    double u_p = 0.0;
    for (;;) {
      if (++sol.iterations > settings.max_iterations) return finish(QpStatus::IterationLimit);
      const double* n_p = qp.c.data() + static_cast<Eigen::Index>(p) * n;
      transpose_times(J, n_p, first[p], last[p], d, n);
      const int free_dims = n - q;
      times_tail(J, d, q, z, n);
      back_substitute(R, d, r, q);

      double t_partial = kInf;   // largest dual step keeping active multipliers >= 0
      int k_drop = -1;
      for (int j = 0; j < q; ++j) {
        if (r(j) > 0.0) {
          const double t = u[j] / r(j);
          if (t < t_partial) {
            t_partial = t;
            k_drop = j;
          }
        }
      }
      double zn = 0.0, d_norm = 0.0, n_p_x = 0.0;
      for (int i = 0; i < n; ++i) {
        d_norm += d(i) * d(i);
        if (i >= q) zn += d(i) * d(i);   // = z . n_p
      }
      for (int i = first[p]; i <= last[p]; ++i) n_p_x += n_p[i] * x(i);
      double t_full = kInf;      // primal step that satisfies p exactly
      if (free_dims > 0 && zn > kDependentRatioSquared * d_norm) t_full = -(n_p_x - qp.d(p)) / zn;

      if (t_partial == kInf && t_full == kInf) return finish(QpStatus::Infeasible);
      if (t_full == kInf) {
        // n_p depends on the active normals: only the multipliers move, until one
        // active constraint can be released.
        for (int j = 0; j < q; ++j) u[j] -= t_partial * r(j);
        u_p += t_partial;
        u[k_drop] = 0.0;
        drop(k_drop);
        continue;
      }
      const double t = std::min(t_partial, t_full);
      for (int i = 0; i < n; ++i) x(i) += t * z(i);
      for (int j = 0; j < q; ++j) u[j] -= t * r(j);
      u_p += t;
      if (t_full <= t_partial) {
        add_to_active_set(J, R, d, q, n);
        active[q - 1] = p;
        u[q - 1] = u_p;
        is_active[p] = true;
        break;
      }
      u[k_drop] = 0.0;
      drop(k_drop);
    }
  }
}

}  // namespace pronk::control
