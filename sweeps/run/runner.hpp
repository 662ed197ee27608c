#pragma once
/// @file
/// The sweep runner: every point of a config's expansion (or of one shard of it) through the
/// engine, in parallel, into points.csv (and field.csv / curve.csv when points ask for them) and
/// manifest.json.
///
/// Guarantees:
/// - Rows are written in point order while the sweep runs; the files are the same bytes for any
///   number of threads, shards (after merge) or resumes, the *_ms columns aside.
/// - Memory is bounded by the number of points in flight, not by the sweep: four blocks per
///   thread of up to 32 consecutive points, as many as take about a millisecond (single points
///   when points are slow, in a small sweep and towards the end).
/// - Every per-point step runs on the worker threads, the rows' text included; the one in-order
///   stage only appends each point's bytes to its files (in writes of a few dozen rows: 32 KiB, or
///   what has gathered when a row arrives 200 ms or more after the last write; a point's field
///   and curve rows before its row of points.csv) and its cells to
///   the tables, in point order.
/// - A file appears under its final name only when whole (see partial_file.hpp); manifest.json
///   is written after the points' files and marks the directory as finished.
/// - One failing point is one row with its status and message, never a failed sweep.
/// - A whole run (not a shard) writes its tables and summary.csv after the manifest, built from
///   the rows as they are appended (the kept rows of a resumed run included): the bytes
///   write_tables would make from the finished points.csv, without reading it back.

#include "../config/config.hpp"
#include "../config/expand.hpp"
#include "engine/solver/result.hpp"
#include "manifest.hpp"
#include "../io/row.hpp"
#include "shard.hpp"

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace stringbed::sweeps {

/// The output directory already holds results that this run may not overwrite or continue.
class OutputExists : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

using SimulateFunction = std::function<Result(const Scene&)>;

struct RunOptions {
    std::filesystem::path out_dir;  ///< the run's directory; a shard writes into out_dir/shard-K-of-N
    unsigned jobs = 0;              ///< worker threads; 0: all cores
    bool resume = false;            ///< continue an interrupted run in the same directory
    /// Remove the run in the directory (finished or not: the files it wrote) and start afresh
    /// (remove_earlier_run). Not with resume.
    bool replace = false;
    std::optional<Shard> shard;     ///< run only this shard's points
    bool progress = false;          ///< print a progress line on stderr
    /// Polled before each block of points is dispatched (a signal handler sets it). Points in
    /// flight are finished and written; the partial files stay for --resume.
    const std::atomic<bool>* stop = nullptr;
    SimulateFunction simulate;      ///< empty: stringbed::simulate
};

struct RunSummary {
    std::filesystem::path dir;       ///< where the files are (out_dir or its shard folder)
    std::size_t points = 0;          ///< rows in points.csv (this shard's points)
    std::size_t failures = 0;        ///< rows whose status is not "ok"
    std::size_t resumed_points = 0;  ///< rows kept from an interrupted run
    unsigned threads = 0;
    bool interrupted = false;        ///< stopped early: the partial files hold the rows written
    bool already_complete = false;   ///< --resume found a finished run of the same config
    /// Why the tables (write_tables of table/aggregate.hpp) of a whole run were not written, or
    /// empty when they were; points.csv and the manifest are complete either way.
    std::string tables_error;
    std::map<std::string, std::size_t> plans;
};

/// Runs the sweep. `config` must be checked (load_config); nothing is created before the output
/// directory has been found free (or resumable). A finished run found by --resume is left as it
/// is (already_complete; run_sweep does not write its tables: the caller may, from points.csv).
/// Throws OutputExists when out_dir holds a finished or partial run and resume is false (or when
/// resuming a finished run of another config), OutputBusy when another process is writing there,
/// IoError when a file cannot be created or written (the partial files then keep the rows so far).
RunSummary run_sweep(const Config& config, const RunOptions& options);

/// One point: scene from the expansion (a ConfigError gives status invalid_scene), simulate (an
/// exception gives status "error"), wall time measured. Never throws. Safe to call concurrently.
PointRecord evaluate_point(const Expansion& expansion, std::size_t index,
                           const SimulateFunction& simulate = {});

}  // namespace stringbed::sweeps
