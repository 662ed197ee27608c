// Nearest crossings, their tie rule, and the named load positions.
#include "engine/geometry/head.hpp"
#include "engine/geometry/locate.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace stringbed;

namespace {
// Mains at x = 12, 24, ..., 192; crosses at y = 13, 26, ..., 247; frame 204 x 260 mm.
const BedGeometry rect_16x19 = rectangle_bed(16, 19, 12.0, 13.0, 12.0, 13.0);
}  // namespace

TEST_CASE("a point near a crossing finds that crossing") {
    const Topology t = build_topology(rect_16x19);
    for (int m = 1; m <= 16; ++m) {
        for (int c = 1; c <= 19; ++c) {
            const double x = 12.0 * m, y = 13.0 * c;
            for (const auto& [dx, dy] :
                 {std::pair{0.0, 0.0}, {5.9, 6.4}, {-5.9, -6.4}, {4.0, -6.0}}) {
                const auto found = nearest_crossing(t, x + dx, y + dy);
                REQUIRE(found);
                CHECK(*found == Crossing{m, c});
            }
        }
    }
    // Beyond the frame the nearest crossing is the corner's.
    CHECK(*nearest_crossing(rect_16x19, -50.0, -50.0) == Crossing{1, 1});
    CHECK(*nearest_crossing(rect_16x19, 1000.0, 1000.0) == Crossing{16, 19});
    CHECK(*nearest_crossing(rect_16x19, 1000.0, -3.0) == Crossing{16, 1});
}

TEST_CASE("ties go to the lower main, then the lower cross") {
    // Halfway between mains 3 and 4 (x = 42) on cross 5 (y = 65).
    CHECK(*nearest_crossing(rect_16x19, 42.0, 65.0) == Crossing{3, 5});
    // Halfway between crosses 5 and 6 on main 3.
    CHECK(*nearest_crossing(rect_16x19, 36.0, 71.5) == Crossing{3, 5});
    // Equidistant from four crossings.
    CHECK(*nearest_crossing(rect_16x19, 42.0, 71.5) == Crossing{3, 5});
    // A rounding-level difference is still a tie.
    CHECK(*nearest_crossing(rect_16x19, 42.0 + 1e-12, 65.0) == Crossing{3, 5});
    // A real difference is not.
    CHECK(*nearest_crossing(rect_16x19, 42.0 + 1e-6, 65.0) == Crossing{4, 5});
}

TEST_CASE("no crossing, no answer") {
    BedGeometry apart;
    apart.mains = {{10.0, 0.0, 20.0}};    // x = 10, y in (0, 20)
    apart.crosses = {{30.0, 0.0, 20.0}};  // y = 30: above the main's end
    CHECK_FALSE(nearest_crossing(apart, 10.0, 30.0));
    CHECK_FALSE(named_crossing(apart, NamedPosition::centre));
    CHECK_FALSE(named_crossing(BedGeometry{}, NamedPosition::centre));
    CHECK_FALSE(nearest_crossing(rect_16x19, NAN, 10.0));
}

TEST_CASE("names of positions") {
    for (const NamedPosition p : {NamedPosition::centre, NamedPosition::top, NamedPosition::bottom})
        CHECK(parse_named_position(to_string(p)) == p);
    CHECK(to_string(NamedPosition::centre) == "centre");
    CHECK_FALSE(parse_named_position("center"));
    CHECK_FALSE(parse_named_position("Top"));
    CHECK_FALSE(parse_named_position(""));
}

TEST_CASE("centre: the crossing nearest the middle, ties to the lower strings") {
    CHECK(*named_crossing(rect_16x19, NamedPosition::centre) == Crossing{8, 10});
    CHECK(*named_crossing(rectangle_bed(18, 20, 11.0, 13.0, 11.0, 13.0), NamedPosition::centre) ==
          Crossing{9, 10});
    CHECK(*named_crossing(rectangle_bed(15, 15, 12.0, 12.0, 20.0, 5.0), NamedPosition::centre) ==
          Crossing{8, 8});
    // The paper's specimen: 16 x 16 at 12 mm.
    CHECK(*named_crossing(rectangle_bed(16, 16, 12.0, 12.0, 12.0, 12.0), NamedPosition::centre) ==
          Crossing{8, 8});
    const BedPoint p = named_point(rect_16x19, NamedPosition::centre);
    CHECK(p.x_mm == doctest::Approx(102.0).epsilon(1e-15));
    CHECK(p.y_mm == doctest::Approx(130.0).epsilon(1e-15));
}

TEST_CASE("top and bottom: half the half length from the centre on the centre line") {
    // Rectangle: y extent 260 mm, so top is at 130 + 65 = 195 (cross 15), bottom at 65 (cross 5).
    CHECK(named_point(rect_16x19, NamedPosition::top).y_mm ==
          doctest::Approx(195.0).epsilon(1e-15));
    CHECK(named_point(rect_16x19, NamedPosition::bottom).x_mm ==
          doctest::Approx(102.0).epsilon(1e-15));
    CHECK(*named_crossing(rect_16x19, NamedPosition::top) == Crossing{8, 15});
    CHECK(*named_crossing(rect_16x19, NamedPosition::bottom) == Crossing{8, 5});

    // An elliptic head with a main on the centre line: b = 165, the centre main spans the full
    // length, so top is 82.5 mm above the centre: crosses 13 mm apart, 82.5 / 13 = 6.35 -> 6 up.
    const BedGeometry head =
        head_bed({330.0, 250.0, 2.0}, centred_offsets(17, 12.0), centred_offsets(19, 13.0));
    CHECK(named_point(head, NamedPosition::centre).x_mm == doctest::Approx(125.0).epsilon(1e-14));
    CHECK(named_point(head, NamedPosition::centre).y_mm == doctest::Approx(165.0).epsilon(1e-14));
    CHECK(named_point(head, NamedPosition::top).y_mm ==
          doctest::Approx(165.0 + 82.5).epsilon(1e-14));
    CHECK(*named_crossing(head, NamedPosition::centre) == Crossing{9, 10});
    CHECK(*named_crossing(head, NamedPosition::top) == Crossing{9, 16});
    CHECK(*named_crossing(head, NamedPosition::bottom) == Crossing{9, 4});
}

TEST_CASE("top and bottom midway between two crosses stay mirror images") {
    // 20 crosses 12 mm apart, 30 mm margins: y extent 288 mm, centre 144, top at 216 and bottom
    // at 72, each exactly midway between two crosses (cross k at 18 + 12 k). A tie towards the
    // centre gives crosses 16 and 5, mirror images in a bed of 20 (16 + 5 = 21); the lower cross
    // at both would give 16 and 4, one of them 12 mm further out.
    const BedGeometry bed = rectangle_bed(17, 20, 12.0, 12.0, 12.0, 30.0);
    CHECK(named_point(bed, NamedPosition::top).y_mm == 216.0);
    CHECK(named_point(bed, NamedPosition::bottom).y_mm == 72.0);
    CHECK(*named_crossing(bed, NamedPosition::top) == Crossing{9, 16});
    CHECK(*named_crossing(bed, NamedPosition::bottom) == Crossing{9, 5});
    // The plain nearest crossing keeps its documented tie rule, and can be asked for the other.
    CHECK(*nearest_crossing(bed, 108.0, 72.0) == Crossing{9, 4});
    CHECK(*nearest_crossing(bed, 108.0, 72.0, CrossTie::higher) == Crossing{9, 5});
}
