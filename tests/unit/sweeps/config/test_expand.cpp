// Expansion: the order list x zip x grid, indices from mixed-radix digits, scenes and hashes.
#include "config_test_support.hpp"
#include "sweeps/config/expand.hpp"

#include <doctest/doctest.h>

#include <set>

using namespace stringbed::sweeps;
using namespace stringbed::sweeps::testing;
using nlohmann::json;

namespace {
Config config_with(const std::string& sweep, const LoadOptions& options = {}) {
    return load_config(specimen(sweep + ","), "t.json", options);
}
}  // namespace

TEST_CASE("no sweep: one point, the base scene") {
    const Config c = load_config(specimen(), "t.json");
    const Expansion e(c);
    CHECK(e.size() == 1);
    CHECK(e.paths().empty());
    CHECK(e.values(0).empty());
    CHECK(e.scene(0) == c.document.at("scene"));
    CHECK_THROWS_AS((void)e.scene(1), std::out_of_range);
}

TEST_CASE("grid: cartesian product, last axis fastest") {
    const Expansion e(config_with(R"("sweep": {"grid": [
      {"path": "scene.mains.tension_N", "values": [180, 200, 220]},
      {"path": "scene.bed.mains", "from": 14, "to": 18, "step": 2}]})"));
    REQUIRE(e.size() == 9);
    CHECK(e.paths() == std::vector<std::string>{"scene.mains.tension_N", "scene.bed.mains"});
    CHECK(e.values(0) == std::vector<json>{180.0, 14});
    CHECK(e.values(1) == std::vector<json>{180.0, 16});
    CHECK(e.values(2) == std::vector<json>{180.0, 18});
    CHECK(e.values(3) == std::vector<json>{200.0, 14});
    CHECK(e.values(8) == std::vector<json>{220.0, 18});
    const json s = e.scene(5);  // tension index 1, mains index 2
    CHECK(s["mains"]["tension_N"] == 200.0);
    CHECK(s["bed"]["mains"] == 18);
    CHECK(s["crosses"]["tension_N"] == 200.0);  // untouched
}

TEST_CASE("list x zip x grid: list outermost, then zip, grid fastest, and columns list, zip, grid") {
    const Expansion e(config_with(R"("sweep": {
      "grid": [{"path": "scene.mains.tension_N", "values": [180, 220]}],
      "zip":  [{"path": "scene.mains.diameter_mm", "values": [1.2, 1.3]},
               {"path": "scene.crosses.diameter_mm", "from": 1.2, "to": 1.3, "count": 2}],
      "list": [{"scene.load.angle_deg": 0}, {"scene.load.angle_deg": 30, "scene.friction.mu": 0.1}]})"));
    REQUIRE(e.size() == 8);
    // List paths in order of first appearance: entry 0 sets only angle_deg.
    CHECK(e.paths() == std::vector<std::string>{"scene.load.angle_deg", "scene.friction.mu",
                                                "scene.mains.diameter_mm", "scene.crosses.diameter_mm",
                                                "scene.mains.tension_N"});
    // Point 0: entry 0 (mu not set: the base 0.2), zip 0, grid 0.
    CHECK(e.values(0) == std::vector<json>{0.0, 0.2, 1.2, 1.2, 180.0});
    CHECK(e.values(1) == std::vector<json>{0.0, 0.2, 1.2, 1.2, 220.0});
    CHECK(e.values(2) == std::vector<json>{0.0, 0.2, 1.3, 1.3, 180.0});
    CHECK(e.values(4) == std::vector<json>{30.0, 0.1, 1.2, 1.2, 180.0});
    CHECK(e.values(7) == std::vector<json>{30.0, 0.1, 1.3, 1.3, 220.0});
    const json s = e.scene(6);
    CHECK(s["load"]["angle_deg"] == 30.0);
    CHECK(s["friction"]["mu"] == 0.1);
    CHECK(s["mains"]["diameter_mm"] == 1.3);
    CHECK(s["crosses"]["diameter_mm"] == 1.3);
    CHECK(s["mains"]["tension_N"] == 180.0);
    CHECK(e.scene(0)["friction"]["mu"] == 0.2);  // entry 0 keeps the base value
}

TEST_CASE("parameter_hash: stable, distinct per point, equal for equal parameters") {
    const Config c = config_with(R"("sweep": {"grid": [
      {"path": "scene.load.angle_deg", "values": [0, 10, 20]},
      {"path": "scene.friction.mu", "from": 0.0, "to": 0.3, "step": 0.1}]})");
    const Expansion e(c);
    std::set<std::string> hashes;
    for (std::size_t i = 0; i < e.size(); ++i) {
        const auto h = e.parameter_hash(i);
        CHECK(h.size() == 16);
        hashes.insert(h);
        CHECK(Expansion(c).parameter_hash(i) == h);  // another expansion of the same config
    }
    CHECK(hashes.size() == 12);
    // The same parameters reached another way (a single-point list) hash alike.
    const Expansion other(config_with(R"("sweep": {"list": [{"scene.load.angle_deg": 10.0, "scene.friction.mu": 0.1}]})"));
    CHECK(other.parameter_hash(0) == e.parameter_hash(5));  // angle 10 (index 1), mu 0.1 (index 1)
    // And an unswept scene hashes like its point of a sweep.
    CHECK(Expansion(config_with(R"("sweep": {"list": [{"scene.load.angle_deg": 0}]})")).parameter_hash(0) ==
          Expansion(config_with("\"sweep\": {}")).parameter_hash(0));
}

TEST_CASE("a million points cost the axes only, and any point comes straight from its index") {
    LoadOptions o;
    const Config c = config_with(R"("sweep": {"grid": [
      {"path": "scene.mains.tension_N", "from": 100, "to": 1099, "step": 1},
      {"path": "scene.crosses.tension_N", "from": 100, "to": 1099, "step": 1}]})", o);
    const Expansion e(c);
    REQUIRE(e.size() == 1000000);
    // Index 123456 = 123 * 1000 + 456.
    CHECK(e.values(123456) == std::vector<json>{223.0, 556.0});
    CHECK(e.values(999999) == std::vector<json>{1099.0, 1099.0});
    CHECK(e.scene(123456)["crosses"]["tension_N"] == 556.0);
}

TEST_CASE("an axis may sweep a whole object: the load position") {
    const Expansion e(config_with(R"("sweep": {"grid": [
      {"path": "scene.load.at", "values": [{"main": 4, "cross": 4}, {"main": 8, "cross": 12}]}]})"));
    REQUIRE(e.size() == 2);
    CHECK(e.paths() == std::vector<std::string>{"scene.load.at"});
    CHECK(e.scene(1)["load"]["at"] == json({{"main", 8}, {"cross", 12}}));
    CHECK(e.scene(1)["load"]["force_N"] == 100.0);  // the rest of the load stays
    CHECK(e.parameter_hash(0) != e.parameter_hash(1));
}

TEST_CASE("point_into a reused Point gives what point gives, in any order and across expansions") {
    // List entries that set different members (one a whole object, another a string in its
    // place, one nothing), a zip and a grid: the reused scene must lose every value of the last
    // point that the next one does not set.
    const Expansion e(config_with(R"("sweep": {
      "grid": [{"path": "scene.mains.tension_N", "values": [180, 220]}],
      "zip":  [{"path": "scene.bed.mains", "values": [14, 16]},
               {"path": "scene.crosses.diameter_mm", "values": [1.2, 1.3]}],
      "list": [{"scene.load.at": "centre", "scene.friction.mu": 0.1},
               {},
               {"scene.load.at": {"main": 4, "cross": 5}, "scene.load.angle_deg": 30}]})"));
    REQUIRE(e.size() == 12);
    const Expansion other(config_with(R"("sweep": {"grid": [{"path": "scene.friction.mu", "values": [0.3, 0.4]}]})"));
    Expansion::Point reused;
    for (const std::size_t i : {5u, 0u, 11u, 3u, 3u, 8u, 1u, 10u, 2u, 9u, 4u, 7u, 6u}) {
        CAPTURE(i);
        e.point_into(i, reused);
        CHECK(reused.scene == e.scene(i));
        CHECK(reused.scene.dump() == e.scene(i).dump());
        CHECK(reused.values == e.values(i));
        CHECK(reused.parameter_hash == e.parameter_hash(i));
        if (i == 8) {  // a point of another sweep in between: the Point starts afresh
            other.point_into(1, reused);
            CHECK(reused.scene == other.scene(1));
        }
    }
}

TEST_CASE("representatives: the first point of each kind, numbers alike, names and keys apart") {
    // Grid: method (2 names) x tension (a range: numbers) x load position (two objects of
    // different keys and one of the same keys as the first). Kinds: 2 methods x 2 key sets.
    const Expansion e(config_with(R"("sweep": {"grid": [
      {"path": "scene.solver.method", "values": ["paper", "adaptive"]},
      {"path": "scene.mains.tension_N", "from": 200, "to": 260, "count": 4},
      {"path": "scene.load.at", "values": [{"main": 8, "cross": 8}, {"x_mm": 90, "y_mm": 90},
                                           {"main": 7, "cross": 9}]}]})"));
    REQUIRE(e.size() == 24);
    // Index = (method * 4 + tension) * 3 + at; the first of each kind has tension 0 and at 0 or 1.
    CHECK(e.representatives(100) == std::vector<std::size_t>{0, 1, 12, 13});
    CHECK(e.representatives(3) == std::vector<std::size_t>{0, 1, 12});

    // List entries count by the keys they set and the kinds of their values; zip by the kinds of
    // all its axes at one index.
    const Expansion l(config_with(R"("sweep": {
      "list": [{"scene.bed.mains": 14}, {"scene.bed.mains": 12}, {"scene.solver.method": "adaptive"}],
      "zip": [{"path": "scene.friction.mu", "values": [0.1, 0.2, 0.3]},
              {"path": "scene.solver.tolerance", "values": [1e-3, 1e-4, 1e-5]}]})"));
    REQUIRE(l.size() == 9);
    CHECK(l.representatives(100) == std::vector<std::size_t>{0, 6});
}
