#include "plan.hpp"

#include <cmath>
#include <numbers>

namespace stringbed {

namespace {
bool has_in_plane_load(const Scene& scene) {
    return scene.load.force_N != 0.0 && std::sin(scene.load.angle_deg * std::numbers::pi / 180.0) != 0.0;
}
}  // namespace

std::string Plan::describe(const Scene& scene) const {
    std::string name;
    if (in_plane_x) name += "x";
    if (in_plane_y) name += "y";
    name += "z-";
    if (!incremental) return name + "linear";
    name += scene.solver.method == Method::paper ? "paper" : "adaptive";
    if (!friction) name += "-frictionless";
    return name;
}

Plan full_plan() { return Plan{}; }

Plan plan_for(const Scene& scene) {
    Plan plan;
    plan.in_plane_x = has_in_plane_load(scene);
    plan.in_plane_y = false;  // loads lie in the x-z plane: the y system's right-hand side is zero
    plan.incremental = plan.in_plane_x;  // without in-plane motion K_z is constant: one linear solve
    plan.friction = plan.in_plane_x && scene.friction.mu > 0.0 &&
                    scene.mains.diameter_mm + scene.crosses.diameter_mm > 0.0;
    plan.keep_field = scene.output.field;
    plan.keep_curve = scene.output.curve;
    plan.reference_error = scene.solver.method == Method::paper && plan.incremental;
    return plan;
}

}  // namespace stringbed
