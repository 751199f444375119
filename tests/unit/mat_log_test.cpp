// MAT logs: field names made MATLAB identifiers, and the file read back with libmatio.
#include "runtime/log/mat_log.h"

#include <gtest/gtest.h>
#include <matio.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

namespace vmsim {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  auto d = fs::temp_directory_path() / ("vmsim_mat_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(MatFieldNames, MapsBusNamesToIdentifiersAndResolvesCollisionsInOrder) {
  const std::vector<std::string> names = {
      "operator.steering_rad", "operator_steering_rad", "2nd", "end", "time", "p[0]", "p(0)",
      std::string(70, 'a'),    std::string(70, 'a')};
  const std::string time = "time";
  const auto f = mat_field_names(names, std::span(&time, 1));
  ASSERT_EQ(f.size(), names.size());
  EXPECT_EQ(f[0], "operator_steering_rad");
  EXPECT_EQ(f[1], "operator_steering_rad_2") << "taken by the first: a suffix";
  EXPECT_EQ(f[2], "x2nd") << "an identifier starts with a letter";
  EXPECT_EQ(f[3], "end_") << "a keyword is no field name";
  EXPECT_EQ(f[4], "time_2") << "time is the time's field";
  EXPECT_EQ(f[5], "p_0_");
  EXPECT_EQ(f[6], "p_0__2");
  EXPECT_EQ(f[7], std::string(63, 'a')) << "MATLAB's 63 characters";
  EXPECT_EQ(f[8], std::string(61, 'a') + "_2");
}

std::vector<double> column_of(matvar_t* s, const char* field) {
  matvar_t* v = Mat_VarGetStructFieldByName(s, field, 0);
  if (v == nullptr || v->class_type != MAT_C_DOUBLE || v->dims[1] != 1) return {};
  const auto* d = static_cast<const double*>(v->data);
  return std::vector<double>(d, d + v->dims[0]);
}

std::string text_of(matvar_t* v) {
  if (v == nullptr || v->class_type != MAT_C_CHAR) return "?";
  return std::string(static_cast<const char*>(v->data), v->nbytes);
}

TEST(MatLog, WritesTheStructTheUnitsAndTheSignalTableAndRenamesOnClose) {
  const auto dir = temp_dir();
  const auto path = (dir / "run-1.mat").string();
  MatLog log(4, false);
  const MatLog::Column cols[] = {{"t", "s"}, {"operator.steering_rad", "rad"}, {"count", ""}};
  log.open(path, cols);
  EXPECT_TRUE(fs::exists(path + ".part"));
  EXPECT_EQ(log.variable(), "run_1");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double rows[3][3] = {{0.0, 0.1, 1}, {0.5, nan, 2}, {1.0, -1e-300, 3}};
  for (const auto& r : rows) log.write_row(r);
  EXPECT_FALSE(log.failed());
  log.close();
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_EQ(log.rows_on_disk(), 3);

  mat_t* mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  EXPECT_EQ(Mat_GetVersion(mat), MAT_FT_MAT5);
  matvar_t* s = Mat_VarRead(mat, "run_1");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->class_type, MAT_C_STRUCT);
  EXPECT_EQ(column_of(s, "time"), (std::vector<double>{0.0, 0.5, 1.0}));
  const auto steer = column_of(s, "operator_steering_rad");
  ASSERT_EQ(steer.size(), 3u);
  EXPECT_EQ(steer[0], 0.1);
  EXPECT_TRUE(std::isnan(steer[1]));
  EXPECT_EQ(steer[2], -1e-300);
  EXPECT_EQ(column_of(s, "count"), (std::vector<double>{1, 2, 3}));
  matvar_t* u = Mat_VarRead(mat, "run_1_units");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(text_of(Mat_VarGetStructFieldByName(u, "time", 0)), "s");
  EXPECT_EQ(text_of(Mat_VarGetStructFieldByName(u, "operator_steering_rad", 0)), "rad");
  EXPECT_EQ(text_of(Mat_VarGetStructFieldByName(u, "count", 0)), "");
  matvar_t* t = Mat_VarRead(mat, "run_1_signals");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->class_type, MAT_C_CELL);
  ASSERT_EQ(t->dims[0], 3u);
  ASSERT_EQ(t->dims[1], 3u);
  EXPECT_EQ(text_of(Mat_VarGetCell(t, 1)), "operator_steering_rad");
  EXPECT_EQ(text_of(Mat_VarGetCell(t, 3 + 1)), "operator.steering_rad");
  EXPECT_EQ(text_of(Mat_VarGetCell(t, 6 + 1)), "rad");
  EXPECT_EQ(text_of(Mat_VarGetCell(t, 3 + 0)), "t");
  Mat_VarFree(s);
  Mat_VarFree(u);
  Mat_VarFree(t);
  Mat_Close(mat);
  fs::remove_all(dir);
}

TEST(MatLog, PastItsReservedRowsARowIsRefusedAndTheRowsBeforeAreKeptAsPart) {
  const auto dir = temp_dir();
  const auto path = (dir / "short.mat").string();
  {
    MatLog log(2, false);
    const MatLog::Column cols[] = {{"t", "s"}, {"x", "m"}};
    log.open(path, cols);
    const double r[] = {1.0, 2.0};
    for (int i = 0; i < 3; ++i) log.write_row(r);
    EXPECT_TRUE(log.failed()) << "the memory was allocated for 2 rows";
    EXPECT_EQ(log.rows(), 2);
    EXPECT_NE(log.error().find("more rows than the run's duration gives"), std::string::npos) << log.error();
    EXPECT_THROW(log.close(), std::runtime_error);
  }
  EXPECT_FALSE(fs::exists(path)) << "a failed log is never renamed";
  mat_t* mat = Mat_Open((path + ".part").c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr) << "the .part holds the rows kept";
  matvar_t* s = Mat_VarRead(mat, "short");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(column_of(s, "x"), (std::vector<double>{2.0, 2.0}));
  Mat_VarFree(s);
  Mat_Close(mat);

  MatLog growing(1, true);
  const MatLog::Column cols[] = {{"t", "s"}};
  growing.open((dir / "grow.mat").string(), cols);
  const double r[] = {1.0};
  for (int i = 0; i < 1000; ++i) growing.write_row(r);
  EXPECT_FALSE(growing.failed()) << "a writer thread's log grows";
  growing.close();
  EXPECT_EQ(growing.rows_on_disk(), 1000);
  fs::remove_all(dir);
}

TEST(MatLog, ARunLongerThanAMatFileHoldsIsRefusedAtOpen) {
  MatLog log(300'000'000, false);  // 2 columns: 4.8 GB
  const MatLog::Column cols[] = {{"t", "s"}, {"x", "m"}};
  try {
    log.open((temp_dir() / "huge.mat").string(), cols);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("more than a MAT v5 variable holds (2 GiB)"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(log.is_open());
}

TEST(MatLog, OpenFailureNamesThePath) {
  MatLog log(1, false);
  const MatLog::Column cols[] = {{"t", "s"}};
  try {
    log.open("/nonexistent_dir_vmsim/x.mat", cols);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_vmsim/x.mat.part"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vmsim
