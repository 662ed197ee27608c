#pragma once
/// @file
/// The aggregated tables of a sweep, computed from its points.csv: the pivots a config declares
/// under "tables" and summary.csv, which every run gets. Layouts are described in docs/tables.md.

#include "../config/config.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace stringbed::sweeps {

/// Writes out_dir/NAME.csv for each table of `config` and out_dir/summary.csv; see the overload.
void write_tables(const Config& config, const std::filesystem::path& points_csv,
                  const std::filesystem::path& out_dir);

/// Reads points_csv once, streaming (memory grows with the tables' sizes, not with the number of
/// points), then writes each table and summary.csv through write_file_aside (partial_file.hpp),
/// so a reader never sees a half-written file.
///
/// A table is a pivot: one row per distinct cell of the `rows` column, one column per distinct
/// cell of the `columns` column (header "PATH=VALUE"), each cell the `reduce` of the `value`
/// column over the points of that row and column whose status is "ok" and whose value is not
/// empty. Without `columns`, a single column named by `value`. Rows and columns come in the order
/// of their first appearance in points_csv. A cell with no such point is empty ("0" for count).
/// count counts non-empty cells and so accepts any column; the other reduces need numbers.
///
/// summary.csv: header name,count,min,mean,max,point_of_min,point_of_max; one row per numeric
/// result column (the columns after "message", timings *_ms and text columns left out) over the
/// ok points, then one row "status=S" per status S with its number of points in `count`
/// ("status=ok" first, the others in alphabetical order). point_of_min/max: the first point
/// reaching the extreme.
///
/// Throws std::runtime_error naming the file (and line) for an unreadable points_csv, a row with
/// the wrong number of fields or a value that is not a number, and naming the table and key for
/// a table whose rows, columns or value is not a column of points_csv (with the nearest column
/// name), an unknown reduce, or a name that is not a plain file stem or is taken ("points",
/// "summary", another table). Throws IoError when a file cannot be written.
void write_tables(const std::vector<TableSpec>& tables, const std::filesystem::path& points_csv,
                  const std::filesystem::path& out_dir);

/// The tables of write_tables, accumulated one row of points.csv at a time, so that a run can
/// build them from its rows as it appends them instead of reading the file back at the end. The
/// same rows in the same order give the same bytes as write_tables on the file they make.
class TableBuilder {
public:
    /// Checks the tables against `header` as write_tables does; `file` names points.csv in the
    /// errors of add().
    TableBuilder(const std::vector<TableSpec>& tables, const std::vector<std::string>& header,
                 std::string file);
    TableBuilder(TableBuilder&&) noexcept;
    TableBuilder& operator=(TableBuilder&&) noexcept;
    ~TableBuilder();

    /// Adds one data row, `line` its line in the file (the header is line 1); `fields` has one
    /// cell per header column. Throws std::runtime_error for a table value that is not a number.
    void add(const std::vector<std::string>& fields, long line);

    /// Writes NAME.csv for each table and summary.csv into out_dir (created if missing).
    void write(const std::filesystem::path& out_dir) const;

private:
    struct State;
    std::unique_ptr<State> m_state;
};

/// The checks write_tables makes before reading any row, against the header points.csv will have
/// (points_header() of io/row.hpp), so that a run can refuse a bad table before it starts.
/// Throws std::runtime_error with the same messages, naming the columns "of points.csv".
void check_tables(const std::vector<TableSpec>& tables, const std::vector<std::string>& header);

}  // namespace stringbed::sweeps
