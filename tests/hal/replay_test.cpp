#include "hal/replay/replay_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "runtime/log/csv_log.h"
#include "tests/support/alloc_counter.h"

namespace vmsim::hal::replay {
namespace {

class Replay : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const auto p = std::filesystem::temp_directory_path() /
                   ("vmsim_replay_" + std::to_string(::getpid()) + "_" + std::to_string(n_++) + ".csv");
    std::ofstream(p) << text;
    files_.push_back(p);
    return p.string();
  }
  void TearDown() override {
    for (const auto& f : files_) std::filesystem::remove(f);
  }
  std::string error_of(const std::string& text) {
    try {
      load_operator_log(write(text));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  }
  std::vector<std::filesystem::path> files_;
  int n_ = 0;
};

TEST_F(Replay, PlaysBackByTimeWithInterpolationAndHeldButtons) {
  const auto path = write(
      "t [s],steering_wheel_angle_rad [rad],axis0 [1],buttons [1]\n"
      "10.0,0.0,0.0,0\n"
      "10.5,1.0,-0.5,3\n"
      "11.0,1.0,0.5,0\n");
  ReplaySource src({.name = "r", .path = path});
  EXPECT_TRUE(src.channels().has(Channel::steering_wheel_angle));
  EXPECT_TRUE(src.channels().has(Channel::axis0));
  EXPECT_FALSE(src.channels().has(Channel::throttle));
  ASSERT_TRUE(src.open());
  OperatorInputs in;
  in.throttle = 0.7;    // not in the log: left alone
  src.poll(100.0, in);  // the first poll maps to the first row
  EXPECT_TRUE(in.valid);
  EXPECT_DOUBLE_EQ(in.steering_wheel_angle_rad, 0.0);
  src.poll(100.25, in);
  EXPECT_DOUBLE_EQ(in.steering_wheel_angle_rad, 0.5);
  EXPECT_DOUBLE_EQ(in.axes[0], -0.25);
  EXPECT_EQ(in.buttons, 0u) << "buttons hold the previous row";
  src.poll(100.75, in);
  EXPECT_DOUBLE_EQ(in.axes[0], 0.0);
  EXPECT_EQ(in.buttons, 3u);
  EXPECT_DOUBLE_EQ(in.throttle, 0.7);
  src.poll(101.0, in);
  EXPECT_TRUE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[0], 0.5);
  src.poll(101.01, in);
  EXPECT_FALSE(in.valid) << "after the end";
  EXPECT_TRUE(src.finished());
  EXPECT_DOUBLE_EQ(in.axes[0], 0.0);
  EXPECT_FALSE(src.status().connected);
}

TEST_F(Replay, LoopsAndStartsWhereAsked) {
  const auto path = write("t [s],axis1 [1]\n0,0\n1,1\n2,0\n");
  ReplaySource src({.name = "r", .path = path, .start_at_s = 0.5, .loop = true});
  src.open();
  OperatorInputs in;
  src.poll(0.0, in);
  EXPECT_DOUBLE_EQ(in.axes[1], 0.5);
  src.poll(2.0, in);  // log time 2.5 -> 0.5 after the loop
  EXPECT_TRUE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[1], 0.5);
}

TEST_F(Replay, ValidColumnZeroGivesNeutral) {
  const auto path = write("t [s],axis0 [1],valid [1]\n0,0.5,1\n1,0.5,0\n2,0.5,1\n");
  ReplaySource src({.name = "r", .path = path, .interpolate = false});
  src.open();
  OperatorInputs in;
  src.poll(0.0, in);
  EXPECT_TRUE(in.valid);
  src.poll(1.5, in);
  EXPECT_FALSE(in.valid);
  EXPECT_DOUBLE_EQ(in.axes[0], 0.0);
}

TEST_F(Replay, ReadsWhatTheRecorderWritesThroughCsvLog) {
  const auto path =
      std::filesystem::temp_directory_path() / ("vmsim_rec_" + std::to_string(::getpid()) + ".csv");
  files_.push_back(path);
  std::vector<CsvLog::Column> cols;
  for (const auto& c : kOperatorLogColumns) cols.push_back({c.name, c.unit});
  CsvLog log;
  log.open(path.string(), cols);
  std::array<double, kOperatorLogColumns.size()> row{};
  for (int i = 0; i < 5; ++i) {
    OperatorInputs in;
    in.steering_wheel_angle_rad = 0.1 * i;
    in.brake = 0.2;
    in.axes[7] = -0.3;
    in.buttons = 0x80000001u;
    in.valid = true;
    operator_log_row(0.01 * i, in, row);
    log.write_row(row);
  }
  log.close();
  ReplaySource src({.name = "r", .path = path.string()});
  src.open();
  OperatorInputs in;
  src.poll(5.0, in);
  src.poll(5.03, in);
  EXPECT_NEAR(in.steering_wheel_angle_rad, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(in.brake, 0.2);
  EXPECT_DOUBLE_EQ(in.axes[7], -0.3);
  EXPECT_EQ(in.buttons, 0x80000001u);
  EXPECT_EQ(src.channels().analog, ChannelSet::all().analog);
}

TEST_F(Replay, BadFilesNameLineColumnAndValue) {
  EXPECT_NE(error_of("").find(":1: empty file"), std::string::npos);
  EXPECT_NE(error_of("t [s],axis9 [1]\n").find(":1: unknown column \"axis9\""), std::string::npos);
  EXPECT_NE(error_of("t [s],brake [rad]\n").find("column \"brake\" has unit [rad], expected [1]"),
            std::string::npos);
  EXPECT_NE(error_of("axis0 [1]\n").find("no time column"), std::string::npos);
  EXPECT_NE(error_of("t,axis0\n").find("is not \"name [unit]\""), std::string::npos);
  const std::string e = error_of("t [s],axis0 [1]\n0,0\n1,abc\n");
  EXPECT_NE(e.find(":3: column \"axis0\": \"abc\" is not a finite number"), std::string::npos) << e;
  EXPECT_NE(error_of("t [s],axis0 [1]\n0,nan\n").find(":2: column \"axis0\": \"nan\""), std::string::npos);
  EXPECT_NE(error_of("t [s],axis0 [1]\n0,0\n0,1\n").find(":3: column \"t\": 0 does not increase"),
            std::string::npos);
  EXPECT_NE(error_of("t [s],axis0 [1]\n0\n").find(":2: 1 cells, the header has 2"), std::string::npos);
  EXPECT_NE(error_of("t [s],buttons [1]\n0,1.5\n").find("not a 32-bit unsigned integer"), std::string::npos);
  EXPECT_NE(error_of("t [s],valid [1]\n0,2\n").find("neither 0 nor 1"), std::string::npos);
  EXPECT_NE(error_of("t [s],clutch [1]\n0,5.2\n")
                .find(":2: column \"clutch\": \"5.2\" is outside the channel's range [0, 1] 1"),
            std::string::npos)
      << error_of("t [s],clutch [1]\n0,5.2\n");
  EXPECT_NE(error_of("t [s],steering_wheel_angle_rad [rad]\n0,-13\n").find("outside the channel's range"),
            std::string::npos);
  // The time column's own cell is named, wherever the column stands.
  EXPECT_NE(error_of("axis0 [1],t [s]\n0.5,1\n0.5,1\n").find(":3: column \"t\": 1 does not increase"),
            std::string::npos);
  EXPECT_NE(error_of("t [s]\n").find("no data rows"), std::string::npos);
  EXPECT_THROW(ReplaySource({.name = "r", .path = "/nonexistent/x.csv"}), std::runtime_error);
}

TEST_F(Replay, PollAllocatesNothing) {
  std::string text = "t [s],axis0 [1],buttons [1]\n";
  for (int i = 0; i < 1000; ++i)
    text += std::to_string(i * 0.01) + "," + std::to_string((i % 7) * 0.1) + ",1\n";
  ReplaySource src({.name = "r", .path = write(text), .loop = true});
  src.open();
  OperatorInputs in;
  test::Counting guard;
  for (int i = 0; i < 50000; ++i) src.poll(i * 0.0005, in);
  EXPECT_EQ(guard.allocations(), 0);
}

}  // namespace
}  // namespace vmsim::hal::replay
