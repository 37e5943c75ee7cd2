// SPDX-License-Identifier: BSD-3-Clause
// The cell refiner's work list (search/cell_refiner.h): cells last in, first out; a retried cell looked at
// again at once; the pieces, heave halves and tilt halves a cell is replaced by looked at second first.
// The searches' results depend on this order (a witness found early lowers the goal of the cells after
// it), so the golden tables hold it too; this test names it.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "search/cell_refiner.h"

namespace swz::search {
namespace {

TEST(CellStack, LastInFirstOutAndPairsSecondFirst) {
  CellStack<int> stack;
  EXPECT_TRUE(stack.empty());
  stack.Push(1);
  stack.Push(std::array<int, 2>{2, 3});
  stack.Push(4);
  std::vector<int> popped;
  int c = 0;
  while (stack.Pop(&c)) popped.push_back(c);
  EXPECT_EQ(popped, (std::vector<int>{4, 3, 2, 1}));
  EXPECT_TRUE(stack.empty());
  EXPECT_FALSE(stack.Pop(&c));
}

/// A policy that records the cells the refiner looks at (Prepare), in order. Cell "B" is cut into
/// "B.out" and "B.in"; "B.in" fails at its centre once (retried); "B.out" is split in tilt (radially: its
/// radial side is the longer) and its halves are proven; "A" is halved in heave into "A.hi" and "A.lo".
class RecordingCells {
 public:
  struct Cell {
    PolarCell cell;
    std::string name;
  };

  std::vector<std::string> seen;

  double FloorRad() const { return 0.01; }
  Prepared Prepare(const Cell& c, CellGeometry* g, CellGeometry* split, CellPair<Cell>* pieces) {
    seen.push_back(c.name + "[" + std::to_string(c.cell.t0).substr(0, 4) + "," +
                   std::to_string(c.cell.t1).substr(0, 4) + "]");
    if (c.name == "B") {
      *pieces = {Cell{c.cell.WithRadii(0.5, c.cell.t1), "B.out"},
                 Cell{c.cell.WithRadii(c.cell.t0, 0.5), "B.in"}};
      return Prepared::kReplaced;
    }
    *g = Geometry(c.cell, c.cell.t1);
    *split = *g;
    return Prepared::kProve;
  }
  PoseVerdict Centre(const Cell& c, const CellGeometry&) {
    PoseVerdict v;
    v.ok = !(c.name == "B.in" && !retried_);
    v.safe_radius_rad = 0;
    return v;
  }
  bool DiskHolds(const Cell& c, const CellGeometry& g, const PoseVerdict&) const {
    return c.name == "B.in" || c.name == "A.hi" || c.name == "A.lo" || g.radial <= 0.25;
  }
  bool ProveWhole(const Cell&, const CellGeometry&, bool*) { return false; }
  void Proven(const Cell&, const CellGeometry&) {}
  CentreFailed Failed(const Cell&, const CellGeometry&, const PoseVerdict&) {
    retried_ = true;
    return CentreFailed::kRetry;
  }
  bool SplitHeave(const Cell& c, const CellGeometry&, const PoseVerdict&, double, CellPair<Cell>* halves) {
    if (c.name != "A") return false;
    *halves = {Cell{c.cell, "A.hi"}, Cell{c.cell, "A.lo"}};
    return true;
  }
  bool Stuck(const Cell&, const CellGeometry&, const PoseVerdict&, double) const { return false; }
  void Unproven(const Cell& c, const CellGeometry&) { seen.push_back("unproven " + c.name); }
  bool WitnessRay(const Cell&, const CellGeometry&, const PoseVerdict&, double) const { return false; }
  void Split(const Cell&, const CellGeometry&) {}

 private:
  bool retried_ = false;
};

TEST(CellRefiner, LooksAtCellsLastInFirstOutAndRetriesAtOnce) {
  RecordingCells policy;
  const std::vector<RecordingCells::Cell> first = {{PolarCell::Make(0, 1, 0, 0.2), "A"},
                                                   {PolarCell::Make(0, 1, 1, 1.5), "B"}};
  RefineCells(policy, first);
  const std::vector<std::string> expected = {
      "B[0.00,1.00]",                          // the last of `first`
      "B.in[0.00,0.50]",  "B.in[0.00,0.50]",   // the second piece, then it again (retried)
      "B.out[0.50,1.00]",                      // split radially:
      "B.out[0.50,0.75]", "B.out[0.75,1.00]",  // its inner half (HalvesAlong's second) first
      "A[0.00,1.00]",     "A.lo[0.00,1.00]",  "A.hi[0.00,1.00]",  // its heave halves, the second first
  };
  EXPECT_EQ(policy.seen, expected);
}

}  // namespace
}  // namespace swz::search
