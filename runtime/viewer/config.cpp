#include "runtime/viewer/config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "generated/arm_controller/arm_controller_signals.h"
#include "generated/plant/plant_signals.h"
#include "runtime/core/config_node.h"

namespace vmsim::viewer {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kBar = 1e-5;
constexpr double kLpm = 60000.0;  // m^3/s -> L/min

}  // namespace

ViewerConfig default_config() {
  ViewerConfig c;
  c.plots.push_back(
      {"Chassis roll and pitch",
       "deg",
       {{"chassis.roll_rad", "roll", kDeg, false}, {"chassis.pitch_rad", "pitch", kDeg, false}}});
  PlotSpec qd{"Joint velocities (dashed: desired)", "deg/s", {}};
  PlotSpec p{"Actuator pressures (A solid, B dashed)", "bar", {{"hyd.p_supply_pa", "supply", kBar, false}}};
  PlotSpec q{"Actuator flows into A", "L/min", {{"hyd.pump_flow_m3ps", "pump", kLpm, false}}};
  // the joints as the JointState topic names them (the plant's), and the arm controller's desired rates
  const auto& joints = gen::plant::signals::index::joint;
  for (size_t j = 0; j < std::size(joints); ++j) {
    const std::string s(joints[j]);
    qd.series.push_back({"joint." + s + ".velocity_radps", s, kDeg, false});
    qd.series.push_back(
        {std::string(gen::arm_controller::signals::out::rate_ref_radps[j]), s + " des", kDeg, true});
    p.series.push_back({"hyd." + s + ".p_a_pa", s + " A", kBar, false});
    p.series.push_back({"hyd." + s + ".p_b_pa", s + " B", kBar, true});
    q.series.push_back({"hyd." + s + ".q_a_m3ps", s, kLpm, false});
  }
  c.plots.push_back(std::move(qd));
  c.plots.push_back(std::move(p));
  c.plots.push_back(std::move(q));
  c.plots.push_back({"Tracking errors",
                     "m",
                     {{"err.vehicle_lateral_m", "vehicle lateral", 1.0, false},
                      {"err.ee_lateral_m", "end effector lateral", 1.0, false},
                      {"err.ee_lateral_preview_m", "end effector, preview", 1.0, true},
                      {"view.tool_error_m", "end effector |tip - ref|", 1.0, false}}});
  return c;
}

std::string automation_mode_text(const SceneSpec& scene, bool present, double value) {
  if (!present) return "";
  if (!std::isfinite(value)) return "invalid";
  const double k = std::round(value);
  if (k >= 0 && k < static_cast<double>(scene.automation_mode_labels.size()) && std::abs(value - k) < 1e-6)
    return scene.automation_mode_labels[static_cast<std::size_t>(k)];
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

namespace {

ViewerConfig from_node(const ConfigNode& root) {
  ViewerConfig c = default_config();
  c.window_s = root.number("window_s", 1.0, 600.0, "s", c.window_s);
  c.history_s = root.number("history_s", c.window_s, 3600.0, "s", std::max(c.history_s, c.window_s));
  if (auto plots = root.get("plots")) {
    c.plots.clear();
    for (const ConfigNode& pn : plots->items()) {
      PlotSpec p{pn.string("title"), pn.string("unit", std::string()), {}};
      for (const ConfigNode& sn : pn.at("series").items()) {
        SeriesSpec s;
        s.signal = sn.string("signal");
        s.label = sn.string("label", s.signal);
        s.scale = sn.number("scale", -1e12, 1e12, "", 1.0);
        s.dashed = sn.boolean("dashed", false);
        sn.done();
        p.series.push_back(std::move(s));
      }
      pn.done();
      c.plots.push_back(std::move(p));
    }
  }
  if (auto sn = root.get("scene")) {
    SceneSpec& s = c.scene;
    struct Key {
      const char* key;
      std::string SceneSpec::*member;
    };
    static constexpr Key kKeys[] = {{"road_vehicle_lateral", &SceneSpec::road_vehicle_lateral},
                                    {"road_kappa", &SceneSpec::road_kappa},
                                    {"road_s", &SceneSpec::road_s},
                                    {"road_heading_error", &SceneSpec::road_heading_error},
                                    {"vehicle_ref_lateral", &SceneSpec::vehicle_ref_lateral},
                                    {"tool_lateral", &SceneSpec::tool_lateral},
                                    {"tool_ref_lateral", &SceneSpec::tool_ref_lateral},

                                    {"vehicle_ref_x", &SceneSpec::vehicle_ref_x},
                                    {"vehicle_ref_y", &SceneSpec::vehicle_ref_y},
                                    {"tool_ref_x", &SceneSpec::tool_ref_x},
                                    {"tool_ref_y", &SceneSpec::tool_ref_y},
                                    {"tool_ref_z", &SceneSpec::tool_ref_z},
                                    {"obstacle_x", &SceneSpec::obstacle_x},
                                    {"obstacle_y", &SceneSpec::obstacle_y},
                                    {"obstacle_radius", &SceneSpec::obstacle_radius},
                                    {"automation_mode", &SceneSpec::automation_mode}};
    for (const Key& k : kKeys) s.*k.member = sn->string(k.key, s.*k.member);
    if (auto labels = sn->get("automation_mode_labels")) {
      s.automation_mode_labels.clear();
      for (const ConfigNode& l : labels->items()) s.automation_mode_labels.push_back(l.as_string());
    }
    s.ref_point_behind_cog_m =
        sn->number("ref_point_behind_cog_m", -20.0, 20.0, "m", s.ref_point_behind_cog_m);
    sn->done();
  }
  root.done();
  return c;
}

}  // namespace

ViewerConfig load_config(const std::string& path) { return from_node(ConfigNode::parse_file(path)); }

ViewerConfig parse_config(const std::string& text, const std::string& name) {
  return from_node(ConfigNode::parse_string(text, name));
}

}  // namespace vmsim::viewer
