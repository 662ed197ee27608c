// Bed shapes: every value of scene.bed.shape builds the bed its keys describe, and a bed the
// numbers cannot make is a diagnostic at /scene/bed.
#include "config_test_support.hpp"
#include "sweeps/config/schema.hpp"

#include "engine/geometry/head.hpp"
#include "engine/geometry/presets.hpp"

#include <charconv>
#include <cmath>
#include <numbers>

using namespace stringbed;
using namespace stringbed::sweeps;
using namespace stringbed::sweeps::testing;
using nlohmann::json;

namespace {

/// A config whose bed is `bed` (the members of the bed object), loaded at `load`.
std::string with_bed(const std::string& bed, const std::string& load = R"("at": "centre")") {
    return R"({"name": "t", "scene": {"bed": {)" + bed + R"(}, "load": {)" + load + "}}}";
}

Scene loaded_scene(const std::string& text) { return to_scene(load_config(text, "t.json").document.at("scene")); }

/// Shortest round-trip text of a double, so that a config carries a number exactly.
std::string exact(double value) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    return {buffer, end};
}

}  // namespace

TEST_CASE("ellipse by length and width: strings on the centre lines, each spanning its chord") {
    const Scene s = loaded_scene(with_bed(R"("shape": "ellipse", "length_mm": 300, "width_mm": 240,
        "mains": 3, "main_spacing_mm": 60, "crosses": 2, "cross_spacing_mm": 100)"));
    REQUIRE(s.bed.mains.size() == 3);
    REQUIRE(s.bed.crosses.size() == 2);
    // a = 120, b = 150: mains at x = 60, 120, 180; crosses at y = 100, 200.
    CHECK(s.bed.mains[0].position_mm == doctest::Approx(60.0).epsilon(1e-14));
    CHECK(s.bed.mains[1].position_mm == doctest::Approx(120.0).epsilon(1e-14));
    CHECK(s.bed.crosses[1].position_mm == doctest::Approx(200.0).epsilon(1e-14));
    // The central main spans the whole length; the one 60 mm off centre the chord
    // 2 b sqrt(1 - (60/120)^2) = 300 sqrt(3)/2.
    CHECK(s.bed.mains[1].begin_mm == doctest::Approx(0.0).epsilon(1e-12));
    CHECK(s.bed.mains[1].end_mm == doctest::Approx(300.0).epsilon(1e-14));
    CHECK(s.bed.mains[0].end_mm - s.bed.mains[0].begin_mm == doctest::Approx(150.0 * std::sqrt(3.0)).epsilon(1e-12));
    // The crosses 50 mm off centre: 2 a sqrt(1 - (50/150)^2) = 240 sqrt(8)/3.
    CHECK(s.bed.crosses[0].end_mm - s.bed.crosses[0].begin_mm == doctest::Approx(80.0 * std::sqrt(8.0)).epsilon(1e-12));
    CHECK(s.bed.area_mm2 == doctest::Approx(std::numbers::pi * 120.0 * 150.0).epsilon(1e-12));
}

TEST_CASE("ellipse and superellipse: explicit offsets from the centre lines") {
    const Scene s = loaded_scene(with_bed(R"("shape": "superellipse", "exponent": 4, "length_mm": 300, "width_mm": 200,
        "main_offsets_mm": [-40, 0, 25.5], "cross_offsets_mm": [-100, 10])"));
    REQUIRE(s.bed.mains.size() == 3);
    CHECK(s.bed.mains[0].position_mm == doctest::Approx(60.0).epsilon(1e-14));
    CHECK(s.bed.mains[2].position_mm == doctest::Approx(125.5).epsilon(1e-14));
    CHECK(s.bed.crosses[0].position_mm == doctest::Approx(50.0).epsilon(1e-14));
    CHECK(s.bed.crosses[1].position_mm == doctest::Approx(160.0).epsilon(1e-14));
    // p = 4: the cross 100 mm below the centre spans 2 a (1 - (100/150)^4)^(1/4).
    const double h = 100.0 * std::pow(1.0 - std::pow(100.0 / 150.0, 4.0), 0.25);
    CHECK(s.bed.crosses[0].end_mm - s.bed.crosses[0].begin_mm == doctest::Approx(2.0 * h).epsilon(1e-12));
    // Area 4ab Gamma(1 + 1/4)^2 / Gamma(1 + 2/4).
    const double g = std::tgamma(1.25) * std::tgamma(1.25) / std::tgamma(1.5);
    CHECK(s.bed.area_mm2 == doctest::Approx(4.0 * 100.0 * 150.0 * g).epsilon(1e-12));
}

TEST_CASE("superellipse by head size and proportions is the preset it describes, and so is the preset by name") {
    for (const Preset& p : presets()) {
        INFO(std::string(p.name));
        const Scene by_numbers = loaded_scene(with_bed(
            R"("shape": "superellipse", "head_sq_in": )" + exact(p.head_sq_in) + R"(, "length_over_width": )" +
            exact(p.length_over_width) + R"(, "exponent": )" + exact(p.exponent) + R"(, "mains": )" +
            std::to_string(p.mains) + R"(, "main_spacing_mm": )" + exact(p.main_spacing_mm) + R"(, "crosses": )" +
            std::to_string(p.crosses) + R"(, "cross_spacing_mm": )" + exact(p.cross_spacing_mm)));
        const Scene by_name = loaded_scene(with_bed(R"("shape": "preset", "preset": ")" + std::string(p.name) + "\""));
        const BedGeometry expected = p.bed();
        CHECK(by_numbers.bed.mains == expected.mains);
        CHECK(by_numbers.bed.crosses == expected.crosses);
        CHECK(by_name.bed.mains == expected.mains);
        CHECK(by_name.bed.crosses == expected.crosses);
        CHECK(by_name.bed.area_mm2 == expected.area_mm2);
        // A head of A square inches has A * 645.16 mm^2 inside its outline.
        CHECK(by_name.bed.area_mm2 == doctest::Approx(p.head_sq_in * 645.16).epsilon(1e-12));
    }
}

TEST_CASE("the schema's preset names are exactly presets(), in order") {
    const json* node = Schema::stringbed().node_at("scene.bed.preset");
    REQUIRE(node != nullptr);
    const json& names = node->at("enum");
    REQUIRE(names.size() == presets().size());
    for (std::size_t k = 0; k < names.size(); ++k) CHECK(names[k].get<std::string>() == presets()[k].name);
}

TEST_CASE("bed keys: each shape takes its own, with the nearest name for a typo") {
    const auto one = [](const std::string& bed, const std::string& pointer) {
        return problem_at(problems_of(with_bed(bed)), pointer).message;
    };
    // An unknown preset suggests the nearest name.
    CHECK(contains(one(R"("shape": "preset", "preset": "16x19-10")", "/scene/bed/preset"), "did you mean \"16x19-100\"?"));
    // A pattern without its head size means the preset of that pattern, not the nearest pattern
    // in edits ("16x16" is one edit from "16x19"): the first preset it begins, in the schema's order.
    CHECK(contains(one(R"("shape": "preset", "preset": "16x19")", "/scene/bed/preset"), "did you mean \"16x19-100\"?"));
    // But a key one letter short is that key, not a longer one it also begins.
    CHECK(contains(one(R"("shape": "rectangle", "main": 16, "crosses": 16, "main_spacing_mm": 12,
                          "cross_spacing_mm": 12)", "/scene/bed/main"), "did you mean \"mains\"?"));
    // A preset takes nothing else; a rectangle's margin is not an ellipse's key; exponent is the superellipse's.
    CHECK(contains(one(R"("shape": "preset", "preset": "16x19-100", "mains": 16)", "/scene/bed/mains"), "unknown key \"mains\""));
    CHECK(contains(one(R"("shape": "ellipse", "length_mm": 300, "width_mm": 240, "mains": 3, "main_spacing_mm": 10,
                          "crosses": 3, "cross_spacing_mm": 10, "margin_x_mm": 5)", "/scene/bed/margin_x_mm"),
                   "unknown key \"margin_x_mm\""));
    CHECK(contains(one(R"("shape": "ellipse", "length_mm": 300, "width_mm": 240, "exponent": 2, "mains": 3,
                          "main_spacing_mm": 10, "crosses": 3, "cross_spacing_mm": 10)", "/scene/bed/exponent"),
                   "unknown key \"exponent\""));
    CHECK(contains(one(R"("shape": "rectangle", "mains": 3, "crosses": 3, "main_spacing_mm": 10,
                          "cross_spacing_mm": 10, "length_mm": 5)", "/scene/bed/length_mm"), "unknown key \"length_mm\""));
    CHECK(contains(one(R"("shape": "superellipse", "length_mm": 300, "width_mm": 240, "mains": 3,
                          "main_spacing_mm": 10, "crosses": 3, "cross_spacing_mm": 10)", "/scene/bed/exponent"),
                   "required key is missing"));
    CHECK(contains(one(R"("shape": "superellipse", "exponent": 0.5, "length_mm": 300, "width_mm": 240, "mains": 3,
                          "main_spacing_mm": 10, "crosses": 3, "cross_spacing_mm": 10)", "/scene/bed/exponent"),
                   "must be >= 1"));
    // The outline and each family need exactly one of their forms.
    const auto outline = problems_of(with_bed(R"("shape": "ellipse", "length_mm": 300,
        "mains": 3, "main_spacing_mm": 10, "crosses": 3, "cross_spacing_mm": 10)"));
    CHECK(contains(problem_at(outline, "/scene/bed").message,
                   "must have exactly one of: length_mm, width_mm | head_sq_in, length_over_width"));
    const auto strings = problems_of(with_bed(R"("shape": "ellipse", "length_mm": 300, "width_mm": 240,
        "mains": 3, "main_spacing_mm": 10, "main_offsets_mm": [0], "crosses": 3, "cross_spacing_mm": 10)"));
    CHECK(contains(problem_at(strings, "/scene/bed").message, "must have exactly one of: mains, main_spacing_mm | main_offsets_mm"));
    // A key of the other form beside a whole form is refused too: the builder would leave it unused.
    const auto stray_count = problems_of(with_bed(R"("shape": "ellipse", "length_mm": 300, "width_mm": 240,
        "main_offsets_mm": [-10, 0, 10], "mains": 7, "crosses": 3, "cross_spacing_mm": 10)"));
    REQUIRE(stray_count.size() == 1);
    CHECK(problem_at(stray_count, "/scene/bed").message ==
          "has mains and main_offsets_mm, keys of different forms: must have exactly one of: mains, main_spacing_mm | "
          "main_offsets_mm");
    const auto stray_spacing = problems_of(with_bed(R"("shape": "ellipse", "length_mm": 300, "width_mm": 240,
        "mains": 3, "main_spacing_mm": 10, "crosses": 3, "cross_spacing_mm": 10, "cross_offsets_mm": [0])"));
    CHECK(contains(problem_at(stray_spacing, "/scene/bed").message,
                   "has crosses, cross_spacing_mm and cross_offsets_mm, keys of different forms"));
    const auto stray_size = problems_of(with_bed(R"("shape": "ellipse", "length_mm": 300, "width_mm": 240,
        "head_sq_in": 100, "mains": 3, "main_spacing_mm": 10, "crosses": 3, "cross_spacing_mm": 10)"));
    CHECK(contains(problem_at(stray_size, "/scene/bed").message,
                   "has length_mm, width_mm and head_sq_in, keys of different forms: must have exactly one of: "
                   "length_mm, width_mm | head_sq_in, length_over_width"));
    const auto stray_length = problems_of(with_bed(R"("shape": "superellipse", "exponent": 2.2, "head_sq_in": 100,
        "length_over_width": 1.33, "length_mm": 320, "mains": 3, "main_spacing_mm": 10, "crosses": 3,
        "cross_spacing_mm": 10)"));
    CHECK(contains(problem_at(stray_length, "/scene/bed").message, "has length_mm, head_sq_in and length_over_width"));
}

TEST_CASE("a head the numbers cannot make is a diagnostic at /scene/bed, with head_bed's reason") {
    // 20 mains 15 mm apart span 285 mm: the outer ones lie outside a 240 mm wide head.
    const auto wide = problems_of(with_bed(R"("shape": "ellipse", "length_mm": 300, "width_mm": 240,
        "mains": 20, "main_spacing_mm": 15, "crosses": 3, "cross_spacing_mm": 10)"));
    REQUIRE(wide.size() == 1);
    CHECK(wide[0].pointer == "/scene/bed");
    CHECK(contains(wide[0].message, "main 1 at offset -142.5 mm"));
    CHECK(wide[0].line == 1);  // located in the text, at the bed object
    const auto unordered = problems_of(with_bed(R"("shape": "ellipse", "length_mm": 300, "width_mm": 240,
        "main_offsets_mm": [0, 0], "crosses": 3, "cross_spacing_mm": 10)"));
    REQUIRE(unordered.size() == 1);
    CHECK(unordered[0].pointer == "/scene/bed");
    CHECK(contains(unordered[0].message, "increasing"));
    // On a scene built by a sweep (not checked by the schema again) it is a ConfigError all the same,
    // which the runner turns into an invalid_scene row.
    json scene = load_config(with_bed(R"("shape": "preset", "preset": "16x19-100")"), "t.json").document.at("scene");
    scene["bed"] = {{"shape", "ellipse"}, {"length_mm", 300.0}, {"width_mm", 100.0},
                    {"mains", 16}, {"main_spacing_mm", 12.0}, {"crosses", 19}, {"cross_spacing_mm", 13.0}};
    const auto problems = scene_problems_of(scene);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].pointer == "/scene/bed");
    CHECK(contains(problems[0].message, "outside the outline's half width 50 mm"));
}

TEST_CASE("a sweep with an impossible bed at some point names the point") {
    const std::string text = R"({"name": "t", "scene": {"bed": {"shape": "ellipse", "length_mm": 300,
        "width_mm": 240, "mains": 16, "main_spacing_mm": 12, "crosses": 19, "cross_spacing_mm": 13},
        "load": {"at": "centre"}}, "sweep": {"grid": [{"path": "scene.bed.main_spacing_mm", "values": [12, 16]}]}})";
    const auto problems = problems_of(text);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].pointer == "/scene/bed");
    CHECK(contains(problems[0].message, "(at point 1: scene.bed.main_spacing_mm=16.0)"));
}
