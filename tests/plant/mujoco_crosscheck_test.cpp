// Rigid-body cross-check of the generated plant against MuJoCo (Debian's libmujoco-dev), an
// independent engine built here from the same geometry and inertias: the 14 x 14 mass matrix of
// chassis, axles and arm, the bias forces (gravity and velocity products) and the wrench at the
// slew bearing on a moving base, at 100 random configurations, velocities and accelerations.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "plant/plant.h"

namespace vmsim::test {
namespace {

namespace pl = gen::plant;
constexpr int kDof = pl::kNumDof;

// The same tree as codegen_in/plant and codegen_in/vehicle, written as MJCF from the parameters.
std::string mjcf(const pl::Params& P) {
  const double lr = P.wheelbase_m - P.cog_to_front_axle_m;
  const double m_arm = P.slew_mass_kg + P.boom_mass_kg + P.arm_mass_kg + P.tool_mass_kg;
  auto tire_static = [&](bool front) {
    const double sprung =
        front ? P.chassis_mass_kg * lr / P.wheelbase_m + m_arm * (lr + P.slew_bearing_x_m) / P.wheelbase_m
              : P.chassis_mass_kg * P.cog_to_front_axle_m / P.wheelbase_m +
                    m_arm * (P.cog_to_front_axle_m - P.slew_bearing_x_m) / P.wheelbase_m;
    return (sprung + (front ? P.front_axle_mass_kg : P.rear_axle_mass_kg)) * P.gravity_mps2 / 2;
  };
  std::ostringstream x;
  x.precision(17);
  auto axle = [&](const char* name, double x_a, double h_rc, double mass, bool front) {
    const double r_design = P.tire_radius_m - tire_static(front) / P.tire_vertical_stiffness_npm;
    x << "<body name='" << name << "' pos='" << x_a << " 0 " << h_rc - P.cog_height_m << "'>"
      << "<joint name='" << name << "_heave' type='slide' axis='0 0 1'/>"
      << "<joint name='" << name << "_roll' type='hinge' axis='1 0 0'/>"
      << "<inertial pos='0 0 " << r_design - h_rc << "' mass='" << mass << "' diaginertia='"
      << P.axle_ixx_kgm2 << " " << P.axle_iyy_kgm2 << " " << P.axle_izz_kgm2 << "'/></body>";
  };
  x << "<mujoco><option gravity='0 0 " << -P.gravity_mps2 << "' timestep='0.0005'/><worldbody>"
    << "<body name='chassis'><freejoint/><inertial pos='0 0 0' mass='" << P.chassis_mass_kg
    << "' diaginertia='" << P.chassis_ixx_kgm2 << " " << P.chassis_iyy_kgm2 << " " << P.chassis_izz_kgm2
    << "'/>";
  axle("front_axle", P.cog_to_front_axle_m, P.roll_centre_height_front_m, P.front_axle_mass_kg, true);
  axle("rear_axle", -lr, P.roll_centre_height_rear_m, P.rear_axle_mass_kg, false);
  const double ax = P.segment_axial_inertia_kgm2;
  x << "<body name='slew' pos='" << P.slew_bearing_x_m << " " << P.slew_bearing_y_m << " "
    << P.slew_bearing_z_m << "'>"
    << "<joint name='slew' type='hinge' axis='0 0 1'/><inertial pos='0 0 " << P.slew_com_height_m
    << "' mass='" << P.slew_mass_kg << "' diaginertia='" << P.slew_ixx_kgm2 << " " << P.slew_ixx_kgm2 << " "
    << P.slew_izz_kgm2 << "'/>"
    << "<body name='boom' pos='" << P.boom_pivot_radius_m << " 0 " << P.boom_pivot_height_m << "'>"
    << "<joint name='boom' type='hinge' axis='0 -1 0'/><inertial pos='" << P.boom_com_m << " 0 0' mass='"
    << P.boom_mass_kg << "' diaginertia='" << ax << " " << P.boom_inertia_kgm2 << " " << P.boom_inertia_kgm2
    << "'/>"
    << "<body name='arm' pos='" << P.boom_length_m << " 0 0'>"
    << "<joint name='arm' type='hinge' axis='0 -1 0'/><inertial pos='" << P.arm_com_m << " 0 0' mass='"
    << P.arm_mass_kg << "' diaginertia='" << ax << " " << P.arm_inertia_kgm2 << " " << P.arm_inertia_kgm2
    << "'/>"
    << "<body name='tool' pos='" << P.arm_length_m << " 0 0'>"
    << "<joint name='tool' type='hinge' axis='0 -1 0'/><inertial pos='" << P.tool_com_m << " 0 0' mass='"
    << P.tool_mass_kg << "' diaginertia='" << P.tool_inertia_kgm2 << " " << P.tool_inertia_kgm2 << " "
    << P.tool_inertia_kgm2 << "'/></body></body></body></body></body></worldbody></mujoco>";
  return x.str();
}

struct Sample {
  pl::States x;
  std::array<double, kDof> ud;
};

Eigen::Matrix3d rot_zyx(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

class MujocoCrossCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    pl::Model m;
    pl::initialize(m);
    P_ = m.P;
    const std::string xml = mjcf(P_);
    path_ = ::testing::TempDir() + "vmsim_plant_crosscheck.xml";
    FILE* f = std::fopen(path_.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(xml.c_str(), f);
    std::fclose(f);
    char err[1000] = "";
    model_ = mj_loadXML(path_.c_str(), nullptr, err, sizeof err);
    ASSERT_NE(model_, nullptr) << "MuJoCo could not load the generated MJCF: " << err;
    data_ = mj_makeData(model_);
    ASSERT_EQ(model_->nv, kDof);
    ASSERT_EQ(model_->nq, kDof + 1);
  }
  void TearDown() override {
    if (data_) mj_deleteData(data_);
    if (model_) mj_deleteModel(model_);
    if (!HasFailure()) std::remove(path_.c_str());
  }

  // Our generalised velocities u = [w_B; v_B; joints] -> MuJoCo's [v_W; w_B; joints]: u_mj = T u.
  Eigen::MatrixXd T(const Eigen::Matrix3d& R) const {
    Eigen::MatrixXd t = Eigen::MatrixXd::Zero(kDof, kDof);
    t.block<3, 3>(0, 3) = R;
    t.block<3, 3>(3, 0) = Eigen::Matrix3d::Identity();
    t.block(6, 6, kDof - 6, kDof - 6).setIdentity();
    return t;
  }

  void load(const pl::States& x, const double* u_ours) {
    const Eigen::Quaterniond q(rot_zyx(x.yaw_rad, x.pitch_rad, x.roll_rad));
    double* qp = data_->qpos;
    qp[0] = x.x_W_m, qp[1] = x.y_W_m, qp[2] = x.z_W_m;
    qp[3] = q.w(), qp[4] = q.x(), qp[5] = q.y(), qp[6] = q.z();
    const double joints[] = {x.front_axle_heave_m, x.front_axle_roll_rad, x.rear_axle_heave_m,
                             x.rear_axle_roll_rad, x.joint_slew_rad,      x.joint_boom_rad,
                             x.joint_arm_rad,      x.joint_tool_rad};
    for (int i = 0; i < 8; ++i) qp[7 + i] = joints[i];
    Eigen::Map<const Eigen::VectorXd> u(u_ours, kDof);
    Eigen::Map<Eigen::VectorXd>(data_->qvel, kDof) = T(rot_zyx(x.yaw_rad, x.pitch_rad, x.roll_rad)) * u;
  }

  pl::Params P_;
  std::string path_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

// Our generalised velocities, in the order of the mechanics (= the order of the tree's bodies).
std::array<double*, kDof> u_fields(pl::States& x) {
  return {&x.wx_B_radps,
          &x.wy_B_radps,
          &x.wz_B_radps,
          &x.vx_B_mps,
          &x.vy_B_mps,
          &x.vz_B_mps,
          &x.front_axle_heave_rate_mps,
          &x.front_axle_roll_rate_radps,
          &x.rear_axle_heave_rate_mps,
          &x.rear_axle_roll_rate_radps,
          &x.joint_slew_rate_radps,
          &x.joint_boom_rate_radps,
          &x.joint_arm_rate_radps,
          &x.joint_tool_rate_radps};
}

TEST_F(MujocoCrossCheck, MassMatrixBiasAndSlewWrenchAgreeAt100RandomStates) {
  std::mt19937 rng(20261214);  // fixed seed: repeatable
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  double worst_M = 0, worst_C = 0, worst_W = 0;
  for (int n = 0; n < 100; ++n) {
    pl::Model m;
    pl::initialize(m);
    pl::States& x = m.X;
    x.x_W_m = uni(-50, 50), x.y_W_m = uni(-50, 50), x.z_W_m = uni(0.5, 2.0);
    x.yaw_rad = uni(-3, 3), x.pitch_rad = uni(-0.5, 0.5), x.roll_rad = uni(-0.5, 0.5);
    x.front_axle_heave_m = uni(-0.08, 0.08), x.rear_axle_heave_m = uni(-0.08, 0.08);
    x.front_axle_roll_rad = uni(-0.15, 0.15), x.rear_axle_roll_rad = uni(-0.15, 0.15);
    x.joint_slew_rad = uni(P_.slew_min_rad, P_.slew_max_rad),
    x.joint_boom_rad = uni(P_.boom_min_rad, P_.boom_max_rad);
    x.joint_arm_rad = uni(P_.arm_min_rad, P_.arm_max_rad),
    x.joint_tool_rad = uni(P_.tool_min_rad, P_.tool_max_rad);
    auto uf = u_fields(x);
    std::array<double, kDof> u{}, ud{};
    for (int i = 0; i < kDof; ++i) {
      const double scale =
          (i >= 3 && i < 6) ? 5.0 : 0.6;  // m/s for the chassis translation, else rad/s or m/s
      u[static_cast<size_t>(i)] = *uf[static_cast<size_t>(i)] = uni(-scale, scale);
      ud[static_cast<size_t>(i)] = uni(-2.0, 2.0);
    }
    const double* X = reinterpret_cast<const double*>(&m.X);
    const double* U = reinterpret_cast<const double*>(&m.U);
    const double* Pp = reinterpret_cast<const double*>(&m.P);
    Eigen::Matrix<double, kDof, kDof, Eigen::RowMajor> M_ours;
    Eigen::Matrix<double, kDof, 1> C_ours;
    pl::mass_matrix_raw(0.0, X, U, Pp, M_ours.data());
    pl::rigid_bias_raw(0.0, X, U, Pp, C_ours.data());
    std::array<double, 6> w_ours{};
    pl::slew_wrench_raw(0.0, X, U, Pp, ud.data(), w_ours.data());

    // MuJoCo
    load(x, u.data());
    mj_forward(model_, data_);
    Eigen::Matrix<double, kDof, kDof, Eigen::RowMajor> M_mj;
    mj_fullM(model_, M_mj.data(), data_->qM);
    Eigen::Map<Eigen::Matrix<double, kDof, 1>> C_mj(data_->qfrc_bias);
    const Eigen::Matrix3d R = rot_zyx(x.yaw_rad, x.pitch_rad, x.roll_rad);
    const Eigen::MatrixXd Tm = T(R);
    const Eigen::Vector3d w_B(u[0], u[1], u[2]), v_B(u[3], u[4], u[5]);
    Eigen::VectorXd wdot = Eigen::VectorXd::Zero(kDof);  // d/dt of T, times u
    wdot.segment<3>(0) = R * w_B.cross(v_B);
    const Eigen::MatrixXd M_expect = Tm.transpose() * M_mj * Tm;
    const Eigen::VectorXd C_expect = Tm.transpose() * (M_mj * wdot + C_mj);

    // slew wrench: MuJoCo's cfrc_int of the slew body (com-based, world axes) at the same accelerations
    Eigen::Map<const Eigen::VectorXd> udv(ud.data(), kDof);
    Eigen::Map<Eigen::VectorXd>(data_->qacc, kDof) = Tm * udv + wdot;
    mj_inverse(model_, data_);
    mj_rnePostConstraint(model_, data_);
    const int slew = mj_name2id(model_, mjOBJ_BODY, "slew");
    const Eigen::Map<const Eigen::Vector3d> n_c(data_->cfrc_int + 6 * slew),
        f_c(data_->cfrc_int + 6 * slew + 3);
    const Eigen::Map<const Eigen::Vector3d> c(data_->subtree_com + 3 * model_->body_rootid[slew]);
    const Eigen::Map<const Eigen::Vector3d> p_slew(data_->xpos + 3 * slew);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_slew(data_->xmat + 9 * slew);
    const Eigen::Vector3d n_at_slew = n_c + (c - p_slew).cross(f_c);
    Eigen::Matrix<double, 6, 1> w_expect;
    w_expect << R_slew.transpose() * n_at_slew, R_slew.transpose() * f_c;
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> w_got(w_ours.data());

    const double eM = (M_ours - M_expect).norm() / M_expect.norm();
    const double eC = (C_ours - C_expect).norm() / C_expect.norm();
    const double eW = (w_got - w_expect).norm() / w_expect.norm();
    worst_M = std::max(worst_M, eM), worst_C = std::max(worst_C, eC), worst_W = std::max(worst_W, eW);
    ASSERT_LT(eM, 1e-6) << "sample " << n << "\nours:\n" << M_ours << "\nMuJoCo:\n" << M_expect;
    ASSERT_LT(eC, 1e-6) << "sample " << n << "\nours: " << C_ours.transpose()
                        << "\nMuJoCo: " << C_expect.transpose();
    ASSERT_LT(eW, 1e-6) << "sample " << n << "\nours: " << w_got.transpose()
                        << "\nMuJoCo: " << w_expect.transpose();
  }
  std::printf(
      "MuJoCo %d cross-check over 100 random states: worst relative error M %.2e, bias %.2e, slew wrench "
      "%.2e\n",
      mj_version(), worst_M, worst_C, worst_W);
}

}  // namespace
}  // namespace vmsim::test
