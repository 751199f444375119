// CSV logs: header with units, full precision, and no complete-looking file after a failure.
#include "runtime/log/csv_log.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace vmsim {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

fs::path temp_dir() {
  auto d = fs::temp_directory_path() / ("vmsim_csv_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(CsvLog, WritesHeaderWithUnitsAndRenamesOnClose) {
  const auto dir = temp_dir();
  const auto path = (dir / "a.csv").string();
  CsvLog log;
  const CsvLog::Column cols[] = {{"t", "s"}, {"roll_rad", "rad"}};
  log.open(path, cols);
  EXPECT_TRUE(fs::exists(path + ".part"));
  EXPECT_FALSE(fs::exists(path));
  const double r1[] = {0.0, 0.1};
  const double r2[] = {0.5, std::nan("")};
  log.write_row(r1);
  log.write_row(r2);
  log.close();
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_EQ(slurp(path), "t [s],roll_rad [rad]\n0,0.10000000000000001\n0.5,nan\n");
  fs::remove_all(dir);
}

// The numbers are printf's "%.17g" text (what every earlier log holds, and what a reader expects):
// special values, subnormals, the extremes and 300000 random values (bit patterns and a uniform range), 48 to
// a row.
TEST(CsvLog, NumbersAreTheTextOfPrintfsPercent17g) {
  const auto dir = temp_dir();
  const auto path = (dir / "n.csv").string();
  constexpr size_t kColumns = 48;
  std::vector<CsvLog::Column> cols;
  for (size_t i = 0; i < kColumns; ++i) cols.push_back({"c" + std::to_string(i), "1"});
  std::vector<double> values = {0.0,    -0.0,    std::nan(""), -std::nan(""),          HUGE_VAL,    -HUGE_VAL,
                                5e-324, -1e-310, 1e-300,       1.7976931348623157e308, 0.1,         1.0 / 3.0,
                                100.0,  1e16,    1e17,         9.9999999999999995e16,  123456789.0, -2.5e-5};
  std::mt19937_64 bits(7);
  std::uniform_real_distribution<double> u(-1e4, 1e4);
  while (values.size() % kColumns != 0 || values.size() < 300000) {
    const std::uint64_t b = bits();
    double v;
    std::memcpy(&v, &b, sizeof v);
    values.push_back(values.size() % 2 == 0 ? v : u(bits));
  }
  CsvLog log;
  log.open(path, cols);
  for (size_t r = 0; r < values.size(); r += kColumns) log.write_row(std::span(values).subspan(r, kColumns));
  log.close();
  std::string expected;
  for (size_t i = 0; i < values.size(); ++i) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", values[i]);
    expected += b;
    expected += (i + 1) % kColumns == 0 ? "\n" : ",";
  }
  const std::string text = slurp(path);
  const std::string rows = text.substr(text.find('\n') + 1);
  EXPECT_EQ(rows.size(), expected.size());
  EXPECT_TRUE(rows == expected)
      << "first difference at byte "
      << std::mismatch(rows.begin(), rows.end(), expected.begin(), expected.end()).first - rows.begin();
  fs::remove_all(dir);
}

TEST(CsvLog, WithoutCloseOnlyThePartFileRemains) {
  const auto dir = temp_dir();
  const auto path = (dir / "b.csv").string();
  {
    CsvLog log;
    const CsvLog::Column cols[] = {{"t", "s"}};
    log.open(path, cols);
    const double r[] = {1.0};
    log.write_row(r);
  }  // destroyed as after a failure: flushed, not renamed
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(slurp(path + ".part"), "t [s]\n1\n");
  fs::remove_all(dir);
}

TEST(CsvLog, OpenFailureNamesThePath) {
  CsvLog log;
  const CsvLog::Column cols[] = {{"t", "s"}};
  try {
    log.open("/nonexistent_dir_vmsim/x.csv", cols);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_vmsim/x.csv.part"), std::string::npos) << e.what();
  }
}

TEST(CsvLog, AWriteErrorIsKeptAndNoRowCountsAsWrittenThatDidNotReachTheFile) {
  const auto dir = temp_dir();
  const auto path = (dir / "full.csv").string();
  fs::remove(path + ".part");
  fs::create_symlink("/dev/full", path + ".part");  // every write: ENOSPC
  CsvLog log;
  const CsvLog::Column cols[] = {{"t", "s"}, {"x", "m"}};
  log.open(path, cols);
  const double r[] = {1.0, 2.0};
  for (int i = 0; i < 100000 && !log.failed(); ++i) log.write_row(r);  // 4 bytes a row: past 64 KiB
  EXPECT_TRUE(log.failed()) << "a full buffer must have met the full device";
  EXPECT_EQ(log.rows_on_disk(), 0);
  EXPECT_NE(log.error().find("No space left on device"), std::string::npos) << log.error();
  EXPECT_NE(log.error().find("(folder " + dir.string() + ")"), std::string::npos) << log.error();
  EXPECT_THROW(log.close(), std::runtime_error);
  EXPECT_FALSE(fs::exists(path)) << "a log that failed is never renamed to its final name";
  fs::remove_all(dir);
}

TEST(CsvLog, RowsOnDiskCountsTheWholeRowsOfEachFlush) {
  const auto dir = temp_dir();
  const auto path = (dir / "c.csv").string();
  CsvLog log;
  const CsvLog::Column cols[] = {{"t", "s"}};
  log.open(path, cols);
  const double r[] = {1.0};
  log.write_row(r);
  log.write_row(r);
  EXPECT_EQ(log.rows(), 2);
  EXPECT_EQ(log.rows_on_disk(), 0) << "still in the buffer";
  log.flush();
  EXPECT_EQ(log.rows_on_disk(), 2);
  log.write_row(r);
  log.close();
  EXPECT_EQ(log.rows_on_disk(), 3);
  EXPECT_EQ(slurp(path), "t [s]\n1\n1\n1\n");
  fs::remove_all(dir);
}

TEST(CsvLog, AFailedRenameLeavesThePartFileAndSaysSo) {
  const auto dir = temp_dir();
  const auto path = (dir / "d.csv").string();
  CsvLog log;
  const CsvLog::Column cols[] = {{"t", "s"}};
  log.open(path, cols);
  fs::create_directories(fs::path(path) / "in_the_way");  // a non-empty folder of the final name
  try {
    log.close();
    FAIL() << "the rename cannot succeed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot rename " + path + ".part"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(path + ".part"));
  fs::remove_all(dir);
}

long lines_in(const std::string& text) {
  return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

// The flush interval on virtual time: the header at open(), then the rows once the interval has
// passed since the last flush, and not before.
TEST(CsvLog, FlushIfDueWritesTheRowsOncePerIntervalOfTheClockItIsGiven) {
  const auto dir = temp_dir();
  const auto path = (dir / "timed.csv").string();
  CsvLog log;
  log.set_flush_interval_ns(500'000'000);
  const CsvLog::Column cols[] = {{"t", "s"}, {"x", "m"}};
  log.open(path, cols);
  EXPECT_EQ(slurp(path + ".part"), "t [s],x [m]\n") << "the header reaches the file at open()";
  const std::int64_t t0 = 7'000'000'000;
  EXPECT_FALSE(log.flush_if_due(t0)) << "the first call starts the interval";
  const double r[] = {1.0, 2.0};
  for (int i = 0; i < 10; ++i) {
    log.write_row(r);
    EXPECT_FALSE(log.flush_if_due(t0 + i * 49'000'000)) << "row " << i << ": inside the interval";
  }
  EXPECT_EQ(lines_in(slurp(path + ".part")), 1) << "no row before the interval has passed";
  EXPECT_TRUE(log.flush_if_due(t0 + 500'000'000));
  EXPECT_EQ(log.rows_on_disk(), 10);
  EXPECT_EQ(lines_in(slurp(path + ".part")), 11);
  log.write_row(r);
  EXPECT_FALSE(log.flush_if_due(t0 + 999'999'999)) << "the next interval starts at the last flush";
  EXPECT_TRUE(log.flush_if_due(t0 + 1'000'000'000));
  EXPECT_EQ(log.rows_on_disk(), 11);
  EXPECT_FALSE(log.flush_if_due(t0 + 2'000'000'000)) << "nothing buffered: nothing to write";
  log.close();

  CsvLog every;
  every.set_flush_interval_ns(0);
  every.open((dir / "every.csv").string(), cols);
  for (int i = 1; i <= 3; ++i) {
    every.write_row(r);
    EXPECT_TRUE(every.flush_if_due(t0)) << "interval 0: after every row, the clock standing still";
    EXPECT_EQ(every.rows_on_disk(), i);
  }
  every.close();
  fs::remove_all(dir);
}

// A file-size limit cuts a write() short in the middle of a row: the file is cut back to its last
// whole row, and rows_on_disk() counts exactly the rows in it.
TEST(CsvLog, AShortWriteThenAnErrorLeavesWholeRowsOnly) {
  const auto dir = temp_dir();
  const auto path = (dir / "limited.csv").string();
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit low = old;
  low.rlim_cur = 10007;  // not on a row boundary
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &low), 0);
  CsvLog log;
  const CsvLog::Column cols[] = {{"t", "s"}, {"x", "m"}};
  log.open(path, cols);
  const double r[] = {0.125, 123456.5};  // "0.125,123456.5\n": 15 bytes
  for (int i = 0; i < 100000 && !log.failed(); ++i) log.write_row(r);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &old), 0);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(log.failed());
  EXPECT_NE(log.error().find("File too large"), std::string::npos) << log.error();
  const std::string text = slurp(path + ".part");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "a cut-off last row was left in the file";
  EXPECT_LE(text.size(), 10007u);
  EXPECT_GT(text.size(), 10007u - 15u) << "the whole rows before the limit stay";
  EXPECT_EQ(log.rows_on_disk(), lines_in(text) - 1);
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) ASSERT_EQ(line, "0.125,123456.5");
  EXPECT_THROW(log.close(), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vmsim
