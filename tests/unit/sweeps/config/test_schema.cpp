// The validator against the embedded schema: types, bounds, unknown keys, defaults, all problems
// at once; and the schema itself stays inside the subset the validator understands.
#include "config_test_support.hpp"
#include "sweeps/config/schema.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace stringbed::sweeps;
using namespace stringbed::sweeps::testing;
using nlohmann::json;

TEST_CASE("the embedded schema is the file in configs/schema") {
    std::ifstream in(STRINGBED_SOURCE_DIR "/configs/schema/stringbed.schema.json");
    REQUIRE(in);
    std::stringstream text;
    text << in.rdbuf();
    CHECK(json::parse(text.str()) == json::parse(embedded_schema_text()));
}

TEST_CASE("every key of the schema has a description, and every leaf a type or an enum") {
    const Schema& schema = Schema::stringbed();
    REQUIRE(schema.paths().size() > 30);
    for (const auto& path : schema.paths()) {
        const json* node = schema.node_at(path);
        REQUIRE(node != nullptr);
        INFO(path);
        CHECK(node->contains("description"));
        CHECK((node->contains("type") || node->contains("enum")));
    }
}

TEST_CASE("a keyword outside the subset is refused when the schema loads") {
    CHECK_THROWS_AS(Schema(json::parse(R"({"type": "object", "patternProperties": {}})")), std::logic_error);
    CHECK_THROWS_AS(Schema(json::parse(R"({"$ref": "#/$defs/missing"})")), std::logic_error);
    CHECK_NOTHROW(Schema(json::parse(R"({"$defs": {"n": {"type": "number"}}, "properties": {"a": {"$ref": "#/$defs/n"}}})")));
}

TEST_CASE("not: a value that matches the excluded schema is refused, one that does not passes") {
    const Schema schema(json::parse(R"({"type": "object", "not": {"anyOf": [{"required": ["a"]}, {"required": ["b"]}]}})"));
    const auto problems = [&](const char* text) {
        json value = json::parse(text);
        std::vector<Diagnostic> out;
        schema.check(value, schema.root(), "", out);
        return out;
    };
    CHECK(problems(R"({"c": 1})").empty());
    CHECK(problems(R"({})").empty());
    for (const char* text : {R"({"a": 1})", R"({"b": 1, "c": 1})"}) {
        const auto out = problems(text);
        REQUIRE(out.size() == 1);
        CHECK(contains(out[0].message, "matches a form it must not"));
    }
}

TEST_CASE("a wrong type names the pointer, the expected type and what was found") {
    const auto problems = problems_of(specimen("", R"("at": {"main": 8, "cross": 8}, "force_N": "100")"));
    const auto d = problem_at(problems, "/scene/load/force_N");
    CHECK(d.message == "expected a number, got a string \"100\"");
    // Line 6 of specimen() holds the load; the value "100" starts in column 56.
    CHECK(d.line == 6);
    CHECK(d.column == 56);
    CHECK(d.to_string("t.json") == "t.json:6:56: /scene/load/force_N: expected a number, got a string \"100\"");
}

TEST_CASE("integers: 16.0 is an integer, 16.5 is not") {
    CHECK(problems_of(specimen("", R"("at": {"main": 8.0, "cross": 8})")).empty());
    const auto d = problem_at(problems_of(specimen("", R"("at": {"main": 8.5, "cross": 8})")), "/scene/load/at/main");
    CHECK(d.message == "expected an integer, got a number 8.5");
}

TEST_CASE("bounds: inclusive and exclusive, with the bound and the value") {
    const std::string text = R"({"name": "t", "scene": {
      "bed": {"shape": "rectangle", "mains": 0, "crosses": 16, "main_spacing_mm": 0, "cross_spacing_mm": 12},
      "mains": {"tension_N": -5},
      "load": {"at": {"main": 8, "cross": 8}, "angle_deg": 90}}})";
    const auto problems = problems_of(text);
    CHECK(problem_at(problems, "/scene/bed/mains").message == "must be >= 1, got 0");
    CHECK(problem_at(problems, "/scene/bed/main_spacing_mm").message == "must be > 0, got 0.0");
    CHECK(problem_at(problems, "/scene/mains/tension_N").message == "must be > 0, got -5.0");
    CHECK(problem_at(problems, "/scene/load/angle_deg").message == "must be < 90, got 90.0");
    CHECK(problems.size() == 4);  // all reported together
}

TEST_CASE("an unknown key suggests the nearest known one") {
    const std::string text = R"({"name": "t", "scene": {
      "bed": {"shape": "rectangle", "mains": 16, "crosses": 16, "main_spacing_mm": 12, "cross_spacing_mm": 12},
      "mains": {"tension": 200},
      "frictoin": {},
      "load": {"at": {"main": 8, "cross": 8}}}})";
    const auto problems = problems_of(text);
    CHECK(problem_at(problems, "/scene/mains/tension").message ==
          "unknown key \"tension\"; did you mean \"tension_N\"?");
    CHECK(problem_at(problems, "/scene/frictoin").message == "unknown key \"frictoin\"; did you mean \"friction\"?");
    // Nothing near: the known keys are listed instead.
    const auto far = problem_at(problems_of(specimen("\"zzzzzzzz\": 1,")), "/zzzzzzzz");
    CHECK(contains(far.message, "known keys here:"));
    CHECK(contains(far.message, "scene"));
}

TEST_CASE("enums list the allowed values and suggest the nearest") {
    const auto problems = problems_of(R"({"name": "t", "scene": {
      "bed": {"shape": "rectangel", "mains": 16, "crosses": 16, "main_spacing_mm": 12, "cross_spacing_mm": 12},
      "solver": {"method": "adaptiv"},
      "load": {"at": {"main": 8, "cross": 8}}}})");
    CHECK(problem_at(problems, "/scene/bed/shape").message ==
          "must be one of \"rectangle\", \"ellipse\", \"superellipse\", \"preset\", got \"rectangel\"; did you mean \"rectangle\"?");
    CHECK(problem_at(problems, "/scene/solver/method").message ==
          "must be one of \"paper\", \"adaptive\", got \"adaptiv\"; did you mean \"adaptive\"?");
}

TEST_CASE("a name that is not one of the listed names says that an object is accepted too") {
    const auto problems = problems_of(R"({"name": "t", "scene": {
      "bed": {"shape": "rectangle", "mains": 16, "crosses": 16, "main_spacing_mm": 12, "cross_spacing_mm": 12},
      "load": {"at": "middle"}}})");
    CHECK(problem_at(problems, "/scene/load/at").message ==
          "must be one of \"centre\", \"top\", \"bottom\", or an object with main and cross, or with "
          "x_mm and y_mm, got \"middle\"");
}

TEST_CASE("missing required keys are each reported") {
    const auto problems = problems_of(R"({"scene": {"bed": {"shape": "rectangle", "mains": 16}, "load": {}}})");
    for (const char* pointer : {"/name", "/scene/bed/crosses", "/scene/bed/main_spacing_mm",
                                "/scene/bed/cross_spacing_mm", "/scene/load/at"})
        CHECK(problem_at(problems, pointer).message == "required key is missing");
    CHECK(problems.size() == 5);
}

TEST_CASE("many problems of different kinds come back in one ConfigError") {
    const std::string text = R"({"name": 3, "scene": {
      "bed": {"shape": "rectangle", "mains": "16", "crosses": 16, "main_spacing_mm": 12, "cross_spacing_mm": 12},
      "friction": {"mu": -0.1, "slip": 0.2},
      "load": {"at": {"main": 8, "cross": 8}}},
      "sweep": {"grid": [{"path": "scene.mains.tension_N", "values": [200, -1]}]}})";
    try {
        (void)load_config(text, "many.json");
        FAIL("expected a ConfigError");
    } catch (const ConfigError& e) {
        CHECK(e.source() == "many.json");
        const auto& p = e.diagnostics();
        CHECK(p.size() == 5);
        (void)problem_at(p, "/name");
        (void)problem_at(p, "/scene/bed/mains");
        (void)problem_at(p, "/scene/friction/mu");
        (void)problem_at(p, "/scene/friction/slip");
        (void)problem_at(p, "/sweep/grid/0/values/1");
        // what() holds one line per problem.
        const std::string what = e.what();
        CHECK(std::count(what.begin(), what.end(), '\n') == 4);
        CHECK(contains(what, "many.json:3:26: /scene/friction/mu: must be >= 0, got -0.1"));
    }
}

TEST_CASE("defaults come from the schema and fill every omitted key") {
    const Config c = load_config(specimen(), "t.json");
    const json& s = c.document.at("scene");
    CHECK(s.at("model").at("alpha") == 0.6);
    CHECK(s.at("friction").at("mu") == 0.2);
    CHECK(s.at("friction").at("slip_mm") == 0.2);
    CHECK(s.at("friction").at("post_slip_mm") == 100.0);
    CHECK(s.at("solver").at("method") == "paper");
    CHECK(s.at("solver").at("increments") == 100);
    CHECK(s.at("solver").at("tolerance") == 1e-6);
    CHECK(s.at("mains").at("tension_N") == 200.0);
    CHECK(s.at("crosses").at("diameter_mm") == 1.3);
    CHECK(s.at("load").at("force_N") == 100.0);
    CHECK(s.at("load").at("angle_deg") == 0.0);
    CHECK(s.at("load").at("patch_radius_mm") == 0.0);
    CHECK(s.at("output").at("field") == false);
    CHECK(s.at("output").at("curve") == false);
    // A margin's default depends on the spacing, so it is not filled in (to_scene derives it).
    CHECK_FALSE(s.at("bed").contains("margin_x_mm"));
    // Given values are kept.
    const Config given = load_config(specimen("", R"("at": {"main": 8, "cross": 8}, "force_N": 50)"), "t.json");
    CHECK(given.document.at("scene").at("load").at("force_N") == 50.0);
}

TEST_CASE("numbers are normalised so that equal parameters dump alike") {
    const Config a = load_config(specimen("", R"("at": {"main": 8, "cross": 8}, "force_N": 100)"), "t.json");
    const Config b = load_config(specimen("", R"("at": {"main": 8.0, "cross": 8}, "force_N": 100.0)"), "t.json");
    CHECK(a.document.at("scene").at("load").at("force_N").is_number_float());
    CHECK(b.document.at("scene").at("load").at("at").at("main").is_number_integer());
    CHECK(a.document.dump() == b.document.dump());
    CHECK(a.hash == b.hash);
    // -0.0 and 0.0 are one angle: equal dumps, and a values array holding both repeats a value.
    const Config plus = load_config(specimen("", R"("at": {"main": 8, "cross": 8}, "angle_deg": 0.0)"), "t.json");
    const Config minus = load_config(specimen("", R"("at": {"main": 8, "cross": 8}, "angle_deg": -0.0)"), "t.json");
    CHECK(plus.hash == minus.hash);
    const auto repeated = problems_of(specimen(R"("sweep": {"grid": [{"path": "scene.load.angle_deg", "values": [0.0, -0.0]}]},)"));
    REQUIRE(repeated.size() == 1);
    CHECK(repeated[0].pointer == "/sweep/grid/0/values/1");
    CHECK(repeated[0].message == "value 0.0 appears twice in this axis");
}

TEST_CASE("the validator accepts and refuses the same documents as python3-jsonschema") {
    // tests/schema/check_cases.py holds python3-jsonschema to the same file.
    std::ifstream in(STRINGBED_SOURCE_DIR "/tests/schema/cases.json");
    REQUIRE(in);
    const json cases = json::parse(in);
    REQUIRE(cases.at("valid").size() >= 5);
    REQUIRE(cases.at("invalid").size() >= 30);
    for (const auto& c : cases.at("valid")) {
        INFO(c.at("why").get<std::string>());
        const auto problems = problems_of(c.at("document").dump());
        CHECK(problems.empty());
        if (!problems.empty()) MESSAGE(problems.front().to_string("case"));
    }
    for (const auto& c : cases.at("invalid")) {
        INFO(c.at("why").get<std::string>());
        CHECK_FALSE(problems_of(c.at("document").dump()).empty());
    }
}

TEST_CASE("a loaded document loads again to itself (a manifest stores it)") {
    LoadOptions o;
    o.sets = {"scene.load.angle_deg=15"};
    const Config first = load_config(specimen(R"("sweep": {"grid": [{"path": "scene.mains.tension_N", "from": 150, "to": 250, "step": 50}]},)"), "t.json", o);
    const Config again = load_config(first.document.dump(), "manifest.json");
    CHECK(again.document == first.document);
    CHECK(again.hash == first.hash);
    CHECK(again.sweep.grid.at(0).values == first.sweep.grid.at(0).values);
}

TEST_CASE("Diagnostic::to_string prints the parts that are known") {
    CHECK(Diagnostic{"/a/b", 3, 7, "bad"}.to_string("f.json") == "f.json:3:7: /a/b: bad");
    CHECK(Diagnostic{"/a/b", 0, 0, "bad"}.to_string("f.json") == "f.json: /a/b: bad");
    CHECK(Diagnostic{"", 3, 7, "bad"}.to_string("f.json") == "f.json:3:7: bad");
    CHECK(Diagnostic{"", 0, 0, "bad"}.to_string("f.json") == "f.json: bad");
    CHECK(Diagnostic{"/a", 2, 1, "bad"}.to_string("") == "2:1: /a: bad");
    CHECK(Diagnostic{"/a", 0, 0, "bad"}.to_string("") == "/a: bad");
    // A key may hold any character: the line stays one line, with no terminal escape in it.
    CHECK(Diagnostic{"/a\nb\x1b[31m", 1, 2, "unknown key \"a\tb\x7f\""}.to_string("f.json") ==
          "f.json:1:2: /a\\u000ab\\u001b[31m: unknown key \"a\\u0009b\\u007f\"");
    // C1 controls (U+0080..U+009F, two bytes in UTF-8) likewise; other characters stay.
    CHECK(one_line("a\xc2\x9b" "31m \xc3\xa9") == "a\\u009b31m \xc3\xa9");
}

TEST_CASE("allOf with if/then/else: what a shape needs depends on the shape") {
    const Schema schema(json::parse(R"({
      "type": "object",
      "properties": {"shape": {"enum": ["square", "round"]}, "side": {"type": "number"},
                     "radius": {"type": "number"}, "sides": {"type": "integer", "default": 4}},
      "allOf": [
        {"if": {"properties": {"shape": {"const": "square"}}}, "then": {"required": ["side"]},
         "else": {"required": ["radius"]}}
      ]})"));
    const auto problems_for = [&schema](const char* text) {
        json value = json::parse(text);
        std::vector<Diagnostic> out;
        schema.check(value, schema.root(), "", out);
        return out;
    };
    CHECK(problems_for(R"({"shape": "square", "side": 1})").empty());
    CHECK(problems_for(R"({"shape": "round", "radius": 1})").empty());
    const auto square = problems_for(R"({"shape": "square", "radius": 1})");
    REQUIRE(square.size() == 1);
    CHECK(square[0].pointer == "/side");
    const auto round = problems_for(R"({"shape": "round", "side": 1})");
    REQUIRE(round.size() == 1);
    CHECK(round[0].pointer == "/radius");
    // The condition is only a probe: it neither reports its own failures nor fills in defaults twice.
    json value = json::parse(R"({"shape": "round", "radius": 2})");
    std::vector<Diagnostic> out;
    schema.check(value, schema.root(), "", out);
    CHECK(out.empty());
    CHECK(value == json::parse(R"({"shape": "round", "radius": 2.0, "sides": 4})"));
}
