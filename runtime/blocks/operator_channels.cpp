#include "runtime/blocks/operator_channels.h"

#include <cstdint>

#include "hal/replay/replay_source.h"

namespace vmsim {
namespace {

const hal::replay::LogColumn& column(int i) noexcept {
  return hal::replay::kOperatorLogColumns[static_cast<size_t>(i + 1)];  // [0] is the time
}
static_assert(hal::replay::kOperatorLogColumns.size() == kOperatorChannels + 1);

}  // namespace

const char* operator_channel_name(int i) noexcept { return column(i).name; }
const char* operator_channel_unit(int i) noexcept { return column(i).unit; }

int operator_channel_index(std::string_view name) noexcept {
  for (int i = 0; i < kOperatorChannels; ++i) {
    if (name == column(i).name) return i;
  }
  return -1;
}

double get_operator_channel(const hal::OperatorInputs& in, int i) noexcept {
  if (i < hal::kNumChannels)
    return hal::channel_ref(const_cast<hal::OperatorInputs&>(in), static_cast<hal::Channel>(i));
  return i == hal::kNumChannels ? static_cast<double>(in.buttons) : (in.valid ? 1.0 : 0.0);
}

void set_operator_channel(hal::OperatorInputs& in, int i, double v) noexcept {
  if (i < hal::kNumChannels) {
    hal::channel_ref(in, static_cast<hal::Channel>(i)) = v;
  } else if (i == hal::kNumChannels) {
    in.buttons = v >= 0.0 && v < 4294967296.0 ? static_cast<std::uint32_t>(v) : 0U;
  } else {
    in.valid = v != 0.0;
  }
}

}  // namespace vmsim
