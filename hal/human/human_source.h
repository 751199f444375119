#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "hal/operator.h"

/// The simulated human operator: an LQ optimal controller of the end effector's lateral task
/// (shared-control.md §1, §5), with the options that make it less ideal. It is an
/// hal::OperatorSource like a joystick: its output is joystick deflection into the same arm
/// controller (velocity IK) the real joystick drives, so swapping it for a device changes nothing
/// else.
namespace vmsim::hal {

class HumanSource final : public OperatorSource {
 public:
  /// Which automation the human plays against (its gain is its Nash best response to that one).
  enum Partner : int { kNone = 0, kNonCooperative = 1, kCooperative = 2 };

  struct Config {
    /// Feedback gains u_h = -K x per partner, x = [e1, e_psi, delta~, z] (shared-control.md §1.3);
    /// for kNone only the end-effector error is fed back (K[0] on e_E, the rest unused).
    std::array<std::array<double, 4>, 3> gains{};
    double ee_ahead_m = 3.0;           ///< [m] x_m0 of the linear model (z = e_E - e1 - x_m0 e_psi)
    double period_s = 0.01;            ///< [s] poll period (the operator rate)
    double delay_s = 0.0;              ///< [s] reaction delay: acts on what it saw this long ago
    double lag_s = 0.0;                ///< [s] neuromuscular first-order lag T_N (0: none)
    double motor_noise_mps = 0.0;      ///< [m/s] std of white noise added to the commanded velocity
    double observation_noise_m = 0.0;  ///< [m] std of white noise on the observed end-effector error
    double max_speed_mps = 0.25;       ///< [m/s] largest lateral end-effector speed it commands
    double reach_speed_mps = 0.3;      ///< [m/s] reach speed of a full stick (the scenario's axis gain)
    int reach_axis = 0;                ///< joystick axis of the reach (hal/operator.h convention)
    double axis_max = 1.0;             ///< [1] joystick saturation
    double dead_band = 0.0;            ///< [1] deflections below this give nothing
    double reach_min_m = 0.0;          ///< [m] it keeps the tool's reach in [reach_min, reach_max]
    double reach_max_m = 1e9;
    std::uint64_t seed = 0;
  };
  /// Indices into the observed signals (observed_signals() gives the names).
  enum Obs : int { kActive, kE1, kEpsi, kDelta, kEE, kSlew, kReach, kDesign, kNumObs };

  explicit HumanSource(const Config& config);

  std::string_view name() const noexcept override { return "human"; }
  bool open() override;
  const SourceStatus& poll(double now_s, OperatorInputs& out) noexcept override;
  const SourceStatus& status() const noexcept override { return status_; }
  ChannelSet channels() const noexcept override;
  std::vector<std::string> observed_signals() const override;
  void observe(const double* values) noexcept override;
  /// The delay line, the lag filter and the noise generators.
  bool save(StateWriter& w) const override;
  void restore(StateReader& r) override;

  /// The end-effector lateral velocity it commanded last [m/s] (before the joystick mapping).
  double last_command_mps() const noexcept { return u_lag_; }

 private:
  Config cfg_;
  SourceStatus status_;
  std::array<double, kNumObs> obs_{};
  std::vector<std::array<double, 5>> fifo_;  // [active, e1, e_psi, delta~, e_E], delay ring
  size_t head_ = 0;
  size_t filled_ = 0;
  double u_lag_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace vmsim::hal
