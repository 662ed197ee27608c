// The in-plane state at full load against the equilibrium it must satisfy, written out by hand.
//
// Under a load in the x-z plane u_y stays zero, so the mains' lengths do not change and the mains'
// lateral springs T_y / L of Eq. (3) are constant. The friction tangent of Eq. (9) depends on the
// slide alone, so Eq. (8) is the derivative of a friction force Phi(u) at each crossing (linear
// up to f_max at slip_mm, then the post-slip slope). Integrated along any path from rest, the x
// system's rate equations give
//   sum over main neighbours  T_y / L (u - u_nb)  +  sum over cross neighbours  (Phi - Phi_nb)  =  F_x at the load
// at every crossing (a grommet's u and Phi are zero). The adaptive method traces the path event by
// event; its end state must satisfy this to rounding. The paper's scheme steps over slip onsets,
// so its residual shows the step error: the check can tell the two apart.
#include "engine/solver/simulate.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

using namespace stringbed;

namespace {

struct Bed {
    int mains, crosses;
    double main_spacing, cross_spacing, margin_x, margin_y;
};

Scene scene_on(const Bed& b, double main_T, double cross_T, double mu, double angle_deg, Crossing at,
               Method method) {
    Scene s;
    s.bed = rectangle_bed(b.mains, b.crosses, b.main_spacing, b.cross_spacing, b.margin_x, b.margin_y);
    s.mains = {main_T, 1.25};
    s.crosses = {cross_T, 1.35};
    s.friction.mu = mu;
    s.load = {100.0, angle_deg, at, 0.0};
    s.solver.method = method;
    s.solver.tolerance = 1e-8;
    s.output.field = true;
    return s;
}

/// Largest |residual| of the x equilibrium over the crossings, relative to F_x.
double equilibrium_residual(const Bed& b, const Scene& s, const Result& r) {
    std::map<std::pair<int, int>, double> ux;
    for (const NodeResult& n : r.field) ux[{n.at.main, n.at.cross}] = n.ux_mm;
    auto u = [&](int m, int c) {
        const auto it = ux.find({m, c});
        return it == ux.end() ? 0.0 : it->second;  // a grommet
    };
    // Segment lengths: a cross runs along x (mains main_spacing apart, margin_x to its grommets),
    // a main along y.
    auto cross_length = [&](int m_left) {  // from main m_left to m_left + 1 (0 or mains: a grommet)
        return m_left == 0 || m_left == b.mains ? b.margin_x : b.main_spacing;
    };
    auto main_length = [&](int c_below) {
        return c_below == 0 || c_below == b.crosses ? b.margin_y : b.cross_spacing;
    };
    // Eq. (5) with the mean diameter, Eq. (4).
    const double d = 0.5 * (s.mains.diameter_mm + s.crosses.diameter_mm);
    auto max_friction = [&](int m, int c) {
        const double f_n = d / 2.0 * (s.crosses.tension_N / cross_length(m - 1) + s.crosses.tension_N / cross_length(m)) +
                           d / 2.0 * (s.mains.tension_N / main_length(c - 1) + s.mains.tension_N / main_length(c));
        return s.friction.mu * f_n;
    };
    // The integral of Eq. (9)'s tangent from zero slide.
    auto phi = [&](int m, int c) {
        if (m < 1 || m > b.mains || c < 1 || c > b.crosses) return 0.0;
        const double f_max = max_friction(m, c), slide = u(m, c), slip = s.friction.slip_mm;
        if (std::abs(slide) <= slip) return f_max * slide / slip;
        return std::copysign(f_max * (1.0 + (std::abs(slide) - slip) / s.friction.post_slip_mm), slide);
    };
    const double fx = s.load.force_N * std::sin(s.load.angle_deg * M_PI / 180.0);
    double worst = 0.0;
    for (int m = 1; m <= b.mains; ++m)
        for (int c = 1; c <= b.crosses; ++c) {
            const double here = u(m, c);
            double sum = s.mains.tension_N / main_length(c - 1) * (here - u(m, c - 1)) +
                         s.mains.tension_N / main_length(c) * (here - u(m, c + 1));
            sum += (phi(m, c) - phi(m - 1, c)) + (phi(m, c) - phi(m + 1, c));
            if (m == s.load.at.main && c == s.load.at.cross) sum -= fx;
            worst = std::max(worst, std::abs(sum));
        }
    return worst / std::abs(fx);
}

}  // namespace

TEST_CASE("adaptive: the in-plane state at full load is in equilibrium with the integrated friction law") {
    struct Case {
        const char* name;
        Bed bed;
        double main_T, cross_T, mu, angle;
        Crossing at;
    };
    const Case cases[] = {
        {"16x16 specimen, 30 degrees", {16, 16, 12.0, 12.0, 12.0, 12.0}, 250.0, 230.0, 0.2, 30.0, {8, 8}},
        {"12x20 uneven, 55 degrees off centre", {12, 20, 13.0, 10.5, 9.0, 15.0}, 280.0, 150.0, 0.35, 55.0, {4, 13}},
        {"24x24, -25 degrees, mu 0.15", {24, 24, 11.0, 11.0, 11.0, 11.0}, 220.0, 220.0, 0.15, -25.0, {13, 12}},
    };
    std::printf("%-36s %8s %8s %14s %14s\n", "x equilibrium at full load", "slipped", "steps", "adaptive",
                "paper (100)");
    for (const Case& c : cases) {
        CAPTURE(c.name);
        const Scene adaptive_scene = scene_on(c.bed, c.main_T, c.cross_T, c.mu, c.angle, c.at, Method::adaptive);
        const Result adaptive = simulate(adaptive_scene);
        REQUIRE(adaptive.status == Status::ok);
        const Scene paper_scene = scene_on(c.bed, c.main_T, c.cross_T, c.mu, c.angle, c.at, Method::paper);
        const Result paper = simulate(paper_scene);
        REQUIRE(paper.status == Status::ok);
        // Crossings slip, in the direction of the load.
        CHECK(adaptive.slipped > 0);
        for (const NodeResult& n : adaptive.field)
            if (n.slipped) CHECK(n.ux_mm * c.angle > 0.0);
        const double adaptive_residual = equilibrium_residual(c.bed, adaptive_scene, adaptive);
        const double paper_residual = equilibrium_residual(c.bed, paper_scene, paper);
        std::printf("%-36s %8d %8d %14.3e %14.3e\n", c.name, adaptive.slipped, adaptive.increments,
                    adaptive_residual, paper_residual);
        CHECK(adaptive_residual < 1e-12);
        CHECK(paper_residual > 1e-6);
    }
}
