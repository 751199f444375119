#include "runtime/viewer/viewer_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vmsim::viewer {

History::History(std::size_t capacity) : t_(std::max<std::size_t>(capacity, 2)), v_(t_.size()) {}

void History::push(double t_s, double value) {
  t_[head_] = t_s;
  v_[head_] = value;
  head_ = (head_ + 1) % t_.size();
  size_ = std::min(size_ + 1, t_.size());
}

void History::clear() noexcept { head_ = size_ = 0; }

std::size_t History::lower_bound(double t_s) const noexcept {
  std::size_t lo = 0, hi = size_;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (t(mid) < t_s)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

ViewerModel::ViewerModel(double history_s, double rate_hz)
    : history_capacity_(static_cast<std::size_t>(std::max(2.0, std::ceil(history_s * rate_hz)))) {
  stream_t_s_.fill(std::numeric_limits<double>::quiet_NaN());
}

void ViewerModel::begin_sample(double t_s, double wall_s, int stream) {
  const auto k = static_cast<std::size_t>(std::clamp(stream, 0, kStreams - 1));
  double& last = stream_t_s_[k];
  ++stream_samples_[k];
  if (!std::isnan(last) && t_s < last - restart_jump_s) {
    clear();
    ++restarts_;
  }
  last = t_s;
  if (!any_ || t_s > t_s_) t_s_ = t_s;
  sample_t_s_ = t_s;
  any_ = true;
  last_wall_s_ = wall_s;
  ++samples_;
}

void ViewerModel::set(std::string_view name, double value) {
  auto it = channels_.find(name);
  if (it == channels_.end())
    it = channels_.emplace(std::string(name), Channel{0.0, 0.0, History(history_capacity_)}).first;
  Channel& c = it->second;
  // Topics are taken one after the other, so samples of one signal come in time order; a time
  // seen before (the same signal on two topics) only updates the value.
  c.value = value;
  if (c.history.size() > 0 && sample_t_s_ <= c.history.t(c.history.size() - 1)) return;
  c.t_s = sample_t_s_;
  c.history.push(sample_t_s_, value);
}

void ViewerModel::set_derived(std::string_view name, double value) {
  const double sample = sample_t_s_;
  sample_t_s_ = t_s_;
  set(name, value);
  sample_t_s_ = sample;
}

double ViewerModel::get(std::string_view name, double fallback) const {
  const Channel* c = channel(name);
  return c ? c->value : fallback;
}

bool ViewerModel::has(std::string_view name) const { return channel(name) != nullptr; }

const Channel* ViewerModel::channel(std::string_view name) const {
  auto it = channels_.find(name);
  return it == channels_.end() ? nullptr : &it->second;
}

std::vector<std::string> ViewerModel::names() const {
  std::vector<std::string> out;
  out.reserve(channels_.size());
  for (const auto& [name, c] : channels_) out.push_back(name);
  return out;
}

bool ViewerModel::receiving(double wall_s, double timeout_s) const noexcept {
  return any_ && wall_s - last_wall_s_ <= timeout_s;
}

double ViewerModel::silence_s(double wall_s) const noexcept {
  return any_ ? wall_s - last_wall_s_ : std::numeric_limits<double>::infinity();
}

void ViewerModel::clear() {
  channels_.clear();
  const std::string scenario = status_.scenario;
  status_ = RunStatus{};
  status_.scenario = scenario;
  t_s_ = sample_t_s_ = 0.0;
  stream_t_s_.fill(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace vmsim::viewer
