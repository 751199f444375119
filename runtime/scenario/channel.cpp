#include "runtime/scenario/channel.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace vmsim {

ChannelFunction ChannelFunction::constant(double v) noexcept {
  ChannelFunction f;
  f.t_ = {0.0};
  f.v_ = {v};
  return f;
}

ChannelFunction ChannelFunction::script(std::vector<double> t_s, std::vector<double> v,
                                        Interpolation interp) {
  if (t_s.empty() || t_s.size() != v.size())
    throw std::invalid_argument("a script needs as many times as values");
  for (size_t i = 1; i < t_s.size(); ++i) {
    if (!(t_s[i] > t_s[i - 1])) throw std::invalid_argument("script times must increase strictly");
  }
  ChannelFunction f;
  f.t_ = std::move(t_s);
  f.v_ = std::move(v);
  f.interp_ = interp;
  return f;
}

void ChannelFunction::set_noise(double std_dev, std::uint64_t seed) {
  noise_ = std_dev;
  rng_.seed(seed);
}

double ChannelFunction::value(double t) noexcept {
  double out;
  const size_t n = t_.size();
  if (n == 1 || t <= t_[0]) {
    out = v_[0];
  } else if (t >= t_[n - 1]) {
    out = v_[n - 1];
  } else {
    if (t < t_[cursor_]) cursor_ = 0;
    while (cursor_ + 1 < n && t_[cursor_ + 1] <= t) ++cursor_;
    const size_t i = cursor_;
    if (interp_ == Interpolation::kHold) {
      out = v_[i];
    } else {
      const double a = (t - t_[i]) / (t_[i + 1] - t_[i]);
      out = v_[i] + a * (v_[i + 1] - v_[i]);
    }
  }
  if (noise_ > 0.0) out += noise_ * normal_(rng_);
  return out;
}

ChannelFunction parse_channel(const ConfigNode& node, double lo, double hi, const std::string& unit,
                              std::uint64_t seed) {
  if (node.is_scalar()) return ChannelFunction::constant(node.as_number(lo, hi, unit));
  if (!node.is_map()) node.fail("expected a number or a map with 'constant' or 'script'");
  const bool has_c = node.has("constant");
  const bool has_s = node.has("script");
  if (has_c == has_s) node.fail("give exactly one of 'constant' or 'script'");
  ChannelFunction f;
  if (has_c) {
    f = ChannelFunction::constant(node.at("constant").as_number(lo, hi, unit));
  } else {
    const auto interp = node.choice("interpolate", {"linear", "hold"}, "linear") == "hold"
                            ? ChannelFunction::Interpolation::kHold
                            : ChannelFunction::Interpolation::kLinear;
    const ConfigNode script = node.at("script");
    std::vector<double> t, v;
    const auto rows = script.items();
    if (rows.empty()) script.fail("a script needs at least one [t_s, value] row");
    for (const auto& row : rows) {
      const auto tv = row.items();
      if (tv.size() != 2) row.fail("expected a [t_s, value] pair");
      const double ti = tv[0].as_number(0.0, 1e9, "s");
      if (!t.empty() && !(ti > t.back())) tv[0].fail("script times must increase strictly");
      t.push_back(ti);
      v.push_back(tv[1].as_number(lo, hi, unit));
    }
    f = ChannelFunction::script(std::move(t), std::move(v), interp);
  }
  if (auto n = node.get("noise_std")) f.set_noise(n->as_number(0.0, hi - lo, unit), seed);
  return f;
}

std::uint64_t name_hash(const std::string& s) noexcept {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

InputSource parse_input_source(const ConfigNode& node, const std::string& unit) {
  InputSource src;
  if (node.is_map()) {
    src.signal = node.string("signal");
    src.gain = node.number("gain", -1e12, 1e12, "", 1.0);
    src.offset = node.number("offset", -1e12, 1e12, unit, 0.0);
    node.done();
    return src;
  }
  if (!node.is_scalar()) node.fail("expected a number (held), a signal name or {signal, gain, offset}");
  const std::string s = node.as_string();
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  if (!s.empty() && *end == '\0') {
    src.held = true;
    src.value = node.as_number(-1e300, 1e300, unit);
  } else {
    src.signal = s;
  }
  return src;
}

}  // namespace vmsim
