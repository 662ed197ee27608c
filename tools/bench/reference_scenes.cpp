#include "reference_scenes.hpp"

#include "engine/geometry/locate.hpp"
#include "engine/geometry/presets.hpp"
#include "engine/solver/simulate.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace stringbed::bench {

namespace {

void load_at_centre(Scene& scene) {
    const auto centre = named_crossing(scene.bed, NamedPosition::centre);
    if (!centre) throw std::runtime_error("the bed has no centre crossing");
    scene.load.at = *centre;
}

Scene normal_scene(BedGeometry bed) {
    Scene scene;
    scene.bed = std::move(bed);
    scene.mains.tension_N = 250.0;
    scene.crosses.tension_N = 230.0;
    scene.load.force_N = 100.0;
    scene.load.angle_deg = 0.0;
    scene.solver.method = Method::paper;
    scene.solver.increments = 100;
    load_at_centre(scene);
    return scene;
}

void make_oblique(Scene& scene, double tolerance) {
    scene.load.angle_deg = 30.0;
    scene.friction.mu = 0.2;
    scene.solver.method = Method::adaptive;
    scene.solver.tolerance = tolerance;
}

Result run_ok(const Scene& scene, const char* what) {
    Result r = simulate(scene);
    if (r.status != Status::ok)
        throw std::runtime_error(std::string(what) + ": " + to_string(r.status) + ": " + r.message);
    return r;
}

}  // namespace

Scene scene_s1() {
    const Preset* preset = find_preset("16x19-100");
    if (!preset) throw std::runtime_error("no preset 16x19-100");
    return normal_scene(preset->bed());
}

Scene scene_s2(double tolerance) {
    Scene scene = scene_s1();
    make_oblique(scene, tolerance);
    return scene;
}

Scene scene_s3() {
    Scene scene = scene_s2(reference_tolerance);
    scene.solver.method = Method::paper;
    scene.solver.increments = 100;
    return scene;
}

Scene square_scene(int n, bool oblique, double tolerance) {
    Scene scene = normal_scene(rectangle_bed(n, n, 12.0, 12.0, 12.0, 12.0));
    if (oblique) make_oblique(scene, tolerance);
    return scene;
}

ToleranceChoice choose_s2_tolerance() {
    ToleranceChoice choice;
    const double k_ref = run_ok(scene_s2(reference_tolerance), "S2 reference").stiffness_N_per_mm;
    const double k_ref_looser = run_ok(scene_s2(1e-9), "S2 reference at 1e-9").stiffness_N_per_mm;
    choice.reference_stiffness_N_per_mm = k_ref;
    choice.reference_spread = std::abs(k_ref - k_ref_looser) / k_ref;
    choice.paper_error = std::abs(run_ok(scene_s3(), "S3").stiffness_N_per_mm - k_ref) / k_ref;

    std::vector<double> candidates;  // loosest first
    for (int decade = 1; decade <= 8; ++decade)
        for (const double mantissa : {1.0, 0.3}) candidates.push_back(mantissa * std::pow(10.0, -decade));
    bool found = false;
    for (auto it = candidates.rbegin(); it != candidates.rend(); ++it) {
        const Result r = simulate(scene_s2(*it));
        const double error = std::abs(r.stiffness_N_per_mm - k_ref) / k_ref;
        if (r.status != Status::ok || !(error < s2_error_target)) break;
        found = true;
        choice.tolerance = *it;
        choice.error = error;
        choice.estimated_error = r.stiffness_error;
        choice.factorizations = r.factorizations;
        choice.increments = r.increments;
    }
    if (!found)
        throw std::runtime_error("S2 at tolerance 3e-9 is not within 1e-4 of its reference");
    return choice;
}

SquareToleranceChoice choose_square_tolerance(const std::vector<int>& sizes) {
    std::vector<double> k_ref;
    for (const int n : sizes)
        k_ref.push_back(run_ok(square_scene(n, true, reference_tolerance), "oblique square reference").stiffness_N_per_mm);
    std::vector<double> candidates;  // loosest first
    for (int decade = 1; decade <= 8; ++decade)
        for (const double mantissa : {1.0, 0.3}) candidates.push_back(mantissa * std::pow(10.0, -decade));
    SquareToleranceChoice choice;
    for (auto it = candidates.rbegin(); it != candidates.rend(); ++it) {
        std::vector<double> errors;
        bool met = true;
        for (size_t i = 0; i < sizes.size() && met; ++i) {
            const Result r = simulate(square_scene(sizes[i], true, *it));
            errors.push_back(std::abs(r.stiffness_N_per_mm - k_ref[i]) / k_ref[i]);
            met = r.status == Status::ok && errors.back() < s2_error_target;
        }
        if (!met) break;
        choice.tolerance = *it;
        choice.error = errors;
    }
    if (choice.error.empty())
        throw std::runtime_error("an oblique square bed at tolerance 3e-9 is not within 1e-4 of its reference");
    return choice;
}

}  // namespace stringbed::bench
