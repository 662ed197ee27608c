#include "simulate.hpp"

#include "../model/friction.hpp"
#include "../model/stiffness.hpp"
#include "load_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <memory>
#include <sstream>

namespace stringbed {

namespace {

/// Share of the load each node carries. A point load puts all of it on the loaded crossing; a
/// patch spreads it over the crossings within the radius with Hertzian weights sqrt(1 - (d/r)^2),
/// normalised to sum to one.
Vector load_weights(const Topology& t, const Load& load, int load_node) {
    Vector w = Vector::Zero(t.node_count());
    w[load_node] = 1.0;
    if (load.patch_radius_mm <= 0.0) return w;
    const double x0 = t.node_x_mm[static_cast<size_t>(load_node)];
    const double y0 = t.node_y_mm[static_cast<size_t>(load_node)];
    const double r2 = load.patch_radius_mm * load.patch_radius_mm;
    for (int v = 0; v < t.node_count(); ++v) {
        const double dx = t.node_x_mm[static_cast<size_t>(v)] - x0;
        const double dy = t.node_y_mm[static_cast<size_t>(v)] - y0;
        const double d2 = dx * dx + dy * dy;
        if (d2 < r2) w[v] = std::sqrt(1.0 - d2 / r2);
    }
    return w / w.sum();
}

/// A point that did not reach full load has no stiffness or deflection to report.
void drop_full_load_results(Result& r) {
    r.stiffness_N_per_mm = Result::nan;
    r.deflection_mm = Result::nan;
}

void finish(const Scene& scene, const Plan& plan, const Topology& t, int load_node,
            const LoadPathState& s, Result& r) {
    const double f_z = scene.load.force_N * std::cos(scene.load.angle_deg * std::numbers::pi / 180.0);
    r.deflection_mm = s.uz[load_node];
    r.stiffness_N_per_mm = f_z / r.deflection_mm;
    r.max_slide_mm = 0.0;
    r.slipped = 0;
    for (int v = 0; v < t.node_count(); ++v) {
        const double slide = std::max(std::abs(s.in_plane.ux[v]), std::abs(s.in_plane.uy[v]));
        r.max_slide_mm = std::max(r.max_slide_mm, slide);
        if (slide > scene.friction.slip_mm) ++r.slipped;
    }
    if (plan.keep_field) {
        r.field.reserve(static_cast<size_t>(t.node_count()));
        for (int v = 0; v < t.node_count(); ++v) {
            const auto k = static_cast<size_t>(v);
            const double slide = std::max(std::abs(s.in_plane.ux[v]), std::abs(s.in_plane.uy[v]));
            r.field.push_back({t.nodes[k], t.node_x_mm[k], t.node_y_mm[k], s.in_plane.ux[v],
                               s.in_plane.uy[v], s.uz[v], slide > scene.friction.slip_mm});
        }
    }
    if (r.status != Status::ok) {
        // An ill-conditioned point keeps its numbers, flagged by its status.
        if (r.status != Status::ill_conditioned) drop_full_load_results(r);
        return;
    }
    const bool finite = std::isfinite(r.stiffness_N_per_mm) && std::isfinite(r.deflection_mm) &&
                        std::isfinite(r.max_slide_mm) && s.uz.allFinite() &&
                        s.in_plane.ux.allFinite() && s.in_plane.uy.allFinite();
    if (!finite) {
        r.status = Status::non_finite;
        r.message = "a displacement is not finite";
    } else if (!(r.deflection_mm > 0.0) && f_z > 0.0) {
        r.status = Status::singular;
        r.message = "the loaded crossing did not move along the load";
    }
}

/// What a thread keeps between simulations on the same bed: the topology, the pattern and the
/// analysed factorizations. A sweep over tensions, friction or loads on one bed analyses it once.
struct BedWorkspace {
    BedGeometry geometry;
    std::unique_ptr<StiffnessPattern> pattern;
    std::unique_ptr<Factorizations> factorizations;
};

BedWorkspace& workspace_for(const BedGeometry& bed) {
    thread_local BedWorkspace workspace;
    if (!workspace.pattern || workspace.geometry.mains != bed.mains ||
        workspace.geometry.crosses != bed.crosses) {
        workspace.geometry = bed;
        workspace.pattern = std::make_unique<StiffnessPattern>(build_topology(bed));
        workspace.factorizations = std::make_unique<Factorizations>();
    }
    return workspace;
}

/// The paper's scheme (Eq. (6)-(8) with the tangents at the start of each increment) has no error
/// control. The left rectangle rule's h/2 (g(1) - g(0)) that run_paper leaves in the result misses
/// the lag of slips found at the end of an increment: with friction, under an oblique load, it is
/// a third to two fifths of the true error (docs/model.md). So the error is estimated as an
/// embedded pair's lower-order member's is: against a solution of much higher accuracy, here the
/// adaptive method on the same scene at a tenth of that first estimate. The estimate is the
/// difference plus the adaptive run's own estimate, so that it stays above the true error while
/// the adaptive one does. A scene whose exact trace collapses a segment before full load fails
/// with collapsed_segment, as the adaptive method would; one the adaptive method cannot finish
/// otherwise, or finishes with a residual or condition it flags, keeps the rectangle estimate
/// (which is then too small as often as not: docs/model.md). The run reuses the bed's factorizations:
/// call it once the paper run's condition has been estimated.
void estimate_paper_error(const Scene& scene, const Plan& plan, const Assembler& assembler,
                          Factorizations& factorizations, const LoadVectors& load, int load_node,
                          const LoadPathState& paper_state, Result& r) {
    if (r.status != Status::ok || !plan.incremental || !std::isfinite(r.deflection_error)) return;
    Scene fine = scene;
    fine.solver.method = Method::adaptive;
    // The floor keeps a rectangle estimate that is near zero by accident (g(1) ~ g(0)) from
    // asking for a reference far more accurate than any paper run can be measured against.
    fine.solver.tolerance = std::clamp(r.deflection_error / 10.0, 1e-8, 1e-3);
    Plan quiet = plan;
    quiet.keep_curve = false;
    quiet.keep_field = false;
    Result a;
    LoadPath path(assembler, factorizations, fine, quiet, load, load_node);
    const LoadPathState state = path.run_adaptive(a);
    path.estimate_condition(a);
    r.factorizations += a.factorizations;
    r.solves += a.solves;
    if (a.status == Status::collapsed_segment) {
        // The exact trace finds a slide that exceeds a segment before full load: the model has no
        // state there, and the paper scheme reached full load only because its slides lag.
        r.status = Status::collapsed_segment;
        r.message = a.message + " (found by the adaptive run behind the error estimate; the paper "
                                "scheme's slides lag and miss it)";
        drop_full_load_results(r);
        return;
    }
    if (a.status != Status::ok || !std::isfinite(a.deflection_error)) return;
    const double reference = state.uz[load_node];
    const double paper = paper_state.uz[load_node];
    if (!(std::isfinite(reference) && reference != 0.0 && std::isfinite(paper) && paper != 0.0)) return;
    r.deflection_error = std::abs(paper / reference - 1.0) + a.deflection_error;
    r.stiffness_error = std::abs(reference / paper - 1.0) + a.stiffness_error;
}

}  // namespace

Result simulate(const Scene& scene) { return simulate(scene, plan_for(scene)); }

Result simulate(const Scene& scene, const Plan& plan) {
    Result r;
    if (std::string e = check_scene(scene); !e.empty()) {
        r.status = Status::invalid_scene;
        r.message = e;
        return r;
    }
    BedWorkspace& workspace = workspace_for(scene.bed);
    const Topology& topology = workspace.pattern->topology();
    r.crossings = topology.node_count();
    const int load_node = topology.node(scene.load.at);
    if (load_node < 0) {
        std::ostringstream s;
        s << "load.at: main " << scene.load.at.main << " and cross " << scene.load.at.cross
          << " do not cross inside the frame";
        r.status = Status::invalid_scene;
        r.message = s.str();
        return r;
    }
    r.plan = plan.describe(scene);
    const Assembler assembler(*workspace.pattern, scene);
    const Vector weights = load_weights(topology, scene.load, load_node);
    const double theta = scene.load.angle_deg * std::numbers::pi / 180.0;
    const LoadVectors load{scene.load.force_N * std::sin(theta) * weights,
                           Vector::Zero(topology.node_count()),
                           scene.load.force_N * std::cos(theta) * weights};

    LoadPath path(assembler, *workspace.factorizations, scene, plan, load, load_node);
    const LoadPathState state = scene.solver.method == Method::adaptive && plan.incremental
                                    ? path.run_adaptive(r)
                                    : path.run_paper(r);
    path.estimate_condition(r);  // before anything else factorizes on this bed
    finish(scene, plan, topology, load_node, state, r);
    if (scene.solver.method == Method::paper && plan.reference_error)
        estimate_paper_error(scene, plan, assembler, *workspace.factorizations, load, load_node, state, r);
    return r;
}

}  // namespace stringbed
