// stringbed_bench: times simulation points against the linear-algebra floor (one LA unit, see
// la_unit.hpp) of their own bed, in one run, and prints the ratios against their targets.
//
//   stringbed_bench [--table-tsv=FILE] [Google Benchmark flags]
//   stringbed_bench --profile=S1|S2|S3|normal-N|oblique-N [--profile-points=N] [--profile-tolerance=T]
//
// Defaults: 7 repetitions, randomly interleaved (a point and its LA unit are measured at the same
// moments of a noisy machine), medians of CPU time. tools/bench.sh runs it; docs/performance.md
// explains the figures. --profile runs N points of one scene after a warm-up and nothing else,
// for `valgrind --tool=callgrind --toggle-collect='*profile_points*'`; normal-N and oblique-N are
// the n x n square beds (oblique at the tolerance the benchmarks choose for them);
// --profile-tolerance sets an adaptive scene's tolerance instead of choosing it.

#include "la_unit.hpp"
#include "orderings.hpp"
#include "reference_scenes.hpp"
#include "summary_table.hpp"

#include "engine/solver/simulate.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace stringbed;
using namespace stringbed::bench;

constexpr int square_sizes[] = {8, 16, 32, 48, 64};
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Targets (docs/performance.md).
constexpr double s1_target_la = 2.0;
constexpr double s2_target_la = 50.0;
constexpr double exponent_target = 1.5;

/// Median CPU time per iteration, microseconds, and the medians of the counters, by benchmark.
struct Timing {
    double cpu_us = nan;
    std::map<std::string, double> counters;
};

class CollectingReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            if (run.error_occurred) continue;
            const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
            const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
            if (!median && !single) continue;
            Timing& t = m_timings[run.run_name.function_name];
            t.cpu_us = run.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(run.time_unit) * 1e6;
            for (const auto& [name, counter] : run.counters) t.counters[name] = counter.value;
        }
        ConsoleReporter::ReportRuns(runs);
    }

    [[nodiscard]] double cpu_us(const std::string& name) const {
        const auto it = m_timings.find(name);
        return it == m_timings.end() ? nan : it->second.cpu_us;
    }
    [[nodiscard]] double counter(const std::string& name, const std::string& counter) const {
        const auto it = m_timings.find(name);
        if (it == m_timings.end()) return nan;
        const auto c = it->second.counters.find(counter);
        return c == it->second.counters.end() ? nan : c->second;
    }

private:
    std::map<std::string, Timing> m_timings;
};

void time_la_unit(benchmark::State& state, const Scene& scene) {
    LaUnit unit(scene);
    unit.run();
    for (auto _ : state) {
        unit.run();
        benchmark::DoNotOptimize(unit.deflection_mm());
    }
    state.counters["crossings"] = unit.crossings();
}

/// K_z factorized and solved in an order computed beforehand (orderings.hpp).
void time_preordered(benchmark::State& state, const Scene& scene, FillOrder order) {
    PreorderedUnit unit(scene, order);
    unit.run();
    for (auto _ : state) {
        unit.run();
        benchmark::DoNotOptimize(unit.deflection_mm());
    }
    state.counters["factor_entries"] = static_cast<double>(unit.factor_entries());
}

void time_plan(benchmark::State& state, const Scene& scene, const Plan& plan) {
    // The first point on a bed builds the thread's workspace (topology, pattern, analysis); a
    // sweep pays that once per bed and thread, so it stays outside the timed loop.
    const Result warm = simulate(scene, plan);
    if (warm.status != Status::ok) {
        state.SkipWithError((std::string(to_string(warm.status)) + ": " + warm.message).c_str());
        return;
    }
    for (auto _ : state) {
        Result r = simulate(scene, plan);
        benchmark::DoNotOptimize(r.stiffness_N_per_mm);
    }
    state.counters["crossings"] = warm.crossings;
    state.counters["factorizations"] = warm.factorizations;
    state.counters["solves"] = warm.solves;
    state.counters["increments"] = warm.increments;
}

/// A point as a sweep runs it: the stages plan_for chooses.
void time_point(benchmark::State& state, const Scene& scene) { time_plan(state, scene, plan_for(scene)); }

/// The paper's scheme alone, without the adaptive run its error estimate comes from.
void time_scheme(benchmark::State& state, const Scene& scene) {
    Plan plan = plan_for(scene);
    plan.reference_error = false;
    time_plan(state, scene, plan);
}

std::string square_name(const char* kind, int n) { return format("%s/square-%dx%d", kind, n, n); }

void register_benchmarks(double s2_tolerance, double square_tolerance) {
    auto add = [](const std::string& name, auto function, Scene scene) {
        benchmark::RegisterBenchmark(name.c_str(), [function, scene](benchmark::State& state) {
            function(state, scene);
        })->Unit(benchmark::kMicrosecond);
    };
    add("la/S1", time_la_unit, scene_s1());
    add("point/S1", time_point, scene_s1());
    add("point/S2", time_point, scene_s2(s2_tolerance));
    add("point/S3", time_point, scene_s3());
    add("scheme/S3", time_scheme, scene_s3());
    for (const int n : square_sizes) {
        const Scene normal = square_scene(n, false, s2_tolerance);
        add(square_name("la", n), time_la_unit, normal);
        add(square_name("normal", n), time_point, normal);
        add(square_name("oblique", n), time_point, square_scene(n, true, square_tolerance));
        add(square_name("order-amd", n), [](benchmark::State& s, const Scene& scene) {
            time_preordered(s, scene, FillOrder::amd);
        }, normal);
        add(square_name("order-nd", n), [](benchmark::State& s, const Scene& scene) {
            time_preordered(s, scene, FillOrder::nested_dissection);
        }, normal);
    }
}

/// Slope of the least-squares line through (log x, log y); NaN with fewer than two finite points.
double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int count = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        if (!(x[i] > 0.0) || !(y[i] > 0.0)) continue;
        const double lx = std::log(x[i]), ly = std::log(y[i]);
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
        ++count;
    }
    if (count < 2) return nan;
    return (count * sxy - sx * sy) / (count * sxx - sx * sx);
}

std::string pass_if(bool measured, bool pass) { return measured ? verdict(pass) : "n/a"; }

SummaryTable summarise(const CollectingReporter& timings, const ToleranceChoice& s2,
                       const SquareToleranceChoice& squares) {
    SummaryTable table;
    const double la = timings.cpu_us("la/S1");
    const double crossings = timings.counter("la/S1", "crossings");
    auto in_la = [&](const char* name) {
        const double us = timings.cpu_us(name);
        return std::pair{us / la, format("%.2f LA (%.1f us)", us / la, us)};
    };

    table.section(format("preset 16x19-100, %.0f crossings; medians of CPU time", crossings));
    table.add("LA unit: LDLT factorize + solve of K_z", format("%.2f us", la));
    const auto [s1, s1_text] = in_la("point/S1");
    table.add("S1 normal 100 N, paper (z-linear)", s1_text, format("<= %.0f LA", s1_target_la),
              pass_if(std::isfinite(s1), s1 <= s1_target_la));
    const auto [s2_la, s2_text] = in_la("point/S2");
    table.add(format("S2 30 deg, mu 0.2, adaptive at tol %.0e", s2.tolerance), s2_text,
              format("<= %.0f LA", s2_target_la), pass_if(std::isfinite(s2_la), s2_la <= s2_target_la));
    table.add("S2 stiffness error vs reference (tol 1e-10)", format("%.2e", s2.error),
              format("< %.0e", s2_error_target), verdict(s2.error < s2_error_target));
    table.add("S2 engine's own error estimate", format("%.2e", s2.estimated_error));
    table.add("S2 factorizations, increments per point",
              format("%d, %d", s2.factorizations, s2.increments));
    table.add("S2 reference: |k(1e-10) - k(1e-9)| / k", format("%.2e", s2.reference_spread));
    const auto [s3_la, s3_text] = in_la("point/S3");
    table.add("S3 S2 with paper, 100 increments", s3_text);
    table.add("S3 the scheme alone (no error estimate)", in_la("scheme/S3").second);
    table.add("S3 stiffness error vs the same reference", format("%.2e", s2.paper_error));
    table.add("S3 / S2 time", format("%.2f", s3_la / s2_la));

    table.section("square beds n x n, 12 mm spacing, load at the centre");
    table.add("oblique beds: adaptive tolerance (all within 1e-4)", format("%.0e", squares.tolerance));
    std::vector<double> n_crossings, la_us, normal_us, oblique_us;
    for (size_t i = 0; i < std::size(square_sizes); ++i) {
        const int n = square_sizes[i];
        const double c = timings.counter(square_name("la", n), "crossings");
        const double unit = timings.cpu_us(square_name("la", n));
        const double normal = timings.cpu_us(square_name("normal", n));
        const double oblique = timings.cpu_us(square_name("oblique", n));
        n_crossings.push_back(c);
        la_us.push_back(unit);
        normal_us.push_back(normal);
        oblique_us.push_back(oblique);
        table.add(format("%dx%d (%.0f crossings): LA unit", n, n, c), format("%.1f us", unit));
        table.add(format("%dx%d normal (S1-like)", n, n), format("%.2f LA (%.1f us)", normal / unit, normal));
        table.add(format("%dx%d oblique (S2-like)", n, n),
                  format("%.2f LA (%.1f us), %.0f factorizations, error %.1e", oblique / unit, oblique,
                         timings.counter(square_name("oblique", n), "factorizations"), squares.error[i]));
        table.add(format("%dx%d K_z pre-ordered: AMD / nested dissection", n, n),
                  format("%.1f / %.1f us, L %.0f / %.0f entries", timings.cpu_us(square_name("order-amd", n)),
                         timings.cpu_us(square_name("order-nd", n)),
                         timings.counter(square_name("order-amd", n), "factor_entries"),
                         timings.counter(square_name("order-nd", n), "factor_entries")));
    }
    const double e_la = fitted_exponent(n_crossings, la_us);
    const double e_normal = fitted_exponent(n_crossings, normal_us);
    const double e_oblique = fitted_exponent(n_crossings, oblique_us);
    table.add("exponent of time vs crossings: LA unit", format("%.2f", e_la));
    table.add("exponent of time vs crossings: normal", format("%.2f", e_normal),
              format("<= %.1f", exponent_target), pass_if(std::isfinite(e_normal), e_normal <= exponent_target));
    table.add("exponent of time vs crossings: oblique", format("%.2f", e_oblique),
              format("<= %.1f", exponent_target), pass_if(std::isfinite(e_oblique), e_oblique <= exponent_target));
    return table;
}

/// Runs `points` simulations of the scene; the symbol callgrind toggles collection on.
[[gnu::noinline]] double profile_points(const Scene& scene, int points) {
    double sum = 0.0;
    for (int i = 0; i < points; ++i) sum += simulate(scene).stiffness_N_per_mm;
    return sum;
}

int run_profile(const std::string& which, int points, double tolerance) {
    Scene scene;
    if (which == "S1") {
        scene = scene_s1();
    } else if (which == "S2") {
        scene = scene_s2(tolerance > 0.0 ? tolerance : choose_s2_tolerance().tolerance);
    } else if (which == "S3") {
        scene = scene_s3();
    } else if (which.rfind("normal-", 0) == 0) {
        scene = square_scene(std::stoi(which.substr(7)), false, reference_tolerance);
    } else if (which.rfind("oblique-", 0) == 0) {
        const std::vector<int> sizes(std::begin(square_sizes), std::end(square_sizes));
        scene = square_scene(std::stoi(which.substr(8)), true,
                             tolerance > 0.0 ? tolerance : choose_square_tolerance(sizes).tolerance);
    } else {
        std::cerr << "--profile: expected S1, S2, S3, normal-N or oblique-N, got " << which << '\n';
        return 2;
    }
    const Result warm = simulate(scene);
    const auto start = std::chrono::steady_clock::now();
    const double sum = profile_points(scene, points);
    const std::chrono::duration<double, std::micro> elapsed = std::chrono::steady_clock::now() - start;
    std::printf("%s: %d points, %.1f us per point, plan %s, %d factorizations, %d solves, %d increments, "
                "checksum %.6g\n",
                which.c_str(), points, elapsed.count() / points, warm.plan.c_str(), warm.factorizations,
                warm.solves, warm.increments, sum);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::string table_tsv, profile;
    int profile_points_count = 100;
    double profile_tolerance = 0.0;
    // Defaults first, so that flags on the command line override them.
    std::vector<char*> args{argv[0]};
    std::string defaults[] = {"--benchmark_repetitions=7", "--benchmark_enable_random_interleaving=true",
                              "--benchmark_report_aggregates_only=true"};
    for (std::string& d : defaults) args.push_back(d.data());
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--table-tsv=", 0) == 0)
            table_tsv = arg.substr(std::strlen("--table-tsv="));
        else if (arg.rfind("--profile=", 0) == 0)
            profile = arg.substr(std::strlen("--profile="));
        else if (arg.rfind("--profile-tolerance=", 0) == 0)
            profile_tolerance = std::stod(arg.substr(std::strlen("--profile-tolerance=")));
        else if (arg.rfind("--profile-points=", 0) == 0)
            profile_points_count = std::stoi(arg.substr(std::strlen("--profile-points=")));
        else
            args.push_back(argv[i]);
    }
    try {
        if (!profile.empty()) return run_profile(profile, profile_points_count, profile_tolerance);

        int count = static_cast<int>(args.size());
        benchmark::Initialize(&count, args.data());
        if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;

        const ToleranceChoice s2 = choose_s2_tolerance();
        const SquareToleranceChoice squares =
            choose_square_tolerance(std::vector<int>(std::begin(square_sizes), std::end(square_sizes)));
        register_benchmarks(s2.tolerance, squares.tolerance);
        CollectingReporter reporter;
        benchmark::RunSpecifiedBenchmarks(&reporter);
        benchmark::Shutdown();

        const SummaryTable table = summarise(reporter, s2, squares);
        std::cout << '\n';
        table.print(std::cout);
        if (!table_tsv.empty()) {
            std::ofstream out(table_tsv);
            table.write_tsv(out);
            if (!out) throw std::runtime_error("cannot write " + table_tsv);
        }
    } catch (const std::exception& e) {
        std::cerr << "stringbed_bench: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
