#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "runtime/scenario/simulation.h"

namespace vmsim {

class BatchGroup;

/// Up to four SIL simulations ("lanes"), each loaded as usual with its own parameters, inputs,
/// operator sources, automation, references and logs, run together in one thread, tick by tick.
/// Every model task whose model and solver a task of the same name in another lane shares is
/// advanced with it by the model's batched forms (BatchGroup: one instance per vector lane); the
/// others step alone. Each lane's logs and summary are those of the same scenario run alone (the
/// batched forms compute each lane's numbers bit for bit), apart from wall-clock figures. A lane
/// that fails or ends stops alone; the others go on.
class LockstepRun {
 public:
  /// Links the lanes (1 to 4, loaded, not started; the caller keeps them alive; a null lane is
  /// left out, keeping the others' numbers). Throws
  /// std::invalid_argument "lane K (SCENARIO) cannot run in lockstep: ..." when a lane cannot
  /// (Simulation::lockstep_refusal). Lanes may differ in anything else; a model task shares a batch
  /// only with lanes that step it at the same times with the same model and solver.
  explicit LockstepRun(std::vector<Simulation*> lanes);
  ~LockstepRun();
  LockstepRun(const LockstepRun&) = delete;
  LockstepRun& operator=(const LockstepRun&) = delete;

  int lanes() const noexcept { return static_cast<int>(lanes_.size()); }
  /// One line per model task: "plant: lanes 0, 1, 2, 3 batched (rk4)", or the lanes that step it
  /// alone and why ("arm_controller: alone in lanes 0, 1 (a discrete model)").
  std::vector<std::string> describe() const;
  /// The number of model tasks advanced in batches (groups of two lanes or more).
  int batched_tasks() const noexcept;

  /// A lane's result: its report, or why it could not start (its output folder, a log file).
  struct Lane {
    RunReport report;
    std::string error;  ///< not empty: the lane did not run (report is empty); "" also for a null lane
  };
  /// Prepares each lane's outputs and starts it, runs every lane to its end, then finishes each
  /// (logs closed, summary written, statistics to control.report after a "lane K:" line). A
  /// signal (control.stop) stops every lane after the tick. Checkpoints are not taken.
  std::vector<Lane> run(const RunControl& control = {});

  // run() in parts, for a program that steps the lanes itself:
  /// Prepares each lane's outputs and starts it (once); a lane that cannot start gets its error.
  void start();
  /// One base tick of every lane still running (a lane that ends or fails stops there); false
  /// when none is left. Allocates nothing and never blocks.
  bool step() noexcept;
  /// Finishes every lane that started (see run()); `signalled`: stopped by SIGINT/SIGTERM.
  std::vector<Lane> finish(std::FILE* report, bool signalled);

 private:
  void stop_lane(size_t lane) noexcept;
  struct Group {
    std::string task;
    std::string solver;      // its solver's name, the same in every lane (BatchGroup::compatible)
    std::vector<int> lanes;  // the lanes it batches, in lane order; its lane i is lanes[i]
    std::unique_ptr<BatchGroup> batch;
  };
  std::vector<Simulation*> lanes_;
  std::vector<Group> groups_;
  std::vector<std::string> alone_;  // describe()'s lines for the tasks that step alone
  std::vector<Lane> out_;
  std::vector<char> going_;  // per lane: started and not ended
  bool started_ = false;
};

}  // namespace vmsim
