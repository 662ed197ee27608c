#pragma once
/// @file
/// Error against run time: one scene solved by both methods over a range of settings, each
/// compared with a tightly converged reference.

#include "engine/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace stringbed::sweeps {

struct ConvergeOptions {
    std::vector<int> increments{10, 25, 50, 100, 200, 400, 800, 1600};  ///< paper method
    std::vector<double> tolerances{1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};  ///< adaptive
    double reference_tolerance = 1e-11;  ///< adaptive, for the reference
    double min_time_ms = 20.0;           ///< each setting is repeated until it has run this long
};

struct ConvergeRow {
    std::string method;   ///< "paper" or "adaptive"
    std::string setting;  ///< increments or tolerance, as text
    std::string status;
    double stiffness_N_per_mm = 0.0;
    int slipped = 0;
    double error = 0.0;           ///< |k - k_ref| / k_ref
    double error_estimate = 0.0;  ///< the point's own estimate, as a run reports it
    int factorizations = 0;       ///< of the method (for paper, without its error estimate's run)
    double wall_ms = 0.0;         ///< median wall time of one solve (the same work)
    double cpu_ms = 0.0;          ///< median CPU time of one solve (the plot's axis: robust to load)
};

struct ConvergeStudy {
    double reference_stiffness_N_per_mm = 0.0;
    int reference_slipped = 0;
    std::vector<ConvergeRow> rows;
};

/// Runs the study. Throws std::runtime_error when the reference itself fails.
ConvergeStudy run_converge(const Scene& scene, const ConvergeOptions& options);

/// Throws OutputPathUnusable when DIR cannot take a study: it cannot be a folder
/// (check_output_directory), it holds a run (its manifest.json, its points file or partial file,
/// or shard folders: the study's files would stand among the run's results), or a folder stands
/// where the study writes one of its files.
void check_converge_output(const std::filesystem::path& dir);

/// Writes DIR/converge.csv (method, setting, status, stiffness_N_per_mm, slipped, error,
/// error_estimate, factorizations, wall_ms, cpu_ms) and DIR/work-precision.svg (error against cpu_ms,
/// log-log, one line per method), each written aside and renamed.
void write_converge(const ConvergeStudy& study, const std::string& title, const std::filesystem::path& dir);

}  // namespace stringbed::sweeps
