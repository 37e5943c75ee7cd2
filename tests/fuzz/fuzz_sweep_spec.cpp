// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the sweep specification (swz sweep SPEC, docs/sweeps.md): LoadSweepSpec, the designs
// it defines (SweepDesigns), and the first designs varied from the shipped robot (VaryDesign). The input
// is the spec's bytes, written to a scratch folder that holds a copy of the shipped robot
// (robot.urdf, robot.srdf) for the spec to name.
// Expected outcomes: a spec and designs, or swz::InputError. Findings: a crash, a hang, a sanitizer
// report, any other exception, a design whose values leave the spec's ranges, a varied model with a
// non-finite or impossible value.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_checks.h"
#include "study/sweep_spec.h"
#include "swz/design_variation.h"
#include "swz/error.h"
#include "swz/robot_loader.h"

#ifndef SWZ_SOURCE_DIR
#error "SWZ_SOURCE_DIR: the repository, for the shipped robot"
#endif

namespace {

using swz::fuzz::Require;

struct Scratch {
  std::string dir;
  swz::RobotModel base;
};

const Scratch& TheScratch() {
  static const Scratch scratch = [] {
    char pattern[] = "/tmp/swz_fuzz_spec_XXXXXX";
    const char* made = ::mkdtemp(pattern);
    if (made == nullptr) std::abort();
    Scratch s;
    s.dir = made;
    namespace fs = std::filesystem;
    const fs::path robots = fs::path(SWZ_SOURCE_DIR) / "robots";
    fs::copy_file(robots / "3rrs_iztech.urdf", fs::path(s.dir) / "robot.urdf");
    fs::copy_file(robots / "3rrs_iztech.srdf", fs::path(s.dir) / "robot.srdf");
    s.base = swz::LoadRobot(s.dir + "/robot.urdf", "");
    return s;
  }();
  return scratch;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Scratch& scratch = TheScratch();
  const std::string path = scratch.dir + "/spec.json";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) std::abort();
  }
  try {
    const swz::study::SweepSpec spec = swz::study::LoadSweepSpec(path);
    Require(!spec.fingerprint.empty(), "spec without a fingerprint");
    const std::vector<swz::study::SweepDesign> designs = swz::study::SweepDesigns(spec);
    Require(!designs.empty(), "a spec without designs was accepted");
    for (size_t k = 0; k < designs.size() && k < 3; ++k) {
      const swz::study::SweepDesign& d = designs[k];
      Require(d.values.size() == spec.parameters.size(), "design with the wrong number of values");
      for (size_t j = 0; j < d.values.size(); ++j) {
        const swz::study::SweepParameter& p = spec.parameters[j];
        Require(d.values[j] >= p.min && d.values[j] <= p.max, "design value outside its range");
      }
      const swz::VariedDesign varied =
          swz::VaryDesign(scratch.base, swz::study::ToDesignParameters(spec, d), spec.design.run.slice.mode);
      if (varied.model) swz::fuzz::CheckModel(*varied.model);
    }
  } catch (const swz::InputError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
