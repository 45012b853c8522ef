#pragma once
// `steadyturn point --all` (solver/root_listing.hpp) in the formats of
// `point`:
//
//   table  the point as `point` prints it, then the roots found, one a line
//   json   {"point": <the object `point --format json` prints>, "roots": [...]}
//   csv    one row per root
//
// A root's cells: `root` (1, 2, ... in the order found, the answer first),
// `answer` (yes/no), `why_not_answer` (empty for the answer; a MODEL.md §6
// reason for an inadmissible root, e.g. wheel_lift_front; `later_crossing`,
// `before_arc_start` or `off_principal_arc` for an admissible one),
// `found_by`, the root's own `status` and `reason` (MODEL.md §6), then its
// numbers: given for every root, inadmissible ones included, since they are
// the evidence (N_f < 0 of a lifted wheel, Ω² < 0); speed and radius need
// Ω² > 0.

#include <ostream>

#include "io/point_format.hpp"
#include "solver/root_listing.hpp"

namespace steadyturn::io {

void write_root_listing(std::ostream& out, const solver::RootListing& listing, PointFormat format,
                        int digits = kDefaultSignificantDigits);

}  // namespace steadyturn::io
