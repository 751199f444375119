// The bottom layer and the Simulation object: schemas enforced by the reader, --set overrides,
// the checkpoint stream, the rate rule, per-task rates, held inputs, stepping, get/set and
// checkpoint/restore in-process.
#include <gtest/gtest.h>

#include "tests/support/error_of.h"

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "runtime/blocks/builtin.h"
#include "runtime/core/channel_function.h"
#include "runtime/core/config_node.h"
#include "runtime/core/names.h"
#include "runtime/core/rates.h"
#include "runtime/core/schema.h"
#include "runtime/core/state_io.h"
#include "runtime/scenario/simulation.h"
#include "support.h"

namespace vmsim {
namespace {

using test::error_of;

Schema sample_schema() {
  Schema inner;
  inner.key("x_m").number("m", Range::above(0)).def(1.0).doc("a length");
  Schema s("a sample");
  s.key("speed_mps").number("m/s", Range::between(0, 10)).def(2.5).doc("a speed");
  s.key("count").integer(Range::between(1, 5)).required().doc("a count");
  s.key("mode").choice({"fast", "slow"}).def("slow").doc("a mode");
  s.key("on").boolean().def(true).doc("a switch");
  s.key("inner").map(inner).doc("a nested map");
  s.key("items").list(inner).doc("a list of maps");
  return s;
}

TEST(Schema, BindEnforcesTypesRangesChoicesRequiredAndUnknownKeysEverywhere) {
  const Schema s = sample_schema();
  auto load = [&](const std::string& text) { return ConfigNode::parse_string(text, "f.yaml").bind(s); };
  const ConfigNode ok = load("count: 3\ninner: {x_m: 2}\nitems: [{x_m: 4}, {}]\n");
  EXPECT_EQ(ok.number("speed_mps"), 2.5) << "the schema's default";
  EXPECT_EQ(ok.integer("count"), 3);
  EXPECT_EQ(ok.choice("mode"), "slow");
  EXPECT_TRUE(ok.boolean("on"));
  EXPECT_EQ(ok.at("inner").number("x_m"), 2.0);
  EXPECT_EQ(ok.at("items").items()[1].number("x_m"), 1.0) << "list elements are bound to their schema";

  EXPECT_NE(error_of([&] { load("speed_mps: 1\n"); }).find("f.yaml:1:1: (top level): missing key 'count'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { load("count: 9\n"); }).find("count: 9 is out of range: must be in [1, 5]"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("count: 1\nmode: fats\n");
            }).find("expected one of fast, slow, got 'fats' (did you mean 'fast'?)"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("count: 1\ninner: {x_m: 0}\n");
            }).find("inner.x_m: 0 is out of range: must be > 0 m"),
            std::string::npos);
  EXPECT_NE(error_of([&] { load("count: 1\nitems: [{x: 1}]\n"); }).find("items[0].x: unknown key 'x'"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("count: 1\nspeeed_mps: 1\n");
            }).find("unknown key 'speeed_mps' (did you mean 'speed_mps'?)"),
            std::string::npos);
  EXPECT_NE(error_of([&] { load("count: 1\non: maybe\n"); }).find("on: expected true or false"),
            std::string::npos);
}

TEST(ConfigNode, IntegersAreDecimalOrHexadecimal) {
  const ConfigNode n =
      ConfigNode::parse_string("a: 0x18FF0133\nb: -0x10\nc: 010\nd: 0x\ne: 0x1g\n", "f.yaml");
  EXPECT_EQ(n.at("a").as_integer(0, 0x1FFFFFFF), 0x18FF0133);
  EXPECT_EQ(n.at("b").as_integer(-100, 100), -16);
  EXPECT_EQ(n.at("c").as_integer(0, 100), 10) << "a leading 0 is no octal prefix";
  EXPECT_EQ(error_of([&] { n.at("d").as_integer(0, 100); }), "f.yaml:4:4: d: expected an integer, got '0x'");
  EXPECT_EQ(error_of([&] { n.at("e").as_integer(0, 100); }),
            "f.yaml:5:4: e: expected an integer, got '0x1g'");
  EXPECT_EQ(error_of([&] { n.at("a").as_integer(0, 0x7FF); }),
            "f.yaml:1:4: a: 0x18FF0133 is out of range: must be in [0, 2047]");
  Schema s;
  s.key("id").integer(Range::between(0, 0x1FFFFFFF)).required().doc("an identifier");
  EXPECT_NE(s.markdown().find("| `id` | integer, [0, 536870911] | required |"), std::string::npos)
      << "integer bounds in full: " << s.markdown();
}

TEST(Schema, TablesComeFromTheDeclaration) {
  const std::string md = sample_schema().markdown();
  EXPECT_NE(md.find("| `speed_mps` | number, [0, 10] m/s | `2.5` | a speed |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `count` | integer, [1, 5] | required | a count |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `inner.x_m` | number, > 0 m | `1` | a length |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `items[].x_m` |"), std::string::npos) << md;
  EXPECT_EQ(Range::above(0).text("kg"), "> 0 kg");
  EXPECT_EQ(Range::between(0, 1).text("1"), "[0, 1]");
  EXPECT_THROW(Schema().key("a").number("m", Range::above(0)).def(0.0), std::logic_error)
      << "a default outside its own range is a programming error";
}

TEST(Overrides, SetAnyKeyByDottedPathWithListItemsAndReportTheAssignment) {
  const std::string doc = "a: 1\nlist: [{b: 2}, {b: 3}]\nmap: {c: 4}\n";
  const ConfigNode n =
      ConfigNode::parse_string(doc, "f.yaml", {"list[1].b=30", "map.d.e=5", "a=[1, 2]", "new=x"});
  EXPECT_EQ(n.at("list").items()[1].at("b").as_string(), "30");
  EXPECT_EQ(n.at("map").at("d").at("e").as_string(), "5") << "missing maps on the way are created";
  EXPECT_EQ(n.at("a").items().size(), 2U);
  EXPECT_EQ(n.at("new").as_string(), "x");
  // An error in an overridden value names the assignment, not a line of the file.
  const ConfigNode m = ConfigNode::parse_string(doc, "f.yaml", {"map.c=abc"});
  EXPECT_EQ(error_of([&] { m.at("map").at("c").as_number(0, 10, ""); }),
            "--set map.c=abc: map.c: expected a number, got 'abc'");
  EXPECT_NE(error_of([&] {
              ConfigNode::parse_string(doc, "f.yaml", {"list[5].b=1"});
            }).find("--set list[5].b=1: list has 2 item(s)"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              ConfigNode::parse_string(doc, "f.yaml", {"list.b=1"});
            }).find("is a list (give an index"),
            std::string::npos);
  EXPECT_NE(
      error_of([&] { ConfigNode::parse_string(doc, "f.yaml", {"a"}); }).find("--set a: expected KEY=VALUE"),
      std::string::npos);
  EXPECT_NE(error_of([&] {
              ConfigNode::parse_string(doc, "f.yaml", {"a.b=1"});
            }).find("is not a map, so it has no key 'b'"),
            std::string::npos);
}

TEST(StateIo, RoundTripsBitForBitAndRefusesWhatDoesNotFit) {
  StateWriter w;
  w.tag("part");
  w.f64(-0.1);
  w.f64(std::nan(""));
  w.u64(~0ULL);
  const std::vector<double> v{1.0 / 3.0, 1e-300};
  w.f64s(v);
  std::mt19937_64 rng(7);
  rng();
  w.random(rng);
  const auto blob = w.take();
  StateReader r(blob);
  r.tag("part");
  EXPECT_EQ(r.f64(), -0.1);
  EXPECT_TRUE(std::isnan(r.f64()));
  EXPECT_EQ(r.u64(), ~0ULL);
  std::vector<double> back(2);
  r.f64s(back, "values");
  EXPECT_EQ(back, v);
  std::mt19937_64 restored;
  r.random(restored);
  EXPECT_EQ(restored(), rng());
  EXPECT_TRUE(r.at_end());
  StateReader wrong(blob);
  EXPECT_NE(error_of([&] { wrong.tag("other"); }).find("expected the part 'other'"), std::string::npos);
  StateReader cut(std::span<const std::uint8_t>(blob.data(), 12));
  cut.tag("part");
  EXPECT_THROW(cut.f64(), CheckpointError);
}

TEST(ChannelFunction, ACopyCarriesOnTheSameNoiseAndANoiselessChannelHasNoGenerator) {
  ChannelFunction a =
      ChannelFunction::script({0.0, 1.0}, {0.0, 2.0}, ChannelFunction::Interpolation::kLinear);
  a.set_noise(0.1, 42);
  (void)a.value(0.1);  // the copy starts mid-sequence (the normal distribution keeps a second draw)
  ChannelFunction b = a;
  ChannelFunction c;
  c = a;
  for (double t : {0.2, 0.3, 0.4}) {
    const double va = a.value(t);
    EXPECT_EQ(va, b.value(t)) << t;
    EXPECT_EQ(va, c.value(t)) << t;
  }
  EXPECT_NE(a.value(0.5), 1.0) << "the noise is there";
  ChannelFunction quiet = ChannelFunction::constant(3.0);
  ChannelFunction q2 = quiet;
  EXPECT_EQ(q2.value(7.0), 3.0);
  EXPECT_LT(sizeof(ChannelFunction), sizeof(std::mt19937_64))
      << "a noiseless channel must not carry the generator's state (scenarios with many references)";
}

TEST(Rates, OneRuleForDivisors) {
  EXPECT_EQ(rate_divisor(100, 2000), 20);
  EXPECT_EQ(rate_divisor(2000, 2000), 1);
  EXPECT_NE(error_of([] { rate_divisor(300, 2000); }).find("300 Hz does not divide the base rate 2000 Hz"),
            std::string::npos);
  EXPECT_THROW(rate_divisor(4000, 2000), std::invalid_argument);
  EXPECT_EQ(whole_ratio(0.001, 0.0005), 2);
  EXPECT_EQ(whole_ratio(0.001, 0.0003), 0);
}

std::string scenario(const std::filesystem::path& dir, const std::string& extra,
                     const std::string& file = "s.yaml") {
  return test::write_file(dir / file, "scenario: s\nduration_s: 2\nseed: 3\n" + extra);
}

std::unique_ptr<Simulation> load(const std::string& file, std::vector<std::string> set = {}) {
  ScenarioOverrides ov;
  ov.set = std::move(set);
  return Simulation::load(file, default_registry(), ov);
}

TEST(Rates, ATaskNamesAClassOrItsOwnRateAndTheHumanClassIsGone) {
  const auto dir = test::temp_dir("core_rates");
  auto sim = load(scenario(dir,
                           "model: {name: vehicle}\ncontroller: {drive: {rate: 200}}\n"
                           "references: {v_mps: 1, rate: {period_s: 0.05, budget_us: 30}}\n"));
  const Scheduler& s = sim->scheduler();
  EXPECT_EQ(s.spec(s.find("drive")).divisor, 10) << "200 Hz at a 2 kHz base rate";
  EXPECT_EQ(s.spec(s.find("reference")).divisor, 100);
  EXPECT_DOUBLE_EQ(s.spec(s.find("reference")).budget_s, 30e-6);
  EXPECT_EQ(s.spec(s.find("operator")).divisor, 20) << "the operator class";
  EXPECT_NE(error_of([&] {
              load(scenario(dir, "model: {name: vehicle}\nrates: {human: 100}\n"));
            }).find("rates.human: unknown key 'human'"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load(scenario(dir, "model: {name: vehicle}\ncontroller: {drive: {rate: 300}}\n"));
            }).find("controller.drive.rate: 300 Hz does not divide the base rate 2000 Hz"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load(scenario(dir, "model: {name: vehicle}\ncontroller: {drive: {rate: sometimes}}\n"));
            }).find("unknown rate class 'sometimes'"),
            std::string::npos);
}

TEST(HeldInputs, ANumberIsThatInputWhateverElseIsWired) {
  const auto dir = test::temp_dir("core_held");
  auto sim = load(
      scenario(dir,
               "model:\n  name: vehicle\n  inputs: {steering_wheel_angle_rad: 1.0, drive_torque_rl_Nm: 500}\n"
               "controller: {drive: {mode: pedals}}\n"
               "operator: {channels: {steering_wheel_angle_rad: 0.3, throttle: 1}}\n"));
  const std::string d = sim->describe();
  EXPECT_NE(d.find("steering_wheel_angle_rad = 1 (held)"), std::string::npos) << d;
  EXPECT_NE(d.find("drive_torque_rl_Nm = 500 (held)"), std::string::npos) << d;
  EXPECT_NE(d.find("drive_torque_rr_Nm <- cmd.drive_torque_rr_Nm"), std::string::npos) << d;
  sim->run_until(0.5);
  EXPECT_DOUBLE_EQ(sim->get("cmd.steering_wheel_angle_rad"), 0.3)
      << "the controller still writes its command";
  EXPECT_GT(sim->get("road_wheel_angle_fl_rad"), 0.03) << "the held 1 rad steers, not the controller's 0.3";
  sim->finish();
}

TEST(Simulation, StepsReadsWritesAndCheckpointsInProcess) {
  const auto dir = test::temp_dir("core_sim");
  const std::string file = scenario(dir,
                                    "model: {name: vehicle, solver: rk3}\n"
                                    "operator: {channels: {throttle: {constant: 0.2, noise_std: 0.05}}}\n"
                                    "controller: {drive: {mode: pedals}}\n"
                                    "outputs: {logs: [{file: log.csv, signals: '*'}]}\n");
  auto a = load(file, {"outputs.folder=" + (dir / "a").string()});
  a->step(1000);
  EXPECT_DOUBLE_EQ(a->time_s(), 0.5);
  const std::vector<std::uint8_t> blob = a->checkpoint();
  a->set("operator.brake", 0.5);
  a->run_until(1.5);
  const double x_a = a->get("chassis_x_W_m");
  const double v_a = a->get("chassis_vx_B_mps");
  EXPECT_FALSE(a->done());
  a->run_until(10);
  EXPECT_TRUE(a->done()) << "the scenario's end";
  EXPECT_DOUBLE_EQ(a->time_s(), 2.0);
  a->finish();

  auto b = load(file, {"outputs.folder=" + (dir / "b").string()});
  b->restore(blob);
  EXPECT_DOUBLE_EQ(b->time_s(), 0.5);
  b->set("operator.brake", 0.5);
  b->run_until(1.5);
  EXPECT_EQ(b->get("chassis_x_W_m"), x_a) << "bit for bit, noise generator included";
  EXPECT_EQ(b->get("chassis_vx_B_mps"), v_a);
  b->finish();

  EXPECT_NE(error_of([&] { b->get("chasis_x_W_m"); }).find("chassis_x_W_m"), std::string::npos);
  auto c = load(file, {"outputs.folder=" + (dir / "c").string()});
  EXPECT_NE(error_of([&] { c->set("operator.nothing", 1); }).find("no task holds that value"),
            std::string::npos);
  EXPECT_NE(error_of([&] { c->set("operator.throttle", 5); }).find("outside [0"), std::string::npos);
  EXPECT_NE(error_of([&] {
              c->set("vehicle.drive_torque_rl_Nm", 5);
            }).find("wired to signal 'cmd.drive_torque_rl_Nm'"),
            std::string::npos);
  // Another scenario's checkpoint, a damaged one, another format.
  auto other = load(scenario(dir, "model: {name: plant, solver: rk4}\n", "other.yaml"),
                    {"outputs.folder=" + (dir / "o").string()});
  EXPECT_NE(error_of([&] { other->restore(blob); }).find("made by scenario 's' with other tasks"),
            std::string::npos);
  std::vector<std::uint8_t> cut(blob.begin(), blob.begin() + static_cast<long>(blob.size() / 2));
  auto d = load(file, {"outputs.folder=" + (dir / "d").string()});
  EXPECT_NE(error_of([&] { d->restore(cut); }).find("truncated"), std::string::npos);
  std::vector<std::uint8_t> junk(64, 7);
  auto e = load(file, {"outputs.folder=" + (dir / "e").string()});
  EXPECT_NE(error_of([&] { e->restore(junk); }).find("not a vmsim checkpoint"), std::string::npos);
}

TEST(Registry, EveryKindHasASchemaWithDescribedKeys) {
  for (const auto* k : default_registry().kinds()) {
    EXPECT_FALSE(k->description.empty()) << k->name;
    for (const auto& f : k->schema.fields()) EXPECT_FALSE(f.description.empty()) << k->name << "." << f.key;
  }
}

}  // namespace
}  // namespace vmsim

TEST(Names, EditDistanceCountsASwapOfNeighboursAsOne) {
  EXPECT_EQ(vmsim::edit_distance("rnu", "run"), 1u);  // not 2, as Levenshtein counts it
  EXPECT_EQ(vmsim::edit_distance("rnu", "fmu"), 2u);
  EXPECT_EQ(vmsim::edit_distance("", "abc"), 3u);
  EXPECT_EQ(vmsim::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(vmsim::edit_distance("ca", "abc"), 3u);  // optimal string alignment: no edit of a swapped pair
  EXPECT_EQ(vmsim::did_you_mean("rnu", {"fmu", "run", "validate"}), " (did you mean 'run'?)");
}
