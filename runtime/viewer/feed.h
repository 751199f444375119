#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/dds/domain.h"
#include "runtime/viewer/config.h"
#include "runtime/viewer/geometry.h"
#include "runtime/viewer/viewer_model.h"

/// The viewer's DDS subscriptions (docs/dds.md): joint states, odometry, hydraulics, status,
/// signals, references and the description. Polled from the render thread: no threads, no locks.
namespace vmsim::viewer {

/// Names the feed gives the values it receives (docs/viewer.md, "Signals"):
///   chassis.{x,y,z}_W_m, chassis.{roll,pitch,yaw}_rad, chassis.vx_B_mps   (rt/odom)
///   joint.<name>.position_rad, joint.<name>.velocity_radps, joint.<name>.effort_Nm (rt/joint_states)
///   hyd.p_supply_pa, hyd.pump_flow_m3ps, hyd.<actuator>.{p_a_pa,p_b_pa,q_a_m3ps,q_b_m3ps,valve}
///   status.real_time_factor, status.overruns                                (rt/vmsim/status)
///   every name of rt/vmsim/signals and rt/vmsim/references as the description lists it.
class DdsFeed {
 public:
  /// Creates the participant and readers; throws std::runtime_error naming what failed.
  explicit DdsFeed(const dds::DomainOptions& options);
  ~DdsFeed();
  DdsFeed(const DdsFeed&) = delete;
  DdsFeed& operator=(const DdsFeed&) = delete;

  /// Takes every waiting sample into the model (and description parameters into the geometry).
  /// wall_s: the caller's wall clock. Returns the number of samples taken.
  int poll(ViewerModel& model, Geometry& geometry, double wall_s);
  /// The ViewerModel stream of rt/odom (one sample per plant publication: the data rate).
  static constexpr int kOdometryStream = 0;
  /// Samples rejected (a Signals_ sample whose layout matches no description, non-finite values).
  std::uint64_t rejected() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vmsim::viewer
