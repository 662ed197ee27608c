// stringbed converge: error against run time for one scene, both methods.

#include "commands.hpp"
#include "load.hpp"

#include "sweeps/converge/converge.hpp"
#include "sweeps/io/partial_file.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>

namespace stringbed::cli {

int converge_command(const ConvergeArgs& args) {
    const std::optional<sweeps::Config> config = load_config_or_report(args.config);
    if (!config) return exit_usage;
    Scene scene;
    try {
        scene = sweeps::to_scene(config->document.at("scene"));
    } catch (const sweeps::ConfigError& error) {
        report_scene_error(*config, std::nullopt, error);
        return exit_usage;
    }
    const std::filesystem::path out =
        args.out_dir.empty() ? std::filesystem::path("results/runs") / (config->name + "-converge") : args.out_dir;
    // Before the study, which takes seconds to minutes: an --out that cannot take it is refused
    // at once (nothing is created until the study's files are written).
    try {
        sweeps::check_converge_output(out);
    } catch (const sweeps::OutputPathUnusable& error) {
        report_error(error.what());
        return exit_usage;
    }
    sweeps::ConvergeStudy study;
    const sweeps::ConvergeOptions options;
    try {
        study = sweeps::run_converge(scene, options);
    } catch (const std::exception& error) {
        report_error(error.what());
        return exit_points_failed;
    }
    try {
        sweeps::write_converge(study, config->name + ": stiffness error against time", out);
    } catch (const sweeps::OutputPathUnusable& error) {  // made a file since the check
        report_error(error.what());
        return exit_usage;
    } catch (const std::exception& error) {
        report_error(sweeps::error_text(error));
        return exit_io;
    }
    std::printf("reference (adaptive, tolerance %g): stiffness %.12g N/mm, %d slipped\n", options.reference_tolerance,
                study.reference_stiffness_N_per_mm, study.reference_slipped);
    std::printf("%-9s %-8s %-18s %8s %11s %11s %8s %10s %10s\n", "method", "setting", "status", "slipped", "error",
                "estimate", "factor.", "wall_ms", "cpu_ms");
    const sweeps::ConvergeRow* paper100 = nullptr;
    for (const sweeps::ConvergeRow& r : study.rows) {
        std::printf("%-9s %-8s %-18s %8d %11.3e %11.3e %8d %10.4f %10.4f\n", r.method.c_str(), r.setting.c_str(),
                    r.status.c_str(), r.slipped, r.error, r.error_estimate, r.factorizations, r.wall_ms, r.cpu_ms);
        if (r.method == "paper" && r.setting == "100") paper100 = &r;
    }
    if (paper100) {
        const sweeps::ConvergeRow* best = nullptr;
        for (const sweeps::ConvergeRow& r : study.rows)
            if (r.method == "adaptive" && r.status == "ok" && r.cpu_ms <= paper100->cpu_ms &&
                (!best || r.error < best->error))
                best = &r;
        std::printf("the paper's 100 increments: %.4g ms CPU, stiffness error %.3g", paper100->cpu_ms, paper100->error);
        if (best)
            std::printf("; adaptive in no more time: %.4g ms CPU, error %.3g (tolerance %s)\n", best->cpu_ms, best->error,
                        best->setting.c_str());
        else
            std::printf("\n");
    }
    std::printf("wrote %s and %s\n", (out / "converge.csv").c_str(), (out / "work-precision.svg").c_str());
    return exit_ok;
}

}  // namespace stringbed::cli
