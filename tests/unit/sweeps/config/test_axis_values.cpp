// Axis values: a range kept as its rule, its values computed from their index, stored as the
// schema normalises them; listed values as listed.
#include "config_test_support.hpp"
#include "sweeps/config/axis_values.hpp"
#include "sweeps/config/expand.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace stringbed::sweeps;
using namespace stringbed::sweeps::testing;
using nlohmann::json;

namespace {
Range range_of(const char* axis, std::size_t max_values = 10'000'000) {
    std::string error;
    Range range(json::parse(axis), max_values, error);
    INFO(error);
    REQUIRE(error.empty());
    return range;
}

Config axis_config(const std::string& sweep) { return load_config(specimen(sweep + ","), "t.json"); }
}  // namespace

TEST_CASE("a range's value k comes from k alone: the decimals a reader expects, in any order") {
    // 150 to 300 in 100,001 values: a step of 0.0015 N, which no double holds exactly.
    const Range r = range_of(R"({"from": 150.0, "to": 300.0, "count": 100001})");
    REQUIRE(r.size() == 100001);
    CHECK(r.value(100000).get<double>() == 300.0);
    CHECK(r.value(1).get<double>() == 150.0015);
    CHECK(r.value(50000).get<double>() == 225.0);
    CHECK(r.value(12345).get<double>() == 168.5175);  // 150 + 12345 * 0.0015
    CHECK(r.value(99999).get<double>() == 299.9985);
    CHECK(r.value(0).get<double>() == 150.0);
    // Asked again, or after others, the same value.
    CHECK(r.value(12345) == r.value(12345));
    CHECK(r.value(1).is_number_float());

    const Range s = range_of(R"({"from": 0.0, "to": 100.0, "step": 0.01})");
    REQUIRE(s.size() == 10001);
    CHECK(s.value(1234).get<double>() == 12.34);
    CHECK(s.value(10000).get<double>() == 100.0);
}

TEST_CASE("an axis of ten million values is a few numbers") {
    const Range r = range_of(R"({"from": 0.0, "to": 1.0, "count": 10000000})");
    const AxisValues values(r, AxisValues::Numbers::as_computed);
    CHECK(values.size() == 10'000'000);
    CHECK(values.computed());
    CHECK(sizeof(values) < 256);  // no storage per value: the rule and a (here empty) list
    CHECK(values[9'999'999].get<double>() == 1.0);
    CHECK(std::abs(values[5'000'000].get<double>() - 5'000'000.0 / 9'999'999.0) <= 1e-9 / 9'999'999.0);
}

TEST_CASE("range values are stored as the schema normalises the parameter's numbers") {
    // The schema makes from/to/step doubles; an "integer" parameter takes the integral values as
    // integers, a "number" parameter takes integers as doubles (Schema::check).
    const Config c = axis_config(R"("sweep": {"grid": [
      {"path": "scene.bed.mains", "from": 12, "to": 18, "step": 2},
      {"path": "scene.mains.tension_N", "from": 150, "to": 300, "count": 4}]})");
    const AxisValues& mains = c.sweep.grid.at(0).values;
    const AxisValues& tension = c.sweep.grid.at(1).values;
    CHECK(mains.computed());
    CHECK(tension.computed());
    REQUIRE(mains.size() == 4);
    for (std::size_t k = 0; k < mains.size(); ++k) {
        CHECK(mains[k].is_number_integer());
        CHECK(mains[k].get<std::int64_t>() == 12 + 2 * static_cast<std::int64_t>(k));
    }
    REQUIRE(tension.size() == 4);
    for (std::size_t k = 0; k < tension.size(); ++k) {
        CHECK(tension[k].is_number_float());
        CHECK(tension[k].get<double>() == 150.0 + 50.0 * static_cast<double>(k));
    }
    // The points' scenes and cells dump the same way as listed values would.
    const Config listed = axis_config(R"("sweep": {"grid": [
      {"path": "scene.bed.mains", "values": [12, 14, 16, 18]},
      {"path": "scene.mains.tension_N", "values": [150, 200, 250, 300]}]})");
    const Expansion a(c), b(listed);
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(a.scene(i).dump() == b.scene(i).dump());
        CHECK(a.parameter_hash(i) == b.parameter_hash(i));
    }
}

TEST_CASE("a range with a value the schema refuses is reported value by value, as before") {
    const auto problems =
        problems_of(specimen(R"("sweep": {"grid": [{"path": "scene.bed.mains", "from": 12, "to": 15, "count": 7}]},)"));
    // 12, 12.5, ..., 15: the three halves at 1, 3, 5 are not integers.
    REQUIRE(problems.size() == 3);
    CHECK(problems[0].pointer == "/sweep/grid/0");
    CHECK(problems[0].message.find("range value 1 (12.5)") == 0);
    CHECK(problems[2].message.find("range value 5 (14.5)") == 0);
}

TEST_CASE("listed and computed values compare by their values") {
    const AxisValues computed(range_of(R"({"from": 1.0, "to": 2.0, "step": 0.25})"), AxisValues::Numbers::as_computed);
    const AxisValues listed(std::vector<json>{1.0, 1.25, 1.5, 1.75, 2.0});
    CHECK_FALSE(listed.computed());
    CHECK(computed == listed);
    CHECK(computed == std::vector<json>{1.0, 1.25, 1.5, 1.75, 2.0});
    CHECK_FALSE(computed == std::vector<json>{1.0, 1.25, 1.5, 1.75});
    CHECK_FALSE(computed == AxisValues(std::vector<json>{1.0, 1.25, 1.5, 1.75, 2.5}));
    CHECK(computed.to_vector() == listed.to_vector());
}

TEST_CASE("Expansion::point: values, scene and hash together, equal to each asked alone") {
    // Ranges on the grid and in the zip, and a list path (friction.mu) that entry 0 leaves unset.
    const Config c = axis_config(R"("sweep": {
      "grid": [{"path": "scene.mains.tension_N", "from": 180, "to": 220, "count": 3}],
      "zip":  [{"path": "scene.mains.diameter_mm", "values": [1.2, 1.3]},
               {"path": "scene.crosses.diameter_mm", "from": 1.2, "to": 1.3, "count": 2}],
      "list": [{"scene.load.angle_deg": 0}, {"scene.load.angle_deg": 30, "scene.friction.mu": 0.1}]})");
    const Expansion e(c);
    REQUIRE(e.size() == 12);
    for (std::size_t i = 0; i < e.size(); ++i) {
        const Expansion::Point p = e.point(i);
        CHECK(p.values == e.values(i));
        CHECK(p.scene == e.scene(i));
        CHECK(p.parameter_hash == e.parameter_hash(i));
    }
    CHECK(e.point(7).scene["mains"]["tension_N"] == 200.0);
    CHECK(e.point(7).scene["friction"]["mu"] == 0.1);
    CHECK(e.point(1).scene["friction"]["mu"] == 0.2);  // entry 0 keeps the base value
    CHECK_THROWS_AS((void)e.point(12), std::out_of_range);
}

TEST_CASE("a long range whose values leave the bounds: the first three named, the rest counted") {
    const auto problems = problems_of(
        specimen(R"("sweep": {"grid": [{"path": "scene.mains.tension_N", "from": -1000, "to": 1000, "count": 2001}]},)"));
    // -1000, -999, ..., 0 are not > 0: 1001 values.
    REQUIRE(problems.size() == 4);
    CHECK(problems[0].message.find("range value 0 (-1000.0)") == 0);
    CHECK(problems[2].message.find("range value 2 (-998.0)") == 0);
    CHECK(problems[3].message == "... and 998 more range values out of bounds");
}
