// Fixed-bin duration histograms: bins, quantiles, exact extremes.
#include "runtime/sched/histogram.h"

#include <gtest/gtest.h>

namespace vmsim {
namespace {

TEST(Histogram, FineAndCoarseBinsAndOverflow) {
  Histogram h;
  h.record(500);         // 0.5 us -> bin 0
  h.record(999'999);     // bin 999
  h.record(1'000'000);   // first coarse bin
  h.record(20'000'000);  // 20 ms: overflow
  EXPECT_EQ(h.count(), 4u);
  EXPECT_EQ(h.bin(0), 1u);
  EXPECT_EQ(h.bin(999), 1u);
  EXPECT_EQ(h.bin(Histogram::kFineBins), 1u);
  EXPECT_EQ(h.bin(Histogram::kBins - 1), 1u);
  EXPECT_EQ(h.min_ns(), 500);
  EXPECT_EQ(h.max_ns(), 20'000'000);
  EXPECT_EQ(Histogram::bin_lower_ns(Histogram::kFineBins + 1), 1'010'000);
  EXPECT_EQ(h.count_at_or_above(1'000'000), 2u);
}

TEST(Histogram, QuantilesAreBinUpperEdgesCappedByTheMaximum) {
  Histogram h;
  for (int i = 0; i < 99; ++i) h.record(10'400);  // 10.4 us
  h.record(300'000);                              // one at 300 us
  EXPECT_EQ(h.quantile_ns(0.5), 11'000);
  EXPECT_EQ(h.quantile_ns(0.99), 11'000);
  EXPECT_EQ(h.quantile_ns(1.0), 300'000);
  EXPECT_NEAR(h.mean_ns(), (99 * 10'400 + 300'000) / 100.0, 1e-9);
  Histogram empty;
  EXPECT_EQ(empty.quantile_ns(0.5), 0);
  EXPECT_EQ(empty.max_ns(), 0);
}

}  // namespace
}  // namespace vmsim
