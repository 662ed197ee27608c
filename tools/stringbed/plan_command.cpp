#include "commands.hpp"
#include "load.hpp"

#include "sweeps/config/expand.hpp"
#include "sweeps/io/row.hpp"
#include "sweeps/run/runner.hpp"

#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>

namespace stringbed::cli {
namespace {

std::string first_values(const std::vector<nlohmann::json>& values, std::size_t shown = 5)
{
    std::string text;
    for (std::size_t i = 0; i < values.size() && i < shown; ++i) {
        text += (i == 0 ? "" : ", ") + sweeps::parameter_cell(values[i]);
    }
    if (values.size() > shown) {
        text += ", ...";
    }
    return text;
}

void print_axes(const char* kind, const std::vector<sweeps::Axis>& axes)
{
    for (const sweeps::Axis& axis : axes) {
        std::cout << "  " << kind << "  " << axis.path << "  " << count_of(axis.values.size(), "value") << ": "
                  << first_values(axis.values) << '\n';
    }
}

std::string duration_text(double seconds)
{
    char text[64];
    if (seconds < 60) {
        std::snprintf(text, sizeof text, "%.2g s", seconds);
    } else if (seconds < 3600) {
        std::snprintf(text, sizeof text, "%.1f min", seconds / 60);
    } else {
        std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
    }
    return text;
}

}  // namespace

int plan_command(const PlanArgs& args)
{
    const std::optional<sweeps::Config> config = load_config_or_report(args.config);
    if (!config) {
        return exit_usage;
    }
    const sweeps::Expansion expansion(*config);
    const std::size_t points = expansion.size();

    std::cout << "config: " << config->name << " (hash " << config->hash << ") from " << config->source << '\n';
    // In the order of the product list x zip x grid, outermost first, as the points and their
    // columns come.
    std::cout << "axes (outermost first):\n";
    if (config->sweep.grid.empty() && config->sweep.zip.empty() && config->sweep.list.empty()) {
        std::cout << "  (none: one point)\n";
    }
    if (const auto& list = config->sweep.list; !list.empty()) {
        // The paths the entries set, in the points' column order, and the first entries, each
        // with what it sets ({} keeps the base scene).
        const std::size_t list_paths =
            expansion.paths().size() - config->sweep.zip.size() - config->sweep.grid.size();
        std::string paths;
        for (std::size_t k = 0; k < list_paths; ++k) paths += (k == 0 ? "" : ", ") + expansion.paths()[k];
        std::string entries;
        constexpr std::size_t shown_entries = 3;
        for (std::size_t i = 0; i < list.size() && i < shown_entries; ++i) {
            std::string entry;
            for (std::size_t k = 0; k < list_paths; ++k) {
                const std::string& path = expansion.paths()[k];
                if (list[i].contains(path)) {
                    entry += (entry.empty() ? "" : ", ") + path + "=" + sweeps::parameter_cell(list[i].at(path));
                }
            }
            entries += (i == 0 ? "{" : ", {") + entry + "}";
        }
        if (list.size() > shown_entries) entries += ", ...";
        std::cout << "  list  " << (paths.empty() ? "(no path)" : paths) << "  "
                  << count_of(list.size(), "explicit point") << ": " << entries << '\n';
    }
    print_axes("zip ", config->sweep.zip);
    print_axes("grid", config->sweep.grid);
    std::cout << "points: " << points << '\n';

    const std::size_t shown = std::min<std::size_t>(points, 10);
    std::cout << (shown == 1 ? std::string("the point:") : "first " + std::to_string(shown) + " points:")
              << "\n  point  parameter_hash";
    for (const std::string& path : expansion.paths()) {
        std::cout << "  " << path;
    }
    std::cout << '\n';
    for (std::size_t i = 0; i < shown; ++i) {
        std::cout << "  " << i << "  " << expansion.parameter_hash(i);
        for (const nlohmann::json& value : expansion.values(i)) {
            std::cout << "  " << sweeps::parameter_cell(value);
        }
        std::cout << '\n';
    }

    // Calibration: the first points, one at a time, up to 5 points or about a second, on a thread
    // of their own, so that a point that takes far longer than that does not hold the plan up.
    struct Calibration {
        std::mutex mutex;
        std::condition_variable changed;
        std::size_t done = 0;
        std::size_t failed = 0;
        double total_ms = 0.0;
        bool finished = false;
    } calibration;
    const auto start = std::chrono::steady_clock::now();
    std::thread worker([&calibration, &expansion, points, start] {
        for (std::size_t i = 0; i < std::min<std::size_t>(points, 5); ++i) {
            const sweeps::PointRecord record = sweeps::evaluate_point(expansion, i);
            const std::lock_guard<std::mutex> lock(calibration.mutex);
            calibration.total_ms += record.wall_ms;
            calibration.failed += record.ok() ? 0 : 1;
            ++calibration.done;
            if (std::chrono::steady_clock::now() - start > std::chrono::seconds(1)) {
                break;
            }
        }
        const std::lock_guard<std::mutex> lock(calibration.mutex);
        calibration.finished = true;
        calibration.changed.notify_all();
    });
    constexpr auto patience = std::chrono::seconds(3);
    std::unique_lock<std::mutex> lock(calibration.mutex);
    const bool finished =
        calibration.changed.wait_until(lock, start + patience, [&calibration] { return calibration.finished; });
    const unsigned jobs = args.jobs > 0 ? args.jobs : static_cast<unsigned>(tbb::info::default_concurrency());
    std::ostringstream out;
    const std::size_t done = calibration.done;
    // A point still running counts as the time it has taken so far: the estimate is then a
    // lower bound.
    const double running_ms =
        finished ? 0.0 : std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() -
                             calibration.total_ms;
    const double per_point_ms = (calibration.total_ms + running_ms) / static_cast<double>(done + (finished ? 0 : 1));
    // Each thread runs whole points: the busiest runs ceil(points / jobs) of them.
    const double estimate_s = per_point_ms * static_cast<double>(points / jobs + (points % jobs != 0)) / 1000.0;
    if (finished) {
        out << "calibration: " << count_of(done, "point") << ", " << per_point_ms << " ms per point";
        if (calibration.failed > 0) {
            out << " (" << calibration.failed << " failed)";
        }
        out << '\n' << "estimated run time: " << duration_text(estimate_s) << " with " << count_of(jobs, "thread") << '\n';
    } else {
        out << "calibration: " << done << " points done; point " << done << " still running after "
            << duration_text(std::chrono::duration<double>(patience).count()) << '\n'
            << "estimated run time: more than " << duration_text(estimate_s) << " with " << count_of(jobs, "thread") << '\n';
    }
    std::cout << out.str() << std::flush;
    if (!finished) {
        // The point cannot be stopped midway, and returning would destroy `expansion` and
        // `calibration` under the thread that still uses them: end the process here.
        std::_Exit(exit_ok);
    }
    lock.unlock();
    worker.join();
    return exit_ok;
}


}  // namespace stringbed::cli
