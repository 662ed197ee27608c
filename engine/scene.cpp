#include "scene.hpp"

#include <cmath>
#include <sstream>

namespace stringbed {

namespace {
template <typename T>
std::string must(const char* field, const char* what, T got) {
    std::ostringstream s;
    s << field << ": must be " << what << ", got " << got;
    return s.str();
}
}  // namespace

std::string check_scene(const Scene& scene) {
    if (auto e = check_geometry(scene.bed); !e.empty()) return e;
    const struct {
        const char* field;
        double value;
        bool positive;  // else non-negative
    } numbers[] = {
        {"mains.tension_N", scene.mains.tension_N, true},
        {"crosses.tension_N", scene.crosses.tension_N, true},
        {"mains.diameter_mm", scene.mains.diameter_mm, false},
        {"crosses.diameter_mm", scene.crosses.diameter_mm, false},
        {"friction.mu", scene.friction.mu, false},
        {"friction.slip_mm", scene.friction.slip_mm, true},
        {"friction.post_slip_mm", scene.friction.post_slip_mm, true},
        {"model.alpha", scene.alpha, true},
        {"load.force_N", scene.load.force_N, true},
        {"load.patch_radius_mm", scene.load.patch_radius_mm, false},
        {"solver.tolerance", scene.solver.tolerance, true},
    };
    for (const auto& n : numbers) {
        if (!std::isfinite(n.value)) return must(n.field, "finite", n.value);
        if (n.positive && !(n.value > 0.0)) return must(n.field, "> 0", n.value);
        if (!n.positive && !(n.value >= 0.0)) return must(n.field, ">= 0", n.value);
    }
    // Eq. (9) with Figure 5's elastic-plastic law: past slip_mm the tangent f_max / post_slip_mm
    // is the softer one. A stiffer one (post_slip_mm < slip_mm) is no friction law this model
    // describes, and the adaptive method's error estimate does not hold for it (docs/model.md).
    if (scene.friction.post_slip_mm < scene.friction.slip_mm) {
        std::ostringstream s;
        s << "friction.post_slip_mm: must be >= slip_mm (" << scene.friction.slip_mm
          << "): beyond the slip the friction tangent f_max/post_slip_mm is the softer one, Eq. (9); got "
          << scene.friction.post_slip_mm;
        return s.str();
    }
    if (!(std::abs(scene.load.angle_deg) < 90.0))
        return must("load.angle_deg", "between -90 and 90 (exclusive)", scene.load.angle_deg);
    if (scene.solver.increments < 1) return must("solver.increments", ">= 1", scene.solver.increments);
    const auto mains = static_cast<int>(scene.bed.mains.size());
    const auto crosses = static_cast<int>(scene.bed.crosses.size());
    const Crossing at = scene.load.at;
    if (at.main < 1 || at.main > mains || at.cross < 1 || at.cross > crosses) {
        std::ostringstream s;
        s << "load.at: crossing (main " << at.main << ", cross " << at.cross
          << ") does not exist on a bed of " << mains << " mains and " << crosses << " crosses";
        return s.str();
    }
    return {};
}

}  // namespace stringbed
