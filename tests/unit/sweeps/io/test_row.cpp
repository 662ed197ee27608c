// GCC 12 at -O3 reports a false -Warray-bounds inside nlohmann::json (JSON_DIAGNOSTICS) when a
// json is built from a string literal.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include "sweeps/io/row.hpp"

#include <doctest/doctest.h>

#include <limits>

#include <algorithm>
#include <cmath>

using namespace stringbed;
using namespace stringbed::sweeps;

TEST_CASE("points header: keys, swept paths, then the result columns")
{
    const auto header = points_header({"scene.mains.tension_N", "scene.load.angle_deg"});
    REQUIRE(header.size() == 2 + 2 + 22);
    CHECK(header[0] == "point");
    CHECK(header[1] == "parameter_hash");
    CHECK(header[2] == "scene.mains.tension_N");
    CHECK(header[3] == "scene.load.angle_deg");
    CHECK(header[4] == "status");
    CHECK(header[5] == "message");
    CHECK(header.back() == "wall_ms");
    // Only the timing column is exempt from the determinism guarantee.
    CHECK(std::count_if(header.begin(), header.end(), [](const std::string& c) { return is_timing_column(c); }) == 1);
}

TEST_CASE("lb/in conversion: 1 N/mm is 5.710147 lb/in")
{
    // 1 lbf = 4.4482216152605 N and 1 in = 25.4 mm exactly; the published factor is 5.710147.
    CHECK(to_lb_per_in(1.0) == doctest::Approx(5.710147).epsilon(1e-7));
    CHECK(to_lb_per_in(10.0) == doctest::Approx(57.10147).epsilon(1e-7));
    // Near the largest double: 1.7e307 N/mm is 9.7e307 lb/in, though 1.7e307 x 25.4 overflows.
    CHECK(to_lb_per_in(1.7e307) == doctest::Approx(1.7e307 * (25.4 / 4.4482216152605)).epsilon(1e-15));
    CHECK(to_lb_per_in(std::numeric_limits<double>::infinity()) == std::numeric_limits<double>::infinity());
}

TEST_CASE("parameter cells: strings bare, numbers shortest round-trip")
{
    CHECK(parameter_cell(nlohmann::json(150.0)) == "150");
    CHECK(parameter_cell(nlohmann::json(0.1)) == "0.1");
    CHECK(parameter_cell(nlohmann::json(12)) == "12");
    CHECK(parameter_cell(nlohmann::json(-3)) == "-3");
    CHECK(parameter_cell(nlohmann::json("adaptive")) == "adaptive");
    CHECK(parameter_cell(nlohmann::json(true)) == "true");
    CHECK(parameter_cell(nlohmann::json::array({1, 2})) == "[1,2]");
    CHECK(parameter_cell(nlohmann::json()).empty());  // no value: a list path an entry leaves unset
}

TEST_CASE("a failed point keeps status, message and plan, and its numeric cells are empty")
{
    PointRecord record;
    record.index = 7;
    record.parameter_hash = "0123456789abcdef";
    record.values = {nlohmann::json(200.0)};
    record.status = "singular";
    record.message = "factorization failed, pivot 3";
    record.result.stiffness_N_per_mm = 12.5;  // must not leak into the row
    record.result.crossings = 64;
    record.result.plan = "xz-paper";
    record.result.field.push_back({});
    record.field_requested = true;
    record.wall_ms = 1.5;

    const auto fields = points_fields(record);
    const auto header = points_header({"scene.mains.tension_N"});
    REQUIRE(fields.size() == header.size());
    CHECK(fields[0] == "7");
    CHECK(fields[1] == "0123456789abcdef");
    CHECK(fields[2] == "200");
    CHECK(fields[3] == "singular");
    CHECK(fields[4] == "factorization failed, pivot 3");
    for (std::size_t i = 5; i + 2 < fields.size(); ++i) {
        CHECK_MESSAGE(fields[i].empty(), header[i]);
    }
    CHECK(fields[fields.size() - 2] == "xz-paper");
    CHECK(fields.back() == "1.5");
    CHECK(field_rows(record).empty());
}

TEST_CASE("an ok point writes its numbers, field and curve")
{
    PointRecord record;
    record.index = 3;
    record.parameter_hash = "ffffffffffffffff";
    record.status = "ok";
    record.result.stiffness_N_per_mm = 2.0;
    record.result.deflection_mm = 50.0;
    record.result.slipped = 2;
    record.result.field.push_back({Crossing{4, 5}, 36.0, 48.0, 0.25, -0.5, 2.0, true});
    record.result.curve.push_back({0.0, 0.0});
    record.result.curve.push_back({100.0, 50.0});

    const auto fields = points_fields(record);
    CHECK(fields[4] == "2");
    CHECK(std::stod(fields[5]) == doctest::Approx(2.0 * 5.710147).epsilon(1e-7));
    CHECK(fields[6] == "50");
    CHECK(fields[8] == "2");
    CHECK(field_rows(record) == "3,4,5,36,48,0.25,-0.5,2,1\n");
    CHECK(curve_rows(record) == "3,0,0,0\n3,1,100,50\n");
}

TEST_CASE("the scene's figures follow crossings, and are written whenever the scene was built")
{
    const auto header = points_header({});
    const auto crossings = std::find(header.begin(), header.end(), "crossings");
    REQUIRE(crossings != header.end());
    const std::vector<std::string> figures(crossings + 1, crossings + 6);
    CHECK(figures == std::vector<std::string>{"mean_main_spacing_mm", "mean_cross_spacing_mm", "bed_area_mm2",
                                              "load_main", "load_cross"});

    // A 3 x 2 rectangle 10 mm and 20 mm apart in a frame one spacing beyond: 40 x 60 mm.
    Scene scene;
    scene.bed = rectangle_bed(3, 2, 10.0, 20.0, 10.0, 20.0);
    scene.load.at = {2, 1};
    PointRecord record;
    record.status = "not_converged";  // the solve failed, the scene did not
    record.scene = scene_figures(scene);
    const auto fields = points_fields(record);
    const auto at = static_cast<std::size_t>(crossings - header.begin()) + 1;
    CHECK(fields[at - 1].empty());  // crossings is a result
    CHECK(fields[at] == "10");
    CHECK(fields[at + 1] == "20");
    CHECK(fields[at + 2] == "2400");
    CHECK(fields[at + 3] == "2");
    CHECK(fields[at + 4] == "1");
    // One main has no gap: the cell is empty, not "nan".
    scene.bed = rectangle_bed(1, 2, 10.0, 20.0, 10.0, 20.0);
    record.scene = scene_figures(scene);
    CHECK(points_fields(record)[at].empty());
}
