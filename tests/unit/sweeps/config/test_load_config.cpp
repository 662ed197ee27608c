// load_config end to end: --set, the sweep block's checks, tables, the default config.
#include "config_test_support.hpp"
#include "sweeps/config/expand.hpp"
#include "sweeps/io/row.hpp"

#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>

using namespace stringbed::sweeps;
using namespace stringbed::sweeps::testing;
using nlohmann::json;

TEST_CASE("--set: values parsed as JSON, else taken as strings, applied before validation") {
    LoadOptions o;
    o.sets = {"scene.load.angle_deg=30", "scene.solver.method=adaptive", "name=\"quoted\"",
              "scene.bed.margin_x_mm=6"};
    const Config c = load_config(specimen(), "t.json", o);
    CHECK(c.document.at("scene").at("load").at("angle_deg") == 30.0);
    CHECK(c.document.at("scene").at("solver").at("method") == "adaptive");  // not JSON: a string
    CHECK(c.name == "quoted");
    CHECK(c.document.at("scene").at("bed").at("margin_x_mm") == 6.0);
    // An object the file omits is created.
    o.sets = {"scene.friction.mu=0.1"};
    CHECK(load_config(specimen(), "t.json", o).document.at("scene").at("friction").at("mu") == 0.1);
    // A value meant as JSON (an object, an array, a quoted string, a number) that does not parse
    // says why, instead of becoming a string; a word that merely starts with a digit is a string.
    o.sets = {R"(scene.load.at={"main": 4, "main": 5})", "scene.load.force_N=1e400", "scene.load.at=[1"};
    const auto problems = problems_of(specimen(), o);
    REQUIRE(problems.size() == 3);
    CHECK(problems[0].message == R"(--set scene.load.at={"main": 4, "main": 5}: the value is not valid JSON: )"
                                 "the key appears twice in its object; keep one");
    CHECK(problems[1].message ==
          "--set scene.load.force_N=1e400: number 1e400 is beyond the range of a double");
    CHECK(problems[2].message.rfind("--set scene.load.at=[1: the value is not valid JSON: syntax error", 0) == 0);
    o.sets = {"scene.bed.shape=preset", "scene.bed.preset=16x19-100"};
    const auto preset = load_config(R"({"name": "t", "scene": {"bed": {"shape": "rectangle"}, "load": {"at": "centre"}}})",
                                    "t.json", o);
    CHECK(preset.document.at("scene").at("bed").at("preset") == "16x19-100");
}

TEST_CASE("--set: an unknown path suggests the nearest, a bad value is checked like the file") {
    LoadOptions o;
    o.sets = {"scene.load.angle=30", "scene.load.force_N=-1", "novalue"};
    const auto problems = problems_of(specimen(), o);
    REQUIRE(problems.size() == 3);
    CHECK(problems[0].pointer.empty());
    CHECK(problems[0].message == "--set scene.load.angle=30: unknown path \"scene.load.angle\"; did you mean \"scene.load.angle_deg\"?");
    CHECK(problems[1].message == "--set novalue: expected PATH=VALUE, e.g. scene.load.angle_deg=30");
    // A problem of the argument itself has no place in the file.
    CHECK(problems[0].line == 0);
    CHECK(problems[1].line == 0);
    CHECK(problem_at(problems, "/scene/load/force_N").message == "must be > 0, got -1.0 (from --set)");
    // A path into an array is not a key: the message says to set the array whole.
    LoadOptions item;
    item.sets = {"sweep.grid.0.values=[1]"};
    const auto into_array = problems_of(specimen(), item);
    REQUIRE(into_array.size() == 1);
    CHECK(into_array[0].message == "--set sweep.grid.0.values=[1]: unknown path \"sweep.grid.0.values\": an array's "
                                   "items cannot be set one by one; set the whole array (sweep.grid=[...])");
    // A number after an object is no array item: the nearest path, as for any unknown one.
    item.sets = {"scene.bed.16=1"};
    const auto into_object = problems_of(specimen(), item);
    REQUIRE(into_object.size() == 1);
    CHECK_FALSE(contains(into_object[0].message, "array"));
    // An empty name is one problem, one line: the pattern's.
    item.sets = {"name="};
    const auto empty_name = problems_of(specimen(), item);
    REQUIRE(empty_name.size() == 1);
    CHECK(contains(empty_name[0].message, "must be letters, digits"));
    // A set value changes the hash.
    LoadOptions angle;
    angle.sets = {"scene.load.angle_deg=30"};
    CHECK(load_config(specimen(), "t.json", angle).hash != load_config(specimen(), "t.json").hash);
}

TEST_CASE("the default config is the paper specimen with a tension sweep, and loads") {
    const Config c = load_config(default_config_text(), "<embedded default>");
    const json& s = c.document.at("scene");
    CHECK(s.at("bed").at("mains") == 16);
    CHECK(s.at("bed").at("crosses") == 16);
    CHECK(s.at("bed").at("main_spacing_mm") == 12.0);
    CHECK(s.at("load").at("force_N") == 100.0);
    CHECK(s.at("load").at("at") == json({{"main", 8}, {"cross", 8}}));
    CHECK(s.at("model").at("alpha") == 0.6);
    REQUIRE(c.sweep.zip.size() == 2);
    CHECK(c.sweep.zip[0].path == "scene.mains.tension_N");
    CHECK(c.sweep.zip[1].path == "scene.crosses.tension_N");
    CHECK(c.sweep.zip[0].values == std::vector<json>{150.0, 200.0, 250.0, 300.0});
    CHECK(Expansion(c).size() == 4);
    REQUIRE(c.tables.size() == 1);
    CHECK(c.tables[0].rows == "scene.mains.tension_N");
    CHECK(c.tables[0].reduce == "mean");
    CHECK(c.tables[0].columns.empty());
}

TEST_CASE("sweep axes: unknown paths, out-of-bounds values, bad ranges, all at once") {
    const auto problems = problems_of(specimen(R"("sweep": {
      "grid": [{"path": "scene.mains.tensoin_N", "values": [1]},
               {"path": "scene.bed.mains", "values": [14, 15.5, 0]},
               {"path": "scene.friction.mu", "from": 0, "to": 1, "step": -0.1},
               {"path": "scene.load.force_N", "from": 0, "to": 10, "step": 0},
               {"path": "scene.crosses.tension_N", "from": -20, "to": 20, "step": 10}]},)"));
    CHECK(problem_at(problems, "/sweep/grid/0/path").message ==
          "unknown parameter path \"scene.mains.tensoin_N\"; did you mean \"scene.mains.tension_N\"?");
    CHECK(problem_at(problems, "/sweep/grid/1/values/1").message == "expected an integer, got a number 15.5");
    CHECK(problem_at(problems, "/sweep/grid/1/values/2").message == "must be >= 1, got 0");
    CHECK(contains(problem_at(problems, "/sweep/grid/2").message, "leads away from `to`"));
    CHECK(problem_at(problems, "/sweep/grid/3").message == "step must not be 0");
    // -20, -10, 0 are not > 0: the first three are named.
    std::size_t tension = 0;
    for (const auto& d : problems) tension += d.pointer == "/sweep/grid/4";
    CHECK(tension == 3);
    CHECK(problems.size() == 8);
}

TEST_CASE("a config's problems come in the order of its text, --set arguments first") {
    // The schema checks a bed's keys before its required ones and the load before the strings;
    // a reader goes down the file.
    const std::string text = R"({
  "name": "t",
  "scene": {
    "bed": {"shape": "rectangle", "mains": 16, "crosses": -3},
    "mains": {"tension_N": "high"},
    "load": {"force_N": 100, "angle_deg": 200}
  }
})";
    LoadOptions o;
    o.sets = {"novalue"};
    const auto problems = problems_of(text, o);
    std::vector<std::string> order;
    for (const auto& d : problems) order.push_back(std::to_string(d.line) + ":" + std::to_string(d.column) + " " + d.pointer);
    const std::vector<std::string> expected = {"0:0 ",
                                               "4:12 /scene/bed/main_spacing_mm",
                                               "4:12 /scene/bed/cross_spacing_mm",
                                               "4:59 /scene/bed/crosses",
                                               "5:28 /scene/mains/tension_N",
                                               "6:13 /scene/load/at",
                                               "6:43 /scene/load/angle_deg"};
    CHECK(order == expected);
}

TEST_CASE("an axis needs exactly one of values, from/to/step, from/to/count") {
    const auto problems = problems_of(specimen(R"("sweep": {"grid": [
      {"path": "scene.load.force_N"},
      {"path": "scene.load.angle_deg", "values": [1], "from": 0, "to": 1, "step": 1},
      {"path": "scene.model.alpha", "from": 0.5, "to": 0.7, "step": 0.1, "count": 3}]},)"));
    const std::string forms = "must have exactly one of: values | from, to, step | from, to, count";
    CHECK(problem_at(problems, "/sweep/grid/0").message == forms);
    // Keys of two forms: named, whether the second form is whole or not.
    CHECK(problem_at(problems, "/sweep/grid/1").message == "has values and step, keys of different forms: " + forms);
    CHECK(problem_at(problems, "/sweep/grid/2").message == "has step and count, keys of different forms: " + forms);
    for (const char* axis : {R"({"path": "scene.load.angle_deg", "values": [1], "step": 1})",
                             R"({"path": "scene.load.angle_deg", "values": [1], "count": 2})"})
        CHECK(contains(problem_at(problems_of(specimen(std::string(R"("sweep": {"grid": [)") + axis + "]},")),
                                  "/sweep/grid/0").message, "keys of different forms: " + forms));
    // Part of a range beside the values: the values alone would run, and the range be ignored.
    CHECK(problem_at(problems_of(specimen(R"("sweep": {"grid": [
      {"path": "scene.load.angle_deg", "values": [1], "from": 0, "to": 1}]},)")), "/sweep/grid/0").message == forms);
}

TEST_CASE("zip axes of unequal length, repeated and nested paths, repeated values are errors") {
    const auto problems = problems_of(specimen(R"("sweep": {
      "zip":  [{"path": "scene.mains.diameter_mm", "values": [1.2, 1.3]},
               {"path": "scene.crosses.diameter_mm", "values": [1.2, 1.25, 1.3]}],
      "grid": [{"path": "scene.mains.diameter_mm", "values": [1.1]},
               {"path": "scene.load", "values": [{"at": {"main": 1, "cross": 1}}]},
               {"path": "scene.load.angle_deg", "values": [10, 10]}],
      "list": [{"scene.friction.mu": 0.1}, {"scene.friction.mu": 0.1}]},)"));
    CHECK(problem_at(problems, "/sweep/zip/1").message ==
          "has 3 values but /sweep/zip/0 has 2; zipped axes must have equal lengths");
    CHECK(problem_at(problems, "/sweep/grid/0/path").message ==
          "\"scene.mains.diameter_mm\" is also swept at /sweep/zip/0/path; sweep each parameter once");
    CHECK(contains(problem_at(problems, "/sweep/grid/2/path").message, "nested with \"scene.load\""));
    CHECK(problem_at(problems, "/sweep/grid/2/values/1").message == "value 10.0 appears twice in this axis");
    CHECK(problem_at(problems, "/sweep/list/1").message == "this entry repeats /sweep/list/0");
}

TEST_CASE("a list path must also be known, start with scene., and take a valid value") {
    const auto problems = problems_of(specimen(R"("sweep": {"list": [
      {"scene.friction.muu": 0.1}, {"name": "x"}, {"scene.load.angle_deg": 95}]},)"));
    CHECK(contains(problem_at(problems, "/sweep/list/0/scene.friction.muu").message, "did you mean \"scene.friction.mu\"?"));
    CHECK(contains(problem_at(problems, "/sweep/list/1/name").message, "must start with \"scene.\""));
    CHECK(problem_at(problems, "/sweep/list/2/scene.load.angle_deg").message == "must be < 90, got 95.0");
}

TEST_CASE("a sweep above max_points is refused with its count, unless allowed") {
    const std::string text = specimen(R"("sweep": {"grid": [
      {"path": "scene.mains.tension_N", "from": 100, "to": 299, "step": 1},
      {"path": "scene.crosses.tension_N", "from": 100, "to": 149, "step": 1}]},)");
    LoadOptions o;
    o.max_points = 9999;
    const auto d = problem_at(problems_of(text, o), "/sweep");
    CHECK(contains(d.message, "the sweep has 10000 points"));
    CHECK(contains(d.message, "scene.mains.tension_N 200 x scene.crosses.tension_N 50"));
    CHECK(contains(d.message, "limit of 9999"));
    o.max_points = 10000;
    CHECK(problems_of(text, o).empty());
    o.max_points = 10;
    o.allow_large = true;
    CHECK(problems_of(text, o).empty());
    // 10^7 x 10^7 x 10^7 points overflow the 64-bit index: refused even when large sweeps are allowed.
    const auto huge = problems_of(specimen(R"("sweep": {"grid": [
      {"path": "scene.mains.tension_N", "from": 100, "to": 300, "count": 10000000},
      {"path": "scene.crosses.tension_N", "from": 100, "to": 300, "count": 10000000},
      {"path": "scene.friction.mu", "from": 0, "to": 0.3, "count": 10000000}]},)"), o);
    REQUIRE(huge.size() == 1);
    CHECK(huge[0].message == "the sweep has more points (scene.mains.tension_N 10000000 x scene.crosses.tension_N "
                             "10000000 x scene.friction.mu 10000000) than a 64-bit index can number");
}

TEST_CASE("whole-scene problems of sweep points are found before anything runs") {
    // A load at main 8 on beds of 6..10 mains: the points with 6 and 7 mains have no main 8.
    const auto problems = problems_of(specimen(R"("sweep": {"grid": [
      {"path": "scene.bed.mains", "from": 6, "to": 10, "step": 1}]},)"));
    // One problem, differing only in numbers between the two: reported once, with the first.
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].pointer == "/scene/load/at/main");
    CHECK(problems[0].message ==
          "main 8 does not exist: the bed has 6 mains (at point 0: scene.bed.mains=6; and 1 more point)");
    // Located in the base: the sweep sets the bed's mains, not the load's main.
    CHECK(problems[0].line == 7);
    // A load swept onto a main the bed lacks is placed at the axis that sets it, not at the base's
    // good value.
    const auto swept = problems_of(specimen(R"("sweep": {"grid": [
      {"path": "scene.load.at.main", "values": [8, 20]}]},)"));
    REQUIRE(swept.size() == 1);
    CHECK(swept[0].message == "main 20 does not exist: the bed has 16 mains (at point 1: scene.load.at.main=20)");
    CHECK(swept[0].line == 4);
    // Every point fails, each with its own numbers: still one line, the first point's numbers
    // named as such ("1 main" and "7 mains" are one kind).
    const auto every = problems_of(specimen(R"("sweep": {"grid": [
      {"path": "scene.bed.mains", "from": 1, "to": 7, "step": 1}]},)"));
    REQUIRE(every.size() == 1);
    CHECK(every[0].message == "main 8 does not exist: the bed has 1 main (at point 0: scene.bed.mains=1; and 6 more points)");
    // Every point fails alike because the sweep sets the same small bed in all of them: the base
    // has 16 mains, so the message names the point that has 6.
    const auto alike = problems_of(specimen(R"("sweep": {"list": [{"scene.bed.mains": 6}],
      "grid": [{"path": "scene.friction.mu", "values": [0.1, 0.2]}]},)"));
    REQUIRE(alike.size() == 1);
    CHECK(alike[0].message ==
          "main 8 does not exist: the bed has 6 mains (at point 0: scene.bed.mains=6, scene.friction.mu=0.1; "
          "and 1 more point)");
    // The same problem in the base itself is the base's: no point is named.
    const auto base = problems_of(R"({"name": "t",
      "sweep": {"grid": [{"path": "scene.friction.mu", "values": [0.1, 0.2]}]},
      "scene": {"bed": {"shape": "rectangle", "mains": 6, "crosses": 16, "main_spacing_mm": 12.0,
                        "cross_spacing_mm": 12.0}, "load": {"at": {"main": 8, "cross": 8}}}})");
    REQUIRE(base.size() == 1);
    CHECK(base[0].message == "main 8 does not exist: the bed has 6 mains");
    // A base too small for the load and every point smaller still: the points' 7 mains are not the
    // base's 6, so the point is named.
    const auto smaller = problems_of(R"({"name": "t",
      "sweep": {"list": [{"scene.bed.mains": 7}], "grid": [{"path": "scene.friction.mu", "values": [0.1, 0.2]}]},
      "scene": {"bed": {"shape": "rectangle", "mains": 6, "crosses": 16, "main_spacing_mm": 12.0,
                        "cross_spacing_mm": 12.0}, "load": {"at": {"main": 8, "cross": 8}}}})");
    REQUIRE(smaller.size() == 1);
    CHECK(smaller[0].message == "main 8 does not exist: the bed has 7 mains (at point 0: scene.bed.mains=7, "
                                "scene.friction.mu=0.1; and 1 more point)");
}

TEST_CASE("two list entries that make one scene are refused") {
    // The base's mu is the default, 0.2: {} and {mu: 0.2} make one scene, as do two entries
    // that set the crossing in two ways.
    const auto same = problems_of(specimen(R"("sweep": {"list": [{}, {"scene.friction.mu": 0.3},
      {"scene.friction.mu": 0.2}]},)"));
    REQUIRE(same.size() == 1);
    CHECK(same[0].pointer == "/sweep/list/2");
    CHECK(same[0].message ==
          "this entry makes the same scene as /sweep/list/0 (what one sets, the other leaves at the base's value)");
    CHECK(same[0].line == 4);
    const auto at = problems_of(specimen(R"("sweep": {"list": [{"scene.load.at.main": 8}, {"scene.load.at.cross": 8}],
      "grid": [{"path": "scene.friction.mu", "values": [0.1, 0.3]}]},)"));
    REQUIRE(at.size() == 1);
    CHECK(at[0].pointer == "/sweep/list/1");
    // Entries that differ in what they make are fine.
    CHECK(problems_of(specimen(R"("sweep": {"list": [{}, {"scene.friction.mu": 0.3}]},)")).empty());
}

TEST_CASE("a swept key that a point's shape or load position does not take is refused") {
    // In the base each of these is an unknown key (the schema's per-shape lists); swept, the
    // point that sets it is checked by the schema, not built ignoring it.
    const auto preset = problems_of(R"({"name": "t", "scene": {
      "bed": {"shape": "preset", "preset": "16x19-100"}, "load": {"at": "centre"}},
      "sweep": {"grid": [{"path": "scene.bed.mains", "values": [14, 16]}]}})");
    REQUIRE(preset.size() == 1);
    CHECK(preset[0].pointer == "/scene/bed/mains");
    CHECK(preset[0].message == "unknown key \"mains\"; known keys here: preset shape (at point 0: "
                               "scene.bed.mains=14, and every point that differs from it only in numbers)");
    const auto at = problems_of(specimen(R"("sweep": {"grid": [{"path": "scene.load.at.x_mm", "values": [10, 20]}]},)"));
    REQUIRE(at.size() == 1);
    CHECK(at[0].pointer == "/scene/load/at/x_mm");
    CHECK(at[0].message.rfind("unknown key \"x_mm\"; known keys here: cross main (at point 0", 0) == 0);
    // A shape that needs keys the base lacks, first made at point 20000: beyond the first 10,000
    // points, whose scenes are built, but one of its kind.
    const auto late = problems_of(specimen(R"("sweep": {"grid": [
      {"path": "scene.bed.shape", "values": ["rectangle", "superellipse"]},
      {"path": "scene.mains.tension_N", "from": 100, "to": 300, "count": 20000}]},)"));
    REQUIRE(late.size() == 2);
    CHECK(late[0].pointer == "/scene/bed/exponent");
    CHECK(late[0].message == "required key is missing (at point 20000: scene.bed.shape=\"superellipse\", "
                             "scene.mains.tension_N=100.0, and every point that differs from it only in numbers)");
    CHECK(late[1].pointer == "/scene/bed");
    // Each is located at the axis that sets the shape (line 4 of the text), not in the base.
    CHECK(late[0].line == 4);
    CHECK(late[1].line == 4);
    CHECK(preset[0].line == 3);
    // A scene the loading did not check (one of a kind beyond the ones it checks) gets the
    // schema's account from to_scene, not the JSON library's.
    json scene = load_config(specimen(), "t.json").document.at("scene");
    scene["bed"]["shape"] = "superellipse";
    const auto built = scene_problems_of(scene);
    REQUIRE_FALSE(built.empty());
    CHECK(built[0].pointer == "/scene/bed/exponent");
    CHECK(built[0].message == "required key is missing");
}

TEST_CASE("point problems are reported in point order however the points were shared out") {
    // 4000 points, checked on several threads when the machine has them: mains 6..9 (the fast
    // axis) under 1000 tensions. Points with 6 or 7 mains have no main 8; the first of each is
    // point 0 or 1 and every fourth point shows them again.
    const auto problems = problems_of(specimen(R"("sweep": {"grid": [
      {"path": "scene.mains.tension_N", "from": 100, "to": 299.8, "step": 0.2},
      {"path": "scene.bed.mains", "from": 6, "to": 9, "step": 1}]},)"));
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].message == "main 8 does not exist: the bed has 6 mains (at point 0: "
                                 "scene.mains.tension_N=100.0, scene.bed.mains=6; and 1999 more points)");
    // Mains 9..6 as the slow axis: the problems first show at points 2000 and 3000, in the
    // shares of later threads, and are named by those points.
    const auto late = problems_of(specimen(R"("sweep": {"grid": [
      {"path": "scene.bed.mains", "from": 9, "to": 6, "step": -1},
      {"path": "scene.mains.tension_N", "from": 100, "to": 299.8, "step": 0.2}]},)"));
    REQUIRE(late.size() == 1);
    CHECK(late[0].message == "main 8 does not exist: the bed has 7 mains (at point 2000: "
                             "scene.bed.mains=7, scene.mains.tension_N=100.0; and 1999 more points)");
}

TEST_CASE("tables: rows and columns must be swept, names unique") {
    const std::string sweep = R"("sweep": {"grid": [{"path": "scene.mains.tension_N", "values": [180, 200]},
                                                   {"path": "scene.load.angle_deg", "values": [0, 30]}]},)";
    const auto ok = load_config(specimen(sweep + R"("tables": [{"name": "k", "value": "stiffness_N_per_mm",
      "rows": "scene.mains.tension_N", "columns": "scene.load.angle_deg", "reduce": "max"}],)"), "t.json");
    REQUIRE(ok.tables.size() == 1);
    CHECK(ok.tables[0].name == "k");
    CHECK(ok.tables[0].value == "stiffness_N_per_mm");
    CHECK(ok.tables[0].columns == "scene.load.angle_deg");
    CHECK(ok.tables[0].reduce == "max");
    const auto problems = problems_of(specimen(sweep + R"("tables": [
      {"name": "k", "value": "v", "rows": "scene.mains.tension"},
      {"name": "k", "value": "v", "rows": "scene.load.angle_deg", "columns": "scene.load.angle_deg"},
      {"name": "bad/name", "value": "v", "rows": "scene.load.angle_deg", "reduce": "median"}],)"));
    CHECK(contains(problem_at(problems, "/tables/0/rows").message, "is not a swept parameter; did you mean \"scene.mains.tension_N\"?"));
    CHECK(problem_at(problems, "/tables/1/name").message == "table \"k\" is also declared at /tables/0");
    CHECK(problem_at(problems, "/tables/1/columns").message == "rows and columns are the same parameter");
    CHECK(problem_at(problems, "/tables/2/name").message ==
          "must be letters, digits, '_', '.' and '-', starting with a letter or digit, got \"bad/name\"");
    CHECK(contains(problem_at(problems, "/tables/2/reduce").message, "\"mean\", \"min\", \"max\", \"sum\", \"count\""));
    // Where a file system ignores case, "Points" is points.csv and "K" is k.csv.
    const auto folded = problems_of(specimen(sweep + R"("tables": [
      {"name": "k", "value": "stiffness_N_per_mm", "rows": "scene.load.angle_deg"},
      {"name": "K", "value": "stiffness_N_per_mm", "rows": "scene.load.angle_deg"},
      {"name": "Points", "value": "stiffness_N_per_mm", "rows": "scene.load.angle_deg"},
      {"name": "converge", "value": "stiffness_N_per_mm", "rows": "scene.load.angle_deg"}],)"));
    CHECK(problem_at(folded, "/tables/1/name").message ==
          "table \"K\" is also declared at /tables/0 as \"k\" (one file where case is ignored)");
    CHECK(problem_at(folded, "/tables/2/name").message ==
          "\"Points\" is taken by the file points.csv that stringbed writes itself");
    CHECK(problem_at(folded, "/tables/3/name").message ==
          "\"converge\" is taken by the file converge.csv that stringbed writes itself");
    // A value or reduce the schema refused is one problem, not also the table check's.
    const auto refused = problems_of(specimen(sweep + R"("tables": [
      {"name": "e", "value": "", "rows": "scene.load.angle_deg"},
      {"name": "r", "value": "status", "rows": "scene.load.angle_deg", "reduce": "averag"},
      {"name": "m", "value": "stifness", "rows": "scene.load.angle_deg", "reduce": "averag"}],)"));
    REQUIRE(refused.size() == 4);
    CHECK(refused[0].pointer == "/tables/0/value");
    CHECK(contains(refused[0].message, "at least 1 character"));
    CHECK(refused[1].pointer == "/tables/1/reduce");
    CHECK(refused[2].pointer == "/tables/2/value");  // still checked against the columns
    CHECK(contains(refused[2].message, "is not a column of points.csv"));
    CHECK(refused[3].pointer == "/tables/2/reduce");
}

TEST_CASE("tables: a value must be a numeric column unless the table counts") {
    const std::string sweep = R"("sweep": {"grid": [{"path": "scene.mains.tension_N", "values": [180, 200]},
                                                   {"path": "scene.solver.method", "values": ["paper", "adaptive"]}]},)";
    const auto problems = problems_of(specimen(sweep + R"("tables": [
      {"name": "a", "value": "status", "rows": "scene.mains.tension_N"},
      {"name": "b", "value": "scene.solver.method", "rows": "scene.mains.tension_N", "reduce": "max"},
      {"name": "c", "value": "parameter_hash", "rows": "scene.mains.tension_N", "reduce": "count"},
      {"name": "d", "value": "scene.mains.tension_N", "rows": "scene.solver.method"}],)"));
    REQUIRE(problems.size() == 2);
    CHECK(problem_at(problems, "/tables/0/value").message ==
          "column \"status\" holds text, not numbers: reduce \"mean\" needs a numeric column (\"count\" counts any)");
    CHECK(problem_at(problems, "/tables/1/value").message ==
          "column \"scene.solver.method\" holds text, not numbers: reduce \"max\" needs a numeric column (\"count\" counts any)");
}

TEST_CASE("tables: a timing is no value") {
    // Its values differ from run to run, and a table is the same bytes on every run; a count of
    // it would be a column headed as a timing, which compare leaves out.
    const std::string sweep = R"("sweep": {"grid": [{"path": "scene.mains.tension_N", "values": [180, 200]}]},)";
    const auto problems = problems_of(specimen(sweep + R"("tables": [
      {"name": "a", "value": "wall_ms", "rows": "scene.mains.tension_N"},
      {"name": "b", "value": "wall_ms", "rows": "scene.mains.tension_N", "reduce": "max"},
      {"name": "c", "value": "wall_ms", "rows": "scene.mains.tension_N", "reduce": "count"}],)"));
    REQUIRE(problems.size() == 3);
    for (const char* at : {"/tables/0/value", "/tables/1/value", "/tables/2/value"}) {
        CAPTURE(at);
        CHECK(problem_at(problems, at).message ==
              "column \"wall_ms\" is a timing (its name ends in _ms), which differs from run to run: a table holds "
              "results, the same on every run");
    }
}

TEST_CASE("Config::hash is FNV-1a 64 of the document's dump") {
    const Config c = load_config(specimen(), "t.json");
    REQUIRE(c.hash.size() == 16);
    CHECK(c.hash.find_first_not_of("0123456789abcdef") == std::string::npos);
    // FNV-1a 64 of "a" is af63dc4c8601ec8c (the published test vector); of "" the offset basis.
    CHECK(load_config(specimen(), "u.json").hash == c.hash);  // the file name is not part of it
    CHECK(load_config(specimen("", R"("at": {"main": 8, "cross": 9})"), "t.json").hash != c.hash);
}

TEST_CASE("a typo in the sweep or a misspelt sweep key is reported once, not again through the tables") {
    const std::string table = R"("tables": [{"name": "k", "value": "stiffness_N_per_mm", "rows": "scene.mains.tension_N"}],)";
    // The axis path is wrong: the table's rows are not checked against it (nor offered as its fix).
    const auto misspelt_path = problems_of(specimen(
        R"("sweep": {"grid": [{"path": "scene.mains.tension_n", "values": [180, 200]}]},)" + table));
    REQUIRE(misspelt_path.size() == 1);
    CHECK(misspelt_path[0].pointer == "/sweep/grid/0/path");
    CHECK(contains(misspelt_path[0].message, "did you mean \"scene.mains.tension_N\"?"));
    // "sweeps" for "sweep": the config has no sweep, which is not news to report.
    const auto misspelt_key = problems_of(specimen(
        R"("sweeps": {"grid": [{"path": "scene.mains.tension_N", "values": [180, 200]}]},)" + table));
    REQUIRE(misspelt_key.size() == 1);
    CHECK(misspelt_key[0].pointer == "/sweeps");
    // Rows that the schema refuses (not a dotted path) are reported once, by the schema.
    const auto not_a_path = problems_of(specimen(
        R"("sweep": {"grid": [{"path": "scene.mains.tension_N", "values": [180, 200]}]},
           "tables": [{"name": "k", "value": "stiffness_N_per_mm", "rows": "mains tension"}],)"));
    REQUIRE(not_a_path.size() == 1);
    CHECK(not_a_path[0].pointer == "/tables/0/rows");
    // An unknown key meant for something else, or a sweep value out of bounds, hides nothing: the
    // table's typo is reported beside it (here with the swept paths known, and not).
    const std::string bad_table = R"("tables": [{"name": "k", "value": "stiffness_N_per_mm", "rows": "scene.mains.tension"}],)";
    const auto beside_comment = problems_of(specimen(
        R"("comment": "x", "sweep": {"grid": [{"path": "scene.mains.tension_N", "values": [180, 200]}]},)" + bad_table));
    CHECK(beside_comment.size() == 2);
    CHECK(contains(problem_at(beside_comment, "/tables/0/rows").message, "is not a swept parameter"));
    const auto beside_value = problems_of(specimen(
        R"("sweep": {"grid": [{"path": "scene.mains.tension_N", "values": [-180, 200]}]},
           "tables": [{"name": "points", "value": "stiffness_N_per_mm", "rows": "scene.mains.tension_N"}],)"));
    CHECK(beside_value.size() == 2);
    CHECK(contains(problem_at(beside_value, "/tables/0/name").message, "taken by the file points.csv"));
}

TEST_CASE("every shipped config loads, with no problem, and names a results folder of its own") {
    namespace fs = std::filesystem;
    std::size_t loaded = 0;
    // A config's name is its default results folder (results/runs/NAME): two configs of one name
    // would refuse each other's finished runs there.
    // Compared as a file system that ignores case sees them (folded_stem).
    std::map<std::string, std::string> names{{folded_stem(load_config(default_config_text(), "<embedded default>").name),
                                              "<embedded default>"}};
    for (const auto& entry : fs::recursive_directory_iterator(STRINGBED_SOURCE_DIR "/configs")) {
        if (entry.path().extension() != ".json" || entry.path().parent_path().filename() == "schema") continue;
        std::ifstream in(entry.path(), std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        INFO(entry.path().string());
        try {
            const Config c = load_config(text.str(), entry.path().string());
            const auto [it, fresh] = names.emplace(folded_stem(c.name), entry.path().string());
            if (!fresh) FAIL("the name \"" << c.name << "\" is also " << it->second << "'s");
            ++loaded;
        } catch (const ConfigError& e) {
            FAIL(e.what());
        }
    }
    CHECK(loaded >= 1);
}

TEST_CASE("\"$schema\" and \"description\" are notes: not part of the document nor of the hash") {
    const Config plain = load_config(specimen(), "t.json");
    const Config hinted = load_config(
        specimen(R"("$schema": "../../somewhere/stringbed.schema.json", "description": "a note",)"), "t.json");
    CHECK_FALSE(hinted.document.contains("$schema"));
    CHECK_FALSE(hinted.document.contains("description"));
    CHECK(hinted.hash == plain.hash);
}

TEST_CASE("a very long string where a pattern applies is refused by length, not matched") {
    const std::string path = "scene." + std::string(1'000'000, 'a');
    const auto problems = problems_of(specimen(R"("sweep": {"grid": [{"path": ")" + path + R"(", "values": [1]}]},)"));
    CHECK(problem_at(problems, "/sweep/grid/0/path").message == "must have at most 200 characters, got 1000006");
    std::string escaping = specimen();
    escaping.replace(escaping.find("\"t\""), 3, "\"../t\"");
    CHECK(contains(problem_at(problems_of(escaping), "/name").message, "starting with a letter or digit, got \"../t\""));
}
