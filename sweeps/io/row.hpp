#pragma once
/// @file
/// The columns of the files a sweep writes, defined once: the runner, resume and merge all build
/// their headers here, so a resumed or merged file cannot drift from a fresh one.

#include "engine/geometry/head.hpp"
#include "engine/scene.hpp"
#include "engine/solver/result.hpp"
#include "parse.hpp"

#include <optional>

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace stringbed::sweeps {

/// points.csv starts with these two columns, then one column per swept path, then result_columns.
inline constexpr std::array<std::string_view, 2> point_key_columns{"point", "parameter_hash"};

/// The result columns of points.csv, after the swept parameters. mean_main_spacing_mm,
/// mean_cross_spacing_mm and bed_area_mm2 are pattern_stats of the point's bed
/// (engine/geometry/head.hpp; a mean gap is empty for a family of one string); load_main and
/// load_cross are the crossing the load resolved to. These five describe the scene, not its
/// solution: they are written whenever the point's scene was built, even when the solve failed.
inline constexpr std::array<std::string_view, 22> result_columns{
    "status",               "message",
    "stiffness_N_per_mm",   "stiffness_lb_per_in",
    "deflection_mm",        "max_slide_mm",
    "slipped",              "crossings",
    "mean_main_spacing_mm", "mean_cross_spacing_mm",
    "bed_area_mm2",         "load_main",
    "load_cross",           "increments",
    "factorizations",       "solves",
    "stiffness_error",      "deflection_error",
    "residual",             "condition",
    "plan",                 "wall_ms"};

inline constexpr std::array<std::string_view, 9> field_columns{
    "point", "main", "cross", "x_mm", "y_mm", "ux_mm", "uy_mm", "uz_mm", "slipped"};

inline constexpr std::array<std::string_view, 4> curve_columns{"point", "step", "force_N",
                                                               "deflection_mm"};

/// One point's curve.csv rows as read back, in file order. The curve is whole when its steps
/// run 0, 1, 2, ... without a gap and the last is at the scene's full force: every method's curve
/// of an ok point ends at full load (the force is the load fraction times F, and the last
/// fraction is exactly 1: the paper's n / increments, the adaptive trace's end), so a curve cut
/// short or missing a row is told from a whole one.
struct CurveTally {
    std::size_t rows = 0;
    bool in_order = true;
    double last_force_N = 0.0;

    /// The point's next row, with curve_columns (its step and force; a cell that is not a
    /// number breaks the order).
    void add(const std::vector<std::string>& row)
    {
        const std::optional<double> step = parse_double(row[1]), force_N = parse_double(row[2]);
        in_order = in_order && step && force_N && *step == static_cast<double>(rows);
        last_force_N = force_N.value_or(0.0);
        ++rows;
    }
    [[nodiscard]] bool whole(double full_force_N) const
    {
        return rows > 0 && in_order && last_force_N == full_force_N;
    }
};

/// Which of an ok point's field.csv and curve.csv rows are missing: a point whose scene asks for
/// an output writes one field row per crossing and a whole curve (CurveTally; the field first
/// when both are short). Resume and merge judge kept rows by it.
enum class MissingRows { none, field, curve };
[[nodiscard]] inline MissingRows missing_rows(bool wants_field, bool wants_curve, std::size_t crossings,
                                              std::size_t field_rows, bool curve_whole)
{
    if (wants_field && field_rows != crossings) return MissingRows::field;
    if (wants_curve && !curve_whole) return MissingRows::curve;
    return MissingRows::none;
}

/// The stems of the CSV files the tool writes itself (STEM.csv), which no table may take: a
/// run's, and converge's study (whose folder a run refuses).
inline constexpr std::array<std::string_view, 5> run_file_stems{"points", "summary", "field", "curve", "converge"};

/// A file name stem as a file system that ignores case sees it ("Points" and "points" name one
/// file on macOS and Windows), for comparing table names with each other and with run_file_stems.
[[nodiscard]] inline std::string folded_stem(std::string_view stem) {
    std::string folded(stem);
    for (char& c : folded)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return folded;
}

/// 1 N/mm in lb/in: 25.4 mm per inch over 4.4482216152605 N per pound-force (exact definitions).
[[nodiscard]] double to_lb_per_in(double stiffness_N_per_mm);

/// Columns holding timings (named *_ms): the only cells that may differ between two runs of the
/// same config.
[[nodiscard]] bool is_timing_column(std::string_view name);

/// The header of points.csv for these swept paths (Expansion::paths()). Defined here, so that the
/// config code (which checks a table's value against it) needs none of the runner's sources.
[[nodiscard]] inline std::vector<std::string> points_header(const std::vector<std::string>& paths)
{
    std::vector<std::string> header(point_key_columns.begin(), point_key_columns.end());
    header.insert(header.end(), paths.begin(), paths.end());
    header.insert(header.end(), result_columns.begin(), result_columns.end());
    return header;
}

/// A swept value as a cell: strings unquoted, numbers via format_number, booleans true/false,
/// null (no value) empty, anything else as its compact JSON dump.
[[nodiscard]] std::string parameter_cell(const nlohmann::json& value);

/// What points.csv reports of a point's scene besides its swept values.
struct SceneFigures {
    PatternStats pattern;  ///< pattern_stats of the bed
    Crossing load_at;      ///< the loaded crossing, as resolved
};

/// The figures of a built scene.
[[nodiscard]] SceneFigures scene_figures(const Scene& scene);

/// What one point produced, ready to be written.
struct PointRecord {
    std::size_t index = 0;
    std::string parameter_hash;
    std::vector<nlohmann::json> values;  ///< in the order of Expansion::paths()
    std::string status;                  ///< to_string(Status), or "error" for an exception
    std::string message;
    Result result;        ///< numbers are written only when status is "ok"
    std::optional<SceneFigures> scene;  ///< set once the point's scene was built
    bool field_requested = false;
    bool curve_requested = false;
    double wall_ms = 0.0;

    [[nodiscard]] bool ok() const { return status == "ok"; }
};

/// The points.csv fields of a record, in points_header() order. A failed point has the cells of
/// its solution empty and keeps its status, message, plan, wall_ms and the five cells that
/// describe its scene (result_columns).
[[nodiscard]] std::vector<std::string> points_fields(const PointRecord& record);

/// The field.csv / curve.csv rows of a record (CSV text); none for a failed point, whose field
/// and curve stop short of full load.
[[nodiscard]] std::string field_rows(const PointRecord& record);
[[nodiscard]] std::string curve_rows(const PointRecord& record);

/// The header line of a file whose columns are `columns`.
template <std::size_t N>
[[nodiscard]] std::vector<std::string> header_of(const std::array<std::string_view, N>& columns)
{
    return {columns.begin(), columns.end()};
}

}  // namespace stringbed::sweeps
