#include "merge.hpp"

#include "../config/schema.hpp"
#include "../config/expand.hpp"
#include "../io/csv.hpp"
#include "manifest.hpp"
#include "../io/partial_file.hpp"
#include "prefix_scan.hpp"
#include "../io/row.hpp"

#include <algorithm>
#include <cstdint>
#include <array>
#include <deque>
#include <fstream>
#include <memory>
#include <optional>
#include <vector>

namespace stringbed::sweeps {
namespace {

namespace fs = std::filesystem;

/// A finished shard file read one record at a time, with one record of lookahead.
class ShardReader {
public:
    ShardReader(const fs::path& file, const std::vector<std::string>& header)
        : m_file(file), m_in(file, std::ios::binary), m_reader(m_in)
    {
        if (!m_in) {
            throw MergeError(file.string() + ": cannot read");
        }
        std::vector<std::string> first;
        if (!read(first) || first != header) {
            throw MergeError(file.string() + ": the header differs from the one this config writes");
        }
        advance();
    }

    [[nodiscard]] bool has_row() const { return m_has; }
    [[nodiscard]] const std::vector<std::string>& row() const { return m_row; }
    [[nodiscard]] const fs::path& file() const { return m_file; }
    [[nodiscard]] long line() const { return m_reader.line(); }
    /// "FILE:N", the file and its current line, for messages.
    [[nodiscard]] std::string where() const { return m_file.string() + ":" + std::to_string(line()); }
    void advance() { m_has = read(m_row); }

private:
    bool read(std::vector<std::string>& fields)
    {
        try {
            if (!m_reader.next(fields)) {
                return false;
            }
        } catch (const CsvError& error) {
            throw MergeError(error.where(m_file.string()));
        }
        if (m_reader.last_unterminated()) {
            throw MergeError(where() + " is cut short (no line break at the end of the file)");
        }
        return true;
    }

    fs::path m_file;
    std::ifstream m_in;
    CsvReader m_reader;
    std::vector<std::string> m_row;
    bool m_has = false;
};

struct ShardDir {
    std::size_t index = 0;
    fs::path path;
    Manifest manifest;
};

std::vector<ShardDir> find_shards(const fs::path& dir)
{
    std::error_code error;
    if (!fs::is_directory(dir, error)) {
        throw MergeError(dir.string() + ": not a directory");
    }
    std::vector<ShardDir> found;
    std::size_t count = 0;
    for (const auto& entry : fs::directory_iterator(dir, error)) {
        Shard shard;
        const std::string name = entry.path().filename().string();
        if (!entry.is_directory()) {
            continue;
        }
        if (!parse_shard_dir_name(name, shard)) {
            // A folder named like a shard's that no run makes (shard-3-of-3, shard-01-of-3, a
            // copy): said, rather than skipped, so the merge cannot leave out what it holds.
            if (name.starts_with("shard-")) {
                throw MergeError(entry.path().string() +
                                 ": not a shard's folder (shard-K-of-N, K from 0 to N - 1); move it out of " +
                                 dir.string() + " to merge the others");
            }
            continue;
        }
        if (count != 0 && shard.count != count) {
            throw MergeError(dir.string() + ": shard folders of different counts (" + std::to_string(count) +
                             " and " + std::to_string(shard.count) + "); keep the folders of one run only");
        }
        count = shard.count;
        found.push_back({shard.index, entry.path(), {}});
    }
    if (error) {
        throw MergeError(dir.string() + ": cannot list: " + error.message());
    }
    if (found.empty()) {
        throw MergeError(dir.string() + ": no shard-K-of-N folders to merge (run with --shard K/N first)");
    }
    std::sort(found.begin(), found.end(), [](const ShardDir& a, const ShardDir& b) { return a.index < b.index; });
    for (std::size_t k = 0; k < count; ++k) {
        if (k >= found.size() || found[k].index != k) {
            throw MergeError((dir / Shard{k, count}.dir_name()).string() + ": missing (all " +
                             std::to_string(count) + " shards are needed)");
        }
    }
    for (ShardDir& shard : found) {
        const fs::path manifest = shard.path / "manifest.json";
        if (!fs::exists(manifest)) {
            throw MergeError(shard.path.string() + ": not finished (no manifest.json); continue it with --resume --shard " +
                             Shard{shard.index, count}.spec());
        }
        try {
            shard.manifest = read_manifest(manifest);
        } catch (const std::runtime_error& e) {
            throw MergeError(e.what());
        }
        if (!shard.manifest.shard || shard.manifest.shard->index != shard.index ||
            shard.manifest.shard->count != count) {
            throw MergeError(manifest.string() + ": does not describe shard " + Shard{shard.index, count}.spec());
        }
        if (shard.manifest.config_hash != found.front().manifest.config_hash) {
            throw MergeError(shard.path.string() + ": from another config (hash " + shard.manifest.config_hash +
                             ", " + found.front().path.filename().string() + " has " +
                             found.front().manifest.config_hash + ")");
        }
    }
    return found;
}

/// The merge's output files, written as partial files and published together once every check
/// has passed; removed if one fails.
class Staged {
public:
    Staged() = default;
    Staged(const Staged&) = delete;
    Staged& operator=(const Staged&) = delete;
    ~Staged()
    {
        for (PartialFile& file : m_files) {
            file.discard();  // a file already published has nothing left to discard
        }
    }
    PartialFile& add(PartialFile file, std::string name)
    {
        m_names.push_back(std::move(name));
        return m_files.emplace_back(std::move(file));
    }
    /// Syncs every file, then renames points.csv, then the others in the order they were added
    /// (the manifest last): a merge stopped between two renames leaves its points.csv, by which
    /// the next merge knows the other files for a merge's (below). A
    /// manifest of an earlier merge is removed first, so that a rename that fails midway leaves
    /// a directory that does not look finished; then each of `earlier` (the earlier merge's
    /// files) that this merge does not write, so that none is left beside the new results.
    void publish(const fs::path& dir, const std::vector<std::string>& earlier)
    {
        for (PartialFile& file : m_files) {
            file.sync();
        }
        std::error_code error;
        fs::remove(dir / "manifest.json", error);
        if (error) {
            throw IoError((dir / "manifest.json").string() + ": cannot replace: " + error.message());
        }
        for (const std::string& name : earlier) {
            if (std::find(m_names.begin(), m_names.end(), name) == m_names.end() && !fs::remove(dir / name, error) &&
                error) {
                throw IoError((dir / name).string() + ": cannot remove an earlier merge's file: " + error.message());
            }
        }
        for (std::size_t k = 0; k < m_files.size(); ++k) {
            if (m_names[k] == "points.csv") m_files[k].publish();
        }
        for (std::size_t k = 0; k < m_files.size(); ++k) {
            if (m_names[k] != "points.csv") m_files[k].publish();
        }
    }

private:
    std::deque<PartialFile> m_files;  // stable references as files are added
    std::vector<std::string> m_names;  // their final names
};

/// field.csv or curve.csv: each point's rows come from the shard that owns the point. Returns
/// how many rows each point has (all zero when no shard has the file); `take(point, row)` sees
/// each row as it is merged.
template <typename Take>
std::vector<std::uint32_t> merge_rows(const fs::path& dir, const std::vector<ShardDir>& shards, const char* name,
                                      const std::vector<std::string>& header, std::size_t total, Staged& staged,
                                      Take&& take)
{
    std::vector<std::uint32_t> rows_of(total, 0);
    const bool any = std::any_of(shards.begin(), shards.end(),
                                 [&](const ShardDir& s) { return fs::exists(s.path / name); });
    if (!any) {
        return rows_of;
    }
    std::vector<std::unique_ptr<ShardReader>> readers;
    for (const ShardDir& s : shards) {
        readers.push_back(fs::exists(s.path / name) ? std::make_unique<ShardReader>(s.path / name, header)
                                                    : nullptr);
    }
    PartialFile& out = staged.add(PartialFile::create(dir, name), name);
    out.append(csv_row(header));
    const std::size_t n = shards.size();
    for (std::size_t point = 0; point < total; ++point) {
        ShardReader* reader = readers[point % n].get();
        while (reader != nullptr && reader->has_row()) {
            std::size_t row_point = 0;
            if (reader->row().size() != header.size() || !parse_index(reader->row()[0], row_point)) {
                throw MergeError(reader->where() +
                                 ": malformed row");
            }
            if (row_point != point) {
                if (row_point < point || row_point % n != point % n) {
                    throw MergeError(reader->where() +
                                     ": point " + std::to_string(row_point) + " out of order or not this shard's");
                }
                break;
            }
            out.append(csv_row(reader->row()));
            take(point, reader->row());
            ++rows_of[point];
            reader->advance();
        }
    }
    for (const auto& reader : readers) {
        if (reader && reader->has_row()) {
            throw MergeError(reader->where() +
                             ": rows beyond the sweep's points");
        }
    }
    return rows_of;
}

/// Whether `status` is one a run writes in points.csv: a Status's name, or "error" for a point
/// whose evaluation threw.
bool is_run_status(const std::string& status)
{
    static constexpr std::array<Status, 7> all = {Status::ok,           Status::invalid_scene, Status::collapsed_segment,
                                                  Status::singular,     Status::not_converged, Status::ill_conditioned,
                                                  Status::non_finite};
    return status == "error" ||
           std::any_of(all.begin(), all.end(), [&status](Status s) { return status == to_string(s); });
}

/// Refuses to replace `file` (DIR's points.csv, or its partial file, with no merge's manifest
/// beside it) unless it holds this sweep's rows: an interrupted merge of these shards, or an
/// unsharded run of the same config, whose rows the merge gives again. Anything else would be
/// lost. Such a file holds points 0, 1, 2, ... in order (a torn last line aside); the parameter
/// hashes of its first and last rows must be this config's.
void check_replaceable(const fs::path& file, const std::vector<std::string>& header, const Expansion& expansion)
{
    const auto refuse = [&file](const std::string& why) {
        throw MergeError(file.string() + ": " + why +
                         ", not this sweep's rows; move it away or merge the shards in a folder of their own");
    };
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        refuse("cannot be read");
    }
    CsvReader reader(in);
    std::vector<std::string> fields;
    std::vector<std::string> first, last;
    std::string why;  // empty while the file may be this sweep's
    try {
        if (!reader.next(fields) || fields != header) {
            why = "holds another header";
        }
        for (std::size_t rows = 0; why.empty() && reader.next(fields) && !reader.last_unterminated(); ++rows) {
            std::size_t point = 0;
            if (fields.size() != header.size() || !parse_index(fields[0], point) || point != rows ||
                point >= expansion.size()) {
                why = "holds rows of another sweep (line " + std::to_string(reader.line()) + ")";
            }
            (rows == 0 ? first : last) = fields;
        }
    } catch (const std::runtime_error& error) {
        why = std::string("is not CSV (") + error.what() + ")";
    }
    for (const std::vector<std::string>* row : {&first, &last}) {
        std::size_t point = 0;
        if (why.empty() && !row->empty() && parse_index((*row)[0], point) &&
            (*row)[1] != expansion.parameter_hash(point)) {
            why = "holds rows of another config";
        }
    }
    if (!why.empty()) {
        refuse(why);
    }
}

}  // namespace

MergeSummary merge_shards(const fs::path& dir)
{
    const std::vector<ShardDir> shards = find_shards(dir);
    const Manifest& first = shards.front().manifest;

    std::vector<std::string> earlier;  // an earlier merge's files in DIR besides its points.csv
    if (fs::exists(dir / "manifest.json")) {
        Manifest existing;
        try {
            existing = read_manifest(dir / "manifest.json");
        } catch (const std::runtime_error& e) {
            throw MergeError(e.what());
        }
        if (const auto refused = unmergeable(existing))
            throw MergeError(dir.string() + ": " + *refused + "; merge the shards in a folder of their own");
        earlier = result_files(existing);  // what the earlier merge wrote
    }

    LoadOptions load;
    load.allow_large = true;
    Config config;
    try {
        config = load_config(first.config.dump(), (shards.front().path / "manifest.json").string(), load);
    } catch (const ConfigError& error) {
        throw MergeError(shards.front().path.string() + "/manifest.json: its config no longer loads: " +
                         (error.diagnostics().empty() ? std::string(error.what())
                                                      : error.diagnostics().front().to_string(error.source())));
    }
    if (config.hash != first.config_hash) {
        throw MergeError(shards.front().path.string() + "/manifest.json: its config reloads with hash " +
                         config.hash + ", not " + first.config_hash);
    }

    const Expansion expansion(config);
    const std::size_t total = expansion.size();
    const std::size_t n = shards.size();
    const std::vector<std::string> header = points_header(expansion.paths());
    const std::size_t status_column =
        static_cast<std::size_t>(std::find(header.begin(), header.end(), "status") - header.begin());
    const std::size_t plan_column =
        static_cast<std::size_t>(std::find(header.begin(), header.end(), "plan") - header.begin());

    if (!fs::exists(dir / "manifest.json")) {
        bool points = false;
        for (const fs::path& file : {dir / "points.csv", partial_path(dir, "points.csv")}) {
            if (fs::exists(file)) {
                check_replaceable(file, header, expansion);
                points = true;
            }
        }
        // Without a run or a merge there (neither a manifest nor a points file), a file under a
        // name the merge writes is someone else's: it would be replaced, as run refuses to.
        for (const std::string& name : result_files(config, false)) {
            if (!points && fs::exists(dir / name)) {
                throw MergeError((dir / name).string() +
                                 ": the merge writes a file of this name, but the folder holds no run or merge; "
                                 "move the file away or merge the shards in a folder of their own");
            }
        }
    }

    MergeSummary summary;
    summary.shards = n;
    create_output_directory(dir);

    Staged staged;
    const std::vector<std::uint32_t> field_rows = merge_rows(dir, shards, "field.csv", header_of(field_columns), total,
                                                             staged, [](std::size_t, const std::vector<std::string>&) {});
    std::vector<CurveTally> curves(total);
    const std::vector<std::uint32_t> curve_rows =
        merge_rows(dir, shards, "curve.csv", header_of(curve_columns), total, staged,
                   [&](std::size_t point, const std::vector<std::string>& row) { curves[point].add(row); });
    const std::size_t crossings_column =
        static_cast<std::size_t>(std::find(header.begin(), header.end(), "crossings") - header.begin());
    Expansion::Point scene;

    std::vector<std::unique_ptr<ShardReader>> readers;
    for (const ShardDir& s : shards) {
        readers.push_back(std::make_unique<ShardReader>(s.path / "points.csv", header));
    }
    PartialFile& out = staged.add(PartialFile::create(dir, "points.csv"), "points.csv");
    out.append(csv_row(header));
    for (std::size_t point = 0; point < total; ++point) {
        ShardReader& reader = *readers[point % n];
        const std::string where = reader.where();
        if (!reader.has_row()) {
            throw MergeError(reader.file().string() + ": point " + std::to_string(point) + " is missing");
        }
        const std::vector<std::string>& row = reader.row();
        std::size_t row_point = 0;
        if (row.size() != header.size() || !parse_index(row[0], row_point)) {
            throw MergeError(where + ": malformed row");
        }
        if (row_point != point) {
            throw MergeError(where + ": expected point " + std::to_string(point) + ", found " +
                             std::to_string(row_point) + (row_point < point ? " (repeated)" : " (a point is missing)"));
        }
        if (row[1] != expansion.parameter_hash(point)) {
            throw MergeError(where + ": point " + std::to_string(point) + " has parameter_hash " + row[1] +
                             ", the config gives " + expansion.parameter_hash(point));
        }
        if (!is_run_status(row[status_column])) {
            throw MergeError(where + ": point " + std::to_string(point) + " has status \"" + row[status_column] +
                             "\", not one a run writes");
        }
        if (row[status_column] == "ok") {
            // A shard that finished wrote every field and curve row its ok points ask for (its
            // checked scene, defaults filled, says which; missing_rows). Fewer means a file lost
            // or cut since.
            expansion.point_into(point, scene);
            std::size_t crossings = 0;
            (void)parse_index(row[crossings_column], crossings);
            const ShardDir& shard = shards[point % n];
            const auto lost = [&](const char* name, std::uint32_t has, const std::string& wants, bool fewer) {
                throw MergeError((shard.path / name).string() + ": point " + std::to_string(point) + " has " +
                                 std::to_string(has) + " rows, its scene asks for " + wants + " (the file was " +
                                 (fewer ? "lost or cut" : "changed") + " after the shard finished); remove " +
                                 shard.path.string() + " and run it again with --shard " + Shard{shard.index, n}.spec() +
                                 " --out " + dir.string());
            };
            const double force_N = scene.load_force_N();
            switch (missing_rows(scene.asks_for("field"), scene.asks_for("curve"), crossings, field_rows[point],
                                 curves[point].whole(force_N))) {
            case MissingRows::field:
                lost("field.csv", field_rows[point], "one per crossing (" + std::to_string(crossings) + ")",
                     field_rows[point] < crossings);
                break;
            case MissingRows::curve:
                lost("curve.csv", curve_rows[point],
                     "its whole load curve (steps from 0 without a gap, the last at its full force, " +
                         format_number(force_N) + " N)",
                     true);
                break;
            case MissingRows::none:
                break;
            }
        }
        out.append(csv_row(row));
        summary.failures += row[status_column] == "ok" ? 0 : 1;
        ++summary.plans[row[plan_column]];
        ++summary.points;
        reader.advance();
    }
    for (const auto& reader : readers) {
        if (reader->has_row()) {
            throw MergeError(reader->where() +
                             ": rows beyond the sweep's points");
        }
    }

    Manifest manifest = manifest_for(config);
    manifest.started_utc = first.started_utc;
    manifest.finished_utc = first.finished_utc;
    for (const ShardDir& s : shards) {
        manifest.started_utc = std::min(manifest.started_utc, s.manifest.started_utc);
        manifest.finished_utc = std::max(manifest.finished_utc, s.manifest.finished_utc);
        manifest.threads += s.manifest.threads;
        manifest.resumed_points += s.manifest.resumed_points;
    }
    manifest.total_points = total;
    manifest.points = summary.points;
    manifest.failures = summary.failures;
    manifest.merged_shards = n;
    manifest.plans = summary.plans;
    PartialFile& manifest_file = staged.add(PartialFile::create(dir, "manifest.json"), "manifest.json");
    manifest_file.append(manifest_text(manifest));
    staged.publish(dir, earlier);  // the manifest last

    summary.config = std::move(config);
    return summary;
}

}  // namespace stringbed::sweeps
