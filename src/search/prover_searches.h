// SPDX-License-Identifier: BSD-3-Clause
// The searches and proofs that take the caller's pose prover (margins/pose_evaluator.h, internal), so that
// one prover (and its collision model) serves every slice, cell or segment a thread computes. Private to the
// library; the installed headers give the same searches from a robot model (slice_search.h,
// slice_boundary.h, path_check.h, pose_margin_zone.h).
#pragma once

#include <vector>

#include "margins/pose_evaluator.h"
#include "swz/heave_proofs.h"
#include "swz/kinematics.h"
#include "swz/pose_margins.h"
#include "swz/slice_boundary.h"
#include "swz/slice_search.h"

namespace swz {

/// SearchSlice (slice_search.h) with the caller's evaluator (made with PoseCheckOptionsFor(options)), so that
/// one evaluator (and its collision model) serves every slice a thread computes. The same result as a fresh
/// evaluator.
SliceResult SearchSlice(PoseEvaluator& evaluator, double z_m, const SliceSearchOptions& options);

/// The radii of a block of slices at heaves z_m (increasing), searched together: with kCover, cells over
/// several slices (a range of heave, proven by the heave bounds of pose_margins.h and the cell
/// enclosures) prove what all of them need, so the work far from the boundaries is shared; near a
/// boundary each slice is searched on its own. Each slice's result keeps SearchSlice's contract (proven
/// radius, witness, bracket at most the tolerance), but its numbers may differ from SearchSlice's within
/// that contract; they depend only on the block (the same for any thread or block order). The baselines
/// search slice by slice. CollisionBackend::kBoth gives kFcl's results (its cross-check changes no
/// verdict); its counts are the block's shared out over the slices, each disagreement at the slice
/// nearest its pose's heave.
std::vector<SliceResult> SearchBlock(PoseEvaluator& evaluator, const std::vector<double>& z_m,
                                     const SliceSearchOptions& options);

/// The boundary of slice `z_m` in `directions` directions (kMinBoundaryDirections..kMaxBoundaryDirections)
/// with the evaluator's robot (made with PoseCheckOptionsFor(options)). options.method must be kCover
/// (the baselines prove nothing between their rays); include_s3 false leaves s3 empty. Deterministic.
/// @throws InputError for a method other than kCover or a direction count out of range.
SliceBoundary SearchSliceBoundary(PoseEvaluator& evaluator, double z_m, const SliceSearchOptions& options,
                                  int directions);

/// The largest radius (rad) at most `radius_rad` such that every pose with tilt sqrt(alpha^2 + beta^2) at
/// most it and heave in [z_lo_m, z_hi_m] is proven to satisfy `level`: cells in (tilt, direction, heave)
/// over the cylinder, each proven by the verdict at its centre (heave at the cell's middle, half-extent its
/// half-height) or by its enclosures (search/cell_proof.h); an unproven cell is split in heave when the
/// heave is what is missing (at the tilt floor, or when its centre's safe disk at its own heave would
/// contain it), down to heave ranges of `heave_floor_m` (<= 0: a 64th of the range), else in tilt down to
/// cells of `floor_rad`; the radius is lowered to the inner edge of the nearest cell left unproven (a
/// failing centre or a cell at both floors). 0 when the axis itself cannot be proven. The S2 reference
/// is the centre of the middle heave. Preconditions: z_lo_m <= z_hi_m, radius_rad >= 0, floor_rad > 0.
/// Uses and resets the evaluator's slice.
double ProveDiskOverHeave(PoseEvaluator& evaluator, ConstraintLevel level, double z_lo_m, double z_hi_m,
                          double radius_rad, double floor_rad, double heave_floor_m = 0);

/// The largest scale s in [0, 1] (about the centre) such that every pose centre(z) + t (cos w, sin w)
/// with t <= s rho(w) and z in [z_lo_m, z_hi_m] is proven to satisfy `level`: as ProveDiskOverHeave, with
/// cells about the shape's centre that end at the scaled boundary; an unproven cell lowers s until the
/// shape ends at its inner edge. The enclosures prove cells only when the centre stays at
/// alpha = beta = 0; elsewhere each cell is proven by its centre's safe radius, which must also cover
/// the centre's drift over the cell's heave. The S2 reference is the axis at the middle heave (a shape
/// away from the axis must prove the axis too; see PoseEvaluator::Evaluate). With failure_margin_rad > 0
/// a failing pose inside the scaled shape lowers s at once until the shape ends that far before it;
/// with 0 the cells about it are refined to the floors first (as ProveDiskOverHeave). Preconditions:
/// z_lo_m <= z_hi_m, floor_rad > 0. Uses and resets the evaluator's slice.
double ProveShapeOverHeave(PoseEvaluator& evaluator, ConstraintLevel level, double z_lo_m, double z_hi_m,
                           const HeaveShape& shape, double floor_rad, double heave_floor_m = 0,
                           double failure_margin_rad = 0);

/// Proves the segment at `level` with `evaluator` (its options say the mode, backend and joint limits).
/// Pieces are halved until proven, failing, or shorter than `floor_rad` in tilt and `floor_m` in heave.
/// The S2 reference of a piece is the centre pose of its middle heave; neighbouring proven pieces share an
/// end, so S2 keeps one sign along a proven segment. Uses and resets the evaluator's slice.
/// With a pose margin (`margin_rad` of tilt distance, `margin_m` of heave; pose_margin_zone.h) every pose
/// within it of a pose of the segment is proven too: a piece's cylinder is widened by the margin (its
/// verdict asked for the piece's heave half-extent plus margin_m, its safe radius against its half-length
/// plus margin_rad); a piece at the floors still unproven leaves the segment unproven.
SegmentProof ProveSegment(PoseEvaluator& evaluator, ConstraintLevel level, const PlatformPose& from,
                          const PlatformPose& to, double floor_rad = 1e-7, double floor_m = 1e-7,
                          double margin_rad = 0, double margin_m = 0);

}  // namespace swz
