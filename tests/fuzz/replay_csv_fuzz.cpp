// Fuzzes the CSV replay reader (hal/replay): the bytes are a recorded operator-input log (or, with
// the `operator.` prefix, a run's wider signal log), parsed as `replay` sources and scenarios read
// it, then played back at a few virtual times with options from the first byte. Besides crashes,
// a log that loads but plays back a channel outside its range or not finite is a finding.
//
// Input: byte 0 (bit 0: column prefix `operator.`; bit 1 loop; bit 2 interpolate; bit 3 hold at
// end; bits 4..7 the time step between polls), then the CSV text.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hal/replay/replay_source.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t opts = data[0];
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::istringstream csv(text);
  vmsim::hal::replay::ReplayConfig config;
  config.path = "log.csv";
  config.column_prefix = (opts & 1) ? "operator." : "";
  config.loop = (opts & 2) != 0;
  config.interpolate = (opts & 4) != 0;
  config.hold_at_end = (opts & 8) != 0;
  vmsim::hal::replay::OperatorLog log;
  try {
    log = vmsim::hal::replay::parse_operator_log(csv, config.path, config.column_prefix);
  } catch (const std::runtime_error& e) {
    // The documented error: "log.csv:LINE: ..." (a ConfigError is one too).
    const std::string what = e.what();
    if (what.rfind("log.csv:", 0) != 0)
      vmsim::fuzz::finding("replay_csv", "an error that does not name the log: " + what);
    vmsim::fuzz::expect_clean("replay_csv", what, text);
    return 0;
  }
  if (log.t_s.empty() || log.values.size() != log.t_s.size() * vmsim::hal::replay::kOperatorLogColumns.size())
    vmsim::fuzz::finding("replay_csv", "a log accepted without rows, or with rows of the wrong width");
  for (std::size_t i = 1; i < log.t_s.size(); ++i)
    if (!(log.t_s[i] > log.t_s[i - 1])) vmsim::fuzz::finding("replay_csv", "time accepted not increasing");
  vmsim::hal::replay::ReplaySource src(config, std::move(log));
  src.open();
  vmsim::hal::OperatorInputs out;
  const double t0 = src.log().t_s.front(), t1 = src.log().t_s.back();
  const double step = (opts >> 4) == 0 ? 1e-3 : (t1 - t0) / (opts >> 4) / 3.0;
  double now = 0.0;
  for (int i = 0; i < 64; ++i, now += step) {
    src.poll(now, out);
    vmsim::fuzz::expect_in_range("replay_csv", out, src.channels());
  }
  return 0;
}
