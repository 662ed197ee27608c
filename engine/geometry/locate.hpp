#pragma once
/// @file
/// Where a load goes: the crossing nearest a point, and the named positions of the paper's
/// Section 3.2 (loads at the centre, top and bottom of the bed, Figures 11-13).

#include "bed.hpp"

#include <optional>
#include <string_view>

namespace stringbed {

/// Two distances closer than this are a tie (mm). Symmetric beds put crossings at equal
/// distances from the centre up to rounding; without it the tie would be broken by rounding.
inline constexpr double tie_tolerance_mm = 1e-9;

/// Which of two crosses at the same distance a tie goes to (after the lower main).
enum class CrossTie { lower, higher };

/// The crossing whose node is nearest (x_mm, y_mm) in the plane of the bed. Ties (distances
/// within tie_tolerance_mm) go to the lower main, then the lower cross (the higher one with
/// CrossTie::higher).
/// @return std::nullopt when the topology has no node or the point is not finite
std::optional<Crossing> nearest_crossing(const Topology& topology, double x_mm, double y_mm,
                                         CrossTie cross_tie = CrossTie::lower);

/// The same on the topology of a bed.
std::optional<Crossing> nearest_crossing(const BedGeometry& bed, double x_mm, double y_mm,
                                         CrossTie cross_tie = CrossTie::lower);

enum class NamedPosition {
    centre,  ///< the crossing nearest the geometric centre
    top,     ///< on the centre line, off_centre_fraction of the half length towards the tip
    bottom,  ///< the same towards the throat
};

/// How far top and bottom lie from the centre, as a fraction of the half length of the bed.
/// Halfway between the centre and the frame on the centre line: a ball (radius 33 mm) there
/// still lands entirely on the strings of any head the ITF allows, and the pair is symmetric
/// about the centre, so a difference between top and bottom comes from the bed, not the distance.
/// The paper shows the three positions in Figures 11-12 but prints no coordinates.
inline constexpr double off_centre_fraction = 0.5;

/// "centre", "top" or "bottom"; std::nullopt for any other text.
std::optional<NamedPosition> parse_named_position(std::string_view name);
std::string_view to_string(NamedPosition position);

struct BedPoint {
    double x_mm = 0.0;
    double y_mm = 0.0;
};

/// The point a named position stands for. The bed's extent is that of its strings: x from the
/// smallest cross begin to the largest cross end, y from the smallest main begin to the largest
/// main end. The centre is the middle of that box (for head_bed the outline's centre (a, b), up
/// to rounding; for rectangle_bed the frame's centre); top and bottom lie at the centre's x,
/// off_centre_fraction of half the y extent above and below (for head_bed the half extent is the
/// half chord of the main nearest the centre line, within 0.1% of b for the presets).
/// Requires a bed with at least one main and one cross.
BedPoint named_point(const BedGeometry& bed, NamedPosition position);

/// nearest_crossing(bed, named_point(bed, position)): on a bed with an even number of mains
/// "centre", "top" and "bottom" fall on the left one of the two central mains; with an even
/// number of crosses "centre" falls on the lower of the two central crosses. A tie between two
/// crosses goes towards the centre: for "top" to the lower, for "bottom" to the higher, so that
/// the two stay mirror images about the centre when the point falls midway between crosses.
std::optional<Crossing> named_crossing(const BedGeometry& bed, NamedPosition position);

}  // namespace stringbed
