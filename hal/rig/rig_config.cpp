// The rig file: the schemas of its top level and of each source type, and the reader that binds an
// item to the schema of its type (ConfigNode checks keys, types, ranges and choices; the checks
// here are the ones a schema cannot express: codes, channel ownership, calibration order).
#include <array>
#include <cmath>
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
constexpr double kRawLimit = 1e12;  // calibration and signal offsets, in the device's own units
constexpr double kFullScaleRad = 7.853981633974483;  // 900 deg lock to lock [A: G29]
constexpr const char* kSteeringChannel = kOperatorChannels[0].name;

/// Other names a rig file may give a channel in `to:` (the channel names are kOperatorChannels').
struct ChannelAlias {
  const char* alias;
  Channel channel;
};
constexpr std::array<ChannelAlias, 2> kChannelAliases{{
    {"steering_wheel_angle", Channel::steering_wheel_angle},
    {"steering", Channel::steering_wheel_angle},
}};

// The analog channels of kOperatorChannels, then the aliases.
std::vector<std::string> channel_names() {
  std::vector<std::string> names;
  for (int i = 0; i < kNumChannels; ++i)
    names.emplace_back(kOperatorChannels[static_cast<std::size_t>(i)].name);
  for (const auto& a : kChannelAliases) names.emplace_back(a.alias);
  return names;
}

Channel channel_named(const std::string& name) {
  for (const auto& a : kChannelAliases) {
    if (name == a.alias) return a.channel;
  }
  const int i = operator_channel_index(name);
  if (i < 0 || i >= kNumChannels) throw std::logic_error("rig file: '" + name + "' is no analog channel");
  return static_cast<Channel>(i);
}

bool is_pedal(Channel c) { return c == Channel::throttle || c == Channel::brake || c == Channel::clutch; }

// ------------------------------------------------------------------------------------ schemas

// Where an axis' calibration comes from when the file does not give it.
enum class Calibration {
  kFromDevice,  // evdev: the axis' absinfo at open
  kJ1939,       // the J1939 fields' normalised -1..1
  kGeneric      // a frame layout of the joystick's own: min and max required
};

void add_axis_mapping_keys(Schema& s, Calibration cal) {
  s.key("to")
      .choice(channel_names())
      .required()
      .doc(
          "the channel the axis drives (steering_wheel_angle and steering name the steering wheel); each "
          "channel "
          "is fed by one axis of one source");
  s.key("unipolar")
      .boolean()
      .doc(
          "0..1 from min to max instead of -1..1 around center; default: true for throttle, brake and "
          "clutch, "
          "else false");
  s.key("invert").boolean().def(false).doc("bipolar: x -> -x; unipolar: x -> 1 - x");
  const Range raw = Range::between(-kRawLimit, kRawLimit);
  const char* units =
      cal == Calibration::kGeneric ? "in the signal's physical units" : "in the device's raw units";
  FieldBuilder min = s.key("min");
  FieldBuilder center = s.key("center");
  FieldBuilder max = s.key("max");
  min.number("", raw);
  center.number("", raw);
  max.number("", raw);
  switch (cal) {
    case Calibration::kFromDevice:
      min.doc(std::string("calibrated end stop (left, back, pedal released) ") + units +
              "; default: the device's");
      center.doc(
          std::string("calibrated rest position (bipolar only) ") + units +
          "; default: the middle of the device's range. The bipolar mapping is piecewise linear, so an "
          "off-centre rest position still reads 0");
      max.doc(std::string("calibrated end stop (right, forward, pedal floored) ") + units +
              "; default: the device's");
      break;
    case Calibration::kJ1939:
      min.def(-1.0).doc("calibrated end stop (left, back) of the field, normalised");
      center.def(0.0).doc("calibrated rest position of the field, normalised (bipolar only)");
      max.def(1.0).doc("calibrated end stop (right, forward) of the field, normalised");
      break;
    case Calibration::kGeneric:
      min.required().doc(std::string("calibrated end stop (left, back, pedal released) ") + units);
      center.def(0.0).doc(std::string("calibrated rest position (bipolar only) ") + units);
      max.required().doc(std::string("calibrated end stop (right, forward, pedal floored) ") + units);
      break;
  }
  FieldBuilder dz = s.key("dead_zone");
  dz.number("1", Range::between(0.0, 0.95));
  const char* dz_doc =
      "part of the normalised range around rest that reads 0; rescaled outside, so full deflection still "
      "reads 1";
  if (cal == Calibration::kFromDevice) {
    dz.doc(std::string(dz_doc) + "; default: the axis' flat / half its range");
  } else {
    dz.def(0.0).doc(dz_doc);
  }
  // at most the steering channel's range: a larger full lock would read beyond what the channel holds
  s.key("full_scale_rad")
      .number("rad",
              Range::between(0.01, kOperatorChannels[static_cast<size_t>(Channel::steering_wheel_angle)].hi))
      .def(kFullScaleRad)
      .doc(
          "steering wheel only: the angle at full lock, half the lock-to-lock rotation (default: 900 degrees "
          "lock to lock [A])");
  s.key("filter_tau_s")
      .number("s", Range::between(0.0, 10.0))
      .def(0.0)
      .doc("first-order low-pass time constant, exact for any HAL period; 0: no filter");
}

void add_button_mapping_keys(Schema& s) {
  s.key("bit")
      .integer(Range::between(0, 31))
      .required()
      .doc("the bit of the button mask it sets; several buttons may set one bit");
  s.key("invert").boolean().def(false).doc("the bit is set while the button is released");
}

// The frame and bits of a generic CAN signal.
void add_signal_keys(Schema& s) {
  const can::CanSignal sig;
  s.key("id")
      .integer(Range::between(0, 0x1FFFFFFF))
      .required()
      .doc("CAN identifier of the frame (0..0x7FF unless extended)");
  s.key("extended").boolean().def(sig.extended).doc("a 29-bit identifier; false: 11-bit");
  s.key("start_bit")
      .integer(Range::between(0, 511))
      .required()
      .doc("little endian: the LSB; big endian: the MSB (DBC numbering); up to 63 unless fd");
  s.key("length").integer(Range::between(1, 64)).def(sig.field.length).doc("bits");
  s.key("byte_order")
      .choice({"little", "big"})
      .def(sig.field.big_endian ? "big" : "little")
      .doc("little: Intel; big: Motorola");
  s.key("signed").boolean().def(sig.field.is_signed).doc("two's complement");
  s.key("scale")
      .number("", Range::between(-1e9, 1e9))
      .def(sig.field.scale)
      .doc("physical = raw * scale + offset");
  s.key("offset").number("", Range::between(-kRawLimit, kRawLimit)).def(sig.field.offset).doc("see scale");
  s.key("valid_min")
      .number("", Range::between(-1e300, 1e300))
      .doc(
          "a physical value below rejects the frame (joysticks that signal faults out of range); default: "
          "none");
  s.key("valid_max")
      .number("", Range::between(-1e300, 1e300))
      .doc("a physical value above rejects the frame; default: none");
}

std::vector<std::string> source_types();

// `name` and `type`: the keys of every source (`type_doc` says which type a table is of).
Schema source_keys(std::string description, std::string type_doc) {
  Schema s(std::move(description));
  s.key("name").string().required().doc("unique in the file; names the source in messages and status");
  s.key("type").choice(source_types()).required().doc(std::move(type_doc));
  return s;
}

Schema evdev_schema() {
  const evdev::EvdevSourceConfig def;
  Schema s = source_keys("a steering wheel, pedals or a joystick on Linux evdev", "evdev");
  Schema device("which device: every given criterion must hold; give at least one");
  device.key("path").string().def("").doc("/dev/input/eventN or a stable /dev/input/by-id/... link");
  device.key("name").string().def("").doc("the exact device name, as `vmsim devices` prints it");
  device.key("vendor")
      .integer(Range::between(0, 0xFFFF))
      .doc("USB vendor id (0x046d: Logitech); default: any");
  device.key("product").integer(Range::between(0, 0xFFFF)).doc("USB product id (0xc24f: G29); default: any");
  s.key("device").map(std::move(device)).required().doc("which device");
  s.key("grab").boolean().def(def.grab).doc("exclusive access: the desktop stops seeing the device");
  s.key("timeout_s")
      .number("s", Range::between(0.0, 3600.0))
      .def(def.timeout_s)
      .doc("neutral and a fault after this long without events; 0: none (evdev devices send only changes)");
  s.key("reopen_interval_s")
      .number("s", Range::between(0.01, 60.0))
      .def(def.reopen_interval_s)
      .doc("between scans for the device while it is absent");
  Schema ff("force feedback");
  ff.key("enabled").boolean().def(true).doc("the block's presence enables it; false turns it off again");
  ff.key("gain")
      .number("1", Range::between(0.0, 1.0))
      .def(def.ff.gain)
      .doc("FF_GAIN: part of the device's full force");
  ff.key("invert")
      .boolean()
      .def(def.ff.invert)
      .doc("direction 0xC000 instead of 0x4000, for wheels that turn the other way");
  ff.key("update_hz")
      .number("Hz", Range::between(1.0, 2000.0))
      .def(def.ff.update_hz)
      .doc("at most this often the constant force is uploaded again, when it changed");
  s.key("force_feedback").map(std::move(ff)).doc("force feedback of a wheel; absent: none");
  Schema axis;
  axis.key("code").string().required().doc("the absolute axis: ABS_X, ABS_RZ, ... or its number");
  add_axis_mapping_keys(axis, Calibration::kFromDevice);
  s.key("axes").list(std::move(axis)).doc("the axes read");
  Schema button;
  button.key("code").string().required().doc("the key or button: BTN_TRIGGER, KEY_A, ... or its number");
  add_button_mapping_keys(button);
  s.key("buttons").list(std::move(button)).doc("the buttons read");
  return s;
}

void add_can_keys(Schema& s, std::vector<std::string> protocols, const char* protocol_doc) {
  const can::CanSourceConfig def;
  s.key("interface").string().required().doc("the SocketCAN interface: can0, vcan0 ...");
  s.key("fd").boolean().def(def.fd).doc("also accept CAN FD frames (the interface needs MTU 72)");
  const std::string first = protocols.front();
  const bool generic = first == "generic";
  FieldBuilder p = s.key("protocol");
  p.choice(std::move(protocols));
  if (generic) {
    p.required();
  } else {
    p.def(first);
  }
  p.doc(protocol_doc);
  s.key("timeout_s")
      .number("s", Range::between(0.001, 60.0))
      .def(def.timeout_s)
      .doc("no valid frame for this long: neutral and a fault");
  s.key("reopen_interval_s")
      .number("s", Range::between(0.01, 60.0))
      .def(def.reopen_interval_s)
      .doc("between attempts to reopen a vanished interface");
}

Schema can_j1939_schema() {
  const can::CanSourceConfig def;
  Schema s = source_keys("a J1939 joystick on SocketCAN: BJM or EJM messages", "can");
  add_can_keys(
      s, {"j1939_bjm", "j1939_ejm"},
      "j1939_bjm: basic joystick message (PGN 0xFDD6 + 2(n-1)); j1939_ejm: extended (0xFDD7 + 2(n-1)); "
      "generic has a table of its own (can-generic)");
  s.key("message").integer(Range::between(1, 3)).def(def.message).doc("n: BJM1..3 or EJM1..3 (2, 3 [A])");
  s.key("source_address")
      .integer(Range::between(0, 253))
      .doc("the J1939 source address to accept; default: any");
  Schema axis;
  axis.key("field").choice({"x", "y", "theta"}).required().doc("x, y; EJM also theta");
  add_axis_mapping_keys(axis, Calibration::kJ1939);
  s.key("axes").list(std::move(axis)).doc("the fields read");
  Schema button;
  button.key("button").integer(Range::between(1, 12)).required().doc("the BJM button (EJM has none)");
  add_button_mapping_keys(button);
  s.key("buttons").list(std::move(button)).doc("the buttons read");
  return s;
}

Schema can_generic_schema() {
  Schema s = source_keys("a CAN joystick with a frame layout of its own", "can");
  add_can_keys(s, {"generic"}, "generic: every axis and button names its frame and bits");
  Schema axis;
  add_signal_keys(axis);
  add_axis_mapping_keys(axis, Calibration::kGeneric);
  s.key("axes").list(std::move(axis)).doc("the signals read as axes");
  Schema button;
  add_signal_keys(button);
  add_button_mapping_keys(button);
  s.key("buttons").list(std::move(button)).doc("the signals read as buttons (non-zero: pressed)");
  return s;
}

Schema replay_schema() {
  const replay::ReplayConfig def;
  Schema s = source_keys("a recorded operator-input CSV log, played back by time", "replay");
  s.key("file").string().required().doc("the log, relative to the rig file's folder");
  s.key("loop").boolean().def(def.loop).doc("start again at the end; else neutral and not valid after it");
  s.key("interpolate")
      .boolean()
      .def(def.interpolate)
      .doc("linear between rows for the analog channels; false: hold the previous row");
  s.key("start_at_s")
      .number("s", Range::between(-kRawLimit, kRawLimit))
      .doc("the log time played at the first poll; default: the first row's");
  return s;
}

// ------------------------------------------------------------------------------------ reading

// A string key that must not be empty.
std::string nonempty(const ConfigNode& m, std::string_view key) {
  std::string v = m.string(key);
  if (v.empty()) m.at(key).fail("expected a non-empty string");
  return v;
}

// A number key of a bound map: its value or its schema default, else `absent` (NaN: "from the
// device").
double number_or(const ConfigNode& m, std::string_view key, double absent) {
  const Field* f = m.schema()->find(key);
  if (m.get(key) || std::holds_alternative<double>(f->default_value)) return m.number(key);
  return absent;
}

// The value of a key where given, else the map: the place a message about the key points to.
ConfigNode at_or_map(const ConfigNode& m, std::string_view key) {
  if (auto v = m.get(key)) return *v;
  return m;
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::vector<ConfigNode> list_items(const ConfigNode& s, std::string_view key) {
  if (auto l = s.get(key)) return l->items();
  return {};
}

AxisMapping read_axis_mapping(const ConfigNode& a) {
  AxisMapping m;
  m.target = channel_named(a.choice("to"));
  m.unipolar = a.boolean("unipolar", is_pedal(m.target));
  m.invert = a.boolean("invert");
  m.min = number_or(a, "min", kNaN);
  m.center = number_or(a, "center", kNaN);
  m.max = number_or(a, "max", kNaN);
  m.dead_zone = number_or(a, "dead_zone", kNaN);
  m.filter_tau_s = a.number("filter_tau_s");
  if (m.target == Channel::steering_wheel_angle) {
    m.full_scale = a.number("full_scale_rad");
  } else if (auto f = a.get("full_scale_rad")) {
    f->fail(std::string("only for the ") + kSteeringChannel + " channel");
  }
  // Calibration order, where known now (NaN: from the device at open).
  if (!std::isnan(m.min) && !std::isnan(m.max) && !(m.min < m.max))
    at_or_map(a, "max").fail("min (" + num(m.min) + ") must be below max (" + num(m.max) + ")");
  if (!m.unipolar && !std::isnan(m.center) && !std::isnan(m.min) && !std::isnan(m.max) &&
      !(m.min < m.center && m.center < m.max))
    at_or_map(a, "center")
        .fail("center (" + num(m.center) + ") must lie strictly between min (" + num(m.min) + ") and max (" +
              num(m.max) + ")");
  return m;
}

ButtonMapping read_button_mapping(const ConfigNode& b) {
  ButtonMapping m;
  m.bit = static_cast<int>(b.integer("bit"));
  m.invert = b.boolean("invert");
  return m;
}

// An evdev code of `type` (EV_ABS, EV_KEY), once per source.
int read_code(const ConfigNode& item, int type, std::set<int>& seen, const char* what) {
  const std::string code = nonempty(item, "code");
  const int ev = evdev::event_code_from_name(type, code);
  if (ev < 0) item.at("code").fail("'" + code + "' is not " + what);
  if (!seen.insert(ev).second) item.at("code").fail("'" + code + "' is mapped twice");
  return ev;
}

SourceConfig read_evdev(const ConfigNode& s, const std::string& /*base_dir*/) {
  evdev::EvdevSourceConfig c;
  c.name = s.string("name");
  const ConfigNode d = s.at("device");
  c.match.path = d.string("path");
  c.match.name = d.string("name");
  if (d.get("vendor")) c.match.vendor = static_cast<int>(d.integer("vendor"));
  if (d.get("product")) c.match.product = static_cast<int>(d.integer("product"));
  if (c.match.path.empty() && c.match.name.empty() && c.match.vendor < 0 && c.match.product < 0)
    d.fail("give at least one of path, name, vendor, product");
  c.grab = s.boolean("grab");
  c.timeout_s = s.number("timeout_s");
  c.reopen_interval_s = s.number("reopen_interval_s");
  if (auto f = s.get("force_feedback")) {
    c.ff.enabled = f->boolean("enabled");
    c.ff.gain = f->number("gain");
    c.ff.invert = f->boolean("invert");
    c.ff.update_hz = f->number("update_hz");
  }
  std::set<int> abs_seen, key_seen;
  for (const auto& a : list_items(s, "axes")) {
    const int ev = read_code(a, EV_ABS, abs_seen, "an absolute axis (ABS_X, ABS_RZ, ...)");
    c.mapping.axes.push_back({ev, read_axis_mapping(a)});
  }
  for (const auto& b : list_items(s, "buttons")) {
    const int ev = read_code(b, EV_KEY, key_seen, "a key or button (BTN_TRIGGER, ...)");
    c.mapping.buttons.push_back({ev, read_button_mapping(b)});
  }
  return c;
}

can::CanSourceConfig read_can_common(const ConfigNode& s) {
  can::CanSourceConfig c;
  c.name = s.string("name");
  c.interface = nonempty(s, "interface");
  c.fd = s.boolean("fd");
  c.timeout_s = s.number("timeout_s");
  c.reopen_interval_s = s.number("reopen_interval_s");
  return c;
}

void require_some_mapping(const ConfigNode& s, const can::CanSourceConfig& c) {
  if (c.mapping.axes.empty() && c.mapping.buttons.empty()) s.fail("the source maps no axis and no button");
}

SourceConfig read_can_j1939(const ConfigNode& s, const std::string& /*base_dir*/) {
  can::CanSourceConfig c = read_can_common(s);
  c.protocol = s.choice("protocol") == "j1939_ejm" ? can::Protocol::j1939_ejm : can::Protocol::j1939_bjm;
  const bool bjm = c.protocol == can::Protocol::j1939_bjm;
  c.message = static_cast<int>(s.integer("message"));
  if (s.get("source_address")) c.source_address = static_cast<int>(s.integer("source_address"));
  std::set<int> fields;
  for (const auto& a : list_items(s, "axes")) {
    const std::string f = a.choice("field");
    const int field = f == "x" ? 0 : f == "y" ? 1 : 2;
    if (field == 2 && bjm) a.at("field").fail("'theta' is not a field of BJM (x, y); EJM has it");
    if (!fields.insert(field).second) a.at("field").fail("'" + f + "' is mapped twice");
    c.mapping.axes.push_back({field, read_axis_mapping(a)});
  }
  const std::vector<ConfigNode> buttons = list_items(s, "buttons");
  if (!bjm && !buttons.empty()) s.at("buttons").fail("EJM messages carry no buttons");
  std::set<int> numbers;
  for (const auto& b : buttons) {
    const int button = static_cast<int>(b.integer("button"));
    if (!numbers.insert(button).second)
      b.at("button").fail("button " + std::to_string(button) + " is mapped twice");
    c.mapping.buttons.push_back({button, read_button_mapping(b)});
  }
  require_some_mapping(s, c);
  return c;
}

can::CanSignal read_signal(const ConfigNode& a, bool fd) {
  can::CanSignal s;
  s.extended = a.boolean("extended");
  const long long id = a.integer("id");
  if (!s.extended && id > 0x7FF)
    a.at("id").fail(
        a.at("id").text() +
        " is out of range: must be in [0, 2047] for an 11-bit identifier (extended: true for 29 bits)");
  s.id = static_cast<std::uint32_t>(id);
  s.field.start_bit = static_cast<int>(a.integer("start_bit"));
  if (!fd && s.field.start_bit > 63)
    a.at("start_bit")
        .fail(a.at("start_bit").text() +
              " is out of range: must be in [0, 63] in a CAN frame (fd: true for 511)");
  s.field.length = static_cast<int>(a.integer("length"));
  s.field.big_endian = a.choice("byte_order") == "big";
  s.field.is_signed = a.boolean("signed");
  s.field.scale = a.number("scale");
  s.field.offset = a.number("offset");
  if (a.get("valid_min")) s.valid_min = a.number("valid_min");
  if (a.get("valid_max")) s.valid_max = a.number("valid_max");
  if (can::bytes_needed(s.field) > (fd ? 64 : 8))
    at_or_map(a, "length")
        .fail("the signal (start_bit " + std::to_string(s.field.start_bit) + ", length " +
              std::to_string(s.field.length) + ") does not fit a frame of " + (fd ? "64" : "8") + " bytes");
  return s;
}

SourceConfig read_can_generic(const ConfigNode& s, const std::string& /*base_dir*/) {
  can::CanSourceConfig c = read_can_common(s);
  c.protocol = can::Protocol::generic;
  for (const auto& a : list_items(s, "axes")) {
    c.axis_signals.push_back(read_signal(a, c.fd));
    c.mapping.axes.push_back({static_cast<int>(c.axis_signals.size() - 1), read_axis_mapping(a)});
  }
  for (const auto& b : list_items(s, "buttons")) {
    c.button_signals.push_back(read_signal(b, c.fd));
    c.mapping.buttons.push_back({static_cast<int>(c.button_signals.size() - 1), read_button_mapping(b)});
  }
  require_some_mapping(s, c);
  return c;
}

SourceConfig read_replay(const ConfigNode& s, const std::string& base_dir) {
  replay::ReplayConfig c;
  c.name = s.string("name");
  const std::string file = nonempty(s, "file");
  const std::filesystem::path p(file);
  c.path = p.is_absolute() ? file : (std::filesystem::path(base_dir) / p).string();
  c.where = s.at("file").where();  // the log loads later (make_rig); its errors name this key
  c.loop = s.boolean("loop");
  c.interpolate = s.boolean("interpolate");
  if (s.get("start_at_s")) c.start_at_s = s.number("start_at_s");
  return c;
}

std::vector<std::string> source_types() {
  // (not from rig_source_types(): its schemas are being built with this list)
  return {"evdev", "can", "replay"};
}

// The type of a `sources[]` item: by `type`, and for CAN by `protocol`.
const RigSourceType& type_of(const ConfigNode& item) {
  const std::string type = item.choice("type");
  std::vector<std::string> protocols;
  for (const auto& t : rig_source_types()) {
    if (t.type == type) protocols.insert(protocols.end(), t.protocols.begin(), t.protocols.end());
  }
  std::string protocol;
  if (!protocols.empty())
    protocol = item.get("protocol") ? item.at("protocol").as_choice(protocols) : protocols[0];
  for (const auto& t : rig_source_types()) {
    if (t.type != type) continue;
    if (protocol.empty()) return t;
    for (const auto& p : t.protocols) {
      if (p == protocol) return t;
    }
  }
  throw std::logic_error("rig file: no source type '" + type + "'");
}

const SourceMapping* mapping_of(const SourceConfig& cfg) {
  if (const auto* e = std::get_if<evdev::EvdevSourceConfig>(&cfg)) return &e->mapping;
  if (const auto* c = std::get_if<can::CanSourceConfig>(&cfg)) return &c->mapping;
  return nullptr;  // replay: its channels are known once the log loads
}

// One channel, one source: the composite takes each channel and button bit from exactly one device.
// Axes and buttons of a mapping are in the order of the item's lists.
class Owners {
 public:
  void claim(const ConfigNode& s, const std::string& name, const SourceMapping& m) {
    const std::vector<ConfigNode> axes = list_items(s, "axes"), buttons = list_items(s, "buttons");
    for (std::size_t a = 0; a < m.axes.size(); ++a) {
      const auto c = static_cast<std::size_t>(m.axes[a].map.target);
      for (std::size_t b = 0; b < a; ++b) {
        if (m.axes[b].map.target == m.axes[a].map.target)
          axes[a].at("to").fail("the channel is already the target of axes[" + std::to_string(b) + "]");
      }
      if (!channel_[c].empty())
        axes[a].at("to").fail(std::string(kOperatorChannels[c].name) + " is already fed by source '" +
                              channel_[c] + "'");
    }
    for (std::size_t i = 0; i < m.buttons.size(); ++i) {
      const auto bit = static_cast<std::size_t>(m.buttons[i].map.bit);
      if (!bit_[bit].empty() && bit_[bit] != name)
        buttons[i].at("bit").fail("button bit " + std::to_string(bit) + " is already fed by source '" +
                                  bit_[bit] + "'");
    }
    for (const auto& a : m.axes) channel_[static_cast<std::size_t>(a.map.target)] = name;
    for (const auto& b : m.buttons) bit_[static_cast<std::size_t>(b.map.bit)] = name;
  }

 private:
  std::array<std::string, kNumChannels> channel_;
  std::array<std::string, 32> bit_;
};

}  // namespace

const Schema& rig_file_schema() {
  static const Schema schema = [] {
    const SteeringFeel feel;
    Schema s("the operator devices of a rig: its sources and the steering feel (docs/hal.md)");
    Schema f("the steering wheel's centring spring and damping, for hal::steering_torque_command() [A]");
    f.key("stiffness_Nm_per_rad")
        .number("N m/rad", Range::between(0.0, 100.0))
        .def(feel.stiffness_Nm_per_rad)
        .doc("centring spring [A]");
    f.key("damping_Nm_s_per_rad")
        .number("N m s/rad", Range::between(0.0, 100.0))
        .def(feel.damping_Nm_s_per_rad)
        .doc("viscous damping [A]");
    f.key("device_max_torque_Nm")
        .number("N m", Range::between(0.01, 100.0))
        .def(feel.device_max_torque_Nm)
        .doc("the wheel's full force (G29 about 2.2 N m [A])");
    f.key("max_command")
        .number("1", Range::between(0.0, 1.0))
        .def(feel.max_command)
        .doc("clamp of the normalised force command");
    s.key("steering_feel").map(std::move(f)).doc("the steering feel; absent: the defaults");
    Schema item = source_keys("one source", "the source type; its other keys are in the table of its type");
    std::string types;
    for (const auto& t : rig_source_types())
      types += (types.empty() ? "" : ", ") + (kRigSourceCategory + ("/" + t.name));
    item.other_keys(
        "KEY", "the keys of the source's type",
        "the other keys of a source, by its type (and protocol for can): `vmsim schema` " + types);
    s.key("sources").list(std::move(item)).required().doc("the sources, at least one");
    return s;
  }();
  return schema;
}

const std::vector<RigSourceType>& rig_source_types() {
  static const std::vector<RigSourceType> types = [] {
    std::vector<RigSourceType> t;
    t.push_back(
        {"evdev", "evdev", {}, "a wheel, pedals or a joystick on Linux evdev", evdev_schema(), read_evdev});
    t.push_back({"can-j1939",
                 "can",
                 {"j1939_bjm", "j1939_ejm"},
                 "a J1939 joystick (BJM, EJM) on SocketCAN",
                 can_j1939_schema(),
                 read_can_j1939});
    t.push_back({"can-generic",
                 "can",
                 {"generic"},
                 "a CAN joystick with a frame layout of its own",
                 can_generic_schema(),
                 read_can_generic});
    t.push_back({"replay", "replay", {}, "a recorded operator-input CSV log", replay_schema(), read_replay});
    return t;
  }();
  return types;
}

RigConfig parse_rig_config(const std::string& yaml_text, const std::string& origin,
                           const std::string& base_dir) {
  const ConfigNode top = ConfigNode::parse_string(yaml_text, origin).bind(rig_file_schema());
  RigConfig rig;
  rig.path = origin;
  if (auto f = top.get("steering_feel")) {
    rig.steering_feel.stiffness_Nm_per_rad = f->number("stiffness_Nm_per_rad");
    rig.steering_feel.damping_Nm_s_per_rad = f->number("damping_Nm_s_per_rad");
    rig.steering_feel.device_max_torque_Nm = f->number("device_max_torque_Nm");
    rig.steering_feel.max_command = f->number("max_command");
  }
  const ConfigNode sources = top.at("sources");
  if (sources.items().empty()) sources.fail("the list is empty");
  std::set<std::string> names;
  Owners owners;
  for (const ConfigNode& item : sources.items()) {
    const RigSourceType& type = type_of(item);
    const ConfigNode s = item.bind(type.schema);
    const std::string name = nonempty(s, "name");
    if (!names.insert(name).second) s.at("name").fail("'" + name + "' is used by two sources");
    SourceConfig cfg = type.read(s, base_dir);
    if (const SourceMapping* m = mapping_of(cfg)) owners.claim(s, name, *m);
    rig.sources.push_back(std::move(cfg));
  }
  return rig;
}

RigConfig load_rig_config(const std::string& path) {
  const std::string text = read_input_file(path, kMaxConfigBytes, "rig file");
  const auto dir = std::filesystem::path(path).parent_path();
  return parse_rig_config(text, path, dir.empty() ? "." : dir.string());
}

}  // namespace vmsim::hal
