// The viewer's data model, kinematics, config and frame building (no SDL, no GL, no DDS).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "runtime/core/config_node.h"
#include "runtime/viewer/config.h"
#include "runtime/viewer/frame.h"
#include "runtime/viewer/geometry.h"
#include "runtime/viewer/series.h"
#include "runtime/viewer/stats.h"
#include "runtime/viewer/viewer_model.h"

namespace vmsim::viewer {
namespace {

TEST(History, KeepsTheNewestSamplesOldestFirst) {
  History h(4);
  for (int i = 0; i < 6; ++i) h.push(i, 10.0 * i);
  ASSERT_EQ(h.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(h.t(i), static_cast<double>(i + 2));
    EXPECT_EQ(h.v(i), 10.0 * static_cast<double>(i + 2));
  }
  h.clear();
  EXPECT_EQ(h.size(), 0u);
}

TEST(History, LowerBoundFindsTheFirstSampleAtOrAfter) {
  History h(8);
  EXPECT_EQ(h.lower_bound(0.0), 0u);
  for (int i = 0; i < 11; ++i) h.push(0.5 * i, i);  // wraps: keeps t = 1.5 .. 5.0
  EXPECT_EQ(h.lower_bound(-1.0), 0u);
  EXPECT_EQ(h.lower_bound(1.5), 0u);
  EXPECT_EQ(h.lower_bound(1.6), 1u);
  EXPECT_EQ(h.t(h.lower_bound(3.0)), 3.0);
  EXPECT_EQ(h.lower_bound(5.0), 7u);
  EXPECT_EQ(h.lower_bound(9.0), 8u);
}

TEST(ViewerModel, LatestValueAndHistoryPerSignal) {
  ViewerModel m(1.0, 100.0);
  EXPECT_FALSE(m.has("a"));
  EXPECT_EQ(m.get("a", 7.0), 7.0);
  for (int k = 0; k < 300; ++k) {
    m.begin_sample(0.01 * k, 100.0 + 0.01 * k);
    m.set("a", k);
  }
  EXPECT_EQ(m.get("a"), 299.0);
  ASSERT_NE(m.channel("a"), nullptr);
  EXPECT_EQ(m.channel("a")->history.size(), 100u);  // 1 s at 100 Hz
  EXPECT_NEAR(m.time_s(), 2.99, 1e-12);
}

TEST(ViewerModel, SameTimeFromTwoTopicsDoesNotDuplicateHistory) {
  ViewerModel m;
  m.begin_sample(1.0, 0.0);
  m.set("a", 1.0);
  m.begin_sample(1.0, 0.0);
  m.set("a", 2.0);
  EXPECT_EQ(m.get("a"), 2.0);
  EXPECT_EQ(m.channel("a")->history.size(), 1u);
}

TEST(ViewerModel, HistoriesKeepEachSamplesOwnTime) {
  // One frame takes topic A's samples at t = 1.00 .. 1.04, then topic B's of the same times.
  ViewerModel m;
  for (int k = 0; k < 5; ++k) {
    m.begin_sample(1.0 + 0.01 * k, 0.0);
    m.set("a", k);
  }
  for (int k = 0; k < 5; ++k) {
    m.begin_sample(1.0 + 0.01 * k, 0.0);
    m.set("b", 10 + k);
  }
  EXPECT_EQ(m.restarts(), 0u);
  EXPECT_NEAR(m.time_s(), 1.04, 1e-12);
  const History& b = m.channel("b")->history;
  ASSERT_EQ(b.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(b.t(k), 1.0 + 0.01 * static_cast<double>(k), 1e-12);
}

TEST(ViewerModel, AnOlderSampleOfAnotherTopicIsNoRestart) {
  // A slow frame: topic 0 is taken up to t = 10, then topic 1's backlog from t = 8.
  ViewerModel m;
  m.begin_sample(10.0, 0.0, 0);
  m.set("a", 1.0);
  m.begin_sample(8.0, 0.0, 1);
  m.set("b", 1.0);
  m.begin_sample(8.01, 0.0, 1);
  EXPECT_EQ(m.restarts(), 0u);
  EXPECT_TRUE(m.has("a"));
  EXPECT_EQ(m.time_s(), 10.0);
  // Topic 1 starting over is.
  m.begin_sample(0.0, 1.0, 1);
  EXPECT_EQ(m.restarts(), 1u);
  EXPECT_FALSE(m.has("a"));
  // And then topic 0 from the new run is not a second restart.
  m.begin_sample(0.01, 1.0, 0);
  EXPECT_EQ(m.restarts(), 1u);
}

TEST(ViewerModel, ReceivingUsesTheCallersWallClock) {
  ViewerModel m;
  EXPECT_FALSE(m.receiving(0.0));
  EXPECT_TRUE(std::isinf(m.silence_s(5.0)));
  m.begin_sample(0.0, 10.0);
  EXPECT_TRUE(m.receiving(10.5));
  EXPECT_FALSE(m.receiving(11.5));
  EXPECT_DOUBLE_EQ(m.silence_s(13.0), 3.0);
}

TEST(ViewerModel, SimulatorRestartClearsHistoriesAndIsCounted) {
  ViewerModel m;
  for (int k = 0; k < 500; ++k) {
    m.begin_sample(0.01 * k, 0.01 * k);
    m.set("a", 1.0);
  }
  m.status().sim_time_s = 4.99;
  m.status().received = true;
  m.status().scenario = "demo";
  // Jitter between topics (a slightly older time) is not a restart.
  m.begin_sample(4.9, 5.0);
  EXPECT_EQ(m.restarts(), 0u);
  // A new run starts again at t = 0.
  m.begin_sample(0.0, 6.0);
  m.set("b", 2.0);
  EXPECT_EQ(m.restarts(), 1u);
  EXPECT_FALSE(m.has("a"));
  EXPECT_TRUE(m.has("b"));
  EXPECT_FALSE(m.status().received);
  EXPECT_EQ(m.status().scenario, "demo");
  EXPECT_EQ(m.time_s(), 0.0);
}

TEST(Geometry, DescriptionParametersOverrideTheDefaults) {
  Geometry g = Geometry::plant_defaults();
  EXPECT_TRUE(g.set_parameter("boom_length_m", 5.0));
  EXPECT_EQ(g.arm.boom_length_m, 5.0);
  EXPECT_TRUE(g.set_parameter("wheelbase_m", 4.5));
  EXPECT_EQ(g.wheelbase_m, 4.5);
  EXPECT_FALSE(g.set_parameter("chassis_mass_kg", 1.0));
  EXPECT_FALSE(g.set_parameter("arm_length_m", std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(g.arm.arm_length_m, Geometry::plant_defaults().arm.arm_length_m);
}

class ConfigFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("viewer_config_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml");
    std::ofstream(path_) << text;
    return path_.string();
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_;
};

TEST_F(ConfigFile, ReplacesPlotsAndSceneNames) {
  const ViewerConfig c =
      load_config(write("window_s: 10\n"
                        "plots:\n"
                        "  - title: Speed\n"
                        "    unit: km/h\n"
                        "    series:\n"
                        "      - {signal: chassis.vx_B_mps, label: v, scale: 3.6}\n"
                        "      - {signal: ref.speed_mps, dashed: true, scale: 3.6}\n"
                        "scene:\n"
                        "  tool_ref_x: my.ref_x\n"));
  EXPECT_EQ(c.window_s, 10.0);
  ASSERT_EQ(c.plots.size(), 1u);
  EXPECT_EQ(c.plots[0].unit, "km/h");
  ASSERT_EQ(c.plots[0].series.size(), 2u);
  EXPECT_EQ(c.plots[0].series[1].label, "ref.speed_mps");
  EXPECT_TRUE(c.plots[0].series[1].dashed);
  EXPECT_EQ(c.plots[0].series[0].scale, 3.6);
  EXPECT_EQ(c.scene.tool_ref_x, "my.ref_x");
  EXPECT_EQ(c.scene.tool_ref_y, SceneSpec{}.tool_ref_y);
}

TEST_F(ConfigFile, UnknownKeyNamesFileLineAndKey) {
  const std::string path = write("plots:\n  - title: A\n    series:\n      - {signal: a, colour: red}\n");
  try {
    load_config(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(":4:"), std::string::npos) << what;
    EXPECT_NE(what.find("colour"), std::string::npos) << what;
  }
}

TEST(ConfigText, ReadsAsTheFileDoesAndErrorsNameTheGivenName) {
  const ViewerConfig c = parse_config("window_s: 10\nscene: {tool_ref_x: my.ref_x}\n", "mine.yaml");
  EXPECT_EQ(c.window_s, 10.0);
  EXPECT_EQ(c.scene.tool_ref_x, "my.ref_x");
  EXPECT_EQ(c.plots.size(), default_config().plots.size());
  try {
    parse_config("history_s: 30\nwindow_s: 0.5\n", "mine.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mine.yaml:2:"), std::string::npos) << what;
    EXPECT_NE(what.find("window_s"), std::string::npos) << what;
  }
}

TEST(DefaultConfig, HasTheIssuesPanels) {
  const ViewerConfig c = default_config();
  ASSERT_EQ(c.plots.size(), 5u);
  int desired = 0;
  for (const SeriesSpec& s : c.plots[1].series) desired += s.dashed;
  EXPECT_EQ(desired, 4);  // one desired velocity per joint
}

TEST(DefaultConfig, AutomationModeText) {
  const SceneSpec s;
  EXPECT_EQ(automation_mode_text(s, false, 2.0), "");
  EXPECT_EQ(automation_mode_text(s, true, 2.0), "cooperative");
  EXPECT_EQ(automation_mode_text(s, true, 1.0), "non-cooperative");
  EXPECT_EQ(automation_mode_text(s, true, 7.0), "7");
  EXPECT_EQ(automation_mode_text(s, true, 1.5), "1.5");
  EXPECT_EQ(automation_mode_text(s, true, std::numeric_limits<double>::quiet_NaN()), "invalid");
}

TEST(Frame, WorldReferencesGiveTheTipError) {
  ViewerModel m;
  const Geometry g = Geometry::plant_defaults();
  const SceneSpec spec;
  Trail tip, ref, tool_ref;
  m.begin_sample(1.0, 1.0);
  m.set("chassis.x_W_m", 10.0);
  m.set("chassis.y_W_m", 0.0);
  m.set("chassis.z_W_m", 1.3);
  SceneInput in = make_scene(m, g, spec, tip, ref, tool_ref, false);
  EXPECT_FALSE(in.has_tool_ref);
  EXPECT_FALSE(in.has_vehicle_ref);
  EXPECT_FALSE(in.road_from_signals);
  EXPECT_FALSE(m.has("view.tool_error_m"));

  // A reference 0.5 m above the tip.
  const Vec3 tip_W = in.links.tip_W;
  m.begin_sample(1.01, 1.01);
  m.set(spec.tool_ref_x, tip_W.x);
  m.set(spec.tool_ref_y, tip_W.y);
  m.set(spec.tool_ref_z, tip_W.z + 0.5);
  in = make_scene(m, g, spec, tip, ref, tool_ref, false);
  EXPECT_TRUE(in.has_tool_ref);
  EXPECT_FALSE(in.has_obstacle);
  EXPECT_NEAR(m.get("view.tool_error_m"), 0.5, 1e-9);
}

// The road task's obstacle: drawn where it says, hidden while its radius is 0 (none ahead).
TEST(Frame, ObstacleFromTheRoadTask) {
  ViewerModel m;
  const Geometry g = Geometry::plant_defaults();
  const SceneSpec spec;
  Trail tip, ref, tool_ref;
  m.begin_sample(1.0, 1.0);
  m.set(spec.obstacle_x, 12.0);
  m.set(spec.obstacle_y, -6.0);
  m.set(spec.obstacle_radius, 0.3);
  SceneInput in = make_scene(m, g, spec, tip, ref, tool_ref, false);
  ASSERT_TRUE(in.has_obstacle);
  EXPECT_EQ(in.obstacle_W.x, 12.0);
  EXPECT_EQ(in.obstacle_W.y, -6.0);
  EXPECT_EQ(in.obstacle_W.z, 0.0);
  EXPECT_EQ(in.obstacle_radius_m, 0.3);
  m.begin_sample(1.01, 1.01);
  m.set(spec.obstacle_radius, 0.0);
  in = make_scene(m, g, spec, tip, ref, tool_ref, false);
  EXPECT_FALSE(in.has_obstacle);
  m.begin_sample(1.02, 1.02);
  m.set(spec.obstacle_radius, 0.3);
  m.set(spec.obstacle_x, std::numeric_limits<double>::quiet_NaN());
  in = make_scene(m, g, spec, tip, ref, tool_ref, false);
  EXPECT_FALSE(in.has_obstacle);
}

// Road-frame references (the shared-control road task): on a straight road along +y the
// reference markers sit beside the machine by (reference - actual) lateral offset, to the left.
TEST(Frame, RoadReferencesOnAStraightRoad) {
  ViewerModel m;
  const Geometry g = Geometry::plant_defaults();
  const SceneSpec spec;
  Trail tip, ref, tool_ref;
  const double yaw = 1.5707963267948966;  // driving along +y, road heading the same
  m.begin_sample(2.0, 2.0);
  m.set("chassis.x_W_m", 5.0);
  m.set("chassis.y_W_m", 20.0);
  m.set("chassis.yaw_rad", yaw);
  m.set(spec.road_heading_error, 0.0);
  m.set(spec.road_s, 17.5);
  m.set(spec.road_vehicle_lateral, -5.0);  // 5 m right of the centre line, which is at x = 0
  m.set(spec.vehicle_ref_lateral, -4.0);
  m.set(spec.tool_lateral, -9.0);
  m.set(spec.tool_ref_lateral, -8.5);
  const SceneInput in = make_scene(m, g, spec, tip, ref, tool_ref, false);
  ASSERT_TRUE(in.road_from_signals);
  ASSERT_TRUE(in.has_vehicle_ref);
  ASSERT_TRUE(in.has_tool_ref);
  // Reference point 2.5 m behind the CoG (y = 17.5), 1 m further left (x - 1).
  EXPECT_NEAR(in.vehicle_ref_W.x, 4.0, 1e-9);
  EXPECT_NEAR(in.vehicle_ref_W.y, 17.5, 1e-9);
  EXPECT_NEAR(in.tool_ref_W.x, in.links.tip_W.x - 0.5, 1e-9);
  EXPECT_NEAR(in.tool_ref_W.y, in.links.tip_W.y, 1e-9);
  // The centre line runs along x = 0, its stations on whole multiples of 2 m of arc length.
  ASSERT_GT(in.road_centre_W.size(), 50u);
  for (const Vec3& p : in.road_centre_W) EXPECT_NEAR(p.x, 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(in.road_centre_W.front().y, 2.0), 0.0, 1e-9);  // s = y here
  EXPECT_LT(in.road_centre_W.front().y, 17.5 - 50.0);
  EXPECT_GT(in.road_centre_W.back().y, 17.5 + 100.0);
}

TEST(Frame, RoadCentreLineFollowsTheCurvature) {
  ViewerModel m;
  const SceneSpec spec;
  m.begin_sample(0.0, 0.0);
  m.set(spec.road_heading_error, 0.0);
  m.set(spec.road_vehicle_lateral, 0.0);
  m.set(spec.road_kappa, 0.01);  // 100 m radius, to the left
  m.set(spec.road_s, 0.0);
  Links l;
  l.chassis.p = {spec.ref_point_behind_cog_m, 0.0, 1.3};  // reference point at the origin
  double heading = 0.0;
  bool from_signals = false;
  const auto pts = road_centre_line(m, spec, l, heading, from_signals);
  ASSERT_TRUE(from_signals);
  for (const Vec3& p : pts) EXPECT_NEAR(std::hypot(p.x, p.y - 100.0), 100.0, 1e-9);  // on the circle
}

TEST(Trail, SkipsTinyStepsAndKeepsTheNewest) {
  Trail t(3, 0.1);
  t.push({0, 0, 0});
  t.push({0.01, 0, 0});
  EXPECT_EQ(t.points().size(), 1u);
  for (int i = 1; i <= 4; ++i) t.push({static_cast<double>(i), 0, 0});
  ASSERT_EQ(t.points().size(), 3u);
  EXPECT_EQ(t.points().front().x, 2.0);
  EXPECT_EQ(t.points().back().x, 4.0);
}

// Frame pacing on a virtual clock: 60 frames/s when the work fits, no catch-up burst after a
// slow frame, and the schedule stays on its grid (no drift from the time a frame takes).
TEST(FramePacer, PacesToTheRateAndRestartsAfterALateFrame) {
  FramePacer pacer(60.0, 0.0);
  const double p = 1.0 / 60.0;
  double t = 0.0;
  for (int i = 0; i < 10; ++i) {
    t += 0.004;  // 4 ms of work
    const double sleep = pacer.sleep_s(t);
    EXPECT_NEAR(sleep, p - 0.004 - (t - 0.004 - i * p), 1e-12);
    t += sleep;
    EXPECT_NEAR(t, (i + 1) * p, 1e-12);  // on the grid
  }
  t += 0.050;  // a 50 ms frame: late, no sleep, the schedule restarts at its end
  EXPECT_EQ(pacer.sleep_s(t), 0.0);
  t += 0.004;
  EXPECT_NEAR(pacer.sleep_s(t), p - 0.004, 1e-12);
}

TEST(FrameStats, PercentilesRateAndSampleRatesOnVirtualTime) {
  FrameStats s(1000);
  // 100 frames 1/60 s apart, the work 5 ms, except every 16th: 30 ms (and its interval 30 ms)
  double t = 10.0;
  std::uint64_t samples = 0, odom = 0;
  for (int i = 0; i < 100; ++i) {
    const bool slow = i % 16 == 15;
    s.frame(t, t + (slow ? 0.030 : 0.005));
    s.samples(samples, odom, t);
    t += slow ? 0.030 : 1.0 / 60.0;
    // 100 Hz odometry and four other topics at 100 Hz: 500 samples per second
    odom = static_cast<std::uint64_t>(std::floor((t - 10.0) * 100.0));
    samples = 5 * odom;
  }
  EXPECT_EQ(s.frames(), 100u);
  EXPECT_NEAR(s.work_ms().p50, 5.0, 1e-9);
  EXPECT_NEAR(s.work_ms().p95, 30.0, 1e-9);  // 6 of 100 are slow: the 95th percentile is one
  EXPECT_NEAR(s.work_ms().max, 30.0, 1e-9);
  EXPECT_NEAR(s.interval_ms().p50, 1000.0 / 60.0, 1e-9);
  EXPECT_NEAR(s.interval_ms().max, 30.0, 1e-9);
  const double span = 93 * (1.0 / 60.0) + 6 * 0.030;  // 99 intervals: the last frame's is not known
  EXPECT_NEAR(s.fps(), 99.0 / span, 1e-9);
  EXPECT_NEAR(s.odometry_rate_hz(), 100.0, 3.0);
  EXPECT_NEAR(s.sample_rate_hz(), 500.0, 15.0);
  EXPECT_NE(s.report().find("frames 100"), std::string::npos);
}

TEST(FrameStats, KeepsTheLastFramesOnly) {
  FrameStats s(10);
  for (int i = 0; i < 30; ++i) s.frame(i * 0.1, i * 0.1 + (i < 20 ? 0.050 : 0.010));
  EXPECT_NEAR(s.work_ms().max, 10.0, 1e-9);  // the first 20 (50 ms) are forgotten
  EXPECT_NEAR(s.interval_ms().p50, 100.0, 1e-9);
  EXPECT_NEAR(s.fps(), 10.0, 1e-9);  // over all frames
}

// Plot decimation: x = 10 px per second, y = -2 px per unit (screen y grows downwards).
ScreenMap test_map() {
  ScreenMap m;
  m.t0_s = 0.0;
  m.x0 = 0.0;
  m.x_per_s = 10.0;
  m.y0 = 100.0;
  m.y_per_unit = -2.0;
  return m;
}

// Vertical distance of a screen point from the polyline at its x (the nearest one over a column).
double distance_px(const std::vector<ScreenPoint>& line, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const double x0 = static_cast<double>(line[i - 1].x), x1 = static_cast<double>(line[i].x);
    const double y0 = static_cast<double>(line[i - 1].y), y1 = static_cast<double>(line[i].y);
    if (x < std::min(x0, x1) || x > std::max(x0, x1)) continue;
    if (x1 == x0) {
      const double lo = std::min(y0, y1), hi = std::max(y0, y1);
      best = std::min(best, y < lo ? lo - y : (y > hi ? y - hi : 0.0));
    } else {
      best = std::min(best, std::abs(y0 + (x - x0) / (x1 - x0) * (y1 - y0) - y));
    }
  }
  return best;
}

TEST(SeriesPolylines, AStraightLineIsTwoPoints) {
  History h(5000);
  for (int i = 0; i < 2000; ++i) h.push(i * 0.01, 3.0 + 0.5 * i * 0.01);  // 100 Hz, 20 s
  std::vector<ScreenPoint> pts;
  std::vector<std::size_t> ends;
  series_polylines(h, 0.0, 1.0, test_map(), 0.3f, pts, ends);
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_LE(pts.size(), 4u);  // 200 columns of 10 samples each
  EXPECT_EQ(pts.front().x, 0.0f);
  EXPECT_NEAR(pts.front().y, 94.0, 1e-4);
  EXPECT_NEAR(pts.back().y, 100.0 - 2.0 * (3.0 + 0.5 * 19.99), 1e-3);
}

TEST(SeriesPolylines, EverySampleStaysWithinTheToleranceOrIsAColumnsExtreme) {
  History h(5000);
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.01;
    h.push(t, 20.0 * std::sin(0.7 * t) + (i == 1234 ? 15.0 : 0.0) + 0.3 * std::sin(40.0 * t));
  }
  std::vector<ScreenPoint> pts;
  std::vector<std::size_t> ends;
  const ScreenMap m = test_map();
  series_polylines(h, 0.0, 2.0, m, 0.3f, pts, ends);
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_LT(pts.size(), 700u);  // at most two a column (400), far fewer than 2000 samples
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double x = std::floor(m.x0 + m.x_per_s * h.t(i)), y = m.y0 + m.y_per_unit * 2.0 * h.v(i);
    EXPECT_LE(distance_px(pts, x, y), 0.31) << "sample " << i;
  }
  // the spike at sample 1234 is drawn at its full height
  const double spike_y = m.y0 + m.y_per_unit * 2.0 * h.v(1234);
  bool found = false;
  for (const ScreenPoint& p : pts) found = found || std::abs(static_cast<double>(p.y) - spike_y) < 1e-3;
  EXPECT_TRUE(found);
}

TEST(SeriesPolylines, NonFiniteValuesSplitTheLineAndOnlyTheWindowIsTaken) {
  History h(100);
  for (int i = 0; i < 60; ++i) h.push(i * 0.1, i == 30 ? std::nan("") : (i % 2 ? 1.0 : -1.0));
  std::vector<ScreenPoint> pts;
  std::vector<std::size_t> ends;
  series_polylines(h, 1.0, 1.0, test_map(), 0.3f, pts, ends);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(pts.front().x, 10.0f);  // from t = 1 s on
  EXPECT_LT(pts[ends[0] - 1].x, 30.0f);
  EXPECT_GT(pts[ends[0]].x, 30.0f);
  EXPECT_EQ(ends[1], pts.size());
  // appends: a second call adds its own polylines
  series_polylines(h, 5.0, 1.0, test_map(), 0.3f, pts, ends);
  EXPECT_EQ(ends.size(), 3u);
}

}  // namespace
}  // namespace vmsim::viewer
