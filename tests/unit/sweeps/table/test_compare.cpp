#include "sweeps/table/compare.hpp"

#include "tests/support/scratch_dir.hpp"

#include <doctest/doctest.h>

#include <sstream>
#include <stdexcept>
#include <string>

using namespace stringbed::sweeps;
using stringbed::testing::ScratchDir;

namespace {

const char* const header =
    "point,parameter_hash,scene.mains.tension_N,status,message,stiffness_N_per_mm,slipped,"
    "residual,plan,wall_ms\n";

struct Outcome {
    int code;
    std::string text;   ///< what compare_results wrote
    std::string error;  ///< the CompareError's message (code compare_unreadable), else empty
};

Outcome run(const std::filesystem::path& a, const std::filesystem::path& b,
            const CompareOptions& options = {})
{
    std::ostringstream out;
    try {
        const int code = compare_results(a, b, options, out);
        return {code, out.str(), {}};
    } catch (const CompareError& error) {
        return {compare_unreadable, out.str(), error.what()};
    }
}

Outcome compare_texts(const std::string& a, const std::string& b, const CompareOptions& options = {})
{
    const ScratchDir dir;
    return run(dir.write("a/points.csv", a), dir.write("b/points.csv", b), options);
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("compare: identical files are equal, timings ignored")
{
    const std::string a = std::string(header) + "0,h,150,ok,,12.5,3,1e-15,z-linear,10\n";
    const std::string b = std::string(header) + "0,h,150,ok,,12.5,3,1e-15,z-linear,9999\n";
    const auto outcome = compare_texts(a, b);
    CHECK(outcome.code == compare_equal);
    CHECK_MESSAGE(outcome.text.starts_with("equal: 1 file compared"), outcome.text);
}

TEST_CASE("compare: |a - b| <= atol + rtol * max(|a|, |b|) at its boundary")
{
    const auto file = [](const std::string& value) {
        return std::string("point,v\n0,") + value + "\n";
    };
    CHECK(compare_texts(file("1"), file("1.0000000005")).code == compare_equal);
    CHECK(compare_texts(file("1"), file("1.000000002")).code == compare_different);
    CHECK(compare_texts(file("0"), file("1e-13")).code == compare_equal);
    CHECK(compare_texts(file("0"), file("1e-11")).code == compare_different);
    CHECK(compare_texts(file("-1e+20"), file("-1.0000000001e+20")).code == compare_equal);
    CHECK(compare_texts(file("inf"), file("inf")).code == compare_equal);
    CHECK(compare_texts(file("inf"), file("1e+308")).code == compare_different);
    CHECK(compare_texts(file(""), file("")).code == compare_equal);
    CHECK(compare_texts(file(""), file("0")).code == compare_different);

    const auto outcome = compare_texts(file("2"), file("2.5"));
    CHECK_MESSAGE(contains(outcome.text, "points.csv: point=0: v: 2 vs 2.5 (relative difference 2.00e-01)"),
                  outcome.text);
    CHECK_MESSAGE(contains(outcome.text, "different: 1 difference in 1 file"), outcome.text);
    // Near the largest double the difference itself would overflow: 1e308 - (-1e308).
    const auto far = compare_texts(file("1e+308"), file("-1e+308"));
    CHECK_MESSAGE(contains(far.text, "v: 1e+308 vs -1e+308 (relative difference 2.00e+00)"), far.text);
    CHECK(compare_texts(file("1.7976931348623157e+308"), file("1.7976931348623155e+308")).code == compare_equal);
}

TEST_CASE("compare: tolerance options, default and per column")
{
    const std::string a = "point,x,y\n0,1.5,100.5\n";
    const std::string b = "point,x,y\n0,1.6,100.6\n";
    CompareOptions options;
    CHECK(compare_texts(a, b, options).code == compare_different);
    options.set_rtol("0.1");
    CHECK(compare_texts(a, b, options).code == compare_equal);

    options = {};
    options.set_rtol("y=1e-2");
    auto outcome = compare_texts(a, b, options);
    CHECK(outcome.code == compare_different);
    CHECK_MESSAGE(contains(outcome.text, ": x: "), outcome.text);
    CHECK_MESSAGE(!contains(outcome.text, ": y: "), outcome.text);

    options.set_atol("x=0.2");
    CHECK(compare_texts(a, b, options).code == compare_equal);

    CHECK(options.rtol_of("y") == 1e-2);
    CHECK(options.rtol_of("x") == 1e-9);
    CHECK(options.atol_of("x") == 0.2);
    CHECK(options.atol_of("y") == 1e-12);

    CHECK_THROWS_AS(options.set_rtol("abc"), std::invalid_argument);
    CHECK_THROWS_AS(options.set_rtol("-1"), std::invalid_argument);
    CHECK_THROWS_AS(options.set_atol("x=inf"), std::invalid_argument);
    CHECK_THROWS_AS(options.set_atol("=1"), std::invalid_argument);
    CHECK_THROWS_AS(options.set_atol("x="), std::invalid_argument);

    // A column neither file has: a typo, refused rather than a check that does nothing.
    options = {};
    options.set_rtol("z=0.5");
    outcome = compare_texts(a, b, options);
    CHECK(outcome.code == compare_unreadable);
    CHECK_MESSAGE(outcome.error == "--rtol z=...: no compared file has a column z", outcome.error);
    CHECK_MESSAGE(outcome.text.empty(), outcome.text);
}

TEST_CASE("compare: count columns compare exactly at any tolerance, measured ones with it")
{
    CompareOptions loose;
    loose.set_rtol("0.5");
    // The counts and indices of the files the tool writes compare exactly by name.
    for (const char* count : {"slipped", "load_main", "main", "cross", "step", "count", "point_of_max"}) {
        CAPTURE(count);
        const std::string column = count;
        CHECK(compare_texts("point," + column + "\n0,3\n", "point," + column + "\n0,4\n", loose).code ==
              compare_different);
    }
    // A tolerance for one of them is refused: it would loosen nothing.
    CompareOptions slipped;
    slipped.set_rtol("slipped=0.5");
    const Outcome refused = compare_texts("point,slipped\n0,3\n", "point,slipped\n0,4\n", slipped);
    CHECK(refused.code == compare_unreadable);
    CHECK_MESSAGE(refused.error == "--rtol slipped=...: slipped holds counts or indices, which compare exactly",
                  refused.error);
    // The tool's measured columns take the tolerance, whole numbers too: a stiffness of exactly
    // 50 N/mm is written "50". 50 against 51 differ by 1/51.
    CompareOptions tenth;
    tenth.set_rtol("0.1");
    CHECK(compare_texts("point,stiffness_N_per_mm\n0,50\n", "point,stiffness_N_per_mm\n0,51\n", tenth).code ==
          compare_equal);
    CHECK(compare_texts("point,stiffness_N_per_mm\n0,50\n", "point,stiffness_N_per_mm\n0,51\n").code ==
          compare_different);
    // Another column of whole numbers (a table of counts, a swept count) compares exactly, unless
    // a tolerance names it.
    CHECK(compare_texts("point,n\n0,3\n1,7\n", "point,n\n0,4\n1,7\n", loose).code == compare_different);
    CompareOptions n_loose;
    n_loose.set_rtol("n=0.5");
    CHECK(compare_texts("point,n\n0,3\n1,7\n", "point,n\n0,4\n1,7\n", n_loose).code == compare_equal);
    CompareOptions n_atol;
    n_atol.set_atol("n=1");
    CHECK(compare_texts("point,n\n0,3\n1,7\n", "point,n\n0,4\n1,7\n", n_atol).code == compare_equal);
    // One cell with a decimal point makes it a number column.
    CHECK(compare_texts("point,n\n0,3\n1,7.5\n", "point,n\n0,4\n1,7.5\n", loose).code == compare_equal);
    // Whole numbers beyond 64 bits and beyond what a double tells apart: digit by digit, and the
    // relative difference from the digits, 1 / 123456789012345678901235 = 8.1e-24.
    const Outcome big =
        compare_texts("point,n\n0,123456789012345678901234\n", "point,n\n0,123456789012345678901235\n", loose);
    CHECK(big.code == compare_different);
    CHECK_MESSAGE(contains(big.text, "(relative difference 8.10e-24)"), big.text);
    // ... within a tolerance of their own; different with none.
    CompareOptions exact;
    exact.set_rtol("0");
    exact.set_atol("0");
    const auto big_number = [](const std::string& value) { return "point,deflection_mm\n0," + value + "\n"; };
    CHECK(compare_texts(big_number("123456789012345678901234"), big_number("123456789012345678901235")).code ==
          compare_equal);
    CHECK(compare_texts(big_number("123456789012345678901234"), big_number("123456789012345678901235"), exact).code ==
          compare_different);
    // Opposite signs: (5e22 + 5e22) / 5e22 = 2.
    CHECK_MESSAGE(contains(compare_texts("point,n\n0,50000000000000000000000\n", "point,n\n0,-50000000000000000000000\n",
                                         loose).text,
                           "(relative difference 2.00e+00)"),
                  "opposite signs");
    CHECK(compare_texts("point,n\n0,-18446744073709551617\n", "point,n\n0,-18446744073709551616\n").code ==
          compare_different);
    const std::string huge(400, '7');  // beyond the largest double: 7...7 against 7...78, R = 0.9
    const Outcome beyond = compare_texts("point,n\n0," + huge + "\n", "point,n\n0," + huge + "8\n", loose);
    CHECK(beyond.code == compare_different);
    CHECK_MESSAGE(contains(beyond.text, "(relative difference 9.00e-01)"), beyond.text);
    CHECK(compare_texts(big_number(huge), big_number(huge + "8"), loose).code == compare_different);
    CHECK(compare_texts(big_number(huge), big_number("000" + huge), exact).code == compare_equal);
    // The same integer written with leading zeros or as -0 is the same integer.
    CHECK(compare_texts("point,n\n0,007\n1,0\n", "point,n\n0,7\n1,-0\n").code == compare_equal);
    CHECK(compare_texts("point,slipped\n0,007\n1,0\n", "point,slipped\n0,7\n1,-0\n").code == compare_equal);
}

TEST_CASE("compare: the lists of counts and measures hold for the tool's own files, not for tables")
{
    // A table heads a mean of slipped "slipped": its cells are means, compared with the tolerance,
    // and a tolerance may name the column there.
    const ScratchDir dir;
    dir.write("a/points.csv", "point,slipped\n0,3\n");
    dir.write("b/points.csv", "point,slipped\n0,3\n");
    dir.write("a/by_mu.csv", "scene.friction.mu,slipped\n0.1,1.5\n");
    dir.write("b/by_mu.csv", "scene.friction.mu,slipped\n0.1,1.50000001\n");
    CompareOptions loose;
    loose.set_rtol("slipped=1e-6");
    auto outcome = run(dir.path() / "a", dir.path() / "b", loose);
    CHECK_MESSAGE(outcome.code == compare_equal, (outcome.text + outcome.error));
    outcome = run(dir.path() / "a", dir.path() / "b");
    CHECK(outcome.code == compare_different);
    CHECK_MESSAGE(contains(outcome.text, "by_mu.csv: row 1 (scene.friction.mu=0.1): slipped:"), outcome.text);
    // In points.csv alone, slipped is a count.
    dir.write("c/points.csv", "point,slipped\n0,3\n");
    dir.write("d/points.csv", "point,slipped\n0,4\n");
    outcome = run(dir.path() / "c", dir.path() / "d", loose);
    CHECK(outcome.code == compare_unreadable);
    CHECK_MESSAGE(contains(outcome.error, "slipped holds counts or indices"), outcome.error);
    // A table of whole numbers that a tolerance does not name compares exactly.
    dir.write("e/by_mu.csv", "scene.friction.mu,stiffness_N_per_mm\n0.1,50\n");
    dir.write("f/by_mu.csv", "scene.friction.mu,stiffness_N_per_mm\n0.1,51\n");
    CompareOptions tenth;
    tenth.set_rtol("0.1");
    CHECK(run(dir.path() / "e", dir.path() / "f", tenth).code == compare_different);
    CompareOptions named;
    named.set_rtol("stiffness_N_per_mm=0.1");
    CHECK(run(dir.path() / "e", dir.path() / "f", named).code == compare_equal);
}

TEST_CASE("compare: two single files are judged the same way round either way")
{
    // points.csv against a copy under another name: neither counts as the tool's own file.
    const ScratchDir dir;
    const auto a = dir.write("a/points.csv", "point,stiffness_N_per_mm\n0,50\n");
    const auto b = dir.write("b/ref-points.csv", "point,stiffness_N_per_mm\n0,51\n");
    CompareOptions tenth;
    tenth.set_rtol("0.1");
    CHECK(run(a, b, tenth).code == run(b, a, tenth).code);
    CompareOptions point;
    point.set_atol("point=5");
    CHECK(run(a, b, point).code == run(b, a, point).code);
    // Both under the tool's name: its lists hold.
    const auto c = dir.write("c/points.csv", "point,stiffness_N_per_mm\n0,51\n");
    CHECK(run(a, c, tenth).code == compare_equal);
    CHECK(run(c, a, tenth).code == compare_equal);
    CHECK(run(a, c, point).code == compare_unreadable);
}

TEST_CASE("compare: atol is in the column's unit, whole numbers or not")
{
    // |7 - 4| = 3 <= atol 3: equal however the numbers are written, near 1e20 too.
    CompareOptions options;
    options.set_rtol("0");
    options.set_atol("3");
    const auto file = [](const std::string& value) { return "point,deflection_mm\n0," + value + "\n"; };
    CHECK(compare_texts(file("7"), file("4"), options).code == compare_equal);
    CHECK(compare_texts(file("7.0"), file("4.0"), options).code == compare_equal);
    CHECK(compare_texts(file("7"), file("3"), options).code == compare_different);
    CompareOptions seven;
    seven.set_rtol("0");
    seven.set_atol("7");
    CHECK(compare_texts(file("100000000000000000007"), file("100000000000000000000"), seven).code == compare_equal);
    CHECK(compare_texts(file("100000000000000000008"), file("100000000000000000000"), seven).code ==
          compare_different);
    // Beyond the largest double, where the ratio of 1 to 10^399 reads 0: still 1 apart.
    const std::string huge = "1" + std::string(399, '0');
    const std::string next = "1" + std::string(398, '0') + "1";
    CompareOptions none;
    none.set_rtol("0");
    none.set_atol("0");
    CHECK(compare_texts(file(huge), file(next), none).code == compare_different);
    CompareOptions one;
    one.set_rtol("0");
    one.set_atol("1");
    CHECK(compare_texts(file(huge), file(next), one).code == compare_equal);
    CHECK(compare_texts(file(huge), file(next)).code == compare_equal);  // within rtol 1e-9
}

TEST_CASE("compare: text compares exactly")
{
    const auto outcome = compare_texts(std::string(header) + "0,h,150,singular,\"pivot, at 3\",,,,z-linear,1\n",
                                       std::string(header) + "0,h,150,singular,\"pivot, at 4\",,,,z-linear,1\n");
    CHECK(outcome.code == compare_different);
    CHECK_MESSAGE(contains(outcome.text, "point=0: message: pivot, at 3 vs pivot, at 4 (relative difference -)"),
                  outcome.text);
}

TEST_CASE("compare: rows pair up by point, and missing rows and columns are differences")
{
    CHECK(compare_texts("point,v\n0,1\n1,2\n", "point,v\n1,2\n0,1\n").code == compare_equal);
    // A point written with a leading zero is that point, as the column compares.
    CHECK(compare_texts("point,v\n0,1\n1,2\n", "point,v\n01,2\n00,1\n").code == compare_equal);
    // ... and two cells that are one point do not identify rows: they pair by position (by the
    // cells as written, 1 with 1 and 01 with 01, these would be equal).
    CHECK(compare_texts("point,v\n1,1\n01,2\n", "point,v\n01,2\n1,1\n").code == compare_different);

    auto outcome = compare_texts("point,v\n0,1\n1,2\n", "point,v\n0,1\n");
    CHECK(outcome.code == compare_different);
    CHECK_MESSAGE(contains(outcome.text, "point=1: row only in A"), outcome.text);

    outcome = compare_texts("point,v\n0,1\n", "point,v,w\n0,1,2\n");
    CHECK(outcome.code == compare_different);
    CHECK_MESSAGE(contains(outcome.text, "column w only in B"), outcome.text);

    // A column only in one file is not a difference when it is a timing.
    CHECK(compare_texts("point,v\n0,1\n", "point,v,solve_ms\n0,1,2\n").code == compare_equal);
    // Column order does not matter.
    CHECK(compare_texts("point,v,w\n0,1,2\n", "point,w,v\n0,2,1\n").code == compare_equal);
}

TEST_CASE("compare: files without a point column pair rows by position, named by their first cell")
{
    const auto outcome = compare_texts("scene.mains.tension_N,k=16\n150,1\n200,2\n",
                                       "scene.mains.tension_N,k=16\n150,1\n200,3\n250,4\n");
    CHECK(outcome.code == compare_different);
    CHECK_MESSAGE(contains(outcome.text, "row 2 (scene.mains.tension_N=200): k=16: 2 vs 3"), outcome.text);
    CHECK_MESSAGE(contains(outcome.text, "row 3: only in B"), outcome.text);
    CHECK_MESSAGE(contains(outcome.text, "different: 2 differences"), outcome.text);
}

TEST_CASE("compare: the list of differences is capped and the rest counted")
{
    std::string a = "point,v\n";
    std::string b = "point,v\n";
    for (int i = 0; i < 30; ++i) {
        a += std::to_string(i) + ",1\n";
        b += std::to_string(i) + ",2\n";
    }
    const auto outcome = compare_texts(a, b);
    CHECK(outcome.code == compare_different);
    int lines = 0;
    std::istringstream in(outcome.text);
    for (std::string line; std::getline(in, line);) {
        lines += contains(line, ": v: 1 vs 2") ? 1 : 0;
    }
    CHECK(lines == 20);
    CHECK_MESSAGE(contains(outcome.text, "... and 10 more differences"), outcome.text);
    CHECK_MESSAGE(contains(outcome.text, "different: 30 differences in 1 file"), outcome.text);
}

TEST_CASE("compare: directories compare every shared csv, and a file in one only is a difference")
{
    const ScratchDir dir;
    dir.write("a/points.csv", "point,v\n0,1\n");
    dir.write("b/points.csv", "point,v\n0,1\n");
    dir.write("a/summary.csv", "name,count\nv,1\n");
    dir.write("b/summary.csv", "name,count\nv,1\n");
    dir.write("a/manifest.json", "{}");
    auto outcome = run(dir.path() / "a", dir.path() / "b");
    CHECK(outcome.code == compare_equal);
    CHECK_MESSAGE(contains(outcome.text, "equal: 2 files compared"), outcome.text);

    dir.write("b/by_tension.csv", "k,v\n1,2\n");
    dir.write("b/summary.csv", "name,count\nv,2\n");
    outcome = run(dir.path() / "a", dir.path() / "b");
    CHECK(outcome.code == compare_different);
    CHECK_MESSAGE(contains(outcome.text, "by_tension.csv: file only in B"), outcome.text);
    CHECK_MESSAGE(contains(outcome.text, "summary.csv: row 1 (name=v): count: 1 vs 2"), outcome.text);
    CHECK_MESSAGE(contains(outcome.text, "different: 2 differences in 2 files"), outcome.text);
}

TEST_CASE("compare: unreadable input throws a CompareError that says where")
{
    const ScratchDir dir;
    const auto good = dir.write("good.csv", "point,v\n0,1\n");
    auto outcome = run(good, dir.path() / "missing.csv");
    CHECK(outcome.code == compare_unreadable);
    CHECK_MESSAGE(contains(outcome.error, "no such file or directory: "), outcome.error);
    CHECK(run(good, dir.path()).code == compare_unreadable);

    // Both kinds of malformed CSV are located as FILE:LINE.
    const auto quote = dir.write("quote.csv", "point,v\n0,\"1\n");
    outcome = run(good, quote);
    CHECK(outcome.code == compare_unreadable);
    CHECK_MESSAGE(contains(outcome.error, "quote.csv:2: unterminated quoted field"), outcome.error);
    CHECK_MESSAGE(outcome.text.empty(), outcome.text);  // no verdict

    const auto ragged = dir.write("ragged.csv", "point,v\n0,1,2\n");
    outcome = run(good, ragged);
    CHECK(outcome.code == compare_unreadable);
    CHECK_MESSAGE(contains(outcome.error, "ragged.csv:2: 3 fields, the header has 2"), outcome.error);

    // A bad file after others that differ: its error alone, no differences without a verdict;
    // when both are bad, A's is the one named.
    dir.write("x/points.csv", "point,v\n0,1\n");
    dir.write("y/points.csv", "point,v\n0,2\n");
    dir.write("x/zzz.csv", "a,b\n1,2,3\n");
    dir.write("y/zzz.csv", "a,b\n1,2,3,4\n");
    outcome = run(dir.path() / "x", dir.path() / "y");
    CHECK(outcome.code == compare_unreadable);
    CHECK_MESSAGE(contains(outcome.error, "x/zzz.csv:2: 3 fields, the header has 2"), outcome.error);
    CHECK_MESSAGE(outcome.text.empty(), outcome.text);

    std::filesystem::create_directories(dir.path() / "empty_a");
    std::filesystem::create_directories(dir.path() / "empty_b");
    CHECK(run(dir.path() / "empty_a", dir.path() / "empty_b").code == compare_unreadable);
}
