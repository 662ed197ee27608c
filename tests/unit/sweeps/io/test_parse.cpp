// Cells read back as numbers: the whole cell or nothing, whatever the locale.
#include "sweeps/io/parse.hpp"

#include <doctest/doctest.h>

#include <clocale>
#include <cmath>
#include <limits>
#include <string>

using namespace stringbed::sweeps;

TEST_CASE("parse_double reads the whole cell, and only a number")
{
    CHECK(parse_double("1.5") == 1.5);
    CHECK(parse_double("-2e-07") == -2e-07);
    CHECK(parse_double("0") == 0.0);
    CHECK(parse_double("18.406277793447167") == 18.406277793447167);  // shortest round trip
    CHECK(parse_double("4.9406564584124654e-324") == std::numeric_limits<double>::denorm_min());
    CHECK(parse_double("inf") == std::numeric_limits<double>::infinity());
    CHECK(parse_double("-inf") == -std::numeric_limits<double>::infinity());
    const auto nan = parse_double("nan");
    REQUIRE(nan.has_value());
    CHECK(std::isnan(*nan));
    for (const char* cell : {"", " 1", "1 ", "+1", "1,5", "1.5x", "0x10", "1e400", "-1e400", "ok", "1.5\n"}) {
        INFO(cell);
        CHECK_FALSE(parse_double(cell).has_value());
    }
}

TEST_CASE("a locale with a decimal comma does not change what a cell reads as")
{
    // de_DE may not be installed; the "C" locale is then all there is, and the check still holds.
    const char* const before = std::setlocale(LC_NUMERIC, nullptr);
    const std::string saved = before ? before : "C";
    std::setlocale(LC_NUMERIC, "de_DE.UTF-8");
    CHECK(parse_double("1.5") == 1.5);
    CHECK_FALSE(parse_double("1,5").has_value());
    std::setlocale(LC_NUMERIC, saved.c_str());
}
