// Assembly of Eq. (1), (3) and (8) on a 2 x 2 bed, entry by entry, worked by hand.
#include "engine/model/stiffness.hpp"

#include <doctest/doctest.h>

using namespace stringbed;

namespace {
// 2 mains 10 mm apart, 2 crosses 14 mm apart, margins 6 (x) and 8 (y).
Scene small_scene() {
    Scene s;
    s.bed = rectangle_bed(2, 2, 10.0, 14.0, 6.0, 8.0);
    s.mains = {250.0, 1.2};
    s.crosses = {180.0, 1.4};
    s.friction = {0.3, 0.2, 100.0};
    s.alpha = 0.6;
    s.load.at = {1, 1};
    return s;
}
double entry(const SparseMatrix& k, int r, int c) { return k.coeff(r, c); }
}  // namespace

TEST_CASE("topology of a rectangle: nodes, segments and their lengths") {
    const Scene s = small_scene();
    const Topology t = build_topology(s.bed);
    REQUIRE(t.node_count() == 4);
    REQUIRE(t.segments.size() == 12u);  // 2 mains x 3 + 2 crosses x 3
    const int n11 = t.node({1, 1}), n12 = t.node({1, 2});
    CHECK(t.node_x_mm[static_cast<size_t>(n11)] == 6.0);
    CHECK(t.node_y_mm[static_cast<size_t>(n12)] == 22.0);
    const Segment& below = t.segments[static_cast<size_t>(t.main_below[static_cast<size_t>(n11)])];
    CHECK(below.i == -1);
    CHECK(below.j == n11);
    CHECK(below.length_mm == 8.0);
    const Segment& right = t.segments[static_cast<size_t>(t.cross_right[static_cast<size_t>(n11)])];
    CHECK(right.j == t.node({2, 1}));
    CHECK(right.length_mm == 10.0);
    CHECK(t.node({3, 1}) == -1);
}

TEST_CASE("Eq. (1): z stiffness alpha*T/Lbar with Lbar updated by the in-plane slide") {
    const Scene s = small_scene();
    const Topology t = build_topology(s.bed);
    const StiffnessPattern shape(t);
    const Assembler a(shape, s);
    const int n11 = t.node({1, 1}), n21 = t.node({2, 1}), n12 = t.node({1, 2});
    InPlaneState st{Vector::Zero(4), Vector::Zero(4)};
    SparseMatrix k;
    a.assemble_z(st, k);
    // node (1,1): crosses (T = 180) 6 and 10 mm either side, mains (T = 250) 8 and 14 mm.
    CHECK(entry(k, n11, n11) == doctest::Approx(0.6 * (180.0 / 6 + 180.0 / 10 + 250.0 / 8 + 250.0 / 14)));
    CHECK(entry(k, n11, n21) == doctest::Approx(-0.6 * 180.0 / 10));
    CHECK(entry(k, n11, n12) == doctest::Approx(-0.6 * 250.0 / 14));
    // Slide node (1,1) by +1 mm in x and node (2,1) by +0.5: the cross segment between them is
    // 10 - 1 + 0.5 = 9.5 long, the one from the left grommet 6 + 1 = 7.
    st.ux[n11] = 1.0;
    st.ux[n21] = 0.5;
    a.assemble_z(st, k);
    CHECK(entry(k, n11, n21) == doctest::Approx(-0.6 * 180.0 / 9.5));
    CHECK(entry(k, n11, n11) == doctest::Approx(0.6 * (180.0 / 7 + 180.0 / 9.5 + 250.0 / 8 + 250.0 / 14)));
    CHECK(a.shortest_length_mm(st) == doctest::Approx(5.5));  // right grommet segment of cross 1: 6 - 0.5
    // Node (1,1) up by 10 mm: main 1's segment above it is 14 - 10 = 4 long; over the crosses
    // alone the shortest is still 5.5.
    st.uy[n11] = 10.0;
    CHECK(a.shortest_length_mm(st) == doctest::Approx(4.0));
    CHECK(a.shortest_length_mm(st, false) == doctest::Approx(5.5));
}

TEST_CASE("Eq. (3) and (8): x system, lateral springs of mains plus non-symmetric friction of crosses") {
    const Scene s = small_scene();
    const Topology t = build_topology(s.bed);
    const StiffnessPattern shape(t);
    const Assembler a(shape, s);
    const int n11 = t.node({1, 1}), n21 = t.node({2, 1}), n12 = t.node({1, 2});
    // Eq. (5) at (1,1) with the mean diameter 1.3: 0.65 (180/6 + 180/10) + 0.65 (250/8 + 250/14).
    const double fmax11 = 0.3 * 0.65 * (180.0 / 6 + 180.0 / 10 + 250.0 / 8 + 250.0 / 14);
    const double fmax21 = 0.3 * 0.65 * (180.0 / 10 + 180.0 / 6 + 250.0 / 8 + 250.0 / 14);
    CHECK(a.max_friction()[n11] == doctest::Approx(fmax11));
    CHECK(a.max_friction()[n21] == doctest::Approx(fmax21));
    InPlaneState st{Vector::Zero(4), Vector::Zero(4)};
    std::vector<char> slipped(4, 0);
    slipped[static_cast<size_t>(n21)] = 1;
    SparseMatrix k;
    a.assemble_x(st, k, &slipped);
    const double k11 = fmax11 / 0.2, k21 = fmax21 / 100.0;
    // Row (1,1): mains' lateral springs 250/8 + 250/14, friction K_11 from both cross segments.
    CHECK(entry(k, n11, n11) == doctest::Approx(250.0 / 8 + 250.0 / 14 + 2 * k11));
    CHECK(entry(k, n11, n21) == doctest::Approx(-k21));  // row i gets -K_j du_j
    CHECK(entry(k, n21, n11) == doctest::Approx(-k11));  // row j gets -K_i du_i
    CHECK(entry(k, n11, n12) == doctest::Approx(-250.0 / 14));
    // Without the override the state decides: |ux| > slip_mm slips.
    st.ux[n21] = -0.25;
    SparseMatrix k2;
    a.assemble_x(st, k2);
    CHECK(entry(k2, n11, n21) == doctest::Approx(-k21));
    // y: crosses' lateral springs and the mains' friction (all elastic here).
    a.assemble_y(st, k);
    CHECK(entry(k, n11, n12) == doctest::Approx(-a.max_friction()[n12] / 0.2));
    CHECK(entry(k, n11, n21) == doctest::Approx(-180.0 / (10.0 + 0.0 - 0.25)));
}

TEST_CASE("Eq. (1) along a straight in-plane path: K_z' by hand, by differences, and its gradient") {
    const Scene s = small_scene();
    const Topology t = build_topology(s.bed);
    const StiffnessPattern shape(t);
    const Assembler a(shape, s);
    const int n11 = t.node({1, 1}), n21 = t.node({2, 1}), n12 = t.node({1, 2}), n22 = t.node({2, 2});
    InPlaneState st{Vector::Zero(4), Vector::Zero(4)};
    st.ux[n11] = 1.0;
    st.ux[n21] = 0.5;
    st.uy[n12] = -0.75;
    InPlaneState rate{Vector::Zero(4), Vector::Zero(4)};
    rate.ux[n11] = 0.3;
    rate.ux[n21] = -0.2;
    rate.uy[n11] = 0.1;
    rate.uy[n12] = 0.4;
    SparseMatrix dk;
    a.assemble_z_rate(st, rate, dk);
    // The cross segment (1,1)-(2,1): Lbar = 10 - 1 + 0.5 = 9.5, changing at -0.3 - 0.2 = -0.5 mm
    // per unit of the path; its spring 0.6 * 180 / Lbar changes at 0.6 * 180 * 0.5 / 9.5^2, and
    // the off-diagonal entry -spring at minus that.
    CHECK(entry(dk, n11, n21) == doctest::Approx(-0.6 * 180.0 * 0.5 / (9.5 * 9.5)).epsilon(1e-14));
    // The main segment (1,1)-(1,2): Lbar = 14 - 0 + (-0.75) = 13.25, changing at -0.1 + 0.4.
    CHECK(entry(dk, n11, n12) == doctest::Approx(0.6 * 250.0 * 0.3 / (13.25 * 13.25)).epsilon(1e-14));
    // Node (1,1)'s diagonal: its four springs' rates. Left grommet segment of cross 1: Lbar 6 + 1,
    // at +0.3; below, main 1 from its grommet: 8 + 0, at +0.1.
    const double diagonal = -0.6 * 180.0 * 0.3 / (7.0 * 7.0) + 0.6 * 180.0 * 0.5 / (9.5 * 9.5) -
                            0.6 * 250.0 * 0.1 / (8.0 * 8.0) - 0.6 * 250.0 * 0.3 / (13.25 * 13.25);
    CHECK(entry(dk, n11, n11) == doctest::Approx(diagonal).epsilon(1e-14));
    CHECK(entry(dk, n22, n22) == 0.0);  // nothing around (2,2) moves

    // Central differences of assemble_z along the path, whose error is of order h^2.
    const double h = 1e-4;
    InPlaneState plus{st.ux + h * rate.ux, st.uy + h * rate.uy};
    InPlaneState minus{st.ux - h * rate.ux, st.uy - h * rate.uy};
    SparseMatrix kp, km;
    a.assemble_z(plus, kp);
    a.assemble_z(minus, km);
    const Eigen::MatrixXd differences = (Eigen::MatrixXd(kp) - Eigen::MatrixXd(km)) / (2.0 * h);
    CHECK((differences - Eigen::MatrixXd(dk)).norm() <= 1e-8 * Eigen::MatrixXd(dk).norm());

    // w^T K_z'(rate) g is linear in the rate with gradient p, for any rate.
    const Vector w = (Vector(4) << 0.9, -0.4, 1.7, 0.2).finished();
    const Vector g = (Vector(4) << 1.1, 2.3, -0.6, 0.8).finished();
    const InPlaneState p = a.z_rate_gradient(st, w, g);
    for (const InPlaneState& r : {rate, InPlaneState{Vector::Ones(4), -0.5 * Vector::Ones(4)},
                                  InPlaneState{(Vector(4) << 0.2, -1.3, 0.7, 0.05).finished(), Vector::Zero(4)}}) {
        a.assemble_z_rate(st, r, dk);
        const double direct = w.dot(dk * g);
        CHECK(p.ux.dot(r.ux) + p.uy.dot(r.uy) == doctest::Approx(direct).epsilon(1e-13));
    }
}
