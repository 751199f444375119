#include "runtime/core/rates.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vmsim {

long whole_ratio(double whole, double part) noexcept {
  const double d = whole / part;
  if (!std::isfinite(d) || !(d >= 0.5) || d > 1e9) return 0;
  const long n = std::lround(d);
  if (n < 1 || std::abs(d - static_cast<double>(n)) > 1e-9 * d) return 0;
  return n;
}

int rate_divisor(double hz, double base_hz) {
  const long n = hz > 0 ? whole_ratio(base_hz, hz) : 0;
  if (n == 0) {
    std::ostringstream os;
    os << hz << " Hz does not divide the base rate " << base_hz << " Hz (use base / N: " << base_hz << ", "
       << base_hz / 2 << ", " << base_hz / 4 << ", " << base_hz / 5 << ", " << base_hz / 10 << ", "
       << base_hz / 20 << " ... Hz)";
    throw std::invalid_argument(os.str());
  }
  return static_cast<int>(n);
}

int step_divisor(double step_s, double base_hz, int max_steps) noexcept {
  if (!(step_s > 0) || !(base_hz > 0)) return 0;
  for (int n = 1; n <= max_steps; ++n) {
    const long d = whole_ratio(n * step_s * base_hz, 1.0);
    if (d > 0 && d <= 1000000000L) return static_cast<int>(d);
  }
  return 0;
}

}  // namespace vmsim
