#include "run_fixture.hpp"
#include "sweeps/config/expand.hpp"
#include "sweeps/io/partial_file.hpp"
#include "sweeps/run/runner.hpp"

#include "engine/solver/simulate.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <optional>
#include <vector>

using namespace stringbed;
using namespace stringbed::sweeps;
using namespace stringbed::sweeps::test;

namespace fs = std::filesystem;

namespace {

RunSummary sweep_into(const Config& config, const fs::path& dir, unsigned jobs, bool resume = false)
{
    RunOptions options;
    options.out_dir = dir;
    options.jobs = jobs;
    options.resume = resume;
    return run_sweep(config, options);
}

void check_same_results(const fs::path& a, const fs::path& b)
{
    for (const char* name : {"points.csv", "field.csv", "curve.csv", "summary.csv"}) {
        CAPTURE(name);
        REQUIRE(fs::exists(a / name));
        REQUIRE(fs::exists(b / name));
        CHECK(without_timings(a / name) == without_timings(b / name));
    }
}

/// The first `rows` data rows of `text` (a CSV with a header and one record per line), then the
/// first `extra` bytes of the next line.
std::string cut(const std::string& text, std::size_t rows, std::size_t extra)
{
    std::size_t at = 0;
    for (std::size_t line = 0; line < rows + 1; ++line) {
        at = text.find('\n', at) + 1;
    }
    return text.substr(0, std::min(text.size(), at + extra));
}

/// Lines of a field/curve file through point `last`, then `extra` bytes of the next line.
std::string cut_after_point(const std::string& text, std::size_t last, std::size_t extra)
{
    std::size_t at = text.find('\n') + 1;
    while (at < text.size() && std::stoul(text.substr(at, text.find(',', at) - at)) <= last) {
        at = text.find('\n', at) + 1;
    }
    return text.substr(0, std::min(text.size(), at + extra));
}

void write(const fs::path& file, const std::string& text)
{
    std::ofstream(file, std::ios::binary) << text;
}

/// An uninterrupted run of a config and the text of its points, field and curve files.
struct WholeRun {
    explicit WholeRun(const Config& config)
    {
        sweep_into(config, dir.path(), 2);
        points = read_text(dir / "points.csv");
        field = read_text(dir / "field.csv");
        curve = read_text(dir / "curve.csv");
    }
    ScratchDir dir;
    std::string points, field, curve;
};

/// Resumes `config` in `dir` on one thread; `calls` counts the points it computes.
RunSummary resume_counting(const Config& config, const fs::path& dir, int& calls)
{
    RunOptions options;
    options.out_dir = dir;
    options.jobs = 1;
    options.resume = true;
    options.simulate = [&calls](const Scene& scene) { ++calls; return simulate(scene); };
    return run_sweep(config, options);
}

}  // namespace

TEST_CASE("a run stopped by the stop flag resumes to the uninterrupted result")
{
    const Config config = small_config();
    ScratchDir whole;
    sweep_into(config, whole.path(), 2);

    ScratchDir dir;
    std::atomic<bool> stop{false};
    std::atomic<int> calls{0};
    RunOptions options;
    options.out_dir = dir.path();
    options.jobs = 2;
    options.stop = &stop;
    options.simulate = [&](const Scene& scene) {
        if (++calls == 5) {
            stop = true;  // what the SIGINT handler does
        }
        return simulate(scene);
    };
    const RunSummary stopped = run_sweep(config, options);
    CHECK(stopped.interrupted);
    CHECK(stopped.points >= 5);
    CHECK(stopped.points < 18);
    CHECK_FALSE(fs::exists(dir / "points.csv"));
    CHECK_FALSE(fs::exists(dir / "manifest.json"));
    REQUIRE(fs::exists(partial_path(dir.path(), "points.csv")));
    // Every dispatched point was finished and written, in order.
    CHECK(read_records(partial_path(dir.path(), "points.csv")).size() == 1 + stopped.points);

    calls = 0;
    options.stop = nullptr;
    options.resume = true;
    const RunSummary resumed = run_sweep(config, options);
    CHECK_FALSE(resumed.interrupted);
    CHECK(resumed.resumed_points == stopped.points);
    CHECK(static_cast<std::size_t>(calls.load()) == 18 - stopped.points);
    CHECK(resumed.points == 18);
    CHECK(resumed.failures == 3);
    check_same_results(whole.path(), dir.path());
    CHECK(read_manifest(dir / "manifest.json").resumed_points == stopped.points);
}

TEST_CASE("resume from a truncated partial with a torn last line")
{
    const Config config = small_config();
    const WholeRun whole(config);
    const std::string &points = whole.points, &field = whole.field, &curve = whole.curve;

    // What a crash leaves: points.csv through point 7 and half of point 8's row; field and curve
    // (written before their point's row) through point 8, field also half a row of point 9.
    for (std::size_t torn_bytes : {0u, 1u, 17u, 60u}) {
        CAPTURE(torn_bytes);
        ScratchDir dir;
        write(partial_path(dir.path(), "points.csv"), cut(points, 8, torn_bytes));
        write(partial_path(dir.path(), "field.csv"), cut_after_point(field, 8, 11));
        write(partial_path(dir.path(), "curve.csv"), cut_after_point(curve, 8, 0));
        int calls = 0;
        const RunSummary resumed = resume_counting(config, dir.path(), calls);
        CHECK(resumed.resumed_points == 8);
        CHECK(calls == 10);
        check_same_results(whole.dir.path(), dir.path());
    }
}

TEST_CASE("resume computes again the kept points whose field or curve rows were lost")
{
    const Config config = small_config();
    const WholeRun whole(config);
    const std::string &points = whole.points, &field = whole.field, &curve = whole.curve;
    const auto records = read_records(whole.dir / "points.csv");
    const auto status = static_cast<std::size_t>(
        std::find(records.front().begin(), records.front().end(), "status") - records.front().begin());
    REQUIRE(status < records.front().size());
    // The row of the first ok point after `point` (every point asks for a field and a curve; a
    // failed one writes neither).
    auto first_ok_after = [&](long point) {
        for (std::size_t j = 0; j + 1 < records.size(); ++j)
            if (static_cast<long>(j) > point && records[j + 1][status] == "ok") return j;
        return records.size() - 1;
    };

    // points.csv through point 7; then field.csv lost, or cut after point 3 (at a line break,
    // as a file system may leave it), or in the middle of a point's rows; or curve.csv lost,
    // short of a row inside a point's rows or of the last point's last row.
    struct Loss {
        std::string what;
        std::optional<std::string> field, curve;
        std::size_t kept;
    };
    // A line break halfway through the field rows of the first ok point after point 3.
    const std::size_t cut_point = first_ok_after(3);
    const std::size_t begin = cut_after_point(field, cut_point - 1, 0).size();
    const std::size_t end = cut_after_point(field, cut_point, 0).size();
    REQUIRE(end > begin);
    const std::size_t halfway = field.find('\n', begin + (end - begin) / 2) + 1;
    REQUIRE(halfway < end);
    // The curve of the same point without one row from the middle of its rows (a gap in its
    // steps), and the curves through point 7 without their last row (the last point's curve
    // short of its full force, as a torn last line leaves it once cut off).
    const std::size_t curve_begin = cut_after_point(curve, cut_point - 1, 0).size();
    const std::size_t curve_end = cut_after_point(curve, cut_point, 0).size();
    const std::size_t curve_middle = curve.find('\n', curve_begin + (curve_end - curve_begin) / 2) + 1;
    REQUIRE(curve_middle < curve_end);
    const std::string curve_gap = curve.substr(0, curve_middle) +
                                  curve.substr(curve.find('\n', curve_middle) + 1);
    const std::string through_7 = cut_after_point(curve, 7, 0);
    const std::string curve_short = through_7.substr(0, through_7.rfind('\n', through_7.size() - 2) + 1);
    std::size_t last_ok = 0;  // the last ok point through point 7
    for (std::size_t j = 0; j <= 7; ++j)
        if (records[j + 1][status] == "ok") last_ok = j;
    const std::vector<Loss> losses{
        {"curve missing a row inside a point's rows", cut_after_point(field, 7, 0), cut_after_point(curve_gap, 7, 0),
         cut_point},
        {"curve cut before its last point's full force", cut_after_point(field, 7, 0), curve_short, last_ok},
        {"field lost", std::nullopt, cut_after_point(curve, 7, 0), first_ok_after(-1)},
        {"field cut after point 3", cut_after_point(field, 3, 0), cut_after_point(curve, 7, 0), first_ok_after(3)},
        {"field cut inside a point's rows", field.substr(0, halfway), cut_after_point(curve, 7, 0), cut_point},
        {"curve lost", cut_after_point(field, 7, 0), std::nullopt, first_ok_after(-1)},
    };
    for (const Loss& loss : losses) {
        CAPTURE(loss.what);
        ScratchDir dir;
        write(partial_path(dir.path(), "points.csv"), cut(points, 8, 0));
        if (loss.field) write(partial_path(dir.path(), "field.csv"), *loss.field);
        if (loss.curve) write(partial_path(dir.path(), "curve.csv"), *loss.curve);
        int calls = 0;
        const RunSummary resumed = resume_counting(config, dir.path(), calls);
        CHECK(resumed.resumed_points == std::min<std::size_t>(loss.kept, 8));
        CHECK(static_cast<std::size_t>(calls) == 18 - resumed.resumed_points);
        check_same_results(whole.dir.path(), dir.path());
    }
}

TEST_CASE("resume keeps only the rows that match the expansion")
{
    const Config config = small_config();
    ScratchDir whole;
    sweep_into(config, whole.path(), 2);
    const std::string points = read_text(whole / "points.csv");

    SUBCASE("a row whose parameter hash differs ends the kept prefix")
    {
        ScratchDir dir;
        std::string partial = cut(points, 10, 0);
        const Expansion expansion(config);
        const std::string hash = expansion.parameter_hash(4);
        partial.replace(partial.find(hash), hash.size(), "0000000000000000");
        write(partial_path(dir.path(), "points.csv"), partial);
        write(partial_path(dir.path(), "field.csv"), cut_after_point(read_text(whole / "field.csv"), 9, 0));
        write(partial_path(dir.path(), "curve.csv"), cut_after_point(read_text(whole / "curve.csv"), 9, 0));
        const RunSummary resumed = sweep_into(config, dir.path(), 2, true);
        CHECK(resumed.resumed_points == 4);
        CHECK(without_timings(dir / "points.csv") == without_timings(whole / "points.csv"));
    }
    SUBCASE("a partial of another config keeps nothing")
    {
        const Config other = small_config({"scene.friction.mu=0.3"});
        ScratchDir dir;
        write(partial_path(dir.path(), "points.csv"), cut(points, 10, 0));
        const RunSummary resumed = sweep_into(other, dir.path(), 2, true);
        CHECK(resumed.resumed_points == 0);
        ScratchDir fresh;
        sweep_into(other, fresh.path(), 2);
        check_same_results(fresh.path(), dir.path());
    }
    SUBCASE("a partial of a config that asked for a field and a curve, resumed by one that asks for neither")
    {
        const Config plain = small_config({"scene.output.field=false", "scene.output.curve=false"});
        ScratchDir fresh;
        sweep_into(plain, fresh.path(), 2);
        REQUIRE_FALSE(fs::exists(fresh / "field.csv"));
        ScratchDir dir;
        write(partial_path(dir.path(), "points.csv"), cut(points, 10, 0));
        write(partial_path(dir.path(), "field.csv"), cut_after_point(read_text(whole / "field.csv"), 9, 0));
        write(partial_path(dir.path(), "curve.csv"), cut_after_point(read_text(whole / "curve.csv"), 9, 0));
        const RunSummary resumed = sweep_into(plain, dir.path(), 2, true);
        CHECK(resumed.resumed_points == 0);
        CHECK_FALSE(fs::exists(dir / "field.csv"));
        CHECK_FALSE(fs::exists(dir / "curve.csv"));
        CHECK_FALSE(fs::exists(partial_path(dir.path(), "field.csv")));
        CHECK(without_timings(dir / "points.csv") == without_timings(fresh / "points.csv"));
    }
    SUBCASE("a header-only field beside kept points that ask for none is dropped")
    {
        const Config plain = small_config({"scene.output.field=false", "scene.output.curve=false"});
        ScratchDir fresh;
        sweep_into(plain, fresh.path(), 2);
        ScratchDir dir;
        write(partial_path(dir.path(), "points.csv"), cut(read_text(fresh / "points.csv"), 10, 0));
        write(partial_path(dir.path(), "field.csv"), cut(read_text(whole / "field.csv"), 0, 0));
        const RunSummary resumed = sweep_into(plain, dir.path(), 2, true);
        CHECK(resumed.resumed_points == 10);
        CHECK_FALSE(fs::exists(dir / "field.csv"));
        CHECK_FALSE(fs::exists(partial_path(dir.path(), "field.csv")));
        CHECK(without_timings(dir / "points.csv") == without_timings(fresh / "points.csv"));
    }
    SUBCASE("a header-only field beside kept points that asked for it is kept")
    {
        // Every point asks for a field and a curve and fails, so neither file has a row: the
        // uninterrupted run publishes both as their header. A resume with every point kept runs
        // nothing that could create them again.
        RunOptions options;
        options.jobs = 2;
        options.simulate = [](const Scene& scene) {
            Result result = simulate(scene);
            result.status = Status::singular;
            result.message = "pivot 3 is zero";
            return result;
        };
        ScratchDir failed;
        options.out_dir = failed.path();
        run_sweep(config, options);
        REQUIRE(read_records(failed / "field.csv").size() == 1);
        REQUIRE(read_records(failed / "curve.csv").size() == 1);
        ScratchDir dir;
        write(partial_path(dir.path(), "points.csv"), read_text(failed / "points.csv"));
        write(partial_path(dir.path(), "field.csv"), read_text(failed / "field.csv"));
        write(partial_path(dir.path(), "curve.csv"), read_text(failed / "curve.csv"));
        int calls = 0;
        options.out_dir = dir.path();
        options.resume = true;
        options.simulate = [&](const Scene& scene) { ++calls; return simulate(scene); };
        const RunSummary resumed = run_sweep(config, options);
        CHECK(resumed.resumed_points == 18);
        CHECK(calls == 0);
        check_same_results(failed.path(), dir.path());
    }
    SUBCASE("finished files without a manifest (a crash between the renames) are rescanned")
    {
        ScratchDir dir;
        fs::copy(whole / "points.csv", dir / "points.csv");
        fs::copy(whole / "field.csv", dir / "field.csv");
        fs::copy(whole / "curve.csv", dir / "curve.csv");
        const RunSummary resumed = sweep_into(config, dir.path(), 2, true);
        CHECK(resumed.resumed_points == 18);
        check_same_results(whole.path(), dir.path());
        CHECK(fs::exists(dir / "manifest.json"));
    }
    SUBCASE("resume into an empty directory is a fresh run")
    {
        ScratchDir dir;
        const RunSummary resumed = sweep_into(config, dir / "new", 2, true);
        CHECK(resumed.resumed_points == 0);
        check_same_results(whole.path(), dir / "new");
    }
}

TEST_CASE("a file under a result's name in a folder without a run is refused, with or without resume")
{
    const Config config = small_config();
    for (const char* name : {"field.csv", "curve.csv", "summary.csv"}) {
        for (const bool resume : {false, true}) {
            CAPTURE(name);
            CAPTURE(resume);
            ScratchDir dir;
            write(dir / name, "my own notes\n");
            try {
                sweep_into(config, dir.path(), 2, resume);
                FAIL("expected OutputExists");
            } catch (const OutputExists& error) {
                CHECK(std::string(error.what()).find(name) != std::string::npos);
            }
            CHECK(read_text(dir / name) == "my own notes\n");  // neither taken over nor removed
            CHECK_FALSE(fs::exists(dir / "points.csv"));
            CHECK_FALSE(fs::exists(partial_path(dir.path(), "points.csv")));
        }
    }
}

TEST_CASE("a converge study's folder is refused, with or without resume")
{
    const Config config = small_config();
    for (const bool resume : {false, true}) {
        CAPTURE(resume);
        ScratchDir dir;
        write(dir / "converge.csv", "method,setting\n");
        try {
            sweep_into(config, dir.path(), 2, resume);
            FAIL("expected OutputExists");
        } catch (const OutputExists& error) {
            CHECK(std::string(error.what()) == dir.path().string() + " holds a converge study (converge.csv); choose a new --out");
        }
        CHECK_FALSE(fs::exists(dir / "points.csv"));
        CHECK_FALSE(fs::exists(partial_path(dir.path(), "points.csv")));
    }
}

TEST_CASE("a loose result that is a symbolic link is refused by resume, and the folder left as it was")
{
    // A run that died between renaming points.csv and writing its manifest leaves loose files,
    // which --resume renames back to their partial names. A link under such a name is no file a
    // run wrote: it is refused before anything is renamed.
    const Config config = small_config();
    ScratchDir dir;
    sweep_into(config, dir.path(), 2);
    fs::remove(dir / "manifest.json");
    const fs::path outside = dir / "outside.csv";
    fs::rename(dir / "points.csv", outside);
    fs::create_symlink(outside, dir / "points.csv");
    const std::string before = read_text(outside);
    try {
        sweep_into(config, dir.path(), 2, true);
        FAIL("expected IoError");
    } catch (const IoError& error) {
        CHECK(std::string(error.what()).find("points.csv: is a symbolic link, not a file this tool wrote") !=
              std::string::npos);
    }
    CHECK(fs::is_symlink(dir / "points.csv"));
    CHECK_FALSE(fs::exists(fs::symlink_status(partial_path(dir.path(), "points.csv"))));
    CHECK(read_text(outside) == before);
}

TEST_CASE("a shard's folder resumes as that shard only")
{
    const Config config = small_config();
    ScratchDir dir;
    run_shard(config, dir.path(), 0, 3);
    const fs::path folder = dir / "shard-0-of-3";
    const std::string before = read_text(folder / "points.csv");
    // As a whole run: its third of the points would pass for the sweep.
    try {
        sweep_into(config, folder, 2, true);
        FAIL("expected OutputExists");
    } catch (const OutputExists& error) {
        CHECK(std::string(error.what()).find("holds shard 0/3 of a sweep, finished: merge it with the others (stringbed merge " +
                                             dir.path().string() + ")") != std::string::npos);
    }
    // An interrupted one too: it would run every point into the shard's folder.
    fs::rename(folder / "points.csv", partial_path(folder, "points.csv"));
    fs::remove(folder / "manifest.json");
    try {
        sweep_into(config, folder, 2, true);
        FAIL("expected OutputExists");
    } catch (const OutputExists& error) {
        CHECK(std::string(error.what()).find("--shard 0/3 --out " + dir.path().string()) != std::string::npos);
    }
    CHECK_THROWS_AS(sweep_into(config, folder / ".", 2, true), OutputExists);  // its name hidden
    fs::create_directory_symlink(folder, dir / "latest");
    CHECK_THROWS_AS(sweep_into(config, dir / "latest", 2, true), OutputExists);
    CHECK(read_text(partial_path(folder, "points.csv")) == before);
    // As the shard it is, it finishes.
    CHECK(run_shard(config, dir.path(), 0, 3, true).points == 6);
    CHECK(read_text(folder / "points.csv") == before);
    // A finished shard moved elsewhere is not the whole sweep either.
    ScratchDir moved;
    fs::rename(folder, moved / "renamed");
    try {
        sweep_into(config, moved / "renamed", 2, true);
        FAIL("expected OutputExists");
    } catch (const OutputExists& error) {
        CHECK(std::string(error.what()).find("holds shard 0/3 of a sweep, finished") != std::string::npos);
    }
    // A whole run that a folder of a shard's name holds is the whole run its manifest says.
    ScratchDir named;
    sweep_into(config, named / "shard-0-of-2", 2);
    CHECK(sweep_into(config, named / "shard-0-of-2", 2, true).already_complete);
}

TEST_CASE("a manifest that cannot be read makes the folder unusable, not unwritable")
{
    ScratchDir dir;
    write(dir / "manifest.json", "");
    try {
        sweep_into(small_config(), dir.path(), 2, true);
        FAIL("expected OutputExists");
    } catch (const OutputExists& error) {
        CHECK(std::string(error.what()).find("manifest.json:1:1: not a stringbed manifest") != std::string::npos);
    }
}
