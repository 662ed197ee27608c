// A pruned plan gives the same results as the full path (every stage, every increment).
#include "engine/solver/simulate.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace stringbed;

namespace {
Scene specimen(double angle_deg, double mu, Method method) {
    Scene s;
    s.bed = rectangle_bed(16, 16, 12.0, 12.0, 12.0, 12.0);
    s.load = {100.0, angle_deg, {8, 8}, 0.0};
    s.friction.mu = mu;
    s.solver.method = method;
    s.solver.increments = 50;
    s.solver.tolerance = 1e-8;
    s.output.field = true;
    s.output.curve = true;
    return s;
}
void check_same(const Result& pruned, const Result& full) {
    REQUIRE(pruned.status == Status::ok);
    REQUIRE(full.status == Status::ok);
    CHECK(std::abs(pruned.stiffness_N_per_mm / full.stiffness_N_per_mm - 1.0) < 1e-12);
    CHECK(std::abs(pruned.deflection_mm / full.deflection_mm - 1.0) < 1e-12);
    CHECK(std::abs(pruned.max_slide_mm - full.max_slide_mm) < 1e-12 * (1.0 + full.max_slide_mm));
    CHECK(pruned.slipped == full.slipped);
    REQUIRE(pruned.field.size() == full.field.size());
    for (size_t k = 0; k < full.field.size(); ++k) {
        CHECK(std::abs(pruned.field[k].uz_mm - full.field[k].uz_mm) < 1e-12 * full.deflection_mm);
        CHECK(std::abs(pruned.field[k].ux_mm - full.field[k].ux_mm) < 1e-12 * (1.0 + full.max_slide_mm));
    }
    REQUIRE(pruned.curve.size() == full.curve.size());
    for (size_t k = 0; k < full.curve.size(); ++k)
        CHECK(std::abs(pruned.curve[k].deflection_mm - full.curve[k].deflection_mm) < 1e-12 * full.deflection_mm);
}
}  // namespace

TEST_CASE("the plan names the stages a scene needs") {
    CHECK(plan_for(specimen(0.0, 0.2, Method::paper)).describe(specimen(0.0, 0.2, Method::paper)) == "z-linear");
    const Scene oblique = specimen(30.0, 0.2, Method::paper);
    CHECK(plan_for(oblique).describe(oblique) == "xz-paper");
    const Scene frictionless = specimen(30.0, 0.0, Method::adaptive);
    CHECK(plan_for(frictionless).describe(frictionless) == "xz-adaptive-frictionless");
    Scene quiet = oblique;
    quiet.output = {};
    CHECK_FALSE(plan_for(quiet).keep_field);
    CHECK(simulate(quiet).field.empty());
    CHECK(simulate(quiet).curve.empty());
}

TEST_CASE("a normal load needs one linear z solve: the same as every increment of the paper's scheme") {
    const Scene s = specimen(0.0, 0.2, Method::paper);
    Plan full = full_plan();
    const Result pruned = simulate(s), all = simulate(s, full);
    CHECK(pruned.factorizations == 1);
    CHECK(all.factorizations > 50);
    check_same(pruned, all);
}

TEST_CASE("an oblique load needs no y solve, and mu = 0 needs no friction state") {
    for (Method method : {Method::paper, Method::adaptive}) {
        // Without friction only the main's lateral springs hold the loaded crossing: at 30 degrees
        // it would slide past its neighbours (collapsed_segment), so that case is loaded at 10.
        for (double mu : {0.0, 0.2}) {
            CAPTURE(mu);
            const Scene s = specimen(mu > 0.0 ? 30.0 : 10.0, mu, method);
            check_same(simulate(s), simulate(s, full_plan()));
        }
    }
}

TEST_CASE("the paper method's reference error changes only its error estimate and its work") {
    const Scene oblique = specimen(30.0, 0.2, Method::paper);
    CHECK(plan_for(oblique).reference_error);
    CHECK_FALSE(plan_for(specimen(0.0, 0.2, Method::paper)).reference_error);  // exact: no path
    CHECK_FALSE(plan_for(specimen(30.0, 0.2, Method::adaptive)).reference_error);
    Plan scheme = plan_for(oblique);
    scheme.reference_error = false;
    const Result with = simulate(oblique), without = simulate(oblique, scheme);
    check_same(with, without);
    CHECK(with.increments == without.increments);
    CHECK(with.factorizations > without.factorizations);
    CHECK(with.solves > without.solves);
    // Without it the estimate is the rectangle rule's, from the first and last increments.
    REQUIRE(without.curve.size() == 51);
    const auto& c = without.curve;
    const double first = c[1].deflection_mm - c[0].deflection_mm;
    const double last = c[50].deflection_mm - c[49].deflection_mm;
    CHECK(without.deflection_error == doctest::Approx(std::abs(0.5 * (last - first) / without.deflection_mm)).epsilon(1e-12));
    CHECK(with.deflection_error != without.deflection_error);
}

TEST_CASE("a paper point whose exact path collapses a segment fails, though its own scheme gets through") {
    // At 45 degrees the 16x16 specimen's slides exceed a segment before 100 N; forward Euler's
    // slides lag the exact ones and reach full load.
    Scene s = specimen(45.0, 0.2, Method::adaptive);
    s.solver.increments = 100;
    const Result exact = simulate(s);
    REQUIRE(exact.status == Status::collapsed_segment);
    s.solver.method = Method::paper;
    Plan scheme = plan_for(s);
    REQUIRE(scheme.reference_error);
    scheme.reference_error = false;
    CHECK(simulate(s, scheme).status == Status::ok);
    const Result r = simulate(s);
    CHECK(r.status == Status::collapsed_segment);
    // Where and at what load the exact path collapses, as the adaptive point says it.
    CHECK(r.message.rfind(exact.message + " (found by the adaptive run behind the error estimate", 0) == 0);
    CHECK(exact.message.find("% of the load (") != std::string::npos);
    CHECK(std::isnan(r.stiffness_N_per_mm));
    CHECK(std::isnan(r.deflection_mm));
}

TEST_CASE("every method's curve runs from 0 to exactly the full force, one step per stage") {
    // 49 * (1.0 / 49) is 0.9999999999999999: the load fraction of step n is n / increments, so
    // that the last row of every curve is the full force (resume and merge tell a whole curve by it).
    for (const int increments : {49, 98, 103, 100}) {
        for (const double angle : {0.0, 30.0}) {
            for (const Method method : {Method::paper, Method::adaptive}) {
                Scene s = specimen(angle, 0.2, method);
                s.solver.increments = increments;
                s.solver.tolerance = 1e-4;
                CAPTURE(increments);
                CAPTURE(angle);
                const Result r = simulate(s);
                REQUIRE(r.status == Status::ok);
                REQUIRE(r.curve.size() >= 2);
                CHECK(r.curve.front().force_N == 0.0);
                CHECK(r.curve.back().force_N == s.load.force_N);
                if (method == Method::paper) CHECK(r.curve.size() == static_cast<size_t>(increments) + 1);
                for (size_t k = 1; k < r.curve.size(); ++k) CHECK(r.curve[k].force_N > r.curve[k - 1].force_N);
            }
        }
    }
}
