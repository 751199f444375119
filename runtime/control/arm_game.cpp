#include "runtime/control/arm_game.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vmsim::control {

Eigen::Matrix4d ArmGameModel::A() const {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a(0, 1) = speed_mps;
  a(1, 2) = speed_mps / wheelbase_m;
  return a;
}

Eigen::Vector4d ArmGameModel::B_automation() const { return Eigen::Vector4d(0, 0, 1, 0); }
Eigen::Vector4d ArmGameModel::B_human() const { return Eigen::Vector4d(0, 0, 0, 1); }
Eigen::RowVector4d ArmGameModel::c_ee() const { return Eigen::RowVector4d(1, ee_ahead_m, 0, 1); }

namespace {
Eigen::MatrixXd scalar(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }
}  // namespace

LqPlayer human_player(const ArmGameModel& m, const HumanWeights& w) {
  const Eigen::RowVector4d c = m.c_ee();
  return {"human", m.B_human(), w.q_ee * c.transpose() * c, scalar(w.r_hh), scalar(w.r_ha)};
}

LqPlayer automation_player(const ArmGameModel& m, const AutomationWeights& w) {
  const Eigen::RowVector4d c = m.c_ee();
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(4, 4);
  Q.diagonal() << w.q_v, w.q_psi, w.q_delta, 0.0;
  Q += w.q_ee * c.transpose() * c;
  return {"automation", m.B_automation(), Q, scalar(w.r_aa), scalar(w.r_ah)};
}

ArmGameGains solve_arm_game(const ArmGameModel& m, const HumanWeights& h, const AutomationWeights& a) {
  const NashSolution s = solve_feedback_nash(m.A(), automation_player(m, a), human_player(m, h));
  ArmGameGains g;
  g.K_automation = s.K[0];
  g.K_human = s.K[1];
  g.spectral_abscissa = spectral_abscissa(s.A_closed);
  g.residual = std::max(s.residual[0], s.residual[1]);
  g.iterations = s.iterations;
  return g;
}

Eigen::RowVector4d human_best_response(const ArmGameModel& m, const HumanWeights& h,
                                       const Eigen::RowVector4d& K_automation) {
  const Eigen::Matrix4d A_cl = m.A() - m.B_automation() * K_automation;
  const LqPlayer p = human_player(m, h);
  // The cross weight r_ha on the automation's input u_a = -K_a x becomes a state weight.
  const Eigen::MatrixXd Q = p.Q + h.r_ha * K_automation.transpose() * K_automation;
  const Eigen::MatrixXd K = lqr_gain(A_cl, p.B, Q, p.R_own);
  const Eigen::Matrix4d A_all = A_cl - m.B_human() * K;
  if (spectral_abscissa(A_all) >= 0.0) {
    std::ostringstream os;
    os << "the human's best response does not stabilise the loop (spectral abscissa "
       << spectral_abscissa(A_all) << ")";
    throw std::runtime_error(os.str());
  }
  return K;
}

double human_arm_only_gain(const HumanWeights& h) { return std::sqrt(h.q_ee / h.r_hh); }

}  // namespace vmsim::control
