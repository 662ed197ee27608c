#pragma once
/// @file
/// manifest.json: what a finished run (or merge) was, written last, so its presence marks the
/// directory's results as complete.

#include "shard.hpp"
#include "../config/config.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace stringbed::sweeps {

struct Manifest {
    nlohmann::json config;      ///< the checked document (defaults filled in, --set applied)
    std::string config_name;
    std::string config_hash;
    std::string tool_version;
    std::string started_utc;    ///< ISO 8601, e.g. "2026-12-12T15:04:05Z"
    std::string finished_utc;
    unsigned threads = 0;       ///< worker threads (for a merge, the sum over its shards)
    std::size_t total_points = 0;  ///< points of the whole sweep
    std::size_t points = 0;        ///< rows in this directory's points.csv
    std::size_t failures = 0;      ///< rows whose status is not "ok"
    std::size_t resumed_points = 0;  ///< rows kept from an interrupted run
    std::optional<Shard> shard;      ///< set for a shard's directory
    std::size_t merged_shards = 0;   ///< N for a merged directory, else 0
    std::map<std::string, std::size_t> plans;  ///< rows per Result::plan ("" for failed scenes)
};

/// Why `merge` cannot write the shards' merge into the folder that holds this manifest ("is a
/// shard's folder", "holds an unsharded run's results"), or nothing: it holds a merge, which a
/// new merge replaces.
[[nodiscard]] std::optional<std::string> unmergeable(const Manifest& manifest);

/// The files besides points.csv that the run (or merge) this manifest describes wrote, or may
/// have: field.csv, curve.csv, and but for a shard's, summary.csv and a NAME.csv per table of its config. Only table
/// names the schema lets a config give (a plain file name stem): a manifest edited by hand must
/// not make a caller remove a file elsewhere.
[[nodiscard]] std::vector<std::string> result_files(const Manifest& manifest);

/// The files a run of `config` writes into its directory besides points.csv and manifest.json:
/// field.csv and curve.csv, and for a whole run (not a shard's) summary.csv and the config's
/// tables. What result_files(Manifest) reads back from the run's manifest.
[[nodiscard]] std::vector<std::string> result_files(const Config& config, bool shard);

/// The manifest as JSON text (two-space indent, trailing newline).
[[nodiscard]] std::string manifest_text(const Manifest& manifest);

/// Reads DIR/manifest.json. Throws std::runtime_error naming the file and the missing or
/// malformed key.
[[nodiscard]] Manifest read_manifest(const std::filesystem::path& file);

/// The current time, UTC, ISO 8601 to the second.
[[nodiscard]] std::string utc_now();

/// PROJECT_VERSION of the build.
[[nodiscard]] const char* tool_version();

/// A manifest that names the config (document, name, hash) and this tool's version; the caller
/// fills in the run's times, threads and counts.
[[nodiscard]] Manifest manifest_for(const Config& config);

}  // namespace stringbed::sweeps
