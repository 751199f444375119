#include "runtime/viewer/geometry.h"

#include <cmath>

#include "generated/plant/plant.h"
#include "generated/plant/plant_signals.h"

namespace vmsim::viewer {

Geometry Geometry::plant_defaults() {
  const gen::plant::Params P{};
  return {P.wheelbase_m,   P.cog_to_front_axle_m,           P.cog_height_m, P.track_front_m, P.track_rear_m,
          P.tire_radius_m, kinematics::ArmGeometry::plant()};
}

bool Geometry::set_parameter(std::string_view name, double value) {
  struct Field {
    std::string_view name;
    double Geometry::*member;
  };
  namespace param = gen::plant::signals::param;
  static constexpr Field kFields[] = {{param::wheelbase_m, &Geometry::wheelbase_m},
                                      {param::cog_to_front_axle_m, &Geometry::cog_to_front_axle_m},
                                      {param::cog_height_m, &Geometry::cog_height_m},
                                      {param::track_front_m, &Geometry::track_front_m},
                                      {param::track_rear_m, &Geometry::track_rear_m},
                                      {param::tire_radius_m, &Geometry::tire_radius_m}};
  if (!std::isfinite(value)) return false;
  for (const Field& f : kFields) {
    if (name == f.name) {
      this->*f.member = value;
      return true;
    }
  }
  return arm.set_parameter(name, value);
}

}  // namespace vmsim::viewer
