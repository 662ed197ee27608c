// Range axes: values from k, `to` included when landed on, integers kept integers.
#include "sweeps/config/range.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace stringbed::sweeps;
using nlohmann::json;

namespace {
std::vector<json> values_of(const char* axis) {
    std::string error;
    auto v = range_values(json::parse(axis), 1000, error);
    INFO(error);
    REQUIRE(error.empty());
    return v;
}
std::string error_of(const char* axis) {
    std::string error;
    (void)range_values(json::parse(axis), 1000, error);
    return error;
}
}  // namespace

TEST_CASE("integer step ranges are integers, `to` included when landed on") {
    const auto v = values_of(R"({"from": 14, "to": 18, "step": 2})");
    REQUIRE(v.size() == 3);
    CHECK(v[0].is_number_integer());
    CHECK(v == std::vector<json>{14, 16, 18});
    CHECK(values_of(R"({"from": 14, "to": 19, "step": 2})") == std::vector<json>{14, 16, 18});
    CHECK(values_of(R"({"from": 18, "to": 14, "step": -2})") == std::vector<json>{18, 16, 14});
    CHECK(values_of(R"({"from": 5, "to": 5, "step": 3})") == std::vector<json>{5});
}

TEST_CASE("float step ranges land on `to` exactly and read as written") {
    // 0.1 * 3 = 0.30000000000000004 and 1.2 + 0.1 = 1.2999999999999998 in doubles: the values
    // must still be the decimals a reader expects, and the last one exactly `to`.
    const auto v = values_of(R"({"from": 0.0, "to": 0.3, "step": 0.1})");
    REQUIRE(v.size() == 4);
    CHECK(v[0].get<double>() == 0.0);
    CHECK(v[1].get<double>() == 0.1);
    CHECK(v[2].get<double>() == 0.2);
    CHECK(v[3].get<double>() == 0.3);
    const auto d = values_of(R"({"from": 1.2, "to": 1.3, "step": 0.1})");
    REQUIRE(d.size() == 2);
    CHECK(d[1].get<double>() == 1.3);
    // 0.7 / 0.1 = 6.999999999999999: still 8 values, ending on 0.7.
    const auto w = values_of(R"({"from": 0.0, "to": 0.7, "step": 0.1})");
    REQUIRE(w.size() == 8);
    CHECK(w[7].get<double>() == 0.7);
    CHECK(w[3].get<double>() == 0.3);
    // Not landing: the last value stays below `to`.
    const auto s = values_of(R"({"from": 0.0, "to": 1.0, "step": 0.3})");
    REQUIRE(s.size() == 4);
    CHECK(s[3].get<double>() == 0.9);
}

TEST_CASE("a long float range does not accumulate error") {
    std::string error;
    const auto v = range_values(json::parse(R"({"from": 0.0, "to": 100.0, "step": 0.01})"), 100000, error);
    REQUIRE(v.size() == 10001);
    CHECK(v[10000].get<double>() == 100.0);
    CHECK(v[1234].get<double>() == 12.34);
    CHECK(v[9999].get<double>() == 99.99);
}

TEST_CASE("count ranges: evenly spaced, both ends included") {
    CHECK(values_of(R"({"from": 1.2, "to": 1.3, "count": 2})") == std::vector<json>{1.2, 1.3});
    CHECK(values_of(R"({"from": 150, "to": 300, "count": 4})") == std::vector<json>{150, 200, 250, 300});
    CHECK(values_of(R"({"from": 150, "to": 300, "count": 4})")[0].is_number_integer());
    // Not divisible: doubles.
    const auto v = values_of(R"({"from": 0, "to": 1, "count": 4})");
    REQUIRE(v.size() == 4);
    // 1/3 has no short decimal: it is rounded to within 1e-9 of a step (1/3) of itself.
    CHECK(std::abs(v[1].get<double>() - 1.0 / 3.0) <= 1e-9 / 3.0);
    CHECK(std::abs(v[2].get<double>() - 2.0 / 3.0) <= 1e-9 / 3.0);
    CHECK(v[3].get<double>() == 1.0);
    CHECK(values_of(R"({"from": 0.5, "to": 0.5, "count": 1})") == std::vector<json>{0.5});
}

TEST_CASE("malformed ranges say why") {
    CHECK(error_of(R"({"from": 0, "to": 1, "step": 0})") == "step must not be 0");
    CHECK(error_of(R"({"from": 0, "to": 1, "step": -1})").find("leads away") != std::string::npos);
    CHECK(error_of(R"({"from": 0, "to": 1, "count": 1})").find("count 1") != std::string::npos);
    CHECK(error_of(R"({"from": 0, "to": 1, "count": 0})") == "count must be >= 1");
    // The same value three times: one point run three times, and counted so in the tables.
    CHECK(error_of(R"({"from": 2, "to": 2, "count": 3})") ==
          "from = to: count 3 gives the value 3 times, and an axis takes each value once; use count 1 (a constant "
          "belongs in the scene), or to != from");
    CHECK(error_of(R"({"from": 2, "to": 2, "count": 1})").empty());
}

TEST_CASE("range_size counts without making the values, and stops at the limit") {
    std::string error;
    CHECK(range_size(json::parse(R"({"from": 0, "to": 1e12, "step": 1})"), 1000, error) == 1001);
    CHECK(range_values(json::parse(R"({"from": 0, "to": 1e12, "step": 1})"), 1000, error).empty());
    CHECK(range_size(json::parse(R"({"from": 0, "to": 999, "step": 1})"), 1000, error) == 1000);
}

TEST_CASE("shortest_near keeps a value that has no short neighbour") {
    CHECK(shortest_near(1.2999999999999998, 1e-10) == 1.3);
    CHECK(shortest_near(1.0 / 3.0, 1e-20) == 1.0 / 3.0);
}
