#include "converge.hpp"

#include "../io/partial_file.hpp"
#include "../io/csv.hpp"
#include "engine/solver/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace stringbed::sweeps {

namespace {

double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

struct Timing {
    double wall_ms, cpu_ms;
};

/// Median wall and thread CPU time of one simulation, repeating until `min_ms` of CPU time have
/// passed (at least 3 runs). CPU time is what the point costs; wall time also holds what other
/// processes took from this core.
Timing time_point(const Scene& scene, const Plan& plan, double min_ms, Result& last) {
    std::vector<double> wall, cpu;
    double total = 0.0;
    while (wall.size() < 3 || (total < min_ms && wall.size() < 1000)) {
        const auto start = std::chrono::steady_clock::now();
        const double cpu_start = thread_cpu_ms();
        last = simulate(scene, plan);
        cpu.push_back(thread_cpu_ms() - cpu_start);
        wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        total += cpu.back();
    }
    return {median(wall), median(cpu)};
}

ConvergeRow row_of(const std::string& method, const std::string& setting, const Result& r, Timing t,
                   double reference) {
    ConvergeRow row;
    row.method = method;
    row.setting = setting;
    row.status = to_string(r.status);
    row.stiffness_N_per_mm = r.stiffness_N_per_mm;
    row.slipped = r.slipped;
    row.error = std::abs(r.stiffness_N_per_mm / reference - 1.0);
    row.error_estimate = r.stiffness_error;
    row.factorizations = r.factorizations;
    row.wall_ms = t.wall_ms;
    row.cpu_ms = t.cpu_ms;
    return row;
}

std::string xml_escape(const std::string& text) {
    std::string out;
    for (char ch : text) {
        switch (ch) {
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '&': out += "&amp;"; break;
            case '"': out += "&quot;"; break;
            default: out += ch;
        }
    }
    return out;
}

/// A small log-log line chart: error against time, one polyline per method.
std::string svg_plot(const ConvergeStudy& study, const std::string& title) {
    const double width = 720, height = 460, left = 80, right = 20, top = 40, bottom = 60;
    double xmin = 1e300, xmax = 0, ymin = 1e300, ymax = 0;
    for (const ConvergeRow& r : study.rows) {
        if (r.status != "ok" || !(r.error > 0) || !(r.cpu_ms > 0)) continue;
        xmin = std::min(xmin, r.cpu_ms), xmax = std::max(xmax, r.cpu_ms);
        ymin = std::min(ymin, r.error), ymax = std::max(ymax, r.error);
    }
    const bool none = xmax == 0;  // no setting with a positive error to place on log axes
    if (none) xmin = 1e-3, xmax = 1, ymin = 1e-12, ymax = 1;
    const double lx0 = std::floor(std::log10(xmin)), lx1 = std::ceil(std::log10(xmax));
    const double ly0 = std::floor(std::log10(ymin)), ly1 = std::ceil(std::log10(ymax));
    auto px = [&](double x) { return left + (std::log10(x) - lx0) / std::max(1.0, lx1 - lx0) * (width - left - right); };
    auto py = [&](double y) { return top + (ly1 - std::log10(y)) / std::max(1.0, ly1 - ly0) * (height - top - bottom); };
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    s << "<text x=\"" << width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << xml_escape(title) << "</text>\n";
    for (double e = lx0; e <= lx1; e += 1) {
        const double x = px(std::pow(10.0, e));
        s << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << height - bottom
          << "\" stroke=\"#ddd\"/><text x=\"" << x << "\" y=\"" << height - bottom + 16
          << "\" text-anchor=\"middle\">1e" << e << "</text>\n";
    }
    for (double e = ly0; e <= ly1; e += 1) {
        const double y = py(std::pow(10.0, e));
        s << "<line x1=\"" << left << "\" y1=\"" << y << "\" x2=\"" << width - right << "\" y2=\"" << y
          << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">1e" << e
          << "</text>\n";
    }
    s << "<text x=\"" << (left + width - right) / 2 << "\" y=\"" << height - 18
      << "\" text-anchor=\"middle\">CPU time per point, ms</text>\n";
    s << "<text transform=\"translate(18," << (top + height - bottom) / 2
      << ") rotate(-90)\" text-anchor=\"middle\">relative stiffness error</text>\n";
    const struct {
        const char* method;
        const char* colour;
    } series[] = {{"paper", "#d62728"}, {"adaptive", "#1f77b4"}};
    int legend = 0;
    for (const auto& line : series) {
        std::ostringstream points;
        for (const ConvergeRow& r : study.rows) {
            if (r.method != line.method || r.status != "ok" || !(r.error > 0)) continue;
            points << px(r.cpu_ms) << "," << py(r.error) << " ";
            s << "<circle cx=\"" << px(r.cpu_ms) << "\" cy=\"" << py(r.error) << "\" r=\"3\" fill=\"" << line.colour
              << "\"><title>" << r.method << " " << r.setting << "</title></circle>\n";
        }
        s << "<polyline fill=\"none\" stroke=\"" << line.colour << "\" stroke-width=\"2\" points=\"" << points.str()
          << "\"/>\n";
        const double ly = top + 16 + 18 * legend++;
        s << "<line x1=\"" << width - right - 150 << "\" y1=\"" << ly << "\" x2=\"" << width - right - 125 << "\" y2=\""
          << ly << "\" stroke=\"" << line.colour << "\" stroke-width=\"2\"/><text x=\"" << width - right - 118
          << "\" y=\"" << ly + 4 << "\">" << line.method << "</text>\n";
    }
    if (none) {
        // A scene without in-plane motion (a normal load, or no friction and no angle) is linear:
        // every setting of both methods is exact but for rounding, and an error of 0 has no place
        // on a log axis.
        s << "<text x=\"" << (left + width - right) / 2 << "\" y=\"" << (top + height - bottom) / 2
          << "\" text-anchor=\"middle\">no setting has a positive error: on this scene every one is exact "
             "(no in-plane motion) or failed</text>\n";
    }
    s << "</svg>\n";
    return s.str();
}

}  // namespace

ConvergeStudy run_converge(const Scene& scene, const ConvergeOptions& options) {
    ConvergeStudy study;
    Scene reference = scene;
    reference.solver.method = Method::adaptive;
    reference.solver.tolerance = options.reference_tolerance;
    reference.output = {};
    const Result ref = simulate(reference);
    if (ref.status != Status::ok)
        throw std::runtime_error(std::string("the reference solve failed: ") + to_string(ref.status) + ": " + ref.message);
    study.reference_stiffness_N_per_mm = ref.stiffness_N_per_mm;
    study.reference_slipped = ref.slipped;
    Scene s = scene;
    s.output = {};
    s.solver.method = Method::paper;
    for (int n : options.increments) {
        s.solver.increments = n;
        // The scheme alone is timed: its error estimate, an adaptive run of the same scene, is
        // what this study measures directly. The estimate a run reports comes from one more run.
        Plan scheme = plan_for(s);
        scheme.reference_error = false;
        Result r;
        const Timing t = time_point(s, scheme, options.min_time_ms, r);
        ConvergeRow row = row_of("paper", std::to_string(n), r, t, ref.stiffness_N_per_mm);
        row.error_estimate = simulate(s).stiffness_error;
        study.rows.push_back(std::move(row));
    }
    s.solver.method = Method::adaptive;
    for (double tol : options.tolerances) {
        s.solver.tolerance = tol;
        Result r;
        const Timing t = time_point(s, plan_for(s), options.min_time_ms, r);
        study.rows.push_back(row_of("adaptive", format_number(tol), r, t, ref.stiffness_N_per_mm));
    }
    return study;
}

void check_converge_output(const std::filesystem::path& dir) {
    check_output_directory(dir);
    std::error_code error;
    // A run's folder, finished or not, or one its shards run in (a merge will write there).
    std::string run;
    for (const char* name : {"manifest.json", "points.csv", ".points.csv.partial"})
        if (run.empty() && std::filesystem::exists(std::filesystem::symlink_status(dir / name, error))) run = name;
    if (run.empty() && std::filesystem::is_directory(dir, error)) {
        for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
            if (entry.path().filename().string().starts_with("shard-") && entry.is_directory(error)) {
                run = entry.path().filename().string();
                break;
            }
        }
    }
    if (!run.empty()) {
        throw OutputPathUnusable(dir.string() + " holds a run (" + run +
                                 "): a study there would stand among its results; choose another --out");
    }
    for (const char* name : {"converge.csv", "work-precision.svg"}) {
        // An earlier study's file is replaced; a folder under its name cannot be, and would fail
        // the second rename after the first had replaced the earlier table.
        if (std::filesystem::is_directory(dir / name, error)) {
            throw OutputPathUnusable((dir / name).string() +
                                     ": a folder, where the study writes a file; move it away or choose another --out");
        }
    }
}

void write_converge(const ConvergeStudy& study, const std::string& title, const std::filesystem::path& dir) {
    check_converge_output(dir);
    create_output_directory(dir);
    std::string csv = csv_row({"method", "setting", "status", "stiffness_N_per_mm", "slipped", "error",
                               "error_estimate", "factorizations", "wall_ms", "cpu_ms"});
    for (const ConvergeRow& r : study.rows)
        csv += csv_row({r.method, r.setting, r.status, format_number(r.stiffness_N_per_mm),
                        format_number(static_cast<long long>(r.slipped)), format_number(r.error),
                        format_number(r.error_estimate), format_number(static_cast<long long>(r.factorizations)),
                        format_number(r.wall_ms), format_number(r.cpu_ms)});
    // Both files are written and synced before either replaces an earlier study's; whatever
    // fails, no partial file is left (discarding a published file does nothing).
    PartialFile table = write_synced(dir, "converge.csv", csv);
    PartialFile plot;
    try {
        plot = write_synced(dir, "work-precision.svg", svg_plot(study, title));
        table.publish();
        plot.publish();
    } catch (...) {
        table.discard();
        plot.discard();
        throw;
    }
}

}  // namespace stringbed::sweeps
