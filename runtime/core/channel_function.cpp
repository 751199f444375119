#include "runtime/core/channel_function.h"

#include <cmath>
#include <stdexcept>

namespace vmsim {

ChannelFunction::ChannelFunction(const ChannelFunction& o)
    : t_(o.t_),
      v_(o.v_),
      interp_(o.interp_),
      cursor_(o.cursor_),
      noise_(o.noise_),
      gen_(o.gen_ ? std::make_unique<Noise>(*o.gen_) : nullptr) {}

ChannelFunction& ChannelFunction::operator=(const ChannelFunction& o) {
  if (this != &o) *this = ChannelFunction(o);
  return *this;
}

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
  if (!gen_) gen_ = std::make_unique<Noise>();
  gen_->rng.seed(seed);
  noise_ = std_dev;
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
  if (noise_ > 0.0) out += noise_ * gen_->normal(gen_->rng);
  return out;
}

void ChannelFunction::save(StateWriter& w) const {
  w.u64(cursor_);
  if (noise_ > 0.0) {
    w.random(gen_->rng);
    w.random(gen_->normal);
  }
}

void ChannelFunction::restore(StateReader& r) {
  const auto c = r.u64();
  if (c >= t_.size()) throw CheckpointError("checkpoint: a channel's script has fewer knots than saved");
  cursor_ = static_cast<size_t>(c);
  if (noise_ > 0.0) {
    r.random(gen_->rng);
    r.random(gen_->normal);
  }
}

const Schema& channel_function_schema() {
  static const Schema s = [] {
    Schema k("a channel as a function of time");
    k.key("constant").custom("a number").doc("the value at all times (instead of script)");
    k.key("script")
        .custom("a list of [t_s, value] pairs, t_s increasing strictly")
        .doc("a time table (instead of constant); the first and last values hold outside it");
    k.key("interpolate").choice({"linear", "hold"}).def("linear").doc("between the script's rows");
    k.key("noise_std")
        .custom("a number >= 0, in the channel's unit")
        .doc("Gaussian noise added to every value, from a generator seeded by the run's seed");
    return k;
  }();
  return s;
}

ChannelFunction parse_channel(const ConfigNode& given, const Range& range, std::string_view unit,
                              std::uint64_t seed) {
  if (given.is_scalar()) return ChannelFunction::constant(given.as_number(range, unit));
  if (!given.is_map()) given.fail(std::string("expected ") + kChannelFunctionForms);
  const ConfigNode node = given.schema() != nullptr ? given : given.bind(channel_function_schema());
  const bool has_c = node.has("constant");
  const bool has_s = node.has("script");
  if (has_c == has_s) node.fail("give exactly one of 'constant' or 'script'");
  ChannelFunction f;
  if (has_c) {
    f = ChannelFunction::constant(node.at("constant").as_number(range, unit));
  } else {
    const auto interp = node.choice("interpolate") == "hold" ? ChannelFunction::Interpolation::kHold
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
      v.push_back(tv[1].as_number(range, unit));
    }
    f = ChannelFunction::script(std::move(t), std::move(v), interp);
  }
  if (auto n = node.get("noise_std")) {
    const double span = std::isfinite(range.hi - range.lo) ? range.hi - range.lo : 1e12;
    f.set_noise(n->as_number(0.0, span, unit), seed);
  }
  return f;
}

}  // namespace vmsim
