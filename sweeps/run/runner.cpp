#include "runner.hpp"

#include "engine/solver/simulate.hpp"
#include "../io/partial_file.hpp"
#include "prefix_scan.hpp"
#include "../table/aggregate.hpp"
#include "../io/csv.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <atomic>
#include <exception>
#include <utility>

// ThreadSanitizer cannot see the ordering that an uninstrumented libtbb makes between the thread
// that starts the pipeline and the workers that run its parallel filter: state the two edges
// (docs/reliability.md, "ThreadSanitizer and oneTBB").
#if defined(__SANITIZE_THREAD__)
#define STRINGBED_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define STRINGBED_TSAN 1
#endif
#endif
#if defined(STRINGBED_TSAN)
extern "C" void __tsan_acquire(void* address);
extern "C" void __tsan_release(void* address);
#endif

namespace stringbed::sweeps {
namespace {

// The synchronisation addresses: at namespace scope, so that a worker reaches them without
// reading a lambda's captures (which the starting thread wrote).
char pipeline_start = 0;
char pipeline_end = 0;

void happens_before([[maybe_unused]] void* sync)
{
#if defined(STRINGBED_TSAN)
    __tsan_release(sync);
#endif
}

void happens_after([[maybe_unused]] void* sync)
{
#if defined(STRINGBED_TSAN)
    __tsan_acquire(sync);
#endif
}

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* points_name = "points.csv";
constexpr const char* field_name = "field.csv";
constexpr const char* curve_name = "curve.csv";
constexpr const char* manifest_name = "manifest.json";

double elapsed_ms(Clock::time_point since)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

std::string diagnostics_text(const ConfigError& error)
{
    std::string text;
    for (const Diagnostic& d : error.diagnostics()) {
        if (!text.empty()) {
            text += "; ";
        }
        text += d.pointer.empty() ? d.message : d.pointer + ": " + d.message;
    }
    return text.empty() ? std::string(error.what()) : text;
}

std::size_t column_of(const std::vector<std::string>& header, std::string_view name)
{
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

/// A finished directory whose points.csv was renamed but whose manifest was not written (the
/// process died in between): put the files back under their partial names so resume rescans them.
void reopen_unfinished(const fs::path& dir)
{
    // A symbolic link is no file this tool wrote (its partial files are never links): refuse it
    // before anything is renamed, so that the folder is left as it was.
    for (const char* name : {points_name, field_name, curve_name}) {
        std::error_code error;
        if (fs::is_symlink(fs::symlink_status(dir / name, error))) {
            throw IoError((dir / name).string() + ": is a symbolic link, not a file this tool wrote; remove it");
        }
    }
    for (const char* name : {points_name, field_name, curve_name}) {
        if (fs::exists(dir / name) && !fs::exists(partial_path(dir, name))) {
            std::error_code error;
            fs::rename(dir / name, partial_path(dir, name), error);
            if (error) {
                throw IoError((dir / name).string() + ": cannot reopen for --resume: " + error.message());
            }
        }
    }
}

/// The folder `dir` names, resolved whatever --out says of it ("x/.", a symbolic link), and the
/// folder that holds it: as written where --out names the folder itself ("sx/shard-0-of-3" gives
/// "sx"), else resolved.
struct FolderNames {
    fs::path itself, parent;
};
FolderNames folder_names(const fs::path& dir)
{
    std::error_code error;
    fs::path itself = fs::weakly_canonical(fs::absolute(dir), error);
    if (error) itself = fs::absolute(dir).lexically_normal();
    itself = (itself / "").parent_path();  // without a trailing separator
    const fs::path written = (dir / "").parent_path();
    fs::path parent = written.filename() == itself.filename()
                          ? (written.has_parent_path() ? written.parent_path() : fs::path("."))
                          : itself.parent_path();
    return {std::move(itself), std::move(parent)};
}

/// A whole run of `config` (not a shard's) into `dir` beside what it must not stand beside: a
/// converge study (converge.csv), or the folders of a sharded run, whose merge would then refuse
/// the folder. `shard` set: a shard's run, which only the study refuses.
void refuse_beside_other_results(const fs::path& dir, const std::optional<Shard>& shard)
{
    if (fs::exists(dir / "converge.csv")) {
        throw OutputExists(dir.string() + " holds a converge study (converge.csv); choose a new --out");
    }
    if (shard || !fs::is_directory(dir)) {
        return;
    }
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (Shard named; entry.is_directory() && parse_shard_dir_name(entry.path().filename().string(), named)) {
            throw OutputExists(dir.string() + " holds the folders of a sharded run (" +
                               entry.path().filename().string() + "): merge them (stringbed merge " + dir.string() +
                               ") or choose a new --out");
        }
    }
}

/// Refuses a folder whose finished run (its `manifest`) is of another shard, or of a shard where
/// `shard` is the whole sweep (or the other way round), than the one about to run there.
void refuse_other_run(const fs::path& dir, const Manifest& manifest, const std::optional<Shard>& shard)
{
    if (manifest.shard == shard) {
        return;
    }
    const auto run_of = [](const std::optional<Shard>& s) { return s ? "shard " + s->spec() : "the whole sweep"; };
    throw OutputExists(dir.string() + " holds a finished run of " + run_of(manifest.shard) + ", not of " +
                       run_of(shard) + "; choose a new --out");
}

/// --replace: removes the run in `dir`, finished or stopped before it finished, so that a fresh
/// one starts there. Only what a run writes, and only regular files (a link or a folder under one
/// of those names, or their partial names, is refused): the files its manifest names (without
/// one, points.csv, field.csv and curve.csv: the summary and the tables come after the manifest)
/// and their partial files. The manifest is first renamed to its partial name, so that
/// the folder no longer looks finished, and removed last: a removal stopped midway is taken up
/// by the next --replace from it. Everything is checked first, and the partial files and the
/// manifest are locked while the files go: a folder a process is writing (or another --replace
/// is clearing) is refused as busy with nothing removed. So is one that --replace would turn
/// into what a run or a merge refuses: a shard's folder replaced by a whole run, a whole run
/// beside shard folders (a merge's, finished or not), a converge study's folder, or a file
/// under a name this config writes that the earlier run did not. A folder without a run is
/// left alone.
void remove_earlier_run(const fs::path& dir, const Config& config, const std::optional<Shard>& shard)
{
    const auto present = [](const fs::path& file) { return fs::exists(fs::symlink_status(file)); };
    const fs::path manifest_file = dir / manifest_name;
    const fs::path taken_up = partial_path(dir, manifest_name);  // a --replace stopped midway
    const bool finished = present(manifest_file);
    const bool replacing = !finished && present(taken_up);
    if (!finished && !replacing && !present(partial_path(dir, points_name)) && !present(dir / points_name)) {
        return;
    }
    if (Shard named; !shard && parse_shard_dir_name(folder_names(dir).itself.filename().string(), named)) {
        throw OutputExists(dir.string() + " is the folder of shard " + named.spec() + "; replace it with --shard " +
                           named.spec() + " --out " + folder_names(dir).parent.string() + " --replace");
    }
    refuse_beside_other_results(dir, shard);  // as the run would after the removal: refused before it
    // Every name removed below must be a regular file or absent; the manifest is locked before it
    // is read, so that a second --replace waits for none of this one's work.
    const auto check_regular = [](const fs::path& file) {
        const fs::file_status status = fs::symlink_status(file);
        if (fs::exists(status) && !fs::is_regular_file(status)) {
            throw OutputExists(file.string() + ": " + (fs::is_symlink(status) ? "a symbolic link" : "not a file") +
                               ", which no run writes: --replace removes only a run's files; move it away");
        }
    };
    for (const fs::path& file : {manifest_file, taken_up}) check_regular(file);
    for (const char* name : {points_name, field_name, curve_name}) check_regular(partial_path(dir, name));
    PartialLocks locks = PartialLocks::take(dir, {points_name, field_name, curve_name});
    if ((finished || replacing) && !locks.lock_file(finished ? manifest_file : taken_up)) {
        // Gone since it was seen: another --replace has set it aside or removed it.
        throw OutputBusy(dir.string() + ": another stringbed process is clearing this directory");
    }

    const std::vector<std::string> writes = result_files(config, shard.has_value());
    std::vector<std::string> names{field_name, curve_name};
    if (finished) {
        Manifest manifest;
        try {
            manifest = read_manifest(manifest_file);
        } catch (const std::runtime_error& error) {
            throw OutputExists(std::string(error.what()) +
                               "; --replace removes only the files a manifest names: remove the run by hand or "
                               "choose a new --out");
        }
        refuse_other_run(dir, manifest, shard);
        names = result_files(manifest);
    } else if (replacing) {
        try {
            names = result_files(read_manifest(taken_up));
        } catch (const std::runtime_error&) {
            // A run stopped while it wrote its manifest: no summary or table yet.
        }
    }
    // A file under a name this run writes but the earlier one did not is someone else's.
    for (const std::string& name : writes) {
        if (std::find(names.begin(), names.end(), name) == names.end() && present(dir / name)) {
            throw OutputExists((dir / name).string() +
                               ": the run writes a file of this name, but the earlier run did not; move the file "
                               "away or choose a new --out");
        }
    }
    names.push_back(points_name);
    for (const std::string& name : names) {
        check_regular(dir / name);
        check_regular(partial_path(dir, name));
    }
    // The summary's and the tables' partial files too (a finished run writes them after its
    // manifest): a run still at them is busy.
    std::vector<std::string> rest;
    for (const std::string& name : names)
        if (name != points_name && name != field_name && name != curve_name) rest.push_back(name);
    PartialLocks table_locks = PartialLocks::take(dir, rest);
    const auto remove = [](const fs::path& file) {
        std::error_code error;
        if (!fs::remove(file, error) && error) {
            throw IoError(file.string() + ": cannot remove the earlier run's file (--replace): " + error.message());
        }
    };
    if (finished) {
        std::error_code error;
        fs::rename(manifest_file, taken_up, error);  // the locked file, now under its partial name
        if (error) {
            throw IoError(manifest_file.string() + ": cannot set aside the earlier run's manifest (--replace): " +
                          error.message());
        }
    }
    for (const std::string& name : names) remove(dir / name);
    locks.remove_all();
    table_locks.remove_all();
    remove(taken_up);
}

/// Whether one of the shard's first `kept` points asks for a field (or, with `field` false, a
/// curve): a point whose scene builds, with output.field (output.curve) set.
bool kept_point_requests(const Expansion& expansion, const Shard& shard, std::size_t kept, bool field)
{
    Expansion::Point point;
    const char* key = field ? "field" : "curve";
    for (std::size_t row = 0; row < kept; ++row) {
        expansion.point_into(shard.point(row), point);
        // The checked document has every default: a point that does not ask needs no scene.
        const auto output = point.scene.find("output");
        if (output != point.scene.end() && output->is_object() && output->contains(key) &&
            (*output)[key] == false) {
            continue;
        }
        try {
            const Scene scene = to_scene(point.scene);
            if (field ? scene.output.field : scene.output.curve) {
                return true;
            }
        } catch (const ConfigError&) {
            // an invalid scene asks for nothing
        }
    }
    return false;
}

/// How many of the leading `points` (the rows --resume would keep, in order) have all of their
/// field and curve rows in the partial files. A point writes them when it is ok and its scene
/// asks (missing_rows says how many). An uninterrupted run leaves them all
/// (they are written before their point's row); a partial file lost or cut short does not, and
/// the points from the first without its rows on are computed again.
struct KeptRow {
    std::size_t point;
    bool ok;
    std::size_t crossings;
};
std::size_t rows_with_outputs(const fs::path& dir, const Expansion& expansion, const Shard& shard,
                              const std::vector<KeptRow>& points)
{
    if (points.empty()) {
        return 0;
    }
    const std::size_t last = points.back().point;
    // Each point's rows in a partial file, over its prefix through the last kept point.
    auto for_each_row = [&](const char* name, const std::vector<std::string>& header, auto&& take) {
        if (!fs::exists(partial_path(dir, name))) {
            return;
        }
        std::size_t previous = 0;
        (void)scan_prefix(partial_path(dir, name), header, [&](const std::vector<std::string>& row) {
            std::size_t point = 0;
            if (row.size() != header.size() || !parse_index(row[0], point) || point > last || point < previous ||
                !shard.owns(point)) {
                return false;
            }
            previous = point;
            take(point, row);
            return true;
        });
    };
    std::map<std::size_t, std::size_t> field;
    std::map<std::size_t, CurveTally> curve;
    for_each_row(field_name, header_of(field_columns),
                 [&](std::size_t point, const std::vector<std::string>&) { ++field[point]; });
    for_each_row(curve_name, header_of(curve_columns),
                 [&](std::size_t point, const std::vector<std::string>& row) { curve[point].add(row); });
    Expansion::Point scene;
    for (std::size_t j = 0; j < points.size(); ++j) {
        if (!points[j].ok) {
            continue;  // a failed point writes neither
        }
        expansion.point_into(points[j].point, scene);  // an ok point's scene was built
        const auto rows = field.find(points[j].point);
        const auto tally = curve.find(points[j].point);
        const bool curve_whole = tally != curve.end() && tally->second.whole(scene.load_force_N());
        if (missing_rows(scene.asks_for("field"), scene.asks_for("curve"), points[j].crossings,
                         rows == field.end() ? 0 : rows->second, curve_whole) != MissingRows::none) {
            return j;
        }
    }
    return points.size();
}

/// A lazily created output file (field.csv, curve.csv): created with its header by the first
/// point that asks for it.
struct LazyFile {
    fs::path dir;
    const char* name = nullptr;
    std::vector<std::string> header;
    PartialFile file;

    void append(std::string_view rows)
    {
        if (!file.is_open()) {
            file = PartialFile::create(dir, name);
            file.append(csv_row(header));
        }
        if (!rows.empty()) {
            file.append(rows);
        }
    }
};

/// Rows waiting to be appended to their files: written together once `limit` bytes have gathered
/// or `interval` has passed, and when the run stops, field and curve rows first, so that a row
/// of points.csv never reaches its file before the rows it promises. One write a few dozen rows
/// instead of one a row; a killed run loses the rows still waiting, which --resume computes again.
struct PendingRows {
    static constexpr std::size_t limit = 32 * 1024;
    static constexpr auto interval = std::chrono::milliseconds(200);
    std::string points;
    std::string field;
    std::string curve;
    bool field_requested = false;
    bool curve_requested = false;
    Clock::time_point last = Clock::now();

    [[nodiscard]] bool due() const
    {
        return points.size() + field.size() + curve.size() >= limit || Clock::now() - last >= interval;
    }

    void flush(PartialFile& points_file, LazyFile& field_file, LazyFile& curve_file)
    {
        if (field_requested) {
            field_file.append(field);
        }
        if (curve_requested) {
            curve_file.append(curve);
        }
        if (!points.empty()) {
            points_file.append(points);
        }
        points.clear();
        field.clear();
        curve.clear();
        field_requested = false;
        curve_requested = false;
        last = Clock::now();
    }
};

/// A point's rows as text, made by the worker that ran the point, so that the in-order stage
/// only appends bytes.
struct PointRows {
    std::vector<std::string> fields;  ///< its cells of points.csv, for the tables
    std::string points;  ///< its row of points.csv
    std::string field;   ///< its rows of field.csv (none for a failed point)
    std::string curve;
    bool field_requested = false;
    bool curve_requested = false;
    double wall_ms = 0.0;
};

/// Fills `rows` with the record's text, reusing the strings' storage: a slot's buffers grow to
/// the longest rows they have held and are not freed until the sweep ends, whichever worker
/// fills them next.
void format_rows(const PointRecord& record, PointRows& rows)
{
    const std::vector<std::string> fields = points_fields(record);
    rows.fields.resize(fields.size());
    for (std::size_t k = 0; k < fields.size(); ++k) {
        rows.fields[k].assign(fields[k]);
    }
    rows.points.clear();
    append_csv_row(rows.points, fields);
    rows.field_requested = record.field_requested;
    rows.curve_requested = record.curve_requested;
    rows.field.clear();
    rows.curve.clear();
    if (record.field_requested) {
        rows.field.assign(field_rows(record));
    }
    if (record.curve_requested) {
        rows.curve.assign(curve_rows(record));
    }
    rows.wall_ms = record.wall_ms;
}

/// Consecutive points of the shard on their way through the pipeline, its rows [first, first +
/// size), and the slot their rows are made in. A block shares out the pipeline's own work (a
/// task, two serial stages, the hand-over of the rows between cores) among its points.
struct InFlight {
    std::size_t first = 0;
    std::size_t size = 0;
    std::size_t slot = 0;
};

/// The most points a block holds, and the work it aims at: a block of cheap points takes about
/// this long, a point that takes longer goes alone.
constexpr std::size_t max_block = 32;
constexpr double block_ms = 1.0;

class Progress {
public:
    Progress(bool enabled, std::size_t done, std::size_t total)
        : m_enabled(enabled), m_start_done(done), m_total(total)
    {
    }

    void update(std::size_t done)
    {
        if (!m_enabled) {
            return;
        }
        const auto now = Clock::now();
        if (done != m_total && now - m_last < std::chrono::milliseconds(200)) {
            return;
        }
        m_last = now;
        const double seconds = std::chrono::duration<double>(now - m_start).count();
        const double rate = seconds > 0 ? static_cast<double>(done - m_start_done) / seconds : 0.0;
        const double eta = rate > 0 ? static_cast<double>(m_total - done) / rate : 0.0;
        std::fprintf(stderr, "\r%zu/%zu points  %.1f points/s  ETA %02d:%02d:%02d\033[K", done,
                     m_total, rate, static_cast<int>(eta / 3600), static_cast<int>(eta / 60) % 60,
                     static_cast<int>(eta) % 60);
        m_shown = true;
    }

    void finish()
    {
        if (m_shown) {
            std::fputc('\n', stderr);
        }
    }

private:
    bool m_enabled;
    std::size_t m_start_done;
    std::size_t m_total;
    Clock::time_point m_start = Clock::now();
    Clock::time_point m_last{};
    bool m_shown = false;
};

}  // namespace

PointRecord evaluate_point(const Expansion& expansion, std::size_t index, const SimulateFunction& simulate)
{
    PointRecord record;
    record.index = index;
    const auto start = Clock::now();
    try {
        thread_local Expansion::Point point;  // reused: see Expansion::point_into
        expansion.point_into(index, point);
        record.parameter_hash = point.parameter_hash;
        record.values = point.values;
        Scene scene;
        try {
            scene = to_scene(point.scene);
        } catch (const ConfigError& error) {
            record.status = "invalid_scene";
            record.message = diagnostics_text(error);
            record.wall_ms = elapsed_ms(start);
            return record;
        }
        record.scene = scene_figures(scene);
        record.field_requested = scene.output.field;
        record.curve_requested = scene.output.curve;
        record.result = simulate ? simulate(scene) : stringbed::simulate(scene);
        record.status = to_string(record.result.status);
        record.message = record.result.message;
    } catch (const std::exception& error) {
        record.status = "error";
        record.message = error.what();
    } catch (...) {
        record.status = "error";
        record.message = "unknown exception";
    }
    record.wall_ms = elapsed_ms(start);
    return record;
}

RunSummary run_sweep(const Config& config, const RunOptions& options)
{
    const Expansion expansion(config);
    const Shard shard = options.shard.value_or(Shard{});
    const std::size_t total = expansion.size();
    const std::size_t count = shard.size(total);

    RunSummary summary;
    summary.dir = options.shard ? options.out_dir / options.shard->dir_name() : options.out_dir;
    const fs::path& dir = summary.dir;

    // A shard's folder goes inside --out, where merge will look for it: refused at once when --out
    // holds a finished run that is not sharded, whose folder merge refuses (only after every
    // shard's work). An interrupted one cannot be told from an interrupted merge: merge judges it.
    if (options.shard && fs::exists(options.out_dir / manifest_name)) {
        std::optional<std::string> refused;  // why merge would refuse --out
        try {
            refused = unmergeable(read_manifest(options.out_dir / manifest_name));
        } catch (const std::runtime_error& e) {
            refused = "holds a manifest.json merge cannot read (" + std::string(e.what()) + ")";
        }
        if (refused)
            throw OutputExists(options.out_dir.string() + " " + *refused + "; write the shards to a folder of their own");
    }

    if (options.replace) {
        if (options.resume) throw std::invalid_argument("--replace and --resume: choose one");
        remove_earlier_run(dir, config, options.shard);
    }
    // What the directory already holds decides whether we may write there.
    const bool finished = fs::exists(dir / manifest_name);
    const bool partial = fs::exists(partial_path(dir, points_name));
    const bool loose = fs::exists(dir / points_name);
    if (!options.resume && (finished || partial || loose)) {
        // A partial file a process holds is a run being written, not an interrupted one: busy.
        if (partial) (void)PartialLocks::take(dir, {points_name});
        throw OutputExists(dir.string() +
                           (finished ? " already holds a finished run; choose a new --out, or run again with "
                                       "--replace to remove it"
                                     : " holds an interrupted run; continue it with --resume, remove it with "
                                       "--replace, or choose a new --out"));
    }
    // A shard's folder is continued as that shard (into --out, where merge looks for it): as a
    // whole run it would keep a shard's rows for the sweep's or finish with a third of them.
    // A finished run is judged by its manifest (below), which says whether it is a shard's.
    if (Shard named; !options.shard && !finished && (partial || loose)) {
        const FolderNames names = folder_names(dir);
        if (parse_shard_dir_name(names.itself.filename().string(), named)) {
            throw OutputExists(dir.string() + " is the folder of shard " + named.spec() + "; continue it with --shard " +
                               named.spec() + " --out " + names.parent.string());
        }
    }
    // Without a run there, a file under a name the run writes is someone else's: the run would
    // overwrite it, or leave it beside its results as if it were one of them.
    if (!finished && !partial && !loose) {
        refuse_beside_other_results(dir, options.shard);
        for (const std::string& name : result_files(config, options.shard.has_value())) {
            if (fs::exists(dir / name)) {
                throw OutputExists((dir / name).string() +
                                   ": the run writes a file of this name, but the folder holds no run; move the "
                                   "file away or choose a new --out");
            }
        }
    }
    if (options.resume && finished) {
        Manifest manifest;
        try {
            manifest = read_manifest(dir / manifest_name);
        } catch (const std::runtime_error& error) {
            throw OutputExists(std::string(error.what()) + "; choose a new --out");
        }
        if (manifest.shard && !options.shard) {
            throw OutputExists(dir.string() + " holds shard " + manifest.shard->spec() +
                               " of a sweep, finished: merge it with the others (stringbed merge " +
                               folder_names(dir).parent.string() + "), or choose a new --out");
        }
        refuse_other_run(dir, manifest, options.shard);
        if (manifest.config_hash != config.hash) {
            throw OutputExists(dir.string() + " holds a finished run of another config (hash " +
                               manifest.config_hash + ", this config " + config.hash +
                               "); choose a new --out");
        }
        summary.points = manifest.points;
        summary.failures = manifest.failures;
        summary.resumed_points = manifest.points;
        summary.threads = manifest.threads;
        summary.plans = manifest.plans;
        summary.already_complete = true;
        return summary;
    }

    const std::vector<std::string> header = points_header(expansion.paths());
    const std::size_t status_column = column_of(header, "status");
    const std::size_t plan_column = column_of(header, "plan");

    // A whole run builds its tables from the rows as they are appended (a shard's come from the
    // merged file). A table that cannot take a row stops only the tables, not the run.
    std::optional<TableBuilder> tables;
    if (!options.shard) {
        tables.emplace(config.tables, header, (dir / points_name).string());
    }
    long table_line = 1;  // the last line of points.csv the tables have seen
    // What the summary and the tables take from each row of points.csv, kept or new.
    auto account = [&](const std::vector<std::string>& fields) {
        summary.failures += fields[status_column] == "ok" ? 0 : 1;
        ++summary.plans[fields[plan_column]];
        if (!tables) {
            return;
        }
        try {
            tables->add(fields, ++table_line);
        } catch (const std::exception& error) {
            summary.tables_error = error.what();
            tables.reset();
        }
    };

    create_output_directory(dir);
    if (options.resume && (partial || loose)) {
        reopen_unfinished(dir);
    } else {
        // No run to continue: a field or curve partial file there is a leftover (of a run whose
        // points file is gone), no result, and would stay beside this run's results. One that a
        // process holds (a merge, before its points file) is refused as busy.
        for (const char* name : {field_name, curve_name}) remove_leftover_partial(dir, name);
    }

    PartialFile points;
    LazyFile field{dir, field_name, header_of(field_columns), {}};
    LazyFile curve{dir, curve_name, header_of(curve_columns), {}};
    std::size_t next_row = 0;  // the shard's next row to dispatch

    if (options.resume && fs::exists(partial_path(dir, points_name))) {
        // The rows that are exactly what this config writes there, each the next point of the
        // run; kept as far as the field and curve rows of their points are all there too.
        const std::size_t crossings_column = column_of(header, "crossings");
        std::vector<KeptRow> matching;
        auto matches = [&](const std::vector<std::string>& row, std::size_t kept) {
            std::size_t point = 0;
            return kept < count && row.size() == header.size() && parse_index(row[0], point) &&
                   point == shard.point(kept) && row[1] == expansion.parameter_hash(point);
        };
        (void)scan_prefix(partial_path(dir, points_name), header, [&](const std::vector<std::string>& row) {
            if (!matches(row, matching.size())) {
                return false;
            }
            std::size_t crossings = 0;
            (void)parse_index(row[crossings_column], crossings);
            matching.push_back({shard.point(matching.size()), row[status_column] == "ok", crossings});
            return true;
        });
        const std::size_t whole = rows_with_outputs(dir, expansion, shard, matching);
        std::size_t kept = 0;
        const PrefixScan scan = scan_prefix(
            partial_path(dir, points_name), header, [&](const std::vector<std::string>& row) {
                if (kept >= whole || !matches(row, kept)) {
                    return false;
                }
                ++kept;
                account(row);
                return true;
            });
        next_row = scan.rows;
        summary.resumed_points = scan.rows;
        points = PartialFile::reopen(dir, points_name, scan.bytes);
        if (!scan.header_ok) {
            points.append(csv_row(header));
        }
        // Every kept point has all of its field and curve rows (rows_with_outputs); anything
        // after the last kept point goes.
        const bool any_kept = next_row > 0;
        const std::size_t last_kept = any_kept ? shard.point(next_row - 1) : 0;
        for (LazyFile* lazy : {&field, &curve}) {
            if (!fs::exists(partial_path(dir, lazy->name))) {
                continue;
            }
            std::size_t previous = 0;
            const PrefixScan rows = scan_prefix(
                partial_path(dir, lazy->name), lazy->header, [&](const std::vector<std::string>& row) {
                    std::size_t point = 0;
                    if (!any_kept || row.size() != lazy->header.size() || !parse_index(row[0], point) ||
                        point > last_kept || point < previous || !shard.owns(point)) {
                        return false;
                    }
                    previous = point;
                    return true;
                });
            // Without kept rows, the file is kept (as its header) only if a kept point asked for
            // it, as an uninterrupted run would have made it: a config edited to ask for no field
            // leaves none.
            if (rows.rows == 0 && !kept_point_requests(expansion, shard, next_row, lazy == &field)) {
                std::error_code ignored;
                fs::remove(partial_path(dir, lazy->name), ignored);
                continue;
            }
            lazy->file = PartialFile::reopen(dir, lazy->name, rows.bytes);
            if (!rows.header_ok) {
                lazy->file.append(csv_row(lazy->header));
            }
        }
    } else {
        points = PartialFile::create(dir, points_name);
        points.append(csv_row(header));
    }

    const std::string started = utc_now();
    const unsigned threads = options.jobs > 0 ? options.jobs
                                              : static_cast<unsigned>(tbb::info::default_concurrency());
    summary.threads = threads;
    std::size_t written = next_row;
    Progress progress(options.progress, written, count);

    // More threads than cores only when asked for: the default limit is the core count.
    const tbb::global_control allow(tbb::global_control::max_allowed_parallelism,
                                    std::max<std::size_t>(threads, tbb::global_control::active_value(
                                                                       tbb::global_control::max_allowed_parallelism)));
    tbb::task_arena arena(static_cast<int>(threads));
    // Each block in flight has a slot of reusable row buffers. At most `tokens` blocks are in
    // flight and they leave the last stage in order, so when block k + tokens is dispatched
    // block k has left it and slot (k mod tokens) is free again. Declared before `joined`, so
    // that they are destroyed after it has joined the workers' writes.
    const std::size_t tokens = static_cast<std::size_t>(threads) * 4;
    std::vector<std::vector<PointRows>> slots(tokens, std::vector<PointRows>(max_block));
    std::size_t dispatched = 0;
    // The mean time of the points written so far sets the size of the next block: written by
    // the last stage, read by the first, which run on different threads.
    std::atomic<double> mean_point_ms{0.0};
    double total_point_ms = 0.0;
    struct PipelineJoined {  // also when a filter throws: TBB has waited for every call by then
        char* sync;
        ~PipelineJoined() { happens_after(sync); }
    } joined{&pipeline_end};
    // A write that fails in the in-order stage stops the input and lets the tokens in flight drain
    // (their rows are freed by TBB as usual); the error is rethrown once the pipeline is done.
    std::exception_ptr write_error;
    std::atomic<bool> write_failed{false};
    PendingRows pending;
    arena.execute([&] {
        const auto filters =
            tbb::make_filter<void, InFlight>(
                tbb::filter_mode::serial_in_order,
                [&](tbb::flow_control& control) -> InFlight {
                    if (next_row >= count || write_failed.load() ||
                        (options.stop != nullptr && options.stop->load())) {
                        control.stop();
                        return {};
                    }
                    const double mean = mean_point_ms.load(std::memory_order_relaxed);
                    // Blocks shrink towards the end (and stay single points in a small sweep),
                    // so that the threads finish together and a stop leaves few points to finish.
                    const std::size_t wanted = std::min(
                        mean > 0.0 ? static_cast<std::size_t>(std::clamp(block_ms / mean, 1.0, double(max_block))) : 1,
                        std::max<std::size_t>(1, (count - next_row) / (4 * tokens)));
                    const InFlight block{next_row, std::min(wanted, count - next_row), dispatched++ % tokens};
                    next_row += block.size;
                    return block;
                }) &
                tbb::make_filter<InFlight, InFlight>(
                    tbb::filter_mode::parallel,
                    [&](InFlight block) {
                        happens_after(&pipeline_start);
                        happens_after(&slots[block.slot]);  // its last block was written
                        for (std::size_t j = 0; j < block.size; ++j)
                            format_rows(evaluate_point(expansion, shard.point(block.first + j), options.simulate),
                                        slots[block.slot][j]);
                        happens_before(&slots[block.slot]);
                        happens_before(&pipeline_end);
                        return block;
                    }) &
                tbb::make_filter<InFlight, void>(
                    tbb::filter_mode::serial_in_order, [&](InFlight block) {
                        happens_after(&slots[block.slot]);
                        const auto done = [&] { happens_before(&slots[block.slot]); };
                        for (std::size_t j = 0; j < block.size && !write_error; ++j) {
                            const PointRows& rows = slots[block.slot][j];
                            try {
                                if (rows.field_requested) {
                                    pending.field_requested = true;
                                    pending.field += rows.field;
                                }
                                if (rows.curve_requested) {
                                    pending.curve_requested = true;
                                    pending.curve += rows.curve;
                                }
                                pending.points += rows.points;
                                if (pending.due()) {
                                    pending.flush(points, field, curve);
                                }
                            } catch (...) {
                                write_error = std::current_exception();
                                write_failed.store(true);
                                return done();
                            }
                            account(rows.fields);
                            total_point_ms += rows.wall_ms;
                            ++written;
                            progress.update(written);
                        }
                        const auto timed = written - summary.resumed_points;  // the points of this run
                        if (timed > 0)
                            mean_point_ms.store(total_point_ms / static_cast<double>(timed),
                                                std::memory_order_relaxed);
                        done();
                    });
        // After the filters (and the captures they hold) are built, before any worker runs them.
        happens_before(&pipeline_start);
        tbb::parallel_pipeline(tokens, filters);
    });
    if (write_error) std::rethrow_exception(write_error);
    pending.flush(points, field, curve);  // the rows of the last points, also when interrupted
    progress.finish();
    summary.points = written;

    if (written < count) {
        summary.interrupted = true;
        return summary;  // the partial files stay; their destructors close them
    }

    // Every file is synced, the manifest's included, before any is renamed: a file that cannot
    // be written leaves none under its final name.
    if (field.file.is_open()) {
        field.file.sync();
    }
    if (curve.file.is_open()) {
        curve.file.sync();
    }
    points.sync();

    Manifest manifest = manifest_for(config);
    manifest.started_utc = started;
    manifest.finished_utc = utc_now();
    manifest.threads = threads;
    manifest.total_points = total;
    manifest.points = written;
    manifest.failures = summary.failures;
    manifest.resumed_points = summary.resumed_points;
    manifest.shard = options.shard;
    manifest.plans = summary.plans;
    PartialFile manifest_file = write_synced(dir, manifest_name, manifest_text(manifest));
    if (field.file.is_open()) {  // synced files stay open until they are published
        field.file.publish();
    }
    if (curve.file.is_open()) {
        curve.file.publish();
    }
    points.publish();
    manifest_file.publish();  // last: it marks a finished directory
    if (tables) {
        try {
            tables->write(dir);
        } catch (const std::exception& error) {
            summary.tables_error = error.what();
        }
    }
    return summary;
}

}  // namespace stringbed::sweeps
