#include "runtime/control/lq_game.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vmsim::control {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

Eigen::MatrixXd sym(const Eigen::MatrixXd& X) { return 0.5 * (X + X.transpose()); }

double rel(const Eigen::MatrixXd& r, const Eigen::MatrixXd& scale) {
  return r.norm() / std::max(1e-300, scale.norm());
}

void check_square(const Eigen::MatrixXd& M, Eigen::Index n, const char* what) {
  if (M.rows() != n || M.cols() != n) {
    throw std::invalid_argument(std::string(what) + " must be " + std::to_string(n) + " x " +
                                std::to_string(n) + ", is " + std::to_string(M.rows()) + " x " +
                                std::to_string(M.cols()));
  }
}

}  // namespace

double spectral_abscissa(const Eigen::MatrixXd& A) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  return es.eigenvalues().real().maxCoeff();
}

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  const Eigen::Index n = A.rows();
  check_square(A, n, "A");
  check_square(Q, n, "Q");
  // (I kron A' + A' kron I) vec(X) = -vec(Q): small n only (the games here have n <= 8)
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd L(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      L.block(i * n, j * n, n, n) =
          A(j, i) * I + (i == j ? Eigen::MatrixXd(A.transpose()) : Eigen::MatrixXd::Zero(n, n));
    }
  }
  Eigen::Map<const Eigen::VectorXd> q(Q.data(), n * n);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(L);
  if (!lu.isInvertible())
    throw std::runtime_error("Lyapunov equation is singular (eigenvalues of A sum to zero)");
  Eigen::VectorXd x = lu.solve(-q);
  return sym(Eigen::Map<Eigen::MatrixXd>(x.data(), n, n));
}

Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  check_square(A, n, "A");
  check_square(Q, n, "Q");
  if (B.rows() != n) throw std::invalid_argument("B must have " + std::to_string(n) + " rows");
  check_square(R, B.cols(), "R");
  Eigen::LLT<Eigen::MatrixXd> Rl(R);
  if (Rl.info() != Eigen::Success) throw std::runtime_error("R is not positive definite");
  const Eigen::MatrixXd S = B * Rl.solve(B.transpose());
  Eigen::MatrixXd Z(2 * n, 2 * n);
  Z << A, -S, -Q, -A.transpose();
  // matrix sign function with determinant scaling (Byers 1987)
  bool converged = false;
  for (int k = 0; k < 200; ++k) {
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
    const double det = std::abs(lu.determinant());
    if (!(det > 0.0) || !std::isfinite(det)) {
      throw std::runtime_error(
          "CARE: the Hamiltonian has eigenvalues on the imaginary axis (not stabilisable or "
          "not detectable)");
    }
    const double c = std::pow(det, -1.0 / static_cast<double>(2 * n));
    const Eigen::MatrixXd Zn = 0.5 * (c * Z + lu.inverse() / c);
    const double change = (Zn - Z).norm() / std::max(1.0, Zn.norm());
    Z = Zn;
    if (change < 1e-13) {
      converged = true;
      break;
    }
  }
  if (!converged) throw std::runtime_error("CARE: the sign iteration did not converge");
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.block(0, n, n, n), Z.block(n, n, n, n) + I;
  rhs << Z.block(0, 0, n, n) + I, Z.block(n, 0, n, n);
  Eigen::MatrixXd P = sym(lhs.colPivHouseholderQr().solve(-rhs));
  const Eigen::MatrixXd res = A.transpose() * P + P * A - P * S * P + Q;
  const double r = rel(res, Q + P * S * P);
  if (!(r < 1e-8)) throw std::runtime_error("CARE: relative residual " + fmt(r) + " too large");
  const double abscissa = spectral_abscissa(A - S * P);
  if (!(abscissa < 0.0)) {
    throw std::runtime_error("CARE: the solution does not stabilise (max Re lambda " + fmt(abscissa) + ")");
  }
  return P;
}

Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R) {
  const Eigen::MatrixXd P = solve_care(A, B, Q, R);
  return R.llt().solve(B.transpose() * P);
}

NashSolution solve_feedback_nash(const Eigen::MatrixXd& A, const LqPlayer& p0, const LqPlayer& p1,
                                 const NashOptions& opt) {
  const Eigen::Index n = A.rows();
  check_square(A, n, "A");
  const LqPlayer* pl[2] = {&p0, &p1};
  for (const LqPlayer* p : pl) {
    if (p->B.rows() != n)
      throw std::invalid_argument(p->name + ": B must have " + std::to_string(n) + " rows");
    check_square(p->Q, n, (p->name + ": Q").c_str());
    check_square(p->R_own, p->B.cols(), (p->name + ": R_own").c_str());
  }
  auto R_cross = [&](int i) -> Eigen::MatrixXd {  // player i's weight on the other's input
    const Eigen::Index mj = pl[1 - i]->B.cols();
    if (pl[i]->R_other.size() == 0) return Eigen::MatrixXd::Zero(mj, mj);
    check_square(pl[i]->R_other, mj, (pl[i]->name + ": R_other").c_str());
    return pl[i]->R_other;
  };
  const std::array<Eigen::MatrixXd, 2> Rx{R_cross(0), R_cross(1)};

  // start: the joint LQR of both players stabilises what neither may alone
  const Eigen::Index m0 = p0.B.cols(), m1 = p1.B.cols();
  Eigen::MatrixXd B(n, m0 + m1);
  B << p0.B, p1.B;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m0 + m1, m0 + m1);
  R.block(0, 0, m0, m0) = p0.R_own;
  R.block(m0, m0, m1, m1) = p1.R_own;
  Eigen::MatrixXd Kj;
  try {
    Kj = lqr_gain(A, B, p0.Q + p1.Q, R);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("Nash game: the joint LQR that starts the iteration failed: ") +
                             e.what());
  }
  NashSolution s;
  s.K[0] = Kj.topRows(m0);
  s.K[1] = Kj.bottomRows(m1);
  for (int it = 1; it <= opt.max_iterations; ++it) {
    s.A_closed = A - p0.B * s.K[0] - p1.B * s.K[1];
    const double abscissa = spectral_abscissa(s.A_closed);
    if (!(abscissa < 0.0)) {
      throw std::runtime_error("Nash game: the closed loop became unstable in iteration " +
                               std::to_string(it) + " (max Re lambda " + fmt(abscissa) + ")");
    }
    std::array<Eigen::MatrixXd, 2> P;
    for (size_t i = 0; i < 2; ++i) {
      const size_t j = 1 - i;
      const Eigen::MatrixXd M =
          pl[i]->Q + s.K[i].transpose() * pl[i]->R_own * s.K[i] + s.K[j].transpose() * Rx[i] * s.K[j];
      P[i] = solve_lyapunov(s.A_closed, M);
    }
    double change = 0.0;
    if (s.P[0].size() != 0) {
      for (size_t i = 0; i < 2; ++i) change = std::max(change, rel(P[i] - s.P[i], P[i]));
    } else {
      change = 1.0;
    }
    s.P = P;
    for (size_t i = 0; i < 2; ++i) s.K[i] = pl[i]->R_own.llt().solve(pl[i]->B.transpose() * s.P[i]);
    s.iterations = it;
    if (change < opt.tolerance) break;
    if (it == opt.max_iterations) {
      throw std::runtime_error("Nash game: no convergence in " + std::to_string(it) +
                               " Lyapunov iterations (last relative change " + fmt(change) + ")");
    }
  }
  s.A_closed = A - p0.B * s.K[0] - p1.B * s.K[1];
  for (size_t i = 0; i < 2; ++i) {
    const size_t j = 1 - i;
    const Eigen::MatrixXd Si = pl[i]->B * pl[i]->R_own.llt().solve(pl[i]->B.transpose());
    const Eigen::MatrixXd res = s.A_closed.transpose() * s.P[i] + s.P[i] * s.A_closed + pl[i]->Q +
                                s.P[i] * Si * s.P[i] + s.K[j].transpose() * Rx[i] * s.K[j];
    s.residual[i] = rel(res, pl[i]->Q + s.P[i] * Si * s.P[i]);
    if (!(s.residual[i] < 1e-8)) {
      throw std::runtime_error("Nash game: residual of " + pl[i]->name + "'s Riccati equation " +
                               fmt(s.residual[i]) + " too large");
    }
  }
  const double abscissa = spectral_abscissa(s.A_closed);
  if (!(abscissa < 0.0))
    throw std::runtime_error("Nash game: closed loop not stable (max Re lambda " + fmt(abscissa) + ")");
  return s;
}

}  // namespace vmsim::control
