// SPDX-License-Identifier: BSD-3-Clause
// The constants of the search's proofs, in one place (private header of the swz library): how far below a
// witness the cells prove, where a cell stops being split, when it sends a witness ray, and how many
// sectors the first cells are. The slice cover (search_cover.cpp), the slice boundary
// (search_boundary.cpp) and the proofs over heave (heave_proofs.cpp) read them from here; the arithmetic
// of their decisions is common/proof_arithmetic.h's.
#pragma once

#include "swz/slice_search.h"

namespace swz::search {

/// The cells prove a radius up to r_upper - kGoalFraction tolerance once a failure is known (the slice
/// disk's radius, a boundary's vertex, a solid's failing pose): the bracket, with a margin for rounding
/// below the tolerance. The public contract's constant (slice_search.h).
inline constexpr double kGoalFraction = kGoalToleranceFraction;
/// Witness rays bisect their first failing bracket to tolerance / kWitnessBisectionFraction.
inline constexpr double kWitnessBisectionFraction = 64;
/// A cell whose sides are below tolerance / kWitnessRayFraction and still unproven sends one ray along
/// its bisector to look for a failure beyond it (the slice disk, the boundary's sectors).
inline constexpr double kWitnessRayFraction = 32;
/// A cell whose sides are below tolerance / kFloorFraction stays unproven and bounds the radius from
/// above (the slice disk, the boundary's sectors).
inline constexpr double kFloorFraction = 2048;
/// Sectors of the slice cover's first cells: SliceSearchOptions::cover_sectors (search_cover.cpp).
/// Sectors of the first cells of a proof over heave (heave_proofs.cpp).
inline constexpr int kHeaveSectors = 64;
/// The boundary: a cell whose centre holds with a safe radius of 0 is left unproven once its sides are
/// below max(kSafeZeroTolerances tolerance, the angular step).
inline constexpr double kSafeZeroTolerances = 32;

}  // namespace swz::search
