#include "run_fixture.hpp"
#include "sweeps/run/manifest.hpp"
#include "sweeps/run/merge.hpp"
#include "sweeps/io/partial_file.hpp"
#include "sweeps/run/runner.hpp"
#include "sweeps/table/aggregate.hpp"
#include "sweeps/config/json_text.hpp"

#include <doctest/doctest.h>

using namespace stringbed;
using namespace stringbed::sweeps;
using namespace stringbed::sweeps::test;

namespace fs = std::filesystem;

namespace {

std::string merge_error(const fs::path& dir)
{
    try {
        (void)merge_shards(dir);
    } catch (const MergeError& error) {
        return error.what();
    }
    return "no error";
}

/// Runs both shards of `config` into `dir`, then sets `column` of data row `row` (1 = the first)
/// of shard `shard`'s points.csv to `value`.
void edit_shard_row(const Config& config, const fs::path& dir, std::size_t shard, std::size_t row,
                    const std::string& column, const std::string& value)
{
    run_shard(config, dir, 0, 2);
    run_shard(config, dir, 1, 2);
    const fs::path file = dir / Shard{shard, 2}.dir_name() / "points.csv";
    auto records = read_records(file);
    const auto at = static_cast<std::size_t>(std::find(records[0].begin(), records[0].end(), column) - records[0].begin());
    REQUIRE(at < records[0].size());
    records[row][at] = value;
    std::string text;
    for (const auto& r : records) {
        text += csv_row(r);
    }
    std::ofstream(file, std::ios::binary) << text;
}

/// Whether `dir` holds its shard folders and nothing else: no merged file, final or partial.
bool only_shards(const fs::path& dir)
{
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (!entry.is_directory() || entry.path().filename().string().rfind("shard-", 0) != 0) {
            return false;
        }
    }
    return true;
}

}  // namespace

TEST_CASE("shards merged equal one run, for several shard counts")
{
    const Config config = small_config();
    ScratchDir whole;
    {
        RunOptions options;
        options.out_dir = whole.path();
        options.jobs = 1;
        run_sweep(config, options);
    }
    for (std::size_t n : {1u, 3u, 20u}) {  // 20 shards: more shards than points
        CAPTURE(n);
        ScratchDir dir;
        for (std::size_t k = 0; k < n; ++k) {
            run_shard(config, dir.path(), k, n);
        }
        const fs::path shard0 = dir / Shard{0, n}.dir_name();
        REQUIRE(fs::exists(shard0 / "points.csv"));
        CHECK(read_manifest(shard0 / "manifest.json").shard->count == n);

        const MergeSummary summary = merge_shards(dir.path());
        CHECK(summary.points == 18);
        CHECK(summary.failures == 3);
        CHECK(summary.config.hash == config.hash);
        for (const char* name : {"points.csv", "field.csv", "curve.csv"}) {
            CAPTURE(name);
            CHECK(without_timings(dir / name) == without_timings(whole / name));
        }
        const Manifest manifest = read_manifest(dir / "manifest.json");
        CHECK(manifest.merged_shards == n);
        CHECK(manifest.points == 18);
        CHECK(manifest.plans == read_manifest(whole / "manifest.json").plans);
        // Merging again gives the same files.
        const std::string first = read_text(dir / "points.csv");
        (void)merge_shards(dir.path());
        CHECK(read_text(dir / "points.csv") == first);
    }
}

TEST_CASE("a merge over an earlier merge of another config leaves none of the earlier files")
{
    // The earlier merge: a field, a curve and a table; the new config asks for none of them.
    const Config before = small_config({"scene.output.field=true", "scene.output.curve=true",
        R"(tables=[{"name": "k", "value": "stiffness_N_per_mm", "rows": "scene.mains.tension_N"}])"});
    const Config after = small_config({"scene.output.field=false", "scene.output.curve=false"});
    ScratchDir dir;
    run_shard(before, dir.path(), 0, 2);
    run_shard(before, dir.path(), 1, 2);
    (void)merge_shards(dir.path());
    write_tables(before, dir / "points.csv", dir.path());
    REQUIRE(fs::exists(dir / "field.csv"));
    REQUIRE(fs::exists(dir / "k.csv"));
    // A manifest edited by hand to name a table by a path (here back into the folder, which
    // stands for any other): a name the schema refuses removes nothing.
    {
        nlohmann::json manifest = nlohmann::json::parse(read_text(dir / "manifest.json"));
        manifest["config"]["tables"].push_back({{"name", "../" + dir.path().filename().string() + "/outside"}});
        std::ofstream(dir / "manifest.json", std::ios::binary) << manifest.dump(2);
        std::ofstream(dir / "outside.csv", std::ios::binary) << "kept\n";
    }
    for (const char* shard : {"shard-0-of-2", "shard-1-of-2"}) fs::remove_all(dir / shard);
    run_shard(after, dir.path(), 0, 2);
    run_shard(after, dir.path(), 1, 2);
    (void)merge_shards(dir.path());
    for (const char* name : {"field.csv", "curve.csv", "k.csv", "summary.csv"}) {
        CAPTURE(name);
        CHECK_FALSE(fs::exists(dir / name));  // summary.csv comes back with write_tables
    }
    CHECK(read_text(dir / "outside.csv") == "kept\n");
    ScratchDir whole;
    RunOptions options;
    options.out_dir = whole.path();
    run_sweep(after, options);
    CHECK(without_timings(dir / "points.csv") == without_timings(whole / "points.csv"));
}

TEST_CASE("a manifest above the 16 MiB limit of a config reads back")
{
    // The manifest holds the whole checked config: a config near the limit makes one beyond it.
    Manifest written;
    written.config = nlohmann::json::object({{"name", "big"}, {"padding", std::string(17u << 20, 'x')}});
    written.config_name = "big";
    written.plans["z-linear"] = 3;
    ScratchDir dir;
    std::ofstream(dir / "manifest.json", std::ios::binary) << manifest_text(written);
    const Manifest read = read_manifest(dir / "manifest.json");
    CHECK(read.config == written.config);
    CHECK(read.plans == written.plans);
}

TEST_CASE("merge refuses incomplete or inconsistent shards and writes nothing")
{
    const Config config = small_config();

    SUBCASE("a missing shard")
    {
        ScratchDir dir;
        run_shard(config, dir.path(), 0, 3);
        run_shard(config, dir.path(), 2, 3);
        CHECK(merge_error(dir.path()).find("shard-1-of-3: missing") != std::string::npos);
        CHECK_FALSE(fs::exists(dir / "points.csv"));
    }
    SUBCASE("a folder named like a shard's that no run writes")
    {
        // A merge that skipped it could leave out the rows it holds.
        for (const char* stray : {"shard-2-of-2", "shard-01-of-2", "shard-x-of-2", "shard-1-of-2 (copy)"}) {
            CAPTURE(stray);
            ScratchDir dir;
            run_shard(config, dir.path(), 0, 2);
            run_shard(config, dir.path(), 1, 2);
            fs::create_directory(dir / stray);
            CHECK(merge_error(dir.path()) == (dir / stray).string() +
                                                 ": not a shard's folder (shard-K-of-N, K from 0 to N - 1); move "
                                                 "it out of " + dir.path().string() + " to merge the others");
            CHECK_FALSE(fs::exists(dir / "points.csv"));
        }
    }
    SUBCASE("a file under a name the merge writes, in a folder without a run or a merge")
    {
        for (const char* name : {"summary.csv", "field.csv"}) {
            CAPTURE(name);
            ScratchDir dir;
            run_shard(config, dir.path(), 0, 2);
            run_shard(config, dir.path(), 1, 2);
            std::ofstream(dir / name) << "my own notes\n";
            CHECK(merge_error(dir.path()) == (dir / name).string() +
                                                 ": the merge writes a file of this name, but the folder holds no run "
                                                 "or merge; move the file away or merge the shards in a folder of "
                                                 "their own");
            CHECK(read_text(dir / name) == "my own notes\n");
            CHECK_FALSE(fs::exists(dir / "points.csv"));
        }
    }
    SUBCASE("an unfinished shard")
    {
        ScratchDir dir;
        run_shard(config, dir.path(), 0, 2);
        run_shard(config, dir.path(), 1, 2);
        fs::remove(dir / "shard-1-of-2" / "manifest.json");
        CHECK(merge_error(dir.path()).find("not finished") != std::string::npos);
        CHECK_FALSE(fs::exists(dir / "points.csv"));
    }
    SUBCASE("a corrupt shard manifest: the file, line and column, the key, what was expected")
    {
        ScratchDir dir;
        run_shard(config, dir.path(), 0, 2);
        run_shard(config, dir.path(), 1, 2);
        const fs::path file = dir / "shard-1-of-2" / "manifest.json";
        const std::string text = read_text(file);
        const auto message_for = [&](const std::string& corrupt) {
            std::ofstream(file, std::ios::binary | std::ios::trunc) << corrupt;
            const std::string message = merge_error(dir.path());
            CHECK(message.find("[json.exception") == std::string::npos);
            CHECK(message.find('\n') == std::string::npos);
            CHECK(only_shards(dir.path()));
            return message;
        };
        const std::string prefix = file.string() + ":";
        CHECK(message_for("{\"tool\":\n") ==
              prefix + "2:1: not a stringbed manifest: invalid JSON: syntax error while parsing "
                       "value - unexpected end of input; expected '[', '{', or a literal");
        std::string threads = text;
        const std::size_t at = threads.find("\"threads\": ") + 11;
        threads.replace(at, threads.find(',', at) - at, "\"two\"");
        const TextPosition where = position_of(threads, at);
        CHECK(message_for(threads) == prefix + std::to_string(where.line) + ":" +
                                          std::to_string(where.column) +
                                          ": /threads: not a stringbed manifest: expected a count "
                                          "(0 or more), found string");
        std::string hash = text;
        hash.replace(hash.find("\"config_hash\""), 13, "\"config_hsh\"");
        CHECK(message_for(hash) == prefix + "1:1: /config_hash: not a stringbed manifest: missing");
        CHECK(message_for("[]") == prefix + "1:1: not a stringbed manifest: expected an object");
    }
    SUBCASE("rows of another run beside the shards, with no manifest: kept unless they are this sweep's")
    {
        ScratchDir dir;
        run_shard(config, dir.path(), 0, 2);
        run_shard(config, dir.path(), 1, 2);
        // An unsharded run of another config, its manifest gone (interrupted before the rename,
        // or removed): its points.csv, and the same rows as a partial file.
        ScratchDir other;
        {
            RunOptions options;
            options.out_dir = other.path();
            run_sweep(small_config({"scene.friction.mu=0.3"}), options);
        }
        const std::string foreign = read_text(other / "points.csv");
        for (const fs::path& file : {dir / "points.csv", partial_path(dir.path(), "points.csv")}) {
            CAPTURE(file);
            std::ofstream(file, std::ios::binary) << foreign;
            CHECK(merge_error(dir.path()) ==
                  file.string() + ": holds rows of another config, not this sweep's rows; move it away or "
                                  "merge the shards in a folder of their own");
            CHECK(read_text(file) == foreign);
            std::ofstream(file, std::ios::binary) << "a,b\n";
            CHECK(merge_error(dir.path()).find(": holds another header, not this sweep's rows") != std::string::npos);
            fs::remove(file);
        }
        // This sweep's rows, cut short (a merge or a run of this config that did not finish): replaced.
        ScratchDir whole;
        {
            RunOptions options;
            options.out_dir = whole.path();
            run_sweep(config, options);
        }
        const std::string mine = read_text(whole / "points.csv");
        // This sweep's first row but not its last (another count of the same axes): kept.
        std::string other_end = mine;
        const std::size_t last_row = other_end.rfind('\n', other_end.size() - 2) + 1;
        const std::size_t hash_at = other_end.find(',', last_row) + 1;
        other_end.replace(hash_at, 16, "0000000000000000");
        std::ofstream(dir / "points.csv", std::ios::binary) << other_end;
        CHECK(merge_error(dir.path()).find("points.csv: holds rows of another config") != std::string::npos);
        // A row beyond the sweep's points.
        std::ofstream(dir / "points.csv", std::ios::binary) << mine << "18" << mine.substr(mine.find('\n') + 2);
        CHECK(merge_error(dir.path()).find("points.csv: holds rows of another sweep (line 20)") != std::string::npos);
        fs::remove(dir / "points.csv");
        // This sweep's rows, torn in the middle of a row: replaced.
        std::ofstream(partial_path(dir.path(), "points.csv"), std::ios::binary) << mine.substr(0, mine.size() / 2);
        CHECK(merge_error(dir.path()) == "no error");
        CHECK(without_timings(dir / "points.csv") == without_timings(whole / "points.csv"));
    }
    SUBCASE("shards of two configs")
    {
        ScratchDir dir;
        run_shard(config, dir.path(), 0, 2);
        run_shard(small_config({"scene.friction.mu=0.3"}), dir.path(), 1, 2);
        CHECK(merge_error(dir.path()).find("another config") != std::string::npos);
    }
    SUBCASE("shard folders of two shard counts")
    {
        ScratchDir dir;
        run_shard(config, dir.path(), 0, 2);
        run_shard(config, dir.path(), 0, 3);
        CHECK(merge_error(dir.path()).find("different counts") != std::string::npos);
    }
    SUBCASE("a row lost from a shard")
    {
        // With a field and a curve, which are merged before points.csv is checked.
        const Config with_files = small_config({"scene.output.field=true", "scene.output.curve=true"});
        ScratchDir dir;
        run_shard(with_files, dir.path(), 0, 2);
        run_shard(with_files, dir.path(), 1, 2);
        const fs::path file = dir / "shard-1-of-2" / "points.csv";
        std::string text = read_text(file);
        const std::size_t second = text.find('\n', text.find('\n') + 1) + 1;
        text.erase(second, text.find('\n', second) + 1 - second);  // drops point 3
        std::ofstream(file, std::ios::binary) << text;
        CHECK(merge_error(dir.path()).find("expected point 3, found 5") != std::string::npos);
        CHECK(only_shards(dir.path()));
    }
    SUBCASE("a row with a wrong parameter hash")
    {
        ScratchDir dir;
        edit_shard_row(config, dir.path(), 0, 2, "parameter_hash", "0123456789abcdef");
        CHECK(merge_error(dir.path()).find("point 2 has parameter_hash 0123456789abcdef") != std::string::npos);
        CHECK(only_shards(dir.path()));
    }
    SUBCASE("a row with a status no run writes")
    {
        ScratchDir dir;
        edit_shard_row(config, dir.path(), 1, 1, "status", "bad");  // point 1: the shard's first row
        CHECK(merge_error(dir.path()).find("points.csv:2: point 1 has status \"bad\", not one a run writes") !=
              std::string::npos);
        CHECK(only_shards(dir.path()));
    }
    SUBCASE("no shards at all")
    {
        ScratchDir dir;
        CHECK(merge_error(dir.path()).find("no shard-K-of-N folders") != std::string::npos);
    }
    SUBCASE("a finished shard's field.csv lost, or its curve.csv cut, since")
    {
        // Every point of the config asks for a field and a curve; point 1 (shard 1's first) is ok.
        ScratchDir dir;
        run_shard(config, dir.path(), 0, 2);
        run_shard(config, dir.path(), 1, 2);
        REQUIRE(read_records(dir / "shard-1-of-2" / "points.csv")[1][0] == "1");
        const fs::path field = dir / "shard-1-of-2" / "field.csv";
        const std::string text = read_text(field);
        fs::remove(field);
        CHECK(merge_error(dir.path()).find("shard-1-of-2/field.csv: point 1 has 0 rows, its scene asks for one per "
                                           "crossing (64)") != std::string::npos);
        CHECK(only_shards(dir.path()));
        // Cut after a line break inside point 1's rows.
        std::ofstream(field, std::ios::binary) << text.substr(0, text.find('\n', text.size() / 8) + 1);
        CHECK(merge_error(dir.path()).find("field.csv: point 1 has ") != std::string::npos);
        std::ofstream(field, std::ios::binary) << text;
        const fs::path curve = dir / "shard-0-of-2" / "curve.csv";
        const std::string curve_text = read_text(curve);
        std::ofstream(curve, std::ios::binary) << curve_text.substr(0, curve_text.find('\n') + 1);  // the header
        CHECK(merge_error(dir.path()).find("shard-0-of-2/curve.csv: point 0 has 0 rows, its scene asks for its whole "
                                           "load curve (steps from 0 without a gap, the last at its full force, 40 N)") !=
              std::string::npos);
        // Point 0's curve without one row from the middle of its rows: a gap in its steps.
        const std::size_t first = curve_text.find('\n') + 1;
        std::size_t middle = first;
        for (int k = 0; k < 3; ++k) middle = curve_text.find('\n', middle) + 1;
        REQUIRE(curve_text.compare(middle, 2, "0,") == 0);
        std::ofstream(curve, std::ios::binary) << curve_text.substr(0, middle) +
                                                      curve_text.substr(curve_text.find('\n', middle) + 1);
        CHECK(merge_error(dir.path()).find("shard-0-of-2/curve.csv: point 0 has ") != std::string::npos);
        // The shard's last point without its last row: short of its full force.
        std::ofstream(curve, std::ios::binary) << curve_text.substr(0, curve_text.rfind('\n', curve_text.size() - 2) + 1);
        CHECK(merge_error(dir.path()).find("its whole load curve") != std::string::npos);
        std::ofstream(curve, std::ios::binary) << curve_text;
        CHECK(merge_error(dir.path()) == "no error");
    }
}

TEST_CASE("a shard writes into its own folder and resumes there")
{
    const Config config = small_config();
    ScratchDir dir;
    run_shard(config, dir.path(), 1, 2);
    CHECK(fs::exists(dir / "shard-1-of-2" / "points.csv"));
    CHECK_FALSE(fs::exists(dir / "points.csv"));
    const auto records = read_records(dir / "shard-1-of-2" / "points.csv");
    REQUIRE(records.size() == 1 + 9);
    for (std::size_t j = 0; j < 9; ++j) {
        CHECK(records[j + 1][0] == std::to_string(2 * j + 1));
    }
    CHECK_THROWS_AS(run_shard(config, dir.path(), 1, 2), OutputExists);
}

TEST_CASE("a shard is refused at once in a folder that holds a finished unsharded run, not in a merged one")
{
    // merge refuses such a folder ("holds an unsharded run's results"): the shards' work would be
    // lost, so the shard is refused before it starts, and its folder is not created.
    const Config config = small_config();
    ScratchDir dir;
    {
        RunOptions options;
        options.out_dir = dir.path();
        run_sweep(config, options);
    }
    try {
        run_shard(config, dir.path(), 0, 2);
        FAIL("the shard ran");
    } catch (const OutputExists& e) {
        CHECK(std::string(e.what()) ==
              dir.path().string() + " holds an unsharded run's results; write the shards to a folder of their own");
    }
    CHECK_FALSE(fs::exists(dir / "shard-0-of-2"));
    // With --resume, as a Slurm array task runs, and into a shard's own folder: refused too.
    RunOptions resumed;
    resumed.out_dir = dir.path();
    resumed.resume = true;
    resumed.shard = Shard{1, 2};
    CHECK_THROWS_AS(run_sweep(config, resumed), OutputExists);
    ScratchDir shards;
    run_shard(config, shards.path(), 0, 2);
    try {
        run_shard(config, shards / "shard-0-of-2", 1, 2);
        FAIL("the shard ran inside a shard's folder");
    } catch (const OutputExists& e) {
        CHECK(std::string(e.what()) == (shards / "shard-0-of-2").string() +
                                           " is a shard's folder; write the shards to a folder of their own");
    }

    // Shards moved by hand into such folders: merge refuses them too, in the same words.
    ScratchDir moved;
    run_shard(config, moved.path(), 0, 2);
    run_shard(config, moved.path(), 1, 2);
    for (const char* shard : {"shard-0-of-2", "shard-1-of-2"}) fs::rename(moved / shard, dir / shard);
    CHECK(merge_error(dir.path()) ==
          dir.path().string() + ": holds an unsharded run's results; merge the shards in a folder of their own");
    fs::copy(dir / "shard-0-of-2", shards / "shard-0-of-2" / "shard-0-of-2", fs::copy_options::recursive);
    fs::copy(dir / "shard-1-of-2", shards / "shard-0-of-2" / "shard-1-of-2", fs::copy_options::recursive);
    CHECK(merge_error(shards / "shard-0-of-2") ==
          (shards / "shard-0-of-2").string() + ": is a shard's folder; merge the shards in a folder of their own");

    // A folder that holds a merge of the shards takes them again (a task run a second time).
    ScratchDir merged;
    run_shard(config, merged.path(), 0, 2);
    run_shard(config, merged.path(), 1, 2);
    (void)merge_shards(merged.path());
    fs::remove_all(merged / "shard-1-of-2");
    CHECK_NOTHROW(run_shard(config, merged.path(), 1, 2));
}
