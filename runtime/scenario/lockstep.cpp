#include "runtime/scenario/lockstep.h"

#include <cstdio>
#include <stdexcept>

#include "runtime/model/batch_group.h"
#include "runtime/model/model_task.h"

namespace vmsim {
namespace {

struct Member {
  int lane;
  ModelTask* task;
  int divisor;
  double base_period_s;
};

// Why a model task steps alone whatever the other lanes hold, or empty when it could share a batch.
std::string alone_by_itself(const ModelTask& t) {
  if (t.discrete()) return "a discrete model";
  if (t.model().info().step_batch4 == nullptr) return "its model has no batched forms";
  if (!BatchGroup::compatible(t, t)) return "solver " + t.solver_name() + " steps alone";
  return {};
}

bool same_batch(const Member& a, const Member& b) {
  // the same tick times in both lanes: the same base period, bit for bit, and the same divisor
  return a.divisor == b.divisor && a.base_period_s == b.base_period_s &&
         BatchGroup::compatible(*a.task, *b.task);
}

std::string lane_list(const std::vector<int>& lanes) {
  std::string s = lanes.size() == 1 ? "lane " : "lanes ";
  for (size_t i = 0; i < lanes.size(); ++i) s += (i > 0 ? ", " : "") + std::to_string(lanes[i]);
  return s;
}

}  // namespace

LockstepRun::LockstepRun(std::vector<Simulation*> lanes) : lanes_(std::move(lanes)) {
  if (lanes_.empty() || lanes_.size() > 4) {
    throw std::invalid_argument("a lockstep run has 1 to 4 lanes, not " + std::to_string(lanes_.size()));
  }
  for (size_t k = 0; k < lanes_.size(); ++k) {
    if (lanes_[k] == nullptr) continue;
    if (const std::string why = lanes_[k]->lockstep_refusal(); !why.empty()) {
      throw std::invalid_argument("lane " + std::to_string(k) + " (" + lanes_[k]->name() +
                                  ") cannot run in lockstep: " + why);
    }
  }
  // The model tasks by name, in the order lane 0 (then the others) lists them.
  std::vector<std::string> names;
  std::vector<std::vector<Member>> members;
  for (size_t k = 0; k < lanes_.size(); ++k) {
    if (lanes_[k] == nullptr) continue;
    Scheduler& s = lanes_[k]->scheduler();
    for (int i : s.added_order()) {
      auto* t = dynamic_cast<ModelTask*>(&s.task(i));
      if (t == nullptr) continue;
      const std::string name(t->name());
      size_t n = 0;
      while (n < names.size() && names[n] != name) ++n;
      if (n == names.size()) {
        names.push_back(name);
        members.emplace_back();
      }
      members[n].push_back({static_cast<int>(k), t, s.spec(i).divisor, s.base_period_s()});
    }
  }
  for (size_t n = 0; n < names.size(); ++n) {
    std::vector<int> alone;
    std::string why;
    std::vector<std::vector<Member>> classes;  // lanes that can share a batch
    for (const Member& m : members[n]) {
      if (const std::string w = alone_by_itself(*m.task); !w.empty()) {
        alone.push_back(m.lane);
        why = w;
        continue;
      }
      size_t c = 0;
      while (c < classes.size() && !same_batch(classes[c][0], m)) ++c;
      if (c == classes.size()) classes.emplace_back();
      classes[c].push_back(m);
    }
    for (auto& c : classes) {
      if (c.size() < 2) {
        alone.push_back(c[0].lane);
        if (why.empty()) why = "no other lane has it with the same solver and rate";
        continue;
      }
      Group g;
      g.task = names[n];
      g.solver = c[0].task->solver_name();
      std::vector<ModelTask*> tasks;
      for (const Member& m : c) {
        g.lanes.push_back(m.lane);
        tasks.push_back(m.task);
      }
      g.batch = std::make_unique<BatchGroup>(tasks);
      groups_.push_back(std::move(g));
    }
    if (!alone.empty()) alone_.push_back(names[n] + ": alone in " + lane_list(alone) + " (" + why + ")");
  }
}

LockstepRun::~LockstepRun() = default;

std::vector<std::string> LockstepRun::describe() const {
  std::vector<std::string> out;
  for (const Group& g : groups_)
    out.push_back(g.task + ": " + lane_list(g.lanes) + " batched (" + g.solver + ")");
  out.insert(out.end(), alone_.begin(), alone_.end());
  return out;
}

int LockstepRun::batched_tasks() const noexcept { return static_cast<int>(groups_.size()); }

void LockstepRun::stop_lane(size_t k) noexcept {
  going_[k] = 0;
  for (Group& g : groups_) {
    for (size_t i = 0; i < g.lanes.size(); ++i)
      if (g.lanes[i] == static_cast<int>(k)) g.batch->deactivate(static_cast<int>(i));
  }
}

void LockstepRun::start() {
  if (started_) return;
  started_ = true;
  out_.assign(lanes_.size(), Lane{});
  going_.assign(lanes_.size(), 0);
  for (size_t k = 0; k < lanes_.size(); ++k) {
    if (lanes_[k] == nullptr) {
      stop_lane(k);
      continue;
    }
    try {
      lanes_[k]->prepare_outputs();
      lanes_[k]->start();
      going_[k] = 1;
    } catch (const std::exception& e) {
      out_[k].error = e.what();
      stop_lane(k);
    }
  }
}

bool LockstepRun::step() noexcept {
  bool any = false;
  for (size_t k = 0; k < lanes_.size(); ++k) {
    if (going_[k] == 0) continue;
    Simulation& sim = *lanes_[k];
    sim.step(1);
    if (sim.done()) {
      stop_lane(k);
    } else {
      any = true;
    }
  }
  return any;
}

std::vector<LockstepRun::Lane> LockstepRun::finish(std::FILE* report, bool signalled) {
  start();
  for (size_t k = 0; k < lanes_.size(); ++k) {
    if (lanes_[k] == nullptr || !out_[k].error.empty()) continue;
    if (report != nullptr) std::fprintf(report, "lane %zu:\n", k);
    out_[k].report = lanes_[k]->finish(report, signalled);
  }
  return std::move(out_);
}

std::vector<LockstepRun::Lane> LockstepRun::run(const RunControl& ctl) {
  start();
  bool signalled = false;
  while (step()) {
    if (ctl.stop != nullptr && ctl.stop->load()) {
      signalled = true;
      break;
    }
  }
  return finish(ctl.report, signalled);
}

}  // namespace vmsim
