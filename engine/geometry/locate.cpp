#include "locate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stringbed {

std::optional<Crossing> nearest_crossing(const Topology& topology, double x_mm, double y_mm, CrossTie cross_tie) {
    std::optional<Crossing> best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (int v = 0; v < topology.node_count(); ++v) {
        const auto k = static_cast<size_t>(v);
        const double d = std::hypot(topology.node_x_mm[k] - x_mm, topology.node_y_mm[k] - y_mm);
        const Crossing c = topology.nodes[k];
        const bool closer = d < best_distance - tie_tolerance_mm;
        const bool preferred =
            best && !closer && d <= best_distance + tie_tolerance_mm &&
            (c.main < best->main ||
             (c.main == best->main && (cross_tie == CrossTie::lower ? c.cross < best->cross : c.cross > best->cross)));
        if (!closer && !preferred) continue;
        // A tie keeps the first distance found, so a chain of near-ties cannot drift.
        if (closer) best_distance = d;
        best = c;
    }
    return best;
}

std::optional<Crossing> nearest_crossing(const BedGeometry& bed, double x_mm, double y_mm, CrossTie cross_tie) {
    return nearest_crossing(build_topology(bed), x_mm, y_mm, cross_tie);
}

std::optional<NamedPosition> parse_named_position(std::string_view name) {
    if (name == "centre") return NamedPosition::centre;
    if (name == "top") return NamedPosition::top;
    if (name == "bottom") return NamedPosition::bottom;
    return std::nullopt;
}

std::string_view to_string(NamedPosition position) {
    switch (position) {
        case NamedPosition::centre: return "centre";
        case NamedPosition::top: return "top";
        case NamedPosition::bottom: return "bottom";
    }
    return "unknown";
}

BedPoint named_point(const BedGeometry& bed, NamedPosition position) {
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
    double y_lo = x_lo, y_hi = -x_lo;
    for (const StringLine& c : bed.crosses) {
        x_lo = std::min(x_lo, c.begin_mm);
        x_hi = std::max(x_hi, c.end_mm);
    }
    for (const StringLine& m : bed.mains) {
        y_lo = std::min(y_lo, m.begin_mm);
        y_hi = std::max(y_hi, m.end_mm);
    }
    const BedPoint centre{0.5 * (x_lo + x_hi), 0.5 * (y_lo + y_hi)};
    const double offset_mm = off_centre_fraction * 0.5 * (y_hi - y_lo);
    switch (position) {
        case NamedPosition::centre: return centre;
        case NamedPosition::top: return {centre.x_mm, centre.y_mm + offset_mm};
        case NamedPosition::bottom: return {centre.x_mm, centre.y_mm - offset_mm};
    }
    return centre;
}

std::optional<Crossing> named_crossing(const BedGeometry& bed, NamedPosition position) {
    if (bed.mains.empty() || bed.crosses.empty()) return std::nullopt;
    const BedPoint p = named_point(bed, position);
    // Towards the centre: bottom mirrors top's lower-cross tie.
    return nearest_crossing(bed, p.x_mm, p.y_mm, position == NamedPosition::bottom ? CrossTie::higher : CrossTie::lower);
}

}  // namespace stringbed
