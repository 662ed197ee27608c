// Where and at what load a slide exceeds a segment's length (status collapsed_segment), on a bed
// worked out by hand.
//
// One main and one cross, 12 mm from the frame on every side, no friction (mu = 0): the crossing's
// x slide is resisted by the main's two lateral springs alone, T / 12 mm each (Eq. (3); u_y stays
// zero, so the main keeps its length), and u_x = lambda F_x / (2 T / 12) along the whole path.
// The cross's segment between the crossing and the frame it moves toward is 12 - u_x long, so it
// reaches 0 at lambda* = 12 (2 T / 12) / F_x. With T = 200 N and F = 1000 N at 60 degrees,
// F_x = 866.03 N and lambda* = 400 / 866.03 = 0.46188: 461.9 N.
#include "engine/solver/simulate.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

using namespace stringbed;

namespace {
Scene single_crossing(Method method) {
    Scene s;
    s.bed = rectangle_bed(1, 1, 12.0, 12.0, 12.0, 12.0);
    s.mains.tension_N = 200.0;
    s.crosses.tension_N = 200.0;
    s.friction.mu = 0.0;
    s.load = {1000.0, 60.0, {1, 1}, 0.0};
    s.solver.method = method;
    s.solver.increments = 100;
    return s;
}
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("a collapse is reported with the segment and the load at which it reaches zero length") {
    const double f_x = 1000.0 * std::sin(60.0 * std::numbers::pi / 180.0);
    const double lambda = 12.0 * (2.0 * 200.0 / 12.0) / f_x;
    REQUIRE(std::abs(lambda - 0.461880) < 1e-6);
    const std::string where = "the first to reach 0, on cross 1 between main 1 and the frame, does so at 46.19% of "
                              "the load (461.9 N)";

    const Result adaptive = simulate(single_crossing(Method::adaptive));
    CAPTURE(adaptive.message);
    CHECK(adaptive.status == Status::collapsed_segment);
    CHECK(contains(adaptive.message, where));

    // The paper's increments are exact here (K_x is constant), so the collapse falls inside
    // increment 47; after it the segment is 12 - 0.47 u_x(1) long.
    const Result paper = simulate(single_crossing(Method::paper));
    CAPTURE(paper.message);
    CHECK(paper.status == Status::collapsed_segment);
    CHECK(contains(paper.message, "in increment 47 of 100 (46% to 47% of the load)"));
    CHECK(contains(paper.message, "the first to reach 0 being on cross 1 between main 1 and the frame"));
    const double after = 12.0 - 0.47 * f_x / (2.0 * 200.0 / 12.0);
    REQUIRE(std::abs(after - (-0.210958)) < 1e-6);
    CHECK(contains(paper.message, "the shortest segment would be -0.210958 mm long"));
}
