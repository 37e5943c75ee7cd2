// SPDX-License-Identifier: BSD-3-Clause
// A whole sweep (docs/sweeps.md) into an output folder, as a library call: `swz sweep` runs it. The folder
// is locked, the journal opened (resumed or fresh), the designs not yet journaled computed over threads
// (and, under the CLI's MPI session, other ranks: a RemoteWorkers), each journaled as it arrives, and the
// tables written at the end (designs.csv, curves.csv, summary.json, best_design/design_ID.urdf + .srdf).
// Nothing is printed (StudyRunOptions' callbacks say what happens).
#pragma once

#include <string>
#include <vector>

#include "study/optimize_study.h"
#include "study/sweep_records.h"
#include "study/sweep_spec.h"
#include "swz/robot_model.h"

namespace swz::study {

/// Everything every rank needs, checked before anything is written.
struct SweepSetup {
  SweepSpec spec;
  RobotModel base;
  std::vector<SweepDesign> designs;
};

/// The setup of a spec loaded with LoadSweepSpec and its robot `base`: the meshes' fingerprint joins the
/// spec's, with S3 the collision geometry is checked, the designs drawn, and a heave range beyond the reach
/// of every design refused. @throws InputError.
SweepSetup PrepareSweepStudy(SweepSpec spec, RobotModel base);

/// The best design: the largest-volume cylinder (ties: the lower id); -1 when no design has one.
int BestDesign(const std::vector<DesignRecord>& records);

/// What a sweep ended with. When `stopped`, the tables were not written and the sweep resumes from the
/// journal.
struct SweepOutcome {
  bool stopped = false;
  size_t designs_before = 0;  ///< In the journal before this run.
  int computed = 0;           ///< New designs this run.
  size_t finished = 0;        ///< Designs in the journal now.
  std::string journal_path;
  double wall_s = 0;
  std::vector<DesignRecord> records;  ///< By id (complete unless stopped).
  int best = -1;                      ///< BestDesign.
  std::string best_urdf;              ///< The best design's URDF written ("" when none).
  std::vector<int> designs;           ///< The best, then the rest of the Pareto front.
};

/// Runs the sweep of `setup` into options.out_dir (options.command "swz sweep"); options.recorded, when
/// given, is called with each design recorded. @throws InputError (the folder, the journal).
SweepOutcome RunSweepStudy(SweepSetup setup, const StudyRunOptions& options);

/// A worker rank's side: the record line of the design whose payload (its id, in decimal) is `payload`;
/// "" when stopped (setup.spec.design.run.stop).
std::string EvaluateSweepPayload(const SweepSetup& setup, const std::string& payload, int rank);

}  // namespace swz::study
