// to_scene: every key lands in its field of the engine's Scene; what only the whole scene shows
// is reported at its pointer.
#include "config_test_support.hpp"
#include "sweeps/config/hash.hpp"

#include <cmath>

using namespace stringbed;
using namespace stringbed::sweeps;
using namespace stringbed::sweeps::testing;
using nlohmann::json;

namespace {
json scene_of(const std::string& text, const std::vector<std::string>& sets = {}) {
    LoadOptions o;
    o.sets = sets;
    return load_config(text, "t.json", o).document.at("scene");
}
}  // namespace

TEST_CASE("to_scene: the paper specimen") {
    const Scene s = to_scene(scene_of(specimen()));
    // 16 mains 12 mm apart with a margin of one spacing: x = 12, 24, ..., 192 in a 204 mm frame.
    REQUIRE(s.bed.mains.size() == 16);
    REQUIRE(s.bed.crosses.size() == 16);
    CHECK(s.bed.mains.front().position_mm == 12.0);
    CHECK(s.bed.mains.back().position_mm == 192.0);
    CHECK(s.bed.mains.front().end_mm == 204.0);
    CHECK(s.bed.crosses.back().end_mm == 204.0);
    CHECK(s.bed.area_mm2 == 204.0 * 204.0);
    CHECK(s.mains.tension_N == 200.0);
    CHECK(s.crosses.diameter_mm == 1.3);
    CHECK(s.friction.mu == 0.2);
    CHECK(s.friction.slip_mm == 0.2);
    CHECK(s.friction.post_slip_mm == 100.0);
    CHECK(s.alpha == 0.6);
    CHECK(s.load.force_N == 100.0);
    CHECK(s.load.angle_deg == 0.0);
    CHECK(s.load.at == Crossing{8, 8});
    CHECK(s.load.patch_radius_mm == 0.0);
    CHECK(s.solver.method == Method::paper);
    CHECK(s.solver.increments == 100);
    CHECK(s.solver.tolerance == 1e-6);
    CHECK_FALSE(s.output.field);
    CHECK_FALSE(s.output.curve);
}

TEST_CASE("to_scene: every value given reaches its field") {
    const Scene s = to_scene(scene_of(R"({"name": "t", "scene": {
      "bed": {"shape": "rectangle", "mains": 18, "crosses": 20, "main_spacing_mm": 11.5,
              "cross_spacing_mm": 10.0, "margin_x_mm": 20.0, "margin_y_mm": 7.0},
      "mains": {"tension_N": 240, "diameter_mm": 1.25},
      "crosses": {"tension_N": 220, "diameter_mm": 1.30},
      "friction": {"mu": 0.35, "slip_mm": 0.1, "post_slip_mm": 50},
      "model": {"alpha": 0.7},
      "load": {"force_N": 80, "angle_deg": -30, "at": {"main": 3, "cross": 17}, "patch_radius_mm": 5},
      "solver": {"method": "adaptive", "increments": 40, "tolerance": 1e-4},
      "output": {"field": true, "curve": true}}})"));
    REQUIRE(s.bed.mains.size() == 18);
    REQUIRE(s.bed.crosses.size() == 20);
    CHECK(s.bed.mains.front().position_mm == 20.0);
    CHECK(s.bed.mains[1].position_mm == 31.5);
    // Width 2 * 20 + 17 * 11.5 = 235.5; height 2 * 7 + 19 * 10 = 204.
    CHECK(s.bed.crosses.front().end_mm == 235.5);
    CHECK(s.bed.mains.front().end_mm == 204.0);
    CHECK(s.bed.crosses.front().position_mm == 7.0);
    CHECK(s.mains.tension_N == 240.0);
    CHECK(s.mains.diameter_mm == 1.25);
    CHECK(s.crosses.tension_N == 220.0);
    CHECK(s.crosses.diameter_mm == 1.3);
    CHECK(s.friction.mu == 0.35);
    CHECK(s.friction.slip_mm == 0.1);
    CHECK(s.friction.post_slip_mm == 50.0);
    CHECK(s.alpha == 0.7);
    CHECK(s.load.force_N == 80.0);
    CHECK(s.load.angle_deg == -30.0);
    CHECK(s.load.at == Crossing{3, 17});
    CHECK(s.load.patch_radius_mm == 5.0);
    CHECK(s.solver.method == Method::adaptive);
    CHECK(s.solver.increments == 40);
    CHECK(s.solver.tolerance == 1e-4);
    CHECK(s.output.field);
    CHECK(s.output.curve);
}

TEST_CASE("to_scene: a load on a crossing the bed does not have") {
    json scene = scene_of(specimen());
    scene["load"]["at"] = {{"main", 20}, {"cross", 17}};
    const auto built = scene_problems_of(scene);
    REQUIRE(built.size() == 2);
    CHECK(built[0].pointer == "/scene/load/at/main");
    CHECK(built[0].message == "main 20 does not exist: the bed has 16 mains");
    CHECK(built[1].pointer == "/scene/load/at/cross");
    CHECK(built[1].message == "cross 17 does not exist: the bed has 16 crosses");
    // load_config finds it too, with the file's name.
    const auto problems = problems_of(specimen("", R"("at": {"main": 20, "cross": 8})"));
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].to_string("t.json") == "t.json:6:29: /scene/load/at/main: main 20 does not exist: the bed has 16 mains");
}

TEST_CASE("to_scene: check_scene's reasons become diagnostics at their pointer") {
    // The schema would refuse this; a scene edited after checking reaches check_scene.
    json scene = scene_of(specimen());
    scene["friction"]["slip_mm"] = -1.0;
    const auto problems = scene_problems_of(scene);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].pointer == "/scene/friction/slip_mm");
    CHECK(contains(problems[0].message, "must be > 0"));
    json broken = scene_of(specimen());
    broken.erase("solver");
    CHECK_THROWS_AS((void)to_scene(broken), ConfigError);
}

TEST_CASE("FNV-1a 64 test vectors") {
    CHECK(fnv1a_hex("") == "cbf29ce484222325");
    CHECK(fnv1a_hex("a") == "af63dc4c8601ec8c");
    CHECK(fnv1a_hex("foobar") == "85944171f73967e8");
}

namespace {
/// The scene of the preset 16x19-100 loaded at `at` (JSON text).
std::string preset_loaded_at(const std::string& at) {
    return R"({"name": "t", "scene": {"bed": {"shape": "preset", "preset": "16x19-100"}, "load": {"at": )" + at + "}}}";
}
}  // namespace

TEST_CASE("load.at by a point of the bed: the nearest crossing") {
    // Specimen mains at x = 12, 24, ..., crosses at y = 12, 24, ...: (37, 50) is nearest (36, 48).
    CHECK(to_scene(scene_of(specimen("", R"("at": {"x_mm": 37, "y_mm": 50})"))).load.at == Crossing{3, 4});
    // In the frame's margin, beyond the last main and cross: the corner crossing.
    CHECK(to_scene(scene_of(specimen("", R"("at": {"x_mm": 203, "y_mm": 204})"))).load.at == Crossing{16, 16});
    CHECK(to_scene(scene_of(specimen("", R"("at": {"x_mm": 0, "y_mm": 0})"))).load.at == Crossing{1, 1});
    // Exactly between mains 8 and 9 (x = 102): the tie goes to the lower main.
    CHECK(to_scene(scene_of(specimen("", R"("at": {"x_mm": 102, "y_mm": 96})"))).load.at == Crossing{8, 8});
}

TEST_CASE("load.at by a point off the bed is refused") {
    // The specimen's frame is 17 x 12 = 204 mm square from the origin; a point just beyond it,
    // or one given from the centre (negative), is no point of the bed.
    for (const char* at : {R"({"x_mm": 1000, "y_mm": 1000})", R"({"x_mm": -20, "y_mm": 50})",
                           R"({"x_mm": 50, "y_mm": 204.001})"}) {
        CAPTURE(at);
        const auto problems = problems_of(specimen("", std::string(R"("at": )") + at));
        REQUIRE(problems.size() == 1);
        CHECK(problems[0].pointer == "/scene/load/at");
        CHECK(contains(problems[0].message, "mm lies outside the frame, which spans x 0 to 204 mm and y 0 to 204 mm"));
    }
    CHECK(problems_of(specimen("", R"("at": {"x_mm": -20, "y_mm": 50})"))[0].message ==
          "the point (-20, 50) mm lies outside the frame, which spans x 0 to 204 mm and y 0 to 204 mm");
    // On a head the box is the outline's: its corner is in it (the crossing nearest it is loaded),
    // a point below the throat is not.
    CHECK(problems_of(preset_loaded_at(R"({"x_mm": 0, "y_mm": 0})")).empty());
    CHECK(contains(problem_at(problems_of(preset_loaded_at(R"({"x_mm": 122.5, "y_mm": -3})")), "/scene/load/at").message,
                   "lies outside the frame"));
}

TEST_CASE("load.at by name: centre, top and bottom") {
    // The specimen's centre (102, 102) ties four crossings: the lower main and cross win.
    CHECK(to_scene(scene_of(specimen("", R"("at": "centre")"))).load.at == Crossing{8, 8});
    // 16x19: the central mains 8 and 9 tie (8 wins), cross 10 is the middle one of 19; top and
    // bottom lie half the half length (about 81 mm, six cross gaps of 13.5 mm) from it.
    CHECK(to_scene(scene_of(preset_loaded_at(R"("centre")"))).load.at == Crossing{8, 10});
    CHECK(to_scene(scene_of(preset_loaded_at(R"("top")"))).load.at == Crossing{8, 16});
    CHECK(to_scene(scene_of(preset_loaded_at(R"("bottom")"))).load.at == Crossing{8, 4});
    // A misspelt name suggests the right one.
    const auto problems = problems_of(preset_loaded_at(R"("center")"));
    CHECK(contains(problem_at(problems, "/scene/load/at").message, "did you mean \"centre\"?"));
}

TEST_CASE("load.at takes one form: strings, or a point") {
    const auto mixed = problems_of(specimen("", R"("at": {"main": 8, "cross": 8, "x_mm": 3})"));
    CHECK(contains(problem_at(mixed, "/scene/load/at/x_mm").message, "unknown key \"x_mm\""));
    const auto half = problems_of(specimen("", R"("at": {"x_mm": 3})"));
    CHECK(contains(problem_at(half, "/scene/load/at/y_mm").message, "required key is missing"));
    const auto number = problems_of(specimen("", R"("at": 8)"));
    CHECK(contains(problem_at(number, "/scene/load/at").message, "expected an object or a string"));
}

TEST_CASE("load.at {main, cross}: exists exactly when build_topology has the crossing") {
    // The resolution tests the two spans directly; it must agree with the topology everywhere,
    // the cut-off corners of a head included.
    json scene = scene_of(preset_loaded_at(R"({"main": 8, "cross": 10})"));
    const Topology topology = build_topology(to_scene(scene).bed);
    int missing = 0;
    for (int m = 1; m <= 16; ++m) {
        for (int c = 1; c <= 19; ++c) {
            scene["load"]["at"] = {{"main", m}, {"cross", c}};
            bool built = true;
            try {
                (void)to_scene(scene);
            } catch (const ConfigError& e) {
                built = false;
                REQUIRE(e.diagnostics().size() == 1);
                CHECK(e.diagnostics()[0].pointer == "/scene/load/at");
                CHECK(e.diagnostics()[0].point_only);
                CHECK(e.diagnostics()[0].message ==
                      "main " + std::to_string(m) + " and cross " + std::to_string(c) + " do not cross inside the frame");
            }
            INFO("main " << m << ", cross " << c);
            CHECK(built == (topology.node({m, c}) >= 0));
            missing += built ? 0 : 1;
        }
    }
    // docs/rackets.md: 300 of the 16 x 19 pairs cross.
    CHECK(missing == 16 * 19 - 300);
}

TEST_CASE("a crossing outside the head: refused alone, left to the run inside a map") {
    // A single scene on a corner pair of a head cannot run: refused.
    const auto single = problems_of(preset_loaded_at(R"({"main": 1, "cross": 1})"));
    REQUIRE(single.size() == 1);
    CHECK(single[0].message == "main 1 and cross 1 do not cross inside the frame");
    // A map over every pair of the head loads: its corner points become invalid_scene rows.
    const std::string map = R"({"name": "t", "scene": {"bed": {"shape": "preset", "preset": "16x19-100"},
        "load": {"at": {"main": 1, "cross": 1}}}, "sweep": {"grid": [
        {"path": "scene.load.at.cross", "from": 1, "to": 19, "step": 1},
        {"path": "scene.load.at.main", "from": 1, "to": 16, "step": 1}]}})";
    CHECK(problems_of(map).empty());
    // A main that does not exist is still an error of the config, not of a point.
    const std::string beyond = R"({"name": "t", "scene": {"bed": {"shape": "preset", "preset": "16x19-100"},
        "load": {"at": {"main": 8, "cross": 10}}}, "sweep": {"grid": [
        {"path": "scene.load.at.main", "from": 1, "to": 17, "step": 1}]}})";
    const auto problems = problems_of(beyond);
    REQUIRE(problems.size() == 1);
    CHECK(contains(problems[0].message, "main 17 does not exist: the bed has 16 mains (at point 16"));
}

TEST_CASE("a member of load.at can be swept only when the base names the crossing by an object") {
    const std::string text = R"({"name": "t", "scene": {"bed": {"shape": "preset", "preset": "16x19-100"},
        "load": {"at": "centre"}}, "sweep": {"grid": [{"path": "scene.load.at.main", "values": [1, 2]}]}})";
    const auto problems = problems_of(text);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].pointer == "/sweep/grid/0/path");
    CHECK(problems[0].message == "\"scene.load.at.main\" cannot be set: the base scene.load.at is \"centre\", not an "
                                 "object; sweep scene.load.at instead");
    // The whole of load.at can be swept from any base form.
    CHECK(problems_of(R"({"name": "t", "scene": {"bed": {"shape": "preset", "preset": "16x19-100"},
        "load": {"at": "centre"}}, "sweep": {"list": [{"scene.load.at": {"main": 8, "cross": 4}},
        {"scene.load.at": {"x_mm": 120, "y_mm": 200}}]}})").empty());
}
