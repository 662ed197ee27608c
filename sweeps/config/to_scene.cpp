#include "bed_shapes.hpp"
#include "config.hpp"
#include "dotted_path.hpp"
#include "schema.hpp"

#include "../io/csv.hpp"

#include "engine/geometry/bed.hpp"
#include "engine/geometry/locate.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

namespace stringbed::sweeps {

namespace {

using nlohmann::json;

/// {"main": M, "cross": C}, checked against the bed it lies on.
Crossing named_by_strings(const json& at, const BedGeometry& bed, std::vector<Diagnostic>& out) {
    const Crossing c{at.at("main").get<int>(), at.at("cross").get<int>()};
    const auto mains = static_cast<int>(bed.mains.size());
    const auto crosses = static_cast<int>(bed.crosses.size());
    bool exists = true;
    if (c.main < 1 || c.main > mains) {
        out.push_back({"/scene/load/at/main", 0, 0,
                       "main " + std::to_string(c.main) + " does not exist: the bed has " + std::to_string(mains) +
                           (mains == 1 ? " main" : " mains")});
        exists = false;
    }
    if (c.cross < 1 || c.cross > crosses) {
        out.push_back({"/scene/load/at/cross", 0, 0,
                       "cross " + std::to_string(c.cross) + " does not exist: the bed has " + std::to_string(crosses) +
                           (crosses == 1 ? " cross" : " crosses")});
        exists = false;
    }
    if (exists && !strings_cross(bed.mains[static_cast<size_t>(c.main - 1)], bed.crosses[static_cast<size_t>(c.cross - 1)])) {
        Diagnostic d{"/scene/load/at", 0, 0,
                     "main " + std::to_string(c.main) + " and cross " + std::to_string(c.cross) +
                         " do not cross inside the frame"};
        d.point_only = true;  // a map over a head's crossings has such corners
        out.push_back(std::move(d));
    }
    return c;
}

/// The loaded crossing. Every way of naming the load's position resolves here: by its strings,
/// as the crossing nearest a point, or by a named position (engine/geometry/locate.hpp).
Crossing resolve_load_at(const json& at, const BedGeometry& bed, std::vector<Diagnostic>& out) {
    if (at.is_object() && at.contains("main")) return named_by_strings(at, bed, out);
    std::optional<Crossing> found;
    if (at.is_string()) {
        const auto& name = at.get_ref<const std::string&>();
        const auto position = parse_named_position(name);
        if (!position) throw std::logic_error("unknown named position \"" + name + "\" (the schema and locate.hpp disagree)");
        found = named_crossing(bed, *position);
    } else {
        const double x = at.at("x_mm").get<double>(), y = at.at("y_mm").get<double>();
        // A point off the bed is a slip of the pen (a coordinate from the centre, not from the
        // frame's corner): its nearest crossing would be an edge one, loaded without a word.
        const double w = bed.frame_width_mm, l = bed.frame_length_mm;
        if (w > 0.0 && l > 0.0) {
            const double slack = 1e-9 * std::max(w, l);  // a point on the frame, up to rounding
            if (!(x >= -slack && x <= w + slack && y >= -slack && y <= l + slack)) {
                // Shortest exact numbers: 128.0001, not 128.
                out.push_back({"/scene/load/at", 0, 0,
                               "the point (" + format_number(x) + ", " + format_number(y) +
                                   ") mm lies outside the frame, which spans x 0 to " + format_number(w) +
                                   " mm and y 0 to " + format_number(l) + " mm"});
                return {};
            }
        }
        found = nearest_crossing(bed, x, y);
    }
    if (!found) {
        out.push_back({"/scene/load/at", 0, 0, "the bed has no crossing to load"});
        return {};
    }
    return *found;
}

/// check_scene's "mains.tension_N: must be > 0, got -5" as a Diagnostic at /scene/mains/tension_N.
Diagnostic from_check_scene(const std::string& reason) {
    const auto colon = reason.find(": ");
    if (colon != std::string::npos) {
        const std::string field = reason.substr(0, colon);
        if (field.find_first_of(" (") == std::string::npos)
            return {"/scene" + pointer_of(field), 0, 0, reason.substr(colon + 2)};
    }
    return {"/scene", 0, 0, reason};
}

Method method_of(const std::string& name) { return name == "adaptive" ? Method::adaptive : Method::paper; }

}  // namespace

BedGeometry to_bed(const json& scene) {
    BedGeometry bed;
    try {
        bed = build_bed(scene.at("bed"));
    } catch (const std::invalid_argument& e) {
        // Numbers each within bounds that together make no bed (a main outside the outline).
        throw ConfigError("", {{"/scene/bed", 0, 0, e.what()}});
    }
    // Strings that rounding puts at one position (a spacing of 1e-300 mm on a head) pass every bound too.
    if (std::string e = check_geometry(bed); !e.empty()) throw ConfigError("", {{"/scene/bed", 0, 0, e}});
    return bed;
}

Scene to_scene(const json& scene) {
    std::vector<Diagnostic> problems;
    Scene s;
    try {
        const json& mains = scene.at("mains");
        const json& crosses = scene.at("crosses");
        const json& friction = scene.at("friction");
        const json& load = scene.at("load");
        const json& solver = scene.at("solver");
        const json& output = scene.at("output");
        s.bed = to_bed(scene);
        s.mains = {mains.at("tension_N").get<double>(), mains.at("diameter_mm").get<double>()};
        s.crosses = {crosses.at("tension_N").get<double>(), crosses.at("diameter_mm").get<double>()};
        s.friction = {friction.at("mu").get<double>(), friction.at("slip_mm").get<double>(),
                      friction.at("post_slip_mm").get<double>()};
        s.alpha = scene.at("model").at("alpha").get<double>();
        s.load.force_N = load.at("force_N").get<double>();
        s.load.angle_deg = load.at("angle_deg").get<double>();
        s.load.patch_radius_mm = load.at("patch_radius_mm").get<double>();
        s.load.at = resolve_load_at(load.at("at"), s.bed, problems);
        s.solver.method = method_of(solver.at("method").get<std::string>());
        s.solver.increments = solver.at("increments").get<int>();
        s.solver.tolerance = solver.at("tolerance").get<double>();
        s.output = {output.at("field").get<bool>(), output.at("curve").get<bool>()};
    } catch (const ConfigError&) {
        throw;
    } catch (const std::exception& e) {
        // Only a scene that does not pass the schema gets here (a point of a kind that loading
        // did not check, or a caller's own scene): the schema says what is wrong with it.
        std::vector<Diagnostic> schema_problems = Schema::stringbed().scene_problems(scene);
        if (!schema_problems.empty()) throw ConfigError("", std::move(schema_problems));
        throw ConfigError("", {{"/scene", 0, 0, std::string("not a checked scene: ") + e.what()}});
    }
    if (problems.empty())
        if (const std::string reason = check_scene(s); !reason.empty()) problems.push_back(from_check_scene(reason));
    if (!problems.empty()) throw ConfigError("", std::move(problems));
    return s;
}

}  // namespace stringbed::sweeps
