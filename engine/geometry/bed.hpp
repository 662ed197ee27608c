#pragma once
/// @file
/// String-bed geometry and its finite-element topology.
///
/// Conventions: x runs along the cross strings, y along the main strings, z out of the bed.
/// Mains are numbered 1..M from the left (smallest x), crosses 1..C from the bottom (smallest y).
/// Each string ends at two fixed grommet nodes where it meets the frame.

#include <string>
#include <vector>

namespace stringbed {

/// A crossing named by its strings, both 1-based.
struct Crossing {
    int main = 1;
    int cross = 1;
    friend bool operator==(const Crossing&, const Crossing&) = default;
};

/// A straight string between two grommets.
/// For a main: `position_mm` is its x, and it runs in y from `begin_mm` to `end_mm`.
/// For a cross: `position_mm` is its y, and it runs in x from `begin_mm` to `end_mm`.
struct StringLine {
    double position_mm = 0.0;
    double begin_mm = 0.0;
    double end_mm = 0.0;
    friend bool operator==(const StringLine&, const StringLine&) = default;
};

/// Where the strings lie. Mains sorted by x, crosses by y.
struct BedGeometry {
    std::vector<StringLine> mains;
    std::vector<StringLine> crosses;
    double area_mm2 = 0.0;  ///< strung area inside the frame
    /// The frame's box, from the origin: [0, frame_width_mm] x [0, frame_length_mm] (a rectangle's
    /// frame; a head's outline touches each side). Zero when the geometry was built by hand.
    double frame_width_mm = 0.0;
    double frame_length_mm = 0.0;
};

/// A rectangular frame: mains `main_spacing_mm` apart, crosses `cross_spacing_mm` apart, the frame
/// `margin_x_mm` outside the outermost mains and `margin_y_mm` outside the outermost crosses.
/// The frame's lower-left corner is the origin.
BedGeometry rectangle_bed(int mains, int crosses, double main_spacing_mm, double cross_spacing_mm,
                          double margin_x_mm, double margin_y_mm);

enum class StringKind { main, cross };

/// A string segment between two consecutive nodes of one string. `i` is the node at the smaller
/// coordinate along the string (left for a cross, bottom for a main), `j` the other; a grommet end
/// is -1, since its displacement is zero.
struct Segment {
    int i = -1;
    int j = -1;
    double length_mm = 0.0;  ///< L^(i,j), the initial length
    StringKind kind = StringKind::main;
};

/// The nodes (crossings inside the frame) and segments of a bed.
struct Topology {
    std::vector<Crossing> nodes;       ///< node index -> crossing
    std::vector<double> node_x_mm;     ///< initial position of each node
    std::vector<double> node_y_mm;
    std::vector<Segment> segments;     ///< mains' segments first, then crosses'
    std::vector<int> node_of;          ///< (main-1) * crosses + (cross-1) -> node, or -1
    int mains = 0;
    int crosses = 0;

    /// The node of a crossing, or -1 when the two strings do not cross inside the frame.
    [[nodiscard]] int node(Crossing c) const;
    [[nodiscard]] int node_count() const { return static_cast<int>(nodes.size()); }
    /// For each node, its two main segments (below, above) and two cross segments (left, right).
    std::vector<int> main_below, main_above, cross_left, cross_right;
};

/// Whether a main and a cross cross inside the frame: each lies strictly inside the other's
/// span. The one test every part of the code uses (symmetric in its arguments).
[[nodiscard]] bool strings_cross(const StringLine& main, const StringLine& cross);

/// Builds the topology. A main and a cross cross when strings_cross says so.
Topology build_topology(const BedGeometry& bed);

/// build_topology(bed).node_count(), by the same test, without building (or allocating) anything.
int crossing_count(const BedGeometry& bed);

/// Checks the geometry: sorted, finite, spans of positive length.
/// @return an empty string when valid, else a one-line reason.
std::string check_geometry(const BedGeometry& bed);

}  // namespace stringbed
