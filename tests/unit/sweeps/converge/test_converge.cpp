// The work-precision study of one scene: its rows, its errors against the reference, and the two
// files it writes.
#include "sweeps/converge/converge.hpp"
#include "engine/solver/simulate.hpp"
#include "sweeps/io/csv.hpp"
#include "sweeps/io/partial_file.hpp"
#include "tests/support/csv_records.hpp"
#include "tests/support/scratch_dir.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace stringbed;
using namespace stringbed::sweeps;
using stringbed::testing::read_records;
using stringbed::testing::read_text;
using stringbed::testing::ScratchDir;

namespace fs = std::filesystem;

namespace {

/// The paper's 16x16 specimen, 100 N at the centre crossing, `angle_deg` from the bed normal.
Scene specimen(double angle_deg) {
    Scene s;
    s.bed = rectangle_bed(16, 16, 12.0, 12.0, 12.0, 12.0);
    s.load = {100.0, angle_deg, {8, 8}, 0.0};
    return s;
}

/// Few settings, each run the minimum 3 times: the study's numbers, not its timings, are tested.
ConvergeOptions small_options(std::vector<int> increments, std::vector<double> tolerances) {
    ConvergeOptions options;
    options.increments = std::move(increments);
    options.tolerances = std::move(tolerances);
    options.min_time_ms = 0.0;
    return options;
}

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string reference_failure(const Scene& scene) {
    try {
        (void)run_converge(scene, small_options({10}, {1e-3}));
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("a converge study has one row per setting: the paper's increments, then the adaptive tolerances, in the options' order") {
    // The rows follow the options as given (here not sorted), paper first, as the header and
    // docs/running.md list them; a normal load keeps the study cheap.
    const Scene scene = specimen(0.0);
    SUBCASE("both methods") {
        const ConvergeStudy study = run_converge(scene, small_options({50, 10, 25}, {1e-4, 1e-2}));
        REQUIRE(study.rows.size() == 5);
        const std::vector<std::string> methods{"paper", "paper", "paper", "adaptive", "adaptive"};
        const std::vector<std::string> increments{"50", "10", "25"};
        for (std::size_t k = 0; k < study.rows.size(); ++k) {
            CAPTURE(k);
            CHECK(study.rows[k].method == methods[k]);
            if (k < 3) CHECK(study.rows[k].setting == increments[k]);
        }
        // A tolerance's setting is a number that reads back to the tolerance itself (it is
        // written as format_number writes a double: the shortest text that round-trips).
        CHECK(std::stod(study.rows[3].setting) == 1e-4);
        CHECK(std::stod(study.rows[4].setting) == 1e-2);
    }
    SUBCASE("no increments: adaptive rows only") {
        const ConvergeStudy study = run_converge(scene, small_options({}, {1e-3}));
        REQUIRE(study.rows.size() == 1);
        CHECK(study.rows[0].method == "adaptive");
    }
    SUBCASE("no settings at all: the reference alone") {
        const ConvergeStudy study = run_converge(scene, small_options({}, {}));
        CHECK(study.rows.empty());
        CHECK(study.reference_stiffness_N_per_mm > 0.0);
    }
}

TEST_CASE("a converge study of a normal load: every setting gives the reference's stiffness") {
    // Under a load along the bed normal (F_x = F_y = 0) no crossing moves in the plane, so the
    // string lengths and with them K_z stay what they were at the start: K_z u_z = F_z is linear.
    // Each increment of the paper's scheme then adds K_z^-1 dF with the same K_z, their sum is
    // K_z^-1 F, and the adaptive method's answer is the same solve: every stiffness equals the
    // reference but for rounding, and nothing slips.
    const ConvergeStudy study = run_converge(specimen(0.0), small_options({10, 400}, {1e-2, 1e-8}));
    REQUIRE(study.rows.size() == 4);
    REQUIRE(study.reference_stiffness_N_per_mm > 0.0);
    CHECK(study.reference_slipped == 0);
    for (const ConvergeRow& row : study.rows) {
        CAPTURE(row.method);
        CAPTURE(row.setting);
        CHECK(row.status == "ok");
        CHECK(std::abs(row.stiffness_N_per_mm / study.reference_stiffness_N_per_mm - 1.0) < 1e-12);
        CHECK(row.error < 1e-12);
        CHECK(row.slipped == 0);
        // A linear scene is one factorization of K_z, whatever the method (engine/solver/plan.hpp:
        // a scene with no in-plane load is not followed along its path).
        CHECK(row.factorizations == 1);
        // docs/model.md: a paper point with no in-plane motion is exact but for rounding and
        // reports zero.
        if (row.method == "paper") CHECK(row.error_estimate == 0.0);
    }
}

TEST_CASE("a converge study of an oblique load: errors against the reference fall where they must") {
    const Scene scene = specimen(30.0);
    const ConvergeStudy study = run_converge(scene, small_options({25, 400}, {1e-2, 1e-4, 1e-8}));
    REQUIRE(study.rows.size() == 5);
    for (const ConvergeRow& row : study.rows) REQUIRE(row.status == "ok");

    // The reference is the adaptive method at the reference tolerance (1e-11 by default), as
    // README.md describes it; simulate is deterministic, so the same solve gives the same bits.
    Scene reference = scene;
    reference.solver.method = Method::adaptive;
    reference.solver.tolerance = 1e-11;
    CHECK(study.reference_stiffness_N_per_mm == simulate(reference).stiffness_N_per_mm);

    for (const ConvergeRow& row : study.rows) {
        CAPTURE(row.method);
        CAPTURE(row.setting);
        // The error column is its definition in converge.hpp: |k - k_ref| / k_ref.
        CHECK(row.error == doctest::Approx(std::abs(row.stiffness_N_per_mm - study.reference_stiffness_N_per_mm) /
                                           study.reference_stiffness_N_per_mm)
                               .epsilon(1e-12));
        CHECK(row.cpu_ms > 0.0);
        // Each run's wall interval encloses its CPU interval (one thread, timed inside it), so
        // the median wall time is not below the median CPU time (up to the clocks' resolution).
        CHECK(row.wall_ms >= 0.99 * row.cpu_ms);
    }

    const ConvergeRow& paper_25 = study.rows[0];
    const ConvergeRow& paper_400 = study.rows[1];
    // Forward Euler lags the slides of the exact path, so it is not exact; it converges at first
    // order (tests/convergence/: 0.97 from 25 to 1600 increments), so 16 times the increments cut
    // the error by about 16; a factor of 4 leaves room for uneven steps.
    CHECK(paper_25.error > 0.0);
    CHECK(paper_400.error > 0.0);
    CHECK(paper_400.error < paper_25.error / 4.0);

    // A paper row times the scheme alone, but reports the error estimate a run of that point
    // reports, the one with the adaptive run behind it (converge.hpp, docs/running.md).
    Scene paper = scene;
    paper.solver.method = Method::paper;
    paper.solver.increments = 25;
    Plan scheme = plan_for(paper);
    scheme.reference_error = false;
    const Result full = simulate(paper), alone = simulate(paper, scheme);
    CHECK(paper_25.factorizations == alone.factorizations);
    CHECK(paper_25.factorizations < full.factorizations);
    CHECK(paper_25.error_estimate == full.stiffness_error);
    CHECK(paper_25.stiffness_N_per_mm == alone.stiffness_N_per_mm);

    // The adaptive method meets its tolerance: docs/model.md reports no true error above 0.80 of
    // its tolerance over 144,017 points (rectangles loaded at the centre at 0 to 60 degrees among
    // them). The reference's own error, below 1e-11, cannot take a row past its tolerance of 1e-8
    // or more.
    for (std::size_t k = 2; k < 5; ++k) {
        const ConvergeRow& row = study.rows[k];
        CAPTURE(row.setting);
        CHECK(row.error <= std::stod(row.setting));
    }
    // A tolerance a million times tighter costs more factorizations (the tolerance sets the cost).
    CHECK(study.rows[4].factorizations > study.rows[2].factorizations);
}

TEST_CASE("a converge study whose reference fails throws std::runtime_error naming the status") {
    SUBCASE("a load that slides a segment shut") {
        // tests/unit/engine/solver/test_plan.cpp: at 45 degrees the specimen's exact path collapses a
        // segment before 100 N, so the adaptive reference cannot reach full load.
        CHECK(contains(reference_failure(specimen(45.0)), to_string(Status::collapsed_segment)));
    }
    SUBCASE("a scene that breaks a constraint") {
        Scene scene = specimen(0.0);
        scene.mains.tension_N = -10.0;  // check_scene refuses a tension that is not positive
        REQUIRE_FALSE(check_scene(scene).empty());
        CHECK(contains(reference_failure(scene), to_string(Status::invalid_scene)));
    }
}

TEST_CASE("write_converge writes the documented table and an SVG plot, and replaces an earlier study's") {
    ConvergeStudy study;
    study.reference_stiffness_N_per_mm = 31.25;
    ConvergeRow a;
    a.method = "paper";
    a.setting = "25";
    a.status = "ok";
    a.stiffness_N_per_mm = 31.5;
    a.slipped = 3;
    a.error = 0.008;
    a.error_estimate = 0.0085;
    a.factorizations = 27;
    a.wall_ms = 1.5;
    a.cpu_ms = 1.25;
    ConvergeRow b = a;
    b.method = "adaptive";
    b.setting = "1e-06";
    b.stiffness_N_per_mm = 31.250001;
    b.error = 3.2e-8;
    b.error_estimate = 4e-8;
    b.factorizations = 12;
    ConvergeRow failed = b;
    failed.setting = "1e-02";
    failed.status = "not_converged";
    failed.stiffness_N_per_mm = Result::nan;  // a failed point reports no stiffness
    failed.error = Result::nan;
    study.rows = {a, b, failed};

    ScratchDir scratch;
    const fs::path dir = scratch / "runs" / "t-converge";  // made with its parents
    write_converge(study, "k <of> \"t\" & co", dir);

    const auto records = read_records(dir / "converge.csv");
    // The columns of docs/running.md and converge.hpp, in that order.
    const std::vector<std::string> header{"method", "setting", "status", "stiffness_N_per_mm", "slipped", "error",
                                          "error_estimate", "factorizations", "wall_ms", "cpu_ms"};
    REQUIRE(records.size() == 1 + study.rows.size());
    CHECK(records[0] == header);
    CHECK(starts_with(read_text(dir / "converge.csv"),
                      "method,setting,status,stiffness_N_per_mm,slipped,error,error_estimate,factorizations,"
                      "wall_ms,cpu_ms\n"));
    // Each cell reads back to the row's value (numbers are written shortest round-trip).
    for (std::size_t k = 0; k < study.rows.size(); ++k) {
        const ConvergeRow& row = study.rows[k];
        const auto& cells = records[k + 1];
        CAPTURE(k);
        REQUIRE(cells.size() == header.size());
        CHECK(cells[0] == row.method);
        CHECK(cells[1] == row.setting);
        CHECK(cells[2] == row.status);
        CHECK(std::stoi(cells[4]) == row.slipped);
        CHECK(std::stod(cells[6]) == row.error_estimate);
        CHECK(std::stoi(cells[7]) == row.factorizations);
        CHECK(std::stod(cells[8]) == row.wall_ms);
        CHECK(std::stod(cells[9]) == row.cpu_ms);
        if (row.status == "ok") {
            CHECK(std::stod(cells[3]) == row.stiffness_N_per_mm);
            CHECK(std::stod(cells[5]) == row.error);
        } else {
            // NaN is an empty cell (csv.hpp), as in points.csv.
            CHECK(cells[3].empty());
            CHECK(cells[5].empty());
        }
    }

    const std::string svg = read_text(dir / "work-precision.svg");
    CHECK((starts_with(svg, "<svg") || starts_with(svg, "<?xml")));
    CHECK(contains(svg, "</svg>"));
    // The title is text in an XML document: its markup characters are escaped.
    CHECK(contains(svg, "k &lt;of&gt; &quot;t&quot; &amp; co"));
    CHECK_FALSE(contains(svg, "<of>"));
    // Both files are written aside and renamed: nothing partial is left.
    for (const auto& entry : fs::directory_iterator(dir)) CHECK_FALSE(contains(entry.path().filename().string(), ".partial"));

    // A second study into the same folder replaces both files.
    study.rows = {b};
    write_converge(study, "second", dir);
    CHECK(read_records(dir / "converge.csv").size() == 2);
    CHECK(contains(read_text(dir / "work-precision.svg"), "second"));

    // A folder where the plot goes is refused before anything is written: the earlier study's
    // table is left as it was, not replaced beside a plot that could not be.
    const std::string table = read_text(dir / "converge.csv");
    fs::remove(dir / "work-precision.svg");
    fs::create_directories(dir / "work-precision.svg" / "x");
    study.rows = {a, b};
    CHECK_THROWS_WITH_AS(write_converge(study, "third", dir),
                         ((dir / "work-precision.svg").string() +
                          ": a folder, where the study writes a file; move it away or choose another --out")
                             .c_str(),
                         OutputPathUnusable);
    CHECK(read_text(dir / "converge.csv") == table);
    for (const auto& entry : fs::directory_iterator(dir)) CHECK_FALSE(contains(entry.path().filename().string(), ".partial"));

    // A folder that holds a run, finished or not, or a sweep's shards: the study would stand
    // among its results.
    for (const char* held : {"manifest.json", "points.csv", ".points.csv.partial", "shard-0-of-2/"}) {
        CAPTURE(held);
        const fs::path run = scratch / "run";
        fs::remove_all(run);
        fs::create_directories(run);
        const std::string name = held;
        if (name.ends_with("/"))
            fs::create_directories(run / name);
        else
            std::ofstream(run / name) << "{}";
        CHECK_THROWS_WITH_AS(write_converge(study, "fourth", run),
                             (run.string() + " holds a run (" + name.substr(0, name.find('/')) +
                              "): a study there would stand among its results; choose another --out")
                                 .c_str(),
                             OutputPathUnusable);
        CHECK_FALSE(fs::exists(run / "converge.csv"));
    }
}

TEST_CASE("the work-precision plot of a study with nothing to plot on log axes keeps its axes, all finite") {
    // Log axes cannot place an error of 0 (a normal load's, but for rounding) or a failed point:
    // log10(0) is -inf. Such rows are left out, and the plot still has its axes, with ticks at
    // powers of ten ("1e-3") and coordinates that are numbers, not "nan" or "inf".
    ConvergeStudy study;
    study.reference_stiffness_N_per_mm = 31.25;
    ConvergeRow exact;
    exact.method = "paper";
    exact.setting = "10";
    exact.status = "ok";
    exact.stiffness_N_per_mm = 31.25;
    exact.error = 0.0;
    exact.factorizations = 1;
    exact.wall_ms = 0.02;
    exact.cpu_ms = 0.02;
    ConvergeRow failed = exact;
    failed.method = "adaptive";
    failed.setting = "0.001";
    failed.status = "not_converged";
    failed.stiffness_N_per_mm = Result::nan;
    failed.error = Result::nan;
    study.rows = {exact, failed};
    ScratchDir dir;
    write_converge(study, "normal load", dir.path());
    const std::string svg = read_text(dir / "work-precision.svg");
    CHECK(starts_with(svg, "<svg"));
    CHECK(contains(svg, "</svg>"));
    CHECK(contains(svg, ">1e"));
    CHECK_FALSE(contains(svg, "nan"));
    CHECK_FALSE(contains(svg, "inf"));
    // An empty plot says why it is empty.
    CHECK(contains(svg, "no setting has a positive error: on this scene every one is exact (no in-plane motion) or failed"));
    CHECK(read_records(dir / "converge.csv").size() == 1 + study.rows.size());
}
