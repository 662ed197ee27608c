#pragma once
// Helpers shared by the runner's tests: a small sweep, temporary directories, and files read back
// without their timing columns.

#include "sweeps/config/config.hpp"
#include "sweeps/io/row.hpp"
#include "sweeps/io/csv.hpp"
#include "sweeps/run/runner.hpp"
#include "tests/support/csv_records.hpp"
#include "tests/support/scratch_dir.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace stringbed::sweeps::test {

/// 18 points on an 8 x 8 bed: oblique loads (incremental, with slip), field and curve requested,
/// and a 5000 N load that collapses a segment when it is oblique (three failed points).
inline constexpr const char* small_sweep = R"json({
  "name": "run-test",
  "scene": {
    "bed":  { "shape": "rectangle", "mains": 8, "crosses": 8, "main_spacing_mm": 12.0, "cross_spacing_mm": 12.0 },
    "load": { "force_N": 50.0, "angle_deg": 20.0, "at": { "main": 4, "cross": 4 } },
    "solver": { "method": "paper", "increments": 20 },
    "output": { "field": true, "curve": true }
  },
  "sweep": {
    "grid": [ { "path": "scene.mains.tension_N", "values": [150.0, 200.0, 250.0] },
              { "path": "scene.load.angle_deg", "values": [0.0, 30.0] },
              { "path": "scene.load.force_N", "values": [40.0, 80.0, 5000.0] } ]
  }
})json";

/// Runs shard K of N of `config` into DIR/shard-K-of-N on two threads (`resume`: as --resume).
inline RunSummary run_shard(const Config& config, const std::filesystem::path& dir, std::size_t k, std::size_t n,
                            bool resume = false)
{
    RunOptions options;
    options.out_dir = dir;
    options.jobs = 2;
    options.shard = Shard{k, n};
    options.resume = resume;
    return run_sweep(config, options);
}

inline Config small_config(std::vector<std::string> sets = {})
{
    LoadOptions options;
    options.sets = std::move(sets);
    return load_config(small_sweep, "small_sweep", options);
}

using stringbed::testing::read_records;
using stringbed::testing::read_text;
using stringbed::testing::ScratchDir;

/// The file's bytes with every *_ms column removed (each record re-joined as the writer joins it).
inline std::string without_timings(const std::filesystem::path& file)
{
    const auto records = read_records(file);
    if (records.empty()) {
        return {};
    }
    std::vector<bool> keep;
    for (const std::string& name : records.front()) {
        keep.push_back(!is_timing_column(name));
    }
    std::string text;
    for (const auto& record : records) {
        std::vector<std::string> kept;
        for (std::size_t i = 0; i < record.size(); ++i) {
            if (i >= keep.size() || keep[i]) {
                kept.push_back(record[i]);
            }
        }
        text += csv_row(kept);
    }
    return text;
}

}  // namespace stringbed::sweeps::test
