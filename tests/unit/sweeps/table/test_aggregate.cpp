#include "sweeps/table/aggregate.hpp"

#include "sweeps/io/csv.hpp"
#include "tests/support/scratch_dir.hpp"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

using namespace stringbed::sweeps;
using stringbed::testing::read_text;
using stringbed::testing::ScratchDir;

namespace {

// Five points of a 2 x 2 sweep with one repeated combination and one failed point. The expected
// tables below are worked out by hand from these cells.
const char* const points_text =
    "point,parameter_hash,scene.bed.mains,scene.mains.tension_N,status,message,"
    "stiffness_N_per_mm,slipped,plan,wall_ms\n"
    "0,h0,16,150,ok,,10,1,z-linear,3.5\n"
    "1,h1,16,200,ok,,20,0,z-linear,2\n"
    "2,h2,18,150,not_converged,\"no convergence, step 3\",,,adaptive,1\n"
    "3,h3,18,200,ok,,40,2,z-linear,4\n"
    "4,h4,16,150,ok,,30,3,z-linear,1\n";

TableSpec table(std::string name, std::string value, std::string rows, std::string columns,
                std::string reduce)
{
    TableSpec spec;
    spec.name = std::move(name);
    spec.value = std::move(value);
    spec.rows = std::move(rows);
    spec.columns = std::move(columns);
    spec.reduce = std::move(reduce);
    return spec;
}

std::string error_of(const std::vector<TableSpec>& tables, const std::filesystem::path& points,
                     const std::filesystem::path& out)
{
    try {
        write_tables(tables, points, out);
    } catch (const std::runtime_error& error) {
        return error.what();
    }
    FAIL("expected an exception");
    return {};
}

}  // namespace

TEST_CASE("write_tables: pivots of each reduce, rows and columns in order of first appearance")
{
    const ScratchDir dir;
    const auto points = dir.write("points.csv", points_text);
    write_tables({table("mean", "stiffness_N_per_mm", "scene.mains.tension_N", "scene.bed.mains", "mean"),
                  table("count", "stiffness_N_per_mm", "scene.mains.tension_N", "scene.bed.mains", "count"),
                  table("sum", "slipped", "scene.bed.mains", "scene.mains.tension_N", "sum"),
                  table("min", "stiffness_N_per_mm", "scene.bed.mains", "", "min"),
                  table("max", "stiffness_N_per_mm", "scene.bed.mains", "", "max")},
                 points, dir.path());
    CHECK(read_text(dir.path() / "mean.csv") ==
          "scene.mains.tension_N,scene.bed.mains=16,scene.bed.mains=18\n"
          "150,20,\n"
          "200,20,40\n");
    CHECK(read_text(dir.path() / "count.csv") ==
          "scene.mains.tension_N,scene.bed.mains=16,scene.bed.mains=18\n"
          "150,2,0\n"
          "200,1,1\n");
    CHECK(read_text(dir.path() / "sum.csv") ==
          "scene.bed.mains,scene.mains.tension_N=150,scene.mains.tension_N=200\n"
          "16,4,0\n"
          "18,,2\n");
    CHECK(read_text(dir.path() / "min.csv") == "scene.bed.mains,stiffness_N_per_mm\n16,10\n18,40\n");
    CHECK(read_text(dir.path() / "max.csv") == "scene.bed.mains,stiffness_N_per_mm\n16,30\n18,40\n");
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        CHECK_MESSAGE(entry.path().extension() != ".partial", "left behind: ", entry.path().string());
    }
}

TEST_CASE("write_tables: the order of first appearance, not sorted order")
{
    const ScratchDir dir;
    const auto points = dir.write("points.csv",
                                  "point,x,y,status,message,v\n"
                                  "0,b,20,ok,,1\n"
                                  "1,a,10,ok,,2\n"
                                  "2,b,10,ok,,3\n");
    write_tables({table("t", "v", "x", "y", "sum")}, points, dir.path());
    CHECK(read_text(dir.path() / "t.csv") == "x,y=20,y=10\nb,1,3\na,,2\n");
}

TEST_CASE("write_tables: count needs no numbers, so a text column can be counted")
{
    const ScratchDir dir;
    const auto points = dir.write("points.csv", points_text);
    write_tables({table("plans", "plan", "scene.bed.mains", "", "count")}, points, dir.path());
    CHECK(read_text(dir.path() / "plans.csv") == "scene.bed.mains,plan\n16,3\n18,1\n");
}

TEST_CASE("write_tables: summary.csv")
{
    const ScratchDir dir;
    const auto points = dir.write("points.csv", points_text);
    write_tables(std::vector<TableSpec>{}, points, dir.path());
    // plan is text and wall_ms a timing: neither is summarised.
    CHECK(read_text(dir.path() / "summary.csv") ==
          "name,count,min,mean,max,point_of_min,point_of_max\n"
          "stiffness_N_per_mm,4,10,25,40,0,3\n"
          "slipped,4,0,1.5,3,1,4\n"
          "status=ok,4,,,,,\n"
          "status=not_converged,1,,,,,\n");
}

TEST_CASE("write_tables: summary of a sweep whose points all failed, statuses sorted, ok first")
{
    const ScratchDir dir;
    const auto points = dir.write("points.csv",
                                  "point,status,message,stiffness_N_per_mm,plan\n"
                                  "0,singular,m,,z-linear\n"
                                  "1,error,m,,z-linear\n"
                                  "2,singular,m,,z-linear\n");
    write_tables(std::vector<TableSpec>{}, points, dir.path());
    CHECK(read_text(dir.path() / "summary.csv") ==
          "name,count,min,mean,max,point_of_min,point_of_max\n"
          "stiffness_N_per_mm,0,,,,,\n"
          "status=ok,0,,,,,\n"
          "status=error,1,,,,,\n"
          "status=singular,2,,,,,\n");
}

TEST_CASE("write_tables: the mean is summed with compensation, so cancellation loses nothing")
{
    // Plain left-to-right summation of 1e16 + 1 - 1e16 gives 0; the exact sum is 1.
    const ScratchDir dir;
    const auto points = dir.write("points.csv",
                                  "point,k,status,message,v\n"
                                  "0,a,ok,,1e+16\n"
                                  "1,a,ok,,1\n"
                                  "2,a,ok,,-1e+16\n");
    write_tables({table("t", "v", "k", "", "mean")}, points, dir.path());
    CHECK(read_text(dir.path() / "t.csv") == "k,v\na," + format_number(1.0 / 3.0) + "\n");
}

TEST_CASE("write_tables: the mean of values near the largest double is finite, where their sum is not")
{
    // 1.5e308 + 1.7e308 overflows; their mean, 1.6e308, does not. The sum stays inf, as it is.
    const ScratchDir dir;
    const auto points = dir.write("points.csv",
                                  "point,k,status,message,v\n"
                                  "0,a,ok,,1.5e+308\n"
                                  "1,a,ok,,1.7e+308\n");
    write_tables({table("m", "v", "k", "", "mean"), table("s", "v", "k", "", "sum")}, points, dir.path());
    CHECK(read_text(dir.path() / "m.csv") == "k,v\na,1.6e+308\n");
    CHECK(read_text(dir.path() / "s.csv") == "k,v\na,inf\n");
}

TEST_CASE("write_tables: parameter cells that need quoting stay one cell")
{
    const ScratchDir dir;
    const auto points = dir.write("points.csv",
                                  "point,scene.load.at,status,message,v\n"
                                  "0,\"[8,8]\",ok,,1\n"
                                  "1,\"[4,4]\",ok,,2\n");
    write_tables({table("t", "v", "point", "scene.load.at", "max")}, points, dir.path());
    CHECK(read_text(dir.path() / "t.csv") ==
          "point,\"scene.load.at=[8,8]\",\"scene.load.at=[4,4]\"\n0,1,\n1,,2\n");
}

TEST_CASE("write_tables: an existing table is replaced")
{
    const ScratchDir dir;
    const auto points = dir.write("points.csv", points_text);
    dir.write("max.csv", "stale\n");
    write_tables({table("max", "stiffness_N_per_mm", "scene.bed.mains", "", "max")}, points,
                 dir.path());
    CHECK(read_text(dir.path() / "max.csv") == "scene.bed.mains,stiffness_N_per_mm\n16,30\n18,40\n");
}

TEST_CASE("write_tables: errors name the table, the key and the nearest column")
{
    const ScratchDir dir;
    const auto points = dir.write("points.csv", points_text);
    const auto out = dir.path() / "out";

    std::string message = error_of(
        {table("by_tension", "stiffness_N_per_m", "scene.mains.tension_N", "", "mean")}, points, out);
    CHECK_MESSAGE(message.find("table \"by_tension\"") != std::string::npos, message);
    CHECK_MESSAGE(message.find("value \"stiffness_N_per_m\"") != std::string::npos, message);
    CHECK_MESSAGE(message.find("; did you mean \"stiffness_N_per_mm\"?") != std::string::npos, message);

    message = error_of({table("t", "slipped", "scene.mains.tension", "", "mean")}, points, out);
    CHECK_MESSAGE(message.find("rows \"scene.mains.tension\"") != std::string::npos, message);
    CHECK_MESSAGE(message.find("; did you mean \"scene.mains.tension_N\"?") != std::string::npos, message);

    message = error_of({table("t", "slipped", "point", "scene.bed.crosses", "mean")}, points, out);
    CHECK_MESSAGE(message.find("columns \"scene.bed.crosses\"") != std::string::npos, message);

    message = error_of({table("t", "slipped", "point", "", "median")}, points, out);
    CHECK_MESSAGE(message.find("reduce must be one of") != std::string::npos, message);

    message = error_of({table("points", "slipped", "point", "", "mean")}, points, out);
    CHECK_MESSAGE(message.find("taken") != std::string::npos, message);

    message = error_of({table("../t", "slipped", "point", "", "mean")}, points, out);
    CHECK_MESSAGE(message.find("plain file name") != std::string::npos, message);

    message = error_of({table("t", "slipped", "point", "", "mean"), table("t", "slipped", "point", "", "max")},
                       points, out);
    CHECK_MESSAGE(message.find("two tables") != std::string::npos, message);

    // Nothing is written when a table is wrong.
    CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("write_tables: malformed points.csv is reported with its line")
{
    const ScratchDir dir;
    const auto out = dir.path() / "out";
    const std::vector<TableSpec> tables{table("t", "v", "k", "", "mean")};

    auto points = dir.write("short.csv", "point,k,status,message,v\n0,a,ok,,1\n1,a,ok\n");
    std::string message = error_of(tables, points, out);
    CHECK_MESSAGE(message.find("short.csv:3: 3 fields, the header has 5") != std::string::npos, message);

    points = dir.write("text.csv", "point,k,status,message,v\n0,a,ok,,1\n1,a,ok,,abc\n");
    message = error_of(tables, points, out);
    CHECK_MESSAGE(message.find("text.csv:3") != std::string::npos, message);
    CHECK_MESSAGE(message.find("\"abc\", not a number") != std::string::npos, message);

    points = dir.write("torn.csv", "point,k,status,message,v\n0,a,ok,,1\n1,a,ok,,2");
    message = error_of(tables, points, out);
    CHECK_MESSAGE(message.find("torn.csv:3") != std::string::npos, message);

    points = dir.write("quote.csv", "point,k,status,message,v\n0,a,ok,\"open,1\n");
    message = error_of(tables, points, out);
    CHECK_MESSAGE(message.find("quote.csv:2: unterminated quoted field") != std::string::npos, message);

    points = dir.write("nostatus.csv", "point,k,v\n0,a,1\n");
    message = error_of(tables, points, out);
    CHECK_MESSAGE(message.find("no \"status\" column") != std::string::npos, message);

    message = error_of(tables, dir.path() / "missing.csv", out);
    CHECK_MESSAGE(message.find("cannot open") != std::string::npos, message);
}

TEST_CASE("write_tables: the Config overload writes the config's tables")
{
    const ScratchDir dir;
    const auto points = dir.write("points.csv", points_text);
    Config config;
    config.tables = {table("by_mains", "stiffness_N_per_mm", "scene.bed.mains", "", "max")};
    write_tables(config, points, dir.path() / "tables");
    CHECK(read_text(dir.path() / "tables" / "by_mains.csv") ==
          "scene.bed.mains,stiffness_N_per_mm\n16,30\n18,40\n");
    CHECK(std::filesystem::exists(dir.path() / "tables" / "summary.csv"));
}

TEST_CASE("check_tables: the same checks against a header, before any point has run")
{
    const std::vector<std::string> header{"point", "parameter_hash", "scene.friction.mu", "status",
                                          "message", "stiffness_N_per_mm", "slipped"};
    CHECK_NOTHROW(check_tables({table("t", "slipped", "scene.friction.mu", "", "max")}, header));
    CHECK_NOTHROW(check_tables({}, header));
    try {
        check_tables({table("t", "slipped", "scene.friction.m", "", "max")}, header);
        FAIL("expected an exception");
    } catch (const std::runtime_error& error) {
        CHECK(std::string(error.what()) ==
              "table \"t\": rows \"scene.friction.m\" is not a column of points.csv; "
              "did you mean \"scene.friction.mu\"?");
    }
    CHECK_THROWS_AS(check_tables({table("summary", "slipped", "point", "", "max")}, header),
                    std::runtime_error);
}
