// The rig config loader: YAML (yaml-cpp) to RigConfig, strict, with FILE:LINE:COLUMN messages.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "hal/rig/rig.h"

namespace vmsim::hal {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Ctx {
  std::string origin;
  std::string base_dir;
};

[[noreturn]] void fail(const Ctx& ctx, const YAML::Node& n, const std::string& key, const std::string& what) {
  std::ostringstream os;
  os << ctx.origin;
  if (n.IsDefined() && n.Mark().line >= 0) os << ":" << n.Mark().line + 1 << ":" << n.Mark().column + 1;
  os << ": " << key << ": " << what;
  throw std::runtime_error(os.str());
}

std::string show(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

/// Reads one YAML mapping; every key must be read, else finish() reports the unknown ones.
class MapReader {
 public:
  MapReader(const Ctx& ctx, const YAML::Node& node, std::string where)
      : ctx_(ctx), node_(node), where_(std::move(where)) {
    if (!node_.IsMap()) fail(ctx_, node_, where_, "expected a mapping, got " + show(node_));
  }
  std::string key(const std::string& k) const { return where_.empty() ? k : where_ + "." + k; }
  YAML::Node get(const std::string& k) {
    used_.insert(k);
    return node_[k];
  }
  bool has(const std::string& k) const { return node_[k].IsDefined() && !node_[k].IsNull(); }

  std::string string(const std::string& k, const std::string& def, bool required = false) {
    const YAML::Node n = get(k);
    if (!n.IsDefined() || n.IsNull()) {
      if (required) fail(ctx_, node_, key(k), "missing (required)");
      return def;
    }
    if (!n.IsScalar() || n.Scalar().empty())
      fail(ctx_, n, key(k), "expected a non-empty string, got " + show(n));
    return n.Scalar();
  }
  double number(const std::string& k, double def, double lo, double hi, bool required = false) {
    const YAML::Node n = get(k);
    if (!n.IsDefined() || n.IsNull()) {
      if (required) fail(ctx_, node_, key(k), "missing (required)");
      return def;
    }
    char* end = nullptr;
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v))
      fail(ctx_, n, key(k), show(n) + " is not a finite number");
    if (v < lo || v > hi) {
      std::ostringstream os;
      os << show(n) << " is outside [" << lo << ", " << hi << "]";
      fail(ctx_, n, key(k), os.str());
    }
    return v;
  }
  long integer(const std::string& k, long def, long lo, long hi, bool required = false) {
    const YAML::Node n = get(k);
    if (!n.IsDefined() || n.IsNull()) {
      if (required) fail(ctx_, node_, key(k), "missing (required)");
      return def;
    }
    char* end = nullptr;
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    const long v = std::strtol(s.c_str(), &end, 0);  // 0x046d works
    if (s.empty() || *end != '\0') fail(ctx_, n, key(k), show(n) + " is not an integer");
    if (v < lo || v > hi)
      fail(ctx_, n, key(k), show(n) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  bool boolean(const std::string& k, bool def) {
    const YAML::Node n = get(k);
    if (!n.IsDefined() || n.IsNull()) return def;
    if (n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false")) return n.Scalar() == "true";
    fail(ctx_, n, key(k), show(n) + " is not true or false");
  }
  YAML::Node list(const std::string& k, bool required = false) {
    const YAML::Node n = get(k);
    if (!n.IsDefined() || n.IsNull()) {
      if (required) fail(ctx_, node_, key(k), "missing (required)");
      return YAML::Node(YAML::NodeType::Sequence);
    }
    if (!n.IsSequence()) fail(ctx_, n, key(k), "expected a list, got " + show(n));
    return n;
  }
  void finish() const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (!used_.count(k)) fail(ctx_, kv.first, key(k), "unknown key");
    }
  }
  const YAML::Node& node() const { return node_; }
  const Ctx& ctx() const { return ctx_; }

 private:
  const Ctx& ctx_;
  YAML::Node node_;
  std::string where_;
  std::set<std::string> used_;
};

Channel parse_channel(MapReader& r, const std::string& k) {
  const YAML::Node n = r.get(k);
  if (!n.IsDefined() || n.IsNull())
    fail(r.ctx(), r.node(), r.key(k), "missing (required): the channel to drive");
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "steering_wheel_angle" || s == "steering") return Channel::steering_wheel_angle;
  if (s == "throttle") return Channel::throttle;
  if (s == "brake") return Channel::brake;
  if (s == "clutch") return Channel::clutch;
  if (s.size() == 5 && s.rfind("axis", 0) == 0 && s[4] >= '0' && s[4] <= '7')
    return static_cast<Channel>(static_cast<int>(Channel::axis0) + (s[4] - '0'));
  fail(r.ctx(), n, r.key(k),
       show(n) + " is not a channel (steering_wheel_angle, throttle, brake, clutch, axis0..axis7)");
}

// The mapping keys shared by every backend. Calibration defaults are NaN for evdev ("from the
// device") and the given values for CAN.
AxisMapping read_axis_mapping(MapReader& r, double def_min, double def_center, double def_max,
                              double def_dz) {
  AxisMapping m;
  m.target = parse_channel(r, "to");
  const bool pedal =
      m.target == Channel::throttle || m.target == Channel::brake || m.target == Channel::clutch;
  m.unipolar = r.boolean("unipolar", pedal);
  m.invert = r.boolean("invert", false);
  constexpr double big = 1e12;
  m.min = r.number("min", def_min, -big, big);
  m.center = r.number("center", def_center, -big, big);
  m.max = r.number("max", def_max, -big, big);
  m.dead_zone = r.number("dead_zone", def_dz, 0.0, 0.95);
  m.filter_tau_s = r.number("filter_tau_s", 0.0, 0.0, 10.0);
  if (m.target == Channel::steering_wheel_angle) {
    m.full_scale =
        r.number("full_scale_rad", 7.853981633974483, 0.01, 50.0);  // 900 deg lock to lock [A: G29]
  } else if (r.has("full_scale_rad")) {
    fail(r.ctx(), r.node()["full_scale_rad"], r.key("full_scale_rad"),
         "only for the steering_wheel_angle channel");
  }
  // Calibration order, where known now (NaN: from the device at open).
  if (!std::isnan(m.min) && !std::isnan(m.max) && !(m.min < m.max))
    fail(r.ctx(), r.node(), r.key("min"), "min must be below max");
  if (!m.unipolar && !std::isnan(m.center) && !std::isnan(m.min) && !std::isnan(m.max) &&
      !(m.min < m.center && m.center < m.max))
    fail(r.ctx(), r.node(), r.key("center"), "center must lie strictly between min and max");
  return m;
}

ButtonMapping read_button_mapping(MapReader& r) {
  ButtonMapping b;
  b.bit = static_cast<int>(r.integer("bit", 0, 0, 31, true));
  b.invert = r.boolean("invert", false);
  return b;
}

evdev::EvdevSourceConfig read_evdev(MapReader& r, const std::string& name) {
  evdev::EvdevSourceConfig c;
  c.name = name;
  {
    MapReader d(r.ctx(), r.get("device"), r.key("device"));
    c.match.path = d.string("path", "");
    c.match.name = d.string("name", "");
    c.match.vendor = static_cast<int>(d.integer("vendor", -1, 0, 0xFFFF));
    c.match.product = static_cast<int>(d.integer("product", -1, 0, 0xFFFF));
    d.finish();
    if (c.match.path.empty() && c.match.name.empty() && c.match.vendor < 0 && c.match.product < 0)
      fail(r.ctx(), d.node(), r.key("device"), "give at least one of path, name, vendor, product");
  }
  c.grab = r.boolean("grab", false);
  c.timeout_s = r.number("timeout_s", 0.0, 0.0, 3600.0);
  c.reopen_interval_s = r.number("reopen_interval_s", 0.5, 0.01, 60.0);
  if (r.has("force_feedback")) {
    MapReader f(r.ctx(), r.get("force_feedback"), r.key("force_feedback"));
    c.ff.enabled = f.boolean("enabled", true);
    c.ff.gain = f.number("gain", 1.0, 0.0, 1.0);
    c.ff.invert = f.boolean("invert", false);
    c.ff.update_hz = f.number("update_hz", 500.0, 1.0, 2000.0);
    f.finish();
  } else {
    r.get("force_feedback");
  }
  std::set<int> abs_seen, key_seen;
  const YAML::Node axes = r.list("axes");
  for (std::size_t i = 0; i < axes.size(); ++i) {
    MapReader a(r.ctx(), axes[i], r.key("axes[" + std::to_string(i) + "]"));
    const std::string code = a.string("code", "", true);
    const int ev = evdev::event_code_from_name(EV_ABS, code);
    if (ev < 0)
      fail(r.ctx(), axes[i]["code"], a.key("code"),
           "'" + code + "' is not an absolute axis (ABS_X, ABS_RZ, ...)");
    if (!abs_seen.insert(ev).second)
      fail(r.ctx(), axes[i]["code"], a.key("code"), "'" + code + "' is mapped twice");
    c.mapping.axes.push_back({ev, read_axis_mapping(a, kNaN, kNaN, kNaN, kNaN)});
    a.finish();
  }
  const YAML::Node buttons = r.list("buttons");
  for (std::size_t i = 0; i < buttons.size(); ++i) {
    MapReader b(r.ctx(), buttons[i], r.key("buttons[" + std::to_string(i) + "]"));
    const std::string code = b.string("code", "", true);
    const int ev = evdev::event_code_from_name(EV_KEY, code);
    if (ev < 0)
      fail(r.ctx(), buttons[i]["code"], b.key("code"),
           "'" + code + "' is not a key or button (BTN_TRIGGER, ...)");
    if (!key_seen.insert(ev).second)
      fail(r.ctx(), buttons[i]["code"], b.key("code"), "'" + code + "' is mapped twice");
    c.mapping.buttons.push_back({ev, read_button_mapping(b)});
    b.finish();
  }
  return c;
}

can::CanSignal read_signal(MapReader& r, bool fd) {
  can::CanSignal s;
  s.extended = r.boolean("extended", false);
  s.id = static_cast<std::uint32_t>(r.integer("id", 0, 0, s.extended ? 0x1FFFFFFF : 0x7FF, true));
  s.field.start_bit = static_cast<int>(r.integer("start_bit", 0, 0, fd ? 511 : 63, true));
  s.field.length = static_cast<int>(r.integer("length", 16, 1, 64));
  const std::string order = r.string("byte_order", "little");
  if (order != "little" && order != "big")
    fail(r.ctx(), r.node()["byte_order"], r.key("byte_order"),
         "'" + order + "' is neither little (Intel) nor big (Motorola)");
  s.field.big_endian = order == "big";
  s.field.is_signed = r.boolean("signed", false);
  s.field.scale = r.number("scale", 1.0, -1e9, 1e9);
  s.field.offset = r.number("offset", 0.0, -1e12, 1e12);
  s.valid_min = r.number("valid_min", -1e300, -1e300, 1e300);
  s.valid_max = r.number("valid_max", 1e300, -1e300, 1e300);
  if (can::bytes_needed(s.field) > (fd ? 64 : 8))
    fail(r.ctx(), r.node(), r.key("start_bit"),
         "the signal does not fit a " + std::string(fd ? "64" : "8") + "-byte frame");
  return s;
}

can::CanSourceConfig read_can(MapReader& r, const std::string& name) {
  can::CanSourceConfig c;
  c.name = name;
  c.interface = r.string("interface", "", true);
  c.fd = r.boolean("fd", false);
  const std::string proto = r.string("protocol", "j1939_bjm");
  if (proto == "j1939_bjm") {
    c.protocol = can::Protocol::j1939_bjm;
  } else if (proto == "j1939_ejm") {
    c.protocol = can::Protocol::j1939_ejm;
  } else if (proto == "generic") {
    c.protocol = can::Protocol::generic;
  } else {
    fail(r.ctx(), r.node()["protocol"], r.key("protocol"),
         "'" + proto + "' is not j1939_bjm, j1939_ejm or generic");
  }
  c.timeout_s = r.number("timeout_s", 0.1, 0.001, 60.0);
  c.reopen_interval_s = r.number("reopen_interval_s", 0.5, 0.01, 60.0);
  const bool j1939 = c.protocol != can::Protocol::generic;
  if (j1939) {
    c.message = static_cast<int>(r.integer("message", 1, 1, 3));
    c.source_address = static_cast<int>(r.integer("source_address", -1, 0, 253));
  }
  const YAML::Node axes = r.list("axes");
  std::set<int> fields;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    MapReader a(r.ctx(), axes[i], r.key("axes[" + std::to_string(i) + "]"));
    int source = 0;
    if (j1939) {
      const std::string f = a.string("field", "", true);
      source = f == "x" ? 0 : f == "y" ? 1 : f == "theta" ? 2 : -1;
      if (source < 0 || (source == 2 && c.protocol == can::Protocol::j1939_bjm))
        fail(r.ctx(), axes[i]["field"], a.key("field"),
             "'" + f + "' is not a field of " +
                 (c.protocol == can::Protocol::j1939_bjm ? "BJM (x, y)" : "EJM (x, y, theta)"));
      if (!fields.insert(source).second)
        fail(r.ctx(), axes[i]["field"], a.key("field"), "'" + f + "' is mapped twice");
      c.mapping.axes.push_back({source, read_axis_mapping(a, -1.0, 0.0, 1.0, 0.0)});
    } else {
      c.axis_signals.push_back(read_signal(a, c.fd));
      source = static_cast<int>(c.axis_signals.size() - 1);
      // Generic signals need their calibration: a joystick's own units are unknown here.
      if (!a.has("min") || !a.has("max"))
        fail(r.ctx(), axes[i], a.key("min"),
             "a generic signal needs min and max (and center) in its physical units");
      c.mapping.axes.push_back({source, read_axis_mapping(a, kNaN, 0.0, kNaN, 0.0)});
    }
    a.finish();
  }
  const YAML::Node buttons = r.list("buttons");
  std::set<int> numbers;
  for (std::size_t i = 0; i < buttons.size(); ++i) {
    MapReader b(r.ctx(), buttons[i], r.key("buttons[" + std::to_string(i) + "]"));
    int source = 0;
    if (j1939) {
      if (c.protocol == can::Protocol::j1939_ejm)
        fail(r.ctx(), buttons[i], b.key("button"), "EJM messages carry no buttons");
      source = static_cast<int>(b.integer("button", 0, 1, 12, true));
      if (!numbers.insert(source).second)
        fail(r.ctx(), buttons[i]["button"], b.key("button"),
             "button " + std::to_string(source) + " is mapped twice");
    } else {
      c.button_signals.push_back(read_signal(b, c.fd));
      source = static_cast<int>(c.button_signals.size() - 1);
    }
    c.mapping.buttons.push_back({source, read_button_mapping(b)});
    b.finish();
  }
  if (c.mapping.axes.empty() && c.mapping.buttons.empty())
    fail(r.ctx(), r.node(), r.key("axes"), "the source maps no axis and no button");
  return c;
}

replay::ReplayConfig read_replay(MapReader& r, const std::string& name, const Ctx& ctx) {
  replay::ReplayConfig c;
  c.name = name;
  const std::string file = r.string("file", "", true);
  const std::filesystem::path p(file);
  c.path = p.is_absolute() ? file : (std::filesystem::path(ctx.base_dir) / p).string();
  c.loop = r.boolean("loop", false);
  c.interpolate = r.boolean("interpolate", true);
  c.start_at_s = r.number("start_at_s", -1e300, -1e12, 1e12);
  return c;
}

}  // namespace

RigConfig parse_rig_config(const std::string& yaml_text, const std::string& origin,
                           const std::string& base_dir) {
  Ctx ctx{origin, base_dir};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(origin + ":" + std::to_string(e.mark.line + 1) + ":" +
                             std::to_string(e.mark.column + 1) + ": YAML syntax: " + e.msg);
  }
  RigConfig rig;
  rig.path = origin;
  MapReader top(ctx, root, "");
  if (top.has("steering_feel")) {
    MapReader f(ctx, top.get("steering_feel"), "steering_feel");
    rig.steering_feel.stiffness_Nm_per_rad =
        f.number("stiffness_Nm_per_rad", rig.steering_feel.stiffness_Nm_per_rad, 0.0, 100.0);
    rig.steering_feel.damping_Nm_s_per_rad =
        f.number("damping_Nm_s_per_rad", rig.steering_feel.damping_Nm_s_per_rad, 0.0, 100.0);
    rig.steering_feel.device_max_torque_Nm =
        f.number("device_max_torque_Nm", rig.steering_feel.device_max_torque_Nm, 0.01, 100.0);
    rig.steering_feel.max_command = f.number("max_command", rig.steering_feel.max_command, 0.0, 1.0);
    f.finish();
  } else {
    top.get("steering_feel");
  }
  const YAML::Node sources = top.list("sources", true);
  if (sources.size() == 0) fail(ctx, sources, "sources", "the list is empty");
  std::set<std::string> names;
  std::uint32_t analog_used = 0, buttons_used = 0;
  std::vector<std::string> owner(64);
  for (std::size_t i = 0; i < sources.size(); ++i) {
    MapReader s(ctx, sources[i], "sources[" + std::to_string(i) + "]");
    const std::string name = s.string("name", "", true);
    if (!names.insert(name).second)
      fail(ctx, sources[i]["name"], s.key("name"), "'" + name + "' is used by two sources");
    const std::string type = s.string("type", "", true);
    SourceConfig cfg;
    if (type == "evdev") {
      cfg = read_evdev(s, name);
    } else if (type == "can") {
      cfg = read_can(s, name);
    } else if (type == "replay") {
      cfg = read_replay(s, name, ctx);
    } else {
      fail(ctx, sources[i]["type"], s.key("type"), "'" + type + "' is not evdev, can or replay");
    }
    s.finish();
    const SourceMapping* mapping = nullptr;
    if (const auto* e = std::get_if<evdev::EvdevSourceConfig>(&cfg)) mapping = &e->mapping;
    if (const auto* c = std::get_if<can::CanSourceConfig>(&cfg)) mapping = &c->mapping;
    if (mapping != nullptr) {
      for (std::size_t a = 0; a < mapping->axes.size(); ++a)
        for (std::size_t b = 0; b < a; ++b)
          if (mapping->axes[a].map.target == mapping->axes[b].map.target)
            fail(ctx, sources[i]["axes"][a], s.key("axes[" + std::to_string(a) + "].to"),
                 "the channel is already the target of axes[" + std::to_string(b) + "]");
    }
    // One channel, one source: the composite takes each channel from exactly one device.
    ChannelSet set;
    if (const auto* e = std::get_if<evdev::EvdevSourceConfig>(&cfg)) set = e->mapping.channels();
    if (const auto* c = std::get_if<can::CanSourceConfig>(&cfg)) set = c->mapping.channels();
    if (std::holds_alternative<replay::ReplayConfig>(cfg)) set = ChannelSet{};  // known once the log loads
    for (int c = 0; c < kNumChannels; ++c) {
      if (!set.has(static_cast<Channel>(c))) continue;
      if ((analog_used >> c) & 1u)
        fail(ctx, sources[i], s.key("axes"),
             "a channel is already fed by source '" + owner[static_cast<std::size_t>(c)] + "'");
      analog_used |= 1u << c;
      owner[static_cast<std::size_t>(c)] = name;
    }
    for (int b = 0; b < 32; ++b) {
      if (!((set.buttons >> b) & 1u)) continue;
      if ((buttons_used >> b) & 1u)
        fail(ctx, sources[i], s.key("buttons"),
             "button bit " + std::to_string(b) + " is already fed by source '" +
                 owner[static_cast<std::size_t>(32 + b)] + "'");
      buttons_used |= 1u << b;
      owner[static_cast<std::size_t>(32 + b)] = name;
    }
    rig.sources.push_back(std::move(cfg));
  }
  top.finish();
  return rig;
}

RigConfig load_rig_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the rig config");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto dir = std::filesystem::path(path).parent_path();
  return parse_rig_config(ss.str(), path, dir.empty() ? "." : dir.string());
}

}  // namespace vmsim::hal
