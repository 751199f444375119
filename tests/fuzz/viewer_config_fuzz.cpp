// Fuzzes the viewer's configuration as `vmsim-viewer --config` reads it: YAML text -> the plot
// panels and the 3D view's signal names. An accepted configuration keeps the documented ranges
// (window_s 1..600 s, history_s from window_s to 3600 s, every scale finite), and the automation
// mode's text comes out for any value.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/core/config_node.h"
#include "runtime/viewer/config.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vmsim::viewer::ViewerConfig c;
  try {
    c = vmsim::viewer::parse_config(text, "viewer.yaml");
  } catch (const vmsim::ConfigError& e) {
    vmsim::fuzz::expect_clean("viewer_config", e.what(), text);
    return 0;
  }
  if (!(c.window_s >= 1.0 && c.window_s <= 600.0))
    vmsim::fuzz::finding("viewer_config", "window_s accepted outside 1..600 s");
  if (!(c.history_s >= c.window_s && c.history_s <= 3600.0))
    vmsim::fuzz::finding("viewer_config", "history_s accepted outside window_s..3600 s");
  for (const auto& p : c.plots) {
    for (const auto& s : p.series) {
      if (!std::isfinite(s.scale))
        vmsim::fuzz::finding("viewer_config", "a series' scale accepted not finite");
    }
  }
  if (!std::isfinite(c.scene.ref_point_behind_cog_m))
    vmsim::fuzz::finding("viewer_config", "ref_point_behind_cog_m accepted not finite");
  for (const double v : {-1.0, 0.0, 1.0, 2.0, 2.5, 1e300, std::nan("")}) {
    (void)vmsim::viewer::automation_mode_text(c.scene, true, v);
  }
  (void)vmsim::viewer::automation_mode_text(c.scene, false, 0.0);
  return 0;
}
