// Convergence along the load path under an oblique load: the paper's scheme (forward Euler) as the
// increments grow, and the adaptive method as its tolerance shrinks, both against a tightly
// converged adaptive reference. The observed orders are printed.
#include "engine/geometry/locate.hpp"
#include "engine/geometry/presets.hpp"
#include "engine/solver/simulate.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

using namespace stringbed;

namespace {
Scene specimen_30(Method method) {
    Scene s;
    s.bed = rectangle_bed(16, 16, 12.0, 12.0, 12.0, 12.0);
    s.load = {100.0, 30.0, {8, 8}, 0.0};
    s.solver.method = method;
    return s;
}
double reference_stiffness() {
    Scene s = specimen_30(Method::adaptive);
    s.solver.tolerance = 1e-11;
    const Result r = simulate(s);
    REQUIRE(r.status == Status::ok);
    return r.stiffness_N_per_mm;
}
}  // namespace

TEST_CASE("the paper's scheme converges at first order as the increments grow") {
    const double k_ref = reference_stiffness();
    std::vector<int> steps{25, 50, 100, 200, 400, 800, 1600};
    std::vector<double> errors;
    std::printf("paper scheme, 16x16 specimen, 100 N at 30 degrees, mu = 0.2\n");
    std::printf("%10s %14s %12s %12s %8s\n", "increments", "stiffness", "error", "estimate", "order");
    for (int n : steps) {
        Scene s = specimen_30(Method::paper);
        s.solver.increments = n;
        const Result r = simulate(s);
        REQUIRE(r.status == Status::ok);
        errors.push_back(std::abs(r.stiffness_N_per_mm / k_ref - 1.0));
        const size_t k = errors.size() - 1;
        const double order = k == 0 ? std::nan("") : std::log2(errors[k - 1] / errors[k]);
        std::printf("%10d %14.10f %12.3e %12.3e %8.3f\n", n, r.stiffness_N_per_mm, errors[k],
                    r.stiffness_error, order);
        // The estimate, against the adaptive method at a tenth of the rectangle rule's estimate,
        // is above the true error and close to it; the rectangle rule's alone was about a third.
        CHECK(r.stiffness_error >= errors[k]);
        CHECK(r.stiffness_error <= 1.1 * errors[k]);
    }
    // First order overall: the error falls by about 64 over six doublings, and it falls at every
    // doubling (a late-found slip makes single steps uneven).
    for (size_t k = 1; k < errors.size(); ++k) CHECK(errors[k] < errors[k - 1]);
    const double overall = std::log2(errors.front() / errors.back()) / static_cast<double>(steps.size() - 1);
    std::printf("observed order over 25..1600 increments: %.3f\n", overall);
    CHECK(overall > 0.8);
    CHECK(overall < 1.3);
}

TEST_CASE("the adaptive method meets its tolerance with far less work") {
    const double k_ref = reference_stiffness();
    std::printf("adaptive method, same scene\n");
    std::printf("%10s %14s %12s %12s %15s\n", "tolerance", "stiffness", "error", "estimate", "factorizations");
    for (double tol : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8}) {
        Scene s = specimen_30(Method::adaptive);
        s.solver.tolerance = tol;
        const Result r = simulate(s);
        REQUIRE(r.status == Status::ok);
        const double error = std::abs(r.stiffness_N_per_mm / k_ref - 1.0);
        std::printf("%10.0e %14.10f %12.3e %12.3e %15d\n", tol, r.stiffness_N_per_mm, error,
                    r.stiffness_error, r.factorizations);
        CHECK(error < tol);
    }
}

namespace {
Scene oblique_square(int n, double tolerance) {
    Scene s;
    s.bed = rectangle_bed(n, n, 12.0, 12.0, 12.0, 12.0);
    s.mains.tension_N = 250.0;
    s.crosses.tension_N = 230.0;
    s.friction.mu = 0.2;
    const auto centre = named_crossing(s.bed, NamedPosition::centre);
    REQUIRE(centre);
    s.load = {100.0, 30.0, *centre, 0.0};
    s.solver.method = Method::adaptive;
    s.solver.tolerance = tolerance;
    return s;
}
}  // namespace

TEST_CASE("the adaptive error estimate bounds the true error across slip events of both signs") {
    // On these beds intervals holding many slip events pass the Hermite term |h^2/12 (g'_a - g'_b)|
    // while the jumps of g' at their events, of both signs, cancel in it: accepted on that term
    // alone, 48x48 at 1e-7 estimated 3.8e-9 for a true error of 3.0e-8 and 64x64 7.1e-9 for
    // 1.6e-8. Bounding by the jumps' absolute values keeps the estimate above the true error.
    std::printf("adaptive method, oblique n x n beds: estimate against true error\n");
    std::printf("%6s %10s %12s %12s %15s\n", "n", "tolerance", "error", "estimate", "factorizations");
    for (const int n : {48, 64}) {
        const Result ref = simulate(oblique_square(n, 1e-12));
        REQUIRE(ref.status == Status::ok);
        for (double tol : {1e-5, 1e-6, 1e-7, 1e-8}) {
            const Result r = simulate(oblique_square(n, tol));
            REQUIRE(r.status == Status::ok);
            const double error = std::abs(r.stiffness_N_per_mm / ref.stiffness_N_per_mm - 1.0);
            std::printf("%6d %10.0e %12.3e %12.3e %15d\n", n, tol, error, r.stiffness_error, r.factorizations);
            CHECK(r.stiffness_error >= error);
            CHECK(error < tol);
        }
    }
}

TEST_CASE("the adaptive error estimate bounds the true error where one interval spans far") {
    // Off-centre loads with few slip events, where the integration accepts long intervals, even
    // the whole path, with events inside. Estimating the jumps of g' at those events from one end
    // of such an interval alone missed them by a factor of ten: the 16x16 specimen at (3, 8),
    // 40 degrees, mu 1, tolerance 1e-4, estimated 8.4e-5 for a true error of 3.2e-4.
    struct Case {
        const char* name;
        int mains, crosses;
        double main_spacing_mm, cross_spacing_mm, margin_x_mm, margin_y_mm;
        double main_tension_N, cross_tension_N, main_diameter_mm, cross_diameter_mm;
        Crossing at;
        double patch_radius_mm = 0.0;
    };
    // The patch spreads the load over 13 crossings, so the jump weights w = K_z^-1 e_load take a
    // solve of their own; under a point load they are g / f.
    const Case cases[] = {{"16x16 specimen at (3, 8)", 16, 16, 12.0, 12.0, 12.0, 12.0, 200.0, 200.0, 1.3, 1.3, {3, 8}},
                          {"16x16 specimen at (8, 8)", 16, 16, 12.0, 12.0, 12.0, 12.0, 200.0, 200.0, 1.3, 1.3, {8, 8}},
                          {"7x9, all unequal, at (3, 6)", 7, 9, 11.0, 13.0, 9.0, 15.0, 260.0, 190.0, 1.25, 1.35, {3, 6}},
                          {"16x16, 25 mm patch at (8, 8)", 16, 16, 12.0, 12.0, 12.0, 12.0, 200.0, 200.0, 1.3, 1.3, {8, 8}, 25.0}};
    std::printf("adaptive method, few slip events, 10 to 40 degrees, mu 0.3 to 1, tolerance 1e-2 to 5e-5\n");
    std::printf("%28s %7s %28s\n", "scene", "points", "least estimate / true error");
    int checked = 0;
    for (const Case& c : cases) {
        int points = 0;
        double least = std::numeric_limits<double>::infinity();
        for (const double angle : {10.0, 15.0, 25.0, 40.0}) {
            for (const double mu : {0.3, 0.5, 1.0}) {
                CAPTURE(c.name);
                CAPTURE(angle);
                CAPTURE(mu);
                Scene s;
                s.bed = rectangle_bed(c.mains, c.crosses, c.main_spacing_mm, c.cross_spacing_mm, c.margin_x_mm,
                                      c.margin_y_mm);
                s.mains = {c.main_tension_N, c.main_diameter_mm};
                s.crosses = {c.cross_tension_N, c.cross_diameter_mm};
                s.friction.mu = mu;
                s.load = {100.0, angle, c.at, c.patch_radius_mm};
                s.solver.method = Method::adaptive;
                s.solver.tolerance = 1e-12;
                const Result ref = simulate(s);
                if (ref.status != Status::ok) continue;  // a slide beyond a segment: no reference
                for (const double tol : {1e-2, 1e-3, 1e-4, 5e-5}) {
                    CAPTURE(tol);
                    s.solver.tolerance = tol;
                    const Result r = simulate(s);
                    REQUIRE(r.status == Status::ok);
                    const double error = std::abs(r.stiffness_N_per_mm / ref.stiffness_N_per_mm - 1.0);
                    CHECK(r.stiffness_error >= error);
                    CHECK(error < tol);
                    if (error > 1e-12) least = std::min(least, r.stiffness_error / error);
                    ++points;
                }
            }
        }
        std::printf("%28s %7d %28.3g\n", c.name, points, least);
        // A bound, but not a loose one: at its tightest within a few times the true error. Jump
        // weights w taken as g / f under the patch (right only under a point load) gave 25.6.
        CHECK(least < 10.0);
        checked += points;
    }
    CHECK(checked >= 160);
}

TEST_CASE("the adaptive error estimate bounds the true error where a split at one event leaves a long smooth half") {
    // Split at its only event, an interval leaves two smooth halves. Accepting them when they
    // differed from the whole by at most its share was no bound: the whole's error at the kink
    // and the halves' own error can cancel in that difference. The first scene, at tolerance
    // 1e-6, estimated 9.9e-9 for a true error of 2.5e-6, almost all of it in the half after the
    // event; each of these scenes had estimated less than a tenth of its true error.
    struct Case {
        const char* name;
        const char* preset;  // or a rectangle
        int mains, crosses;
        double main_tension_N, cross_tension_N, angle_deg, mu;
        std::optional<Crossing> at;  // or the centre
        double tolerance;
    };
    const Case cases[] = {
        {"head 16x16 at (4, 8), 30 deg, mu 0.1", "16x16", 0, 0, 250.0, 250.0, 30.0, 0.1, Crossing{4, 8}, 1e-6},
        {"the same, tolerance 1e-7", "16x16", 0, 0, 250.0, 250.0, 30.0, 0.1, Crossing{4, 8}, 1e-7},
        {"head 16x15 at (3, 5), 40 deg, mu 0.1", "16x15", 0, 0, 300.0, 200.0, 40.0, 0.1, Crossing{3, 5}, 1e-6},
        {"head 16x15 at the centre, 10 deg, mu 0.05", "16x15", 0, 0, 150.0, 150.0, 10.0, 0.05, std::nullopt, 2e-6},
        {"12x12 at (6, 3), 60 deg, mu 0.4", nullptr, 12, 12, 150.0, 150.0, 60.0, 0.4, Crossing{6, 3}, 1e-6},
        {"24x24 at (2, 2), 50 deg, mu 0.2", nullptr, 24, 24, 150.0, 150.0, 50.0, 0.2, Crossing{2, 2}, 1e-6}};
    std::printf("adaptive method, a split at one event leaving a long smooth half\n");
    std::printf("%44s %10s %12s %12s\n", "scene", "tolerance", "true error", "estimate");
    for (const Case& c : cases) {
        CAPTURE(c.name);
        Scene s;
        s.bed = c.preset ? find_preset(c.preset)->bed() : rectangle_bed(c.mains, c.crosses, 12.0, 12.0, 12.0, 12.0);
        s.mains = {c.main_tension_N, 1.3};
        s.crosses = {c.cross_tension_N, 1.3};
        s.friction.mu = c.mu;
        const std::optional<Crossing> centre = named_crossing(s.bed, NamedPosition::centre);
        REQUIRE((c.at || centre));
        s.load = {100.0, c.angle_deg, c.at ? *c.at : *centre, 0.0};
        s.solver.method = Method::adaptive;
        s.solver.tolerance = 1e-12;
        const Result ref = simulate(s);
        REQUIRE(ref.status == Status::ok);
        s.solver.tolerance = c.tolerance;
        const Result r = simulate(s);
        REQUIRE(r.status == Status::ok);
        const double error = std::abs(r.stiffness_N_per_mm / ref.stiffness_N_per_mm - 1.0);
        std::printf("%44s %10.0e %12.3g %12.3g\n", c.name, c.tolerance, error, r.stiffness_error);
        CHECK(r.stiffness_error >= error);
        CHECK(r.stiffness_error <= c.tolerance);
        CHECK(error < c.tolerance);
    }
}

TEST_CASE("the paper scheme's error estimate is above its true error and close to it") {
    // Loads at several angles and frictions, on the specimen and on a racket head; each true error
    // is measured against the adaptive method at tolerance 1e-11.
    struct Case {
        const char* name;
        int n;  // an n x n rectangle, or 0 for the preset 16x19-100
        double angle_deg, mu;
        int increments;
    };
    const Case cases[] = {{"16x16, 15 deg, mu 0.2", 16, 15.0, 0.2, 50},
                          {"16x16, 45 deg, mu 0.3", 16, 45.0, 0.3, 100},
                          {"12x12, 30 deg, mu 0.1", 12, 30.0, 0.1, 40},
                          {"20x20, 10 deg, mu 0", 20, 10.0, 0.0, 60},
                          {"16x19-100, 30 deg, mu 0.2", 0, 30.0, 0.2, 100}};
    std::printf("paper scheme: estimate against true error\n");
    std::printf("%28s %12s %12s %12s\n", "scene", "error", "estimate", "rectangle");
    for (const Case& c : cases) {
        CAPTURE(c.name);
        Scene s;
        s.bed = c.n > 0 ? rectangle_bed(c.n, c.n, 12.0, 12.0, 12.0, 12.0) : find_preset("16x19-100")->bed();
        s.friction.mu = c.mu;
        const auto centre = named_crossing(s.bed, NamedPosition::centre);
        REQUIRE(centre);
        s.load = {100.0, c.angle_deg, *centre, 0.0};
        s.solver.method = Method::adaptive;
        s.solver.tolerance = 1e-11;
        const Result ref = simulate(s);
        REQUIRE(ref.status == Status::ok);
        s.solver.method = Method::paper;
        s.solver.increments = c.increments;
        s.output.curve = true;
        const Result r = simulate(s);
        REQUIRE(r.status == Status::ok);
        // The rectangle rule's estimate, h/2 (g(1) - g(0)) from the first and the last increments.
        const auto& curve = r.curve;
        REQUIRE(curve.size() == static_cast<size_t>(c.increments) + 1);
        const double first = curve[1].deflection_mm - curve[0].deflection_mm;
        const double last = curve.back().deflection_mm - curve[curve.size() - 2].deflection_mm;
        const double rectangle = std::abs(0.5 * (last - first) / r.deflection_mm);
        const double error = std::abs(r.stiffness_N_per_mm / ref.stiffness_N_per_mm - 1.0);
        std::printf("%28s %12.3e %12.3e %12.3e\n", c.name, error, r.stiffness_error, rectangle);
        CHECK(r.stiffness_error >= error);
        CHECK(r.stiffness_error <= 1.1 * error);
    }
}

TEST_CASE("each point of the adaptive force-deflection curve is the deflection under that force") {
    // The load is proportional, so the state at load fraction t of the path under F is the end
    // state of the path under t F: every curve row can be checked by a run of its own.
    const double cases[][2] = {{0.0, 10.0}, {0.2, 30.0}};  // mu, angle (degrees)
    for (const auto& [mu, angle] : cases) {
        CAPTURE(mu);
        Scene s = specimen_30(Method::adaptive);
        s.friction.mu = mu;
        s.load.angle_deg = angle;
        s.solver.tolerance = 1e-9;
        s.output.curve = true;
        const Result r = simulate(s);
        CAPTURE(r.message);
        REQUIRE(r.status == Status::ok);
        REQUIRE(r.curve.size() >= 3);
        CHECK(r.curve.front().force_N == 0.0);
        CHECK(r.curve.front().deflection_mm == 0.0);
        CHECK(r.curve.back().deflection_mm == r.deflection_mm);
        for (size_t k = 1; k < r.curve.size(); ++k) {
            CAPTURE(k);
            CHECK(r.curve[k].force_N > r.curve[k - 1].force_N);
            Scene part = s;
            part.load.force_N = r.curve[k].force_N;
            part.output.curve = false;
            const Result end = simulate(part);
            REQUIRE(end.status == Status::ok);
            CHECK(std::abs(r.curve[k].deflection_mm / end.deflection_mm - 1.0) <= 1e-7);
        }
    }
}
