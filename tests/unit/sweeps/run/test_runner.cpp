#include "run_fixture.hpp"
#include "sweeps/config/expand.hpp"
#include "sweeps/io/partial_file.hpp"
#include "sweeps/run/merge.hpp"
#include "sweeps/run/runner.hpp"
#include "sweeps/table/aggregate.hpp"

#include "engine/solver/simulate.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

using namespace stringbed;
using namespace stringbed::sweeps;
using namespace stringbed::sweeps::test;
namespace fs = std::filesystem;

namespace {

RunSummary run_into(const Config& config, const std::filesystem::path& dir, unsigned jobs)
{
    RunOptions options;
    options.out_dir = dir;
    options.jobs = jobs;
    return run_sweep(config, options);
}

}  // namespace

TEST_CASE("rows come in point order and match the engine run point by point")
{
    const Config config = small_config();
    const Expansion expansion(config);
    ScratchDir dir;
    const RunSummary summary = run_into(config, dir.path(), 3);
    CHECK(summary.points == 18);
    CHECK_FALSE(summary.interrupted);

    const auto records = read_records(dir / "points.csv");
    REQUIRE(records.size() == 19);
    const auto& header = records.front();
    CHECK(header == points_header(expansion.paths()));
    const auto column = [&](const char* name) {
        return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    std::size_t failures = 0;
    for (std::size_t i = 0; i < 18; ++i) {
        const auto& row = records[i + 1];
        REQUIRE(row.size() == header.size());
        CHECK(row[0] == std::to_string(i));
        CHECK(row[1] == expansion.parameter_hash(i));
        // The reference: the engine called directly on the point's scene.
        const Result direct = simulate(to_scene(expansion.scene(i)));
        CHECK(row[column("status")] == to_string(direct.status));
        if (direct.status == Status::ok) {
            CHECK(std::stod(row[column("stiffness_N_per_mm")]) == direct.stiffness_N_per_mm);
            CHECK(std::stod(row[column("deflection_mm")]) == direct.deflection_mm);
            CHECK(std::stoi(row[column("crossings")]) == 64);
        } else {
            ++failures;
            CHECK(row[column("stiffness_N_per_mm")].empty());
            CHECK_FALSE(row[column("message")].empty());
        }
    }
    // Only the oblique 5000 N load (one point per tension) slides a crossing past the end of a
    // segment; a normal load is linear and slides nothing.
    CHECK(failures == 3);
    CHECK(summary.failures == failures);

    // manifest.json says the same.
    const Manifest manifest = read_manifest(dir / "manifest.json");
    CHECK(manifest.points == 18);
    CHECK(manifest.failures == failures);
    CHECK(manifest.config_hash == config.hash);
    CHECK(manifest.config == config.document);
    CHECK(manifest.threads == 3);
    CHECK_FALSE(manifest.shard.has_value());
    std::size_t planned = 0;
    for (const auto& [plan, count] : manifest.plans) {
        planned += count;
    }
    CHECK(planned == 18);
    CHECK(manifest.started_utc.size() == 20);
    CHECK(manifest.started_utc.back() == 'Z');
    CHECK_FALSE(std::filesystem::exists(partial_path(dir.path(), "points.csv")));
}

TEST_CASE("one thread and four threads write the same bytes, timings aside")
{
    const Config config = small_config();
    ScratchDir one;
    ScratchDir four;
    run_into(config, one.path(), 1);
    run_into(config, four.path(), 4);
    for (const char* name : {"points.csv", "field.csv", "curve.csv"}) {
        CAPTURE(name);
        REQUIRE(std::filesystem::exists(one / name));
        CHECK(without_timings(one / name) == without_timings(four / name));
    }
    // field.csv and curve.csv have no timing column: identical bytes outright.
    CHECK(read_text(one / "field.csv") == read_text(four / "field.csv"));
    // 15 ok points of 64 crossings each; failed points write no field.
    CHECK(read_records(one / "field.csv").size() == 1 + 15 * 64);
}

TEST_CASE("an exception or a failed status in one point is one row, not a failed sweep")
{
    const Config config = small_config();
    ScratchDir dir;
    RunOptions options;
    options.out_dir = dir.path();
    options.jobs = 2;
    options.simulate = [](const Scene& scene) {
        if (scene.mains.tension_N == 200.0 && scene.load.force_N == 40.0) {
            throw std::runtime_error("solver blew up, \"badly\"");
        }
        Result result = simulate(scene);
        if (scene.mains.tension_N == 250.0 && scene.load.force_N == 80.0) {
            result.status = Status::singular;
            result.message = "pivot 3 is zero";
        }
        return result;
    };
    const RunSummary summary = run_sweep(config, options);
    const auto records = read_records(dir / "points.csv");
    REQUIRE(records.size() == 19);
    // Point index: tension (3) x angle (2) x force (3), force fastest.
    const auto& thrown = records[1 + 6 + 0];
    CHECK(thrown[2] == "200");
    CHECK(thrown[5] == "error");
    CHECK(thrown[6] == "solver blew up, \"badly\"");
    CHECK(thrown[7].empty());
    const auto& singular = records[1 + 13];
    CHECK(singular[5] == "singular");
    CHECK(singular[6] == "pivot 3 is zero");
    CHECK(singular[7].empty());
    // Two injected of each kind (one per angle) and the three collapsing 5000 N loads.
    CHECK(summary.failures == 2 + 2 + 3);
}

TEST_CASE("an existing result is refused without --resume")
{
    const Config config = small_config();
    ScratchDir dir;
    run_into(config, dir.path(), 2);
    const std::string before = read_text(dir / "points.csv");
    try {
        run_into(config, dir.path(), 2);
        FAIL("expected OutputExists");
    } catch (const OutputExists& error) {
        CHECK(std::string(error.what()).find("finished run") != std::string::npos);
    }
    CHECK(read_text(dir / "points.csv") == before);

    // A partial file is refused too, with the hint to resume.
    ScratchDir partial;
    { PartialFile f = PartialFile::create(partial.path(), "points.csv"); f.append("point\n"); }
    try {
        run_into(config, partial.path(), 2);
        FAIL("expected OutputExists");
    } catch (const OutputExists& error) {
        CHECK(std::string(error.what()).find("--resume") != std::string::npos);
    }
    // ... but one that a process holds is a run being written, not an interrupted one: busy.
    {
        PartialFile held = PartialFile::reopen(partial.path(), "points.csv", 6);
        CHECK_THROWS_AS(run_into(config, partial.path(), 2), OutputBusy);
    }

    // Resuming a finished run of the same config does nothing; of another config, refuses.
    RunOptions options;
    options.out_dir = dir.path();
    options.resume = true;
    const RunSummary again = run_sweep(config, options);
    CHECK(again.already_complete);
    CHECK(again.points == 18);
    CHECK_THROWS_AS(run_sweep(small_config({"scene.friction.mu=0.3"}), options), OutputExists);
}

TEST_CASE("--replace removes the earlier run's files, finished or not, and runs afresh")
{
    // The earlier run: a table, field and curve files, and a file of the user's beside them.
    const Config earlier = small_config(
        {R"(tables=[{"name": "by_tension", "value": "stiffness_N_per_mm", "rows": "scene.mains.tension_N"}])"});
    // The new one writes no field, curve or table of that name.
    const Config config = small_config({"scene.output.field=false", "scene.output.curve=false"});
    ScratchDir fresh;
    run_into(config, fresh.path(), 2);

    const auto replace_into_config = [&](const Config& with, const fs::path& dir) {
        RunOptions options;
        options.out_dir = dir;
        options.jobs = 2;
        options.replace = true;
        return run_sweep(with, options);
    };
    const auto replace_into = [&](const fs::path& dir) { return replace_into_config(config, dir); };
    for (const bool finished : {true, false}) {
        CAPTURE(finished);
        ScratchDir dir;
        run_into(earlier, dir.path(), 2);
        REQUIRE(fs::exists(dir / "by_tension.csv"));
        REQUIRE(fs::exists(dir / "field.csv"));
        if (!finished) {  // stopped before its manifest (so before its summary and tables), its
                          // points put back as a partial file
            fs::remove(dir / "manifest.json");
            fs::remove(dir / "summary.csv");
            fs::remove(dir / "by_tension.csv");
            fs::rename(dir / "points.csv", partial_path(dir.path(), "points.csv"));
        }
        std::ofstream(dir / "notes.txt") << "mine\n";
        const RunSummary summary = replace_into(dir.path());
        CHECK(summary.resumed_points == 0);
        for (const char* name : {"points.csv", "summary.csv"}) {
            CAPTURE(name);
            CHECK(without_timings(dir / name) == without_timings(fresh / name));
        }
        for (const char* name : {"field.csv", "curve.csv", "by_tension.csv"}) CHECK_FALSE(fs::exists(dir / name));
        CHECK(read_text(dir / "notes.txt") == "mine\n");
        for (const auto& entry : fs::directory_iterator(dir.path()))
            CHECK_FALSE(entry.path().filename().string().ends_with(".partial"));
    }

    // A folder without a run: nothing is removed, and a file under a result's name is refused
    // as without --replace.
    ScratchDir other;
    std::ofstream(other / "summary.csv") << "mine\n";
    CHECK_THROWS_AS(replace_into(other.path()), OutputExists);
    CHECK(read_text(other / "summary.csv") == "mine\n");

    // Refused with nothing removed: a folder a process is writing (a run holds its points
    // partial file, a merge its field one first), a link or a folder under a result's name, a
    // converge study's folder.
    const auto refused_whole = [&](const std::string& why, auto&& prepare, auto&& check_error) {
        CAPTURE(why);
        ScratchDir dir;
        run_into(earlier, dir.path(), 2);
        const auto extra = prepare(dir.path());
        const std::string points = read_text(dir / "points.csv");
        check_error([&] { replace_into(dir.path()); });
        CHECK(fs::exists(dir / "manifest.json"));
        CHECK(fs::exists(fs::symlink_status(dir / "by_tension.csv")));
        CHECK(fs::exists(dir / "field.csv"));
        CHECK(read_text(dir / "points.csv") == points);
        return extra;
    };
    for (const char* held : {"points.csv", "field.csv", "summary.csv", "by_tension.csv"}) {
        refused_whole(
            std::string("busy: ") + held,
            [&](const fs::path& dir) { return std::make_shared<PartialFile>(PartialFile::create(dir, held)); },
            [](auto&& replace) { CHECK_THROWS_AS(replace(), OutputBusy); });
    }
    refused_whole(
        "a link under a table's name",
        [](const fs::path& dir) {
            fs::rename(dir / "by_tension.csv", dir / "elsewhere.csv");
            fs::create_symlink("elsewhere.csv", dir / "by_tension.csv");
            return 0;
        },
        [](auto&& replace) {
            CHECK_THROWS_WITH_AS(replace(), doctest::Contains("by_tension.csv: a symbolic link, which no run writes"),
                                 OutputExists);
        });
    refused_whole(
        "another --replace clearing it (the manifest locked)",
        [](const fs::path& dir) {
            auto locks = std::make_shared<PartialLocks>(PartialLocks::take(dir, {}));
            REQUIRE(locks->lock_file(dir / "manifest.json"));
            return locks;
        },
        [](auto&& replace) { CHECK_THROWS_AS(replace(), OutputBusy); });
    refused_whole(
        "a link at a partial file's name",
        [](const fs::path& dir) {
            fs::create_symlink("elsewhere.csv", partial_path(dir, "field.csv"));
            return 0;
        },
        [](auto&& replace) {
            CHECK_THROWS_WITH_AS(replace(), doctest::Contains(".field.csv.partial: a symbolic link, which no run writes"),
                                 OutputExists);
        });
    refused_whole(
        "a folder at a partial file's name",
        [](const fs::path& dir) {
            fs::create_directories(partial_path(dir, "curve.csv"));
            return 0;
        },
        [](auto&& replace) {
            CHECK_THROWS_WITH_AS(replace(), doctest::Contains(".curve.csv.partial: not a file"), OutputExists);
        });
    refused_whole(
        "a folder under the set-aside manifest's name",
        [](const fs::path& dir) {
            fs::create_directories(partial_path(dir, "manifest.json") / "x");
            return 0;
        },
        [](auto&& replace) {
            CHECK_THROWS_WITH_AS(replace(), doctest::Contains(".manifest.json.partial: not a file"), OutputExists);
        });
    refused_whole(
        "a converge study",
        [](const fs::path& dir) {
            std::ofstream(dir / "converge.csv") << "method\n";
            return 0;
        },
        [](auto&& replace) { CHECK_THROWS_WITH_AS(replace(), doctest::Contains("converge study"), OutputExists); });

    // A file under a table name this config declares but the earlier run did not: someone
    // else's, refused with nothing removed.
    {
        ScratchDir dir;
        run_into(config, dir.path(), 2);
        std::ofstream(dir / "by_tension.csv") << "mine\n";
        CHECK_THROWS_WITH_AS(replace_into_config(earlier, dir.path()),
                             doctest::Contains("by_tension.csv: the run writes a file of this name, but the earlier run did not"),
                             OutputExists);
        CHECK(fs::exists(dir / "manifest.json"));
        CHECK(read_text(dir / "by_tension.csv") == "mine\n");
    }

    // An interrupted run wrote no summary or table (they come after its manifest): a table's
    // file there is someone else's, even when the set-aside manifest cannot be read.
    for (const bool unreadable : {false, true}) {
        CAPTURE(unreadable);
        ScratchDir dir;
        run_into(earlier, dir.path(), 2);
        fs::remove(dir / "manifest.json");
        fs::remove(dir / "summary.csv");
        fs::rename(dir / "points.csv", partial_path(dir.path(), "points.csv"));
        if (unreadable) std::ofstream(partial_path(dir.path(), "manifest.json")) << "{\"tool\":";
        std::ofstream(dir / "by_tension.csv") << "mine\n";
        CHECK_THROWS_WITH_AS(replace_into_config(earlier, dir.path()),
                             doctest::Contains("by_tension.csv: the run writes a file of this name, but the earlier run did not"),
                             OutputExists);
        CHECK(read_text(dir / "by_tension.csv") == "mine\n");
        CHECK(fs::exists(partial_path(dir.path(), "points.csv")));
    }
    // A finished run's summary and table partial files (left by one stopped while it wrote
    // them) go with it.
    {
        ScratchDir dir;
        run_into(earlier, dir.path(), 2);
        std::ofstream(partial_path(dir.path(), "by_tension.csv")) << "half";
        replace_into(dir.path());
        CHECK_FALSE(fs::exists(partial_path(dir.path(), "by_tension.csv")));
    }

    // Shard folders without a merge yet: a whole run (replacing or not) would stand beside them.
    {
        ScratchDir dir;
        run_shard(earlier, dir.path(), 0, 2);
        run_shard(earlier, dir.path(), 1, 2);
        for (const bool replace : {false, true}) {
            CAPTURE(replace);
            RunOptions options;
            options.out_dir = dir.path();
            options.replace = replace;
            CHECK_THROWS_WITH_AS(run_sweep(config, options),
                                 doctest::Contains("holds the folders of a sharded run (shard-"), OutputExists);
            CHECK_FALSE(fs::exists(dir / "points.csv"));
        }
        (void)merge_shards(dir.path());  // the folder is still the shards' to merge
    }

    // A shard's folder replaced without --shard, or a merge by a whole run beside its shard
    // folders: refused, as a run or a merge would refuse what it left.
    ScratchDir sharded;
    run_shard(earlier, sharded.path(), 0, 2);
    run_shard(earlier, sharded.path(), 1, 2);
    const std::string shard_points = read_text(sharded / "shard-1-of-2" / "points.csv");
    CHECK_THROWS_WITH_AS(replace_into(sharded / "shard-1-of-2"),
                         doctest::Contains("is the folder of shard 1/2; replace it with --shard 1/2 --out"),
                         OutputExists);
    CHECK(read_text(sharded / "shard-1-of-2" / "points.csv") == shard_points);
    (void)merge_shards(sharded.path());
    CHECK_THROWS_WITH_AS(replace_into(sharded.path()),
                         doctest::Contains("holds the folders of a sharded run (shard-"), OutputExists);
    CHECK(fs::exists(sharded / "manifest.json"));
    // ... a merge stopped before its manifest too.
    fs::rename(sharded / "manifest.json", partial_path(sharded.path(), "manifest.json"));
    CHECK_THROWS_WITH_AS(replace_into(sharded.path()),
                         doctest::Contains("holds the folders of a sharded run (shard-"), OutputExists);
    CHECK(fs::exists(sharded / "points.csv"));

    // A --replace stopped midway (its manifest set aside as the partial one, some files gone) is
    // taken up by the next: the earlier run's table goes too, though this config has none.
    ScratchDir stopped;
    run_into(earlier, stopped.path(), 2);
    fs::rename(stopped / "manifest.json", partial_path(stopped.path(), "manifest.json"));
    fs::remove(stopped / "field.csv");
    replace_into(stopped.path());
    CHECK(without_timings(stopped / "points.csv") == without_timings(fresh / "points.csv"));
    CHECK_FALSE(fs::exists(stopped / "by_tension.csv"));
    CHECK_FALSE(fs::exists(partial_path(stopped.path(), "manifest.json")));
}

TEST_CASE("an output directory that cannot be created is an IoError and writes nothing")
{
    const Config config = small_config();
    ScratchDir dir;
    { std::ofstream(dir / "file") << "x"; }
    CHECK_THROWS_AS(run_into(config, dir / "file" / "out", 1), IoError);
}

TEST_CASE("a fresh run removes leftover field and curve partial files, and writes through no link")
{
    // Field and curve partial files without a points one belong to no run that can be continued
    // (their points file is gone): a fresh run, here one that writes neither, leaves none behind.
    const Config config = small_config({"scene.output.field=false", "scene.output.curve=false"});
    ScratchDir dir;
    { std::ofstream(partial_path(dir.path(), "field.csv")) << "point\n"; }
    { std::ofstream(partial_path(dir.path(), "curve.csv")) << "point\n"; }
    run_into(config, dir.path(), 2);
    CHECK(fs::exists(dir / "points.csv"));
    CHECK_FALSE(fs::exists(partial_path(dir.path(), "field.csv")));
    CHECK_FALSE(fs::exists(partial_path(dir.path(), "curve.csv")));
    // One that a process holds, as a merge holds its field partial file before it makes its
    // points one, is not removed: the run is refused as busy.
    ScratchDir busy;
    {
        PartialFile held = PartialFile::create(busy.path(), "field.csv");
        CHECK_THROWS_AS(run_into(config, busy.path(), 2), OutputBusy);
        CHECK(fs::exists(partial_path(busy.path(), "field.csv")));
    }
    // A partial file that is a symbolic link (to nothing, or to a file outside the folder) is not
    // written through.
    ScratchDir linked;
    const fs::path outside = linked / "outside.csv";
    fs::create_symlink(outside, partial_path(linked.path(), "points.csv"));
    try {
        run_into(config, linked.path(), 2);
        FAIL("expected IoError");
    } catch (const IoError& error) {
        CHECK(std::string(error.what()).find(".points.csv.partial: is a symbolic link, not a file this tool wrote") !=
              std::string::npos);
    }
    CHECK_FALSE(fs::exists(outside));
}

TEST_CASE("points run concurrently, at most --jobs at a time")
{
    const Config config = small_config();
    std::atomic<int> in_flight{0};
    std::atomic<int> most{0};
    ScratchDir dir;
    RunOptions options;
    options.out_dir = dir.path();
    options.jobs = 3;
    options.simulate = [&](const Scene& scene) {
        const int now = ++in_flight;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {
        }
        // Waits, needing no core, until a second point is running too (or 1 s has passed): a
        // runner that runs points one at a time never gets there, one that runs them together
        // does however busy the machine is.
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
        while (most.load() < 2 && std::chrono::steady_clock::now() < until) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        --in_flight;
        return simulate(scene);
    };
    const RunSummary summary = run_sweep(config, options);
    CHECK(summary.threads == 3);
    CHECK(most.load() >= 2);
    CHECK(most.load() <= 3);
}

TEST_CASE("a whole run writes the tables write_tables makes from its points.csv")
{
    const Config config = small_config(
        {R"(tables=[{"name": "by_tension", "value": "stiffness_N_per_mm", "rows": "scene.mains.tension_N",
                     "columns": "scene.load.force_N", "reduce": "mean"},
                    {"name": "slipped", "value": "slipped", "rows": "scene.load.angle_deg", "reduce": "max"}])"});
    REQUIRE(config.tables.size() == 2);
    ScratchDir dir;
    const RunSummary summary = run_into(config, dir.path(), 2);
    CHECK(summary.tables_error.empty());
    ScratchDir again;
    write_tables(config, dir / "points.csv", again.path());
    for (const char* name : {"by_tension.csv", "slipped.csv", "summary.csv"}) {
        CAPTURE(name);
        REQUIRE(std::filesystem::exists(dir / name));
        CHECK(read_text(dir / name) == read_text(again / name));
    }
    // One row per tension, one column per force; the collapsed 5000 N points have no mean.
    CHECK(read_records(dir / "by_tension.csv").size() == 4);
    CHECK(read_records(dir / "by_tension.csv")[0].size() == 4);
}

TEST_CASE("a table that cannot take a row stops the tables, not the run")
{
    // "plan" is text: its mean is refused at the first ok row, line 2 of points.csv. A config
    // cannot ask for this table (load_config refuses a text column's mean), so it is made here.
    Config config = small_config();
    config.tables.push_back(TableSpec{"plans", "plan", "scene.mains.tension_N", "", "mean"});
    ScratchDir dir;
    const RunSummary summary = run_into(config, dir.path(), 2);
    CHECK_MESSAGE(summary.tables_error.find("points.csv:2: table \"plans\"") != std::string::npos,
                  summary.tables_error);
    CHECK(summary.points == 18);
    CHECK(read_records(dir / "points.csv").size() == 19);
    CHECK(std::filesystem::exists(dir / "manifest.json"));
    CHECK_FALSE(std::filesystem::exists(dir / "plans.csv"));
    CHECK_FALSE(std::filesystem::exists(dir / "summary.csv"));
}

TEST_CASE("a shard writes no tables: they come from the merged points.csv")
{
    const Config config = small_config();
    ScratchDir dir;
    RunOptions options;
    options.out_dir = dir.path();
    options.shard = Shard{0, 2};
    const RunSummary summary = run_sweep(config, options);
    CHECK(std::filesystem::exists(summary.dir / "points.csv"));
    CHECK_FALSE(std::filesystem::exists(summary.dir / "summary.csv"));
}
