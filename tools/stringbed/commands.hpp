#pragma once
/// @file
/// The subcommands of `stringbed`. Each returns the process exit code:
/// 0 success (every point ok), 1 some points failed (the sweep is still complete),
/// 2 bad config or usage, 3 an output file could not be written, 130 interrupted.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace stringbed::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_points_failed = 1;
inline constexpr int exit_usage = 2;
inline constexpr int exit_io = 3;
inline constexpr int exit_internal = 4;  ///< an error the tool has no diagnosis for (a defect)
inline constexpr int exit_interrupted = 130;

/// What every command that reads a config takes.
struct ConfigArgs {
    std::string config_path;  ///< empty: the embedded default config
    std::vector<std::string> sets;
    std::size_t max_points = 1000000;
    bool allow_large = false;
};

struct RunArgs {
    ConfigArgs config;
    std::string out_dir;  ///< empty: results/runs/<config name>
    unsigned jobs = 0;    ///< 0: the CPUs the process may use
    bool resume = false;
    bool replace = false;
    bool failed_points_ok = false;  ///< exit 0, not 1, when the sweep is complete with failed points
    std::string shard;    ///< "", "K/N" or "slurm"
    std::vector<std::string> command_line;  ///< for the resume hint after an interruption
};

struct PlanArgs {
    ConfigArgs config;
    unsigned jobs = 0;
};

struct CompareArgs {
    std::string a, b;
    std::vector<std::string> rtol, atol;
    std::size_t max_reported = 20;
};

/// `stringbed bed`: the strings and frame of one point's scene, as CSV for plots.
struct BedArgs {
    ConfigArgs config;
    std::size_t point = 0;  ///< the sweep point whose scene is drawn
    std::string out;        ///< file; empty or "-": stdout
};

/// `stringbed converge`: error against run time of the config's base scene, both methods.
struct ConvergeArgs {
    ConfigArgs config;
    std::filesystem::path out_dir;  ///< empty: results/runs/<config name>-converge
};

int run_command(const RunArgs& args);
int merge_command(const std::string& dir);
int plan_command(const PlanArgs& args);
int compare_command(const CompareArgs& args);
int bed_command(const BedArgs& args);
int converge_command(const ConvergeArgs& args);

}  // namespace stringbed::cli
