#include "compare.hpp"
#include "../io/row.hpp"

#include "../io/csv.hpp"
#include "../io/parse.hpp"
#include "../io/partial_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace stringbed::sweeps {
namespace {

/// Whether `file` (a file name) is one the tool writes with columns of its own: the lists below
/// hold for those only. A table (NAME.csv) heads its cells with swept values or its value's name
/// (a mean of slipped is headed "slipped"), so its columns are judged by their cells.
bool own_file(std::string_view file)
{
    return file == "points.csv" || file == "field.csv" || file == "curve.csv" || file == "summary.csv" ||
           file == "converge.csv";
}

template <std::size_t N>
bool listed(const std::array<std::string_view, N>& list, std::string_view name)
{
    return std::find(list.begin(), list.end(), name) != list.end();
}

/// Columns of the files the tool writes that hold counts or indices (points.csv, field.csv,
/// curve.csv, summary.csv): compared exactly whatever the tolerance.
constexpr std::array<std::string_view, 14> integer_columns{
    "point",     "slipped",   "crossings", "increments", "factorizations", "solves",       "load_main",
    "load_cross", "main",     "cross",     "step",       "count",          "point_of_min", "point_of_max"};

/// Columns of the files the tool writes that hold measured or computed numbers (points.csv,
/// field.csv, curve.csv, summary.csv, converge.csv): compared with the tolerance even when every
/// cell is a whole number, as a stiffness of exactly 50 N/mm is written "50".
constexpr std::array<std::string_view, 22> number_columns{
    "stiffness_N_per_mm", "stiffness_lb_per_in", "deflection_mm", "max_slide_mm", "mean_main_spacing_mm",
    "mean_cross_spacing_mm", "bed_area_mm2", "stiffness_error", "deflection_error", "residual", "condition",
    "x_mm", "y_mm", "ux_mm", "uy_mm", "uz_mm", "force_N", "min", "mean", "max", "error", "error_estimate"};

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
};

Table read_table(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw CompareError("cannot open " + path.string());
    }
    Table table;
    CsvReader reader(in);
    std::vector<std::string> fields;
    try {
        if (!reader.next(table.header)) {
            throw CompareError(path.string() + ": empty file, expected a header line");
        }
        std::set<std::string> names;
        for (const auto& name : table.header) {
            if (!names.insert(name).second) {
                throw CompareError(path.string() + ":1: column \"" + name + "\" appears twice");
            }
        }
        while (reader.next(fields)) {
            if (fields.size() != table.header.size()) {
                throw CompareError(path.string() + ":" + std::to_string(reader.line()) + ": " +
                                 std::to_string(fields.size()) + " fields, the header has " +
                                 std::to_string(table.header.size()));
            }
            table.rows.push_back(fields);
        }
    } catch (const CompareError&) {
        throw;
    } catch (const CsvError& error) {
        throw CompareError(error.where(path.string()));
    } catch (const std::runtime_error& error) {
        throw CompareError(path.string() + ": " + error.what());
    }
    return table;
}

enum class Kind { integer, number, text };

/// A decimal integer of any length ("-42", "123456789012345678901234"), in its canonical form:
/// without a sign for zero and without leading zeros; nullopt for anything else ("1.0", "+1").
std::optional<std::string> decimal_integer(std::string_view cell)
{
    const bool negative = !cell.empty() && cell.front() == '-';
    std::string_view digits = cell.substr(negative ? 1 : 0);
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        return std::nullopt;
    }
    const std::size_t first = std::min(digits.find_first_not_of('0'), digits.size() - 1);
    digits.remove_prefix(first);
    return (negative && digits != "0" ? "-" : "") + std::string(digits);
}

/// How far apart two different canonical decimal_integer strings are, from the digits
/// themselves (beyond 2^53 two integers that differ can be one double, and beyond 1e308 none is),
/// each to about 15 digits: |a - b|, max(|a|, |b|) (either infinite beyond the largest double)
/// and their ratio (finite at any length).
struct IntegerGap {
    double difference, magnitude, relative;
};
IntegerGap integer_gap(const std::string& a, const std::string& b)
{
    const bool neg_a = a.front() == '-', neg_b = b.front() == '-';
    std::string x = a.substr(neg_a ? 1 : 0), y = b.substr(neg_b ? 1 : 0);  // magnitudes
    const auto less = [](const std::string& p, const std::string& q) {
        return p.size() != q.size() ? p.size() < q.size() : p < q;
    };
    if (less(x, y)) std::swap(x, y);  // x the larger magnitude
    // The difference's magnitude: |x| - |y| for the same sign, |x| + |y| otherwise, digit by digit.
    std::string d(x.size() + 1, '0');
    int carry = 0;
    for (std::size_t k = 0; k < d.size(); ++k) {
        const int dx = k < x.size() ? x[x.size() - 1 - k] - '0' : 0;
        const int dy = k < y.size() ? y[y.size() - 1 - k] - '0' : 0;
        int digit = neg_a == neg_b ? dx - dy - carry : dx + dy + carry;
        carry = neg_a == neg_b ? (digit < 0 ? 1 : 0) : (digit >= 10 ? 1 : 0);
        digit += neg_a == neg_b ? (digit < 0 ? 10 : 0) : (digit >= 10 ? -10 : 0);
        d[d.size() - 1 - k] = static_cast<char>('0' + digit);
    }
    d.erase(0, std::min(d.find_first_not_of('0'), d.size() - 1));
    // Each as m * 10^e with m from its first 17 digits.
    const auto leading = [](const std::string& digits, int& exponent) {
        const std::size_t n = std::min<std::size_t>(digits.size(), 17);
        exponent = static_cast<int>(digits.size() - n);
        return *parse_double(digits.substr(0, n));
    };
    int e_d = 0, e_x = 0;
    const double m_d = leading(d, e_d), m_x = leading(x, e_x);
    return {m_d * std::pow(10.0, e_d), m_x * std::pow(10.0, e_x), m_d / m_x * std::pow(10.0, e_d - e_x)};
}

/// |a - b| <= atol + rtol * max(|a|, |b|), given the difference, the larger magnitude and their
/// ratio: as written while the difference is finite (atol and the difference in the same unit:
/// 7 against 4 at atol 3 is equal), else divided by the magnitude (1e308 against -1e308).
bool within(double difference, double magnitude, double relative, double rtol, double atol)
{
    if (std::isfinite(difference) && difference <= atol) {
        return true;  // whatever the magnitude (10^400 against 10^400 + 1 at atol 1)
    }
    if (std::isfinite(difference) && std::isfinite(magnitude)) {
        return difference <= atol + rtol * magnitude;
    }
    // Two whole numbers beyond the largest double whose ratio reads 0 (below the least double)
    // still differ: within any rtol but 0.
    if (relative == 0.0) {
        return rtol > 0.0;
    }
    return relative <= rtol + (std::isfinite(magnitude) ? atol / magnitude : 0.0);
}

/// How a column compares (`own`: of one of the tool's own files, own_file): integer when it is a
/// count of such a file; else, when every non-empty cell of both files is a number, a number
/// column, unless it is none of the own files' number columns, has no tolerance of its own
/// (`tolerance_given`) and every cell is a whole number (a table of counts, a swept count): then
/// integer. Text otherwise.
Kind kind_of(bool own, std::string_view name, const Table& a, std::size_t column_a, const Table& b,
             std::size_t column_b, bool tolerance_given)
{
    if (own && listed(integer_columns, name)) {
        return Kind::integer;
    }
    const bool measured = tolerance_given || (own && listed(number_columns, name));
    bool all_integers = true;
    bool any_cell = false;
    const auto scan = [&](const Table& table, std::size_t column) {
        for (const auto& row : table.rows) {
            const std::string& cell = row[column];
            if (cell.empty()) {
                continue;
            }
            any_cell = true;
            if (!decimal_integer(cell)) {
                all_integers = false;
                if (!parse_double(cell)) {
                    return false;
                }
            }
        }
        return true;
    };
    if (!scan(a, column_a) || !scan(b, column_b)) {
        return Kind::text;
    }
    if (!any_cell) {
        return Kind::text;
    }
    return all_integers && !measured ? Kind::integer : Kind::number;
}

std::string scientific(double value)
{
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                      std::chars_format::scientific, 2);
    return {buffer.data(), result.ptr};
}

/// A cell as shown in a difference line: line breaks escaped, empty shown as "(empty)".
std::string shown(const std::string& cell)
{
    if (cell.empty()) {
        return "(empty)";
    }
    std::string text;
    for (const char c : cell) {
        if (c == '\n') {
            text += "\\n";
        } else if (c == '\r') {
            text += "\\r";
        } else {
            text.push_back(c);
        }
    }
    return text;
}

class Report {
public:
    Report(std::ostream& out, std::size_t max_reported) : m_out(out), m_max(max_reported) {}

    void difference(const std::string& line)
    {
        if (m_count < m_max) {
            m_out << line << '\n';
        }
        ++m_count;
    }
    [[nodiscard]] std::size_t count() const { return m_count; }
    void finish_list() const
    {
        if (m_count > m_max) {
            m_out << "... and " << (m_count - m_max) << " more difference"
                  << (m_count - m_max == 1 ? "" : "s") << '\n';
        }
    }

private:
    std::ostream& m_out;
    std::size_t m_max;
    std::size_t m_count = 0;
};

/// Whether two cells of a column are equal; `relative` receives the relative difference of two
/// numbers that differ.
bool cells_equal(const std::string& a, const std::string& b, Kind kind, double rtol, double atol,
                 std::string& relative)
{
    relative.assign(1, '-');  // not = "-": GCC 12 -O3 warns falsely (-Wrestrict)
    if (a == b) {
        return true;
    }
    if (kind == Kind::text) {
        return false;
    }
    if (kind == Kind::integer) {
        // Digit by digit: beyond 2^53 (or 64 bits) two integers that differ can read as one double.
        const auto x = decimal_integer(a);
        const auto y = decimal_integer(b);
        if (x && y) {
            if (*x == *y) {
                return true;
            }
            relative = scientific(integer_gap(*x, *y).relative);
        }
        return false;
    }
    if (const auto i = decimal_integer(a), j = decimal_integer(b); i && j) {
        // Two whole numbers: the relative difference from their digits, which beyond 2^53 can
        // read as one double (and beyond 1e308 as none).
        if (*i == *j) {
            return true;
        }
        const IntegerGap gap = integer_gap(*i, *j);
        if (within(gap.difference, gap.magnitude, gap.relative, rtol, atol)) {
            return true;
        }
        relative = scientific(gap.relative);
        return false;
    }
    const auto x = parse_double(a);
    const auto y = parse_double(b);
    if (!x || !y) {
        return false;
    }
    if (!std::isfinite(*x) || !std::isfinite(*y)) {
        return *x == *y;  // inf equals only inf: a tolerance scaled by an infinity would pass anything
    }
    const double scale = std::max(std::abs(*x), std::abs(*y));
    if (scale == 0.0) {
        return true;  // 0 and -0
    }
    // The ratio divides each by the scale first: the difference of two numbers near the largest
    // double overflows (1e308 against -1e308 differ by 2 in it).
    const double relative_difference = std::abs(*x / scale - *y / scale);
    if (within(std::abs(*x - *y), scale, relative_difference, rtol, atol)) {
        return true;
    }
    relative = scientific(relative_difference);
    return false;
}

/// A `point` cell as a key: an integer in its canonical form ("01" is point 1, as the column
/// compares), anything else as written.
std::string point_key(const std::string& cell)
{
    auto canonical = decimal_integer(cell);
    return canonical ? std::move(*canonical) : cell;
}

/// The `point` cells of a table, as keys, when they identify its rows (present, non-empty and
/// unique).
std::optional<std::unordered_map<std::string, std::size_t>> point_index(const Table& table)
{
    const auto it = std::find(table.header.begin(), table.header.end(), "point");
    if (it == table.header.end()) {
        return std::nullopt;
    }
    const auto column = static_cast<std::size_t>(it - table.header.begin());
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
        const std::string& cell = table.rows[row][column];
        if (cell.empty() || !index.try_emplace(point_key(cell), row).second) {
            return std::nullopt;
        }
    }
    return index;
}

/// The first record of a CSV file: its header (none when it cannot be read; read_table says why).
std::vector<std::string> file_header(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::vector<std::string> header;
    try {
        CsvReader reader(in);
        reader.next(header);
    } catch (const std::runtime_error&) {
        header.clear();
    }
    return header;
}

/// Each file to compare, and whether it counts as one of the tool's own (own_file): in a pair of
/// single files, only when both have that name, so that A against B judges as B against A.
struct Compared {
    std::filesystem::path path;
    bool own;
};

/// Refuses a tolerance for a column that none of `files` has (a typo, not a looser check) or that
/// every file holding it has as a count. Before anything is compared, so that no difference is
/// printed first.
void check_tolerance_columns(const CompareOptions& options, const std::vector<Compared>& files)
{
    std::set<std::string> columns;    // of every file
    std::set<std::string> loosened;   // those a tolerance can apply to: not a count of an own file
    for (const auto& [file, own] : files) {
        const auto header = file_header(file);
        columns.insert(header.begin(), header.end());
        for (const auto& name : header)
            if (!own || !listed(integer_columns, name)) loosened.insert(name);
    }
    for (const auto* given : {&options.column_rtol, &options.column_atol}) {
        for (const auto& [column, _] : *given) {
            const std::string flag = given == &options.column_rtol ? "--rtol " : "--atol ";
            if (columns.count(column) == 0) {
                throw CompareError(flag + column + "=...: no compared file has a column " + column);
            }
            if (loosened.count(column) == 0) {
                throw CompareError(flag + column + "=...: " + column + " holds counts or indices, which compare exactly");
            }
        }
    }
}

void compare_tables(const std::string& label, bool own, const Table& a, const Table& b,
                    const CompareOptions& options, Report& report)
{
    struct Column {
        std::string name;
        std::size_t in_a;
        std::size_t in_b;
        Kind kind;
        double rtol;
        double atol;
    };
    std::vector<Column> columns;
    for (std::size_t i = 0; i < a.header.size(); ++i) {
        const std::string& name = a.header[i];
        if (is_timing_column(name)) {
            continue;
        }
        const auto it = std::find(b.header.begin(), b.header.end(), name);
        if (it == b.header.end()) {
            report.difference(label + ": column " + name + " only in A");
            continue;
        }
        const auto j = static_cast<std::size_t>(it - b.header.begin());
        const bool own_tolerance = options.column_rtol.contains(name) || options.column_atol.contains(name);
        columns.push_back({name, i, j, kind_of(own, name, a, i, b, j, own_tolerance), options.rtol_of(name),
                           options.atol_of(name)});
    }
    for (const auto& name : b.header) {
        if (!is_timing_column(name) &&
            std::find(a.header.begin(), a.header.end(), name) == a.header.end()) {
            report.difference(label + ": column " + name + " only in B");
        }
    }

    // Rows pair up by point when both files have a point column that identifies their rows,
    // by position otherwise.
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    const auto index_a = point_index(a);
    const auto index_b = point_index(b);
    const bool by_point = index_a && index_b;
    if (by_point) {
        const auto point_a = static_cast<std::size_t>(
            std::find(a.header.begin(), a.header.end(), "point") - a.header.begin());
        const auto point_b = static_cast<std::size_t>(
            std::find(b.header.begin(), b.header.end(), "point") - b.header.begin());
        for (std::size_t row = 0; row < a.rows.size(); ++row) {
            const std::string& point = a.rows[row][point_a];
            const auto it = index_b->find(point_key(point));
            if (it == index_b->end()) {
                report.difference(label + ": point=" + point + ": row only in A");
            } else {
                pairs.emplace_back(row, it->second);
            }
        }
        for (const auto& row : b.rows) {
            if (!index_a->contains(point_key(row[point_b]))) {
                report.difference(label + ": point=" + row[point_b] + ": row only in B");
            }
        }
    } else {
        const std::size_t common = std::min(a.rows.size(), b.rows.size());
        for (std::size_t row = 0; row < common; ++row) {
            pairs.emplace_back(row, row);
        }
        for (std::size_t row = common; row < a.rows.size(); ++row) {
            report.difference(label + ": row " + std::to_string(row + 1) + ": only in A");
        }
        for (std::size_t row = common; row < b.rows.size(); ++row) {
            report.difference(label + ": row " + std::to_string(row + 1) + ": only in B");
        }
    }

    const auto row_name = [&](std::size_t row) {
        if (by_point) {
            const auto it = std::find(a.header.begin(), a.header.end(), "point");
            return "point=" + a.rows[row][static_cast<std::size_t>(it - a.header.begin())];
        }
        std::string name = "row " + std::to_string(row + 1);
        if (!a.header.empty()) {
            name += " (" + a.header[0] + "=" + shown(a.rows[row][0]) + ")";
        }
        return name;
    };
    std::string relative;
    for (const auto& [row_a, row_b] : pairs) {
        for (const auto& column : columns) {
            const std::string& x = a.rows[row_a][column.in_a];
            const std::string& y = b.rows[row_b][column.in_b];
            if (!cells_equal(x, y, column.kind, column.rtol, column.atol, relative)) {
                report.difference(label + ": " + row_name(row_a) + ": " + column.name + ": " +
                                  shown(x) + " vs " + shown(y) + " (relative difference " +
                                  relative + ")");
            }
        }
    }
}

std::vector<std::string> csv_files(const std::filesystem::path& directory)
{
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(directory)) {
        if (entry.is_regular_file() && entry.path().extension() == ".csv") {
            names.push_back(entry.path().filename().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

double parse_tolerance(std::string_view text, std::string_view flag, std::string_view argument)
{
    const auto value = parse_double(text);
    if (!value || !std::isfinite(*value) || *value < 0.0) {
        throw std::invalid_argument(std::string(flag) + " " + std::string(argument) +
                                    ": expected X or COLUMN=X with X a number >= 0");
    }
    return *value;
}

void set_tolerance(std::string_view argument, std::string_view flag, double& fallback,
                   std::map<std::string, double, std::less<>>& per_column)
{
    const auto equals = argument.rfind('=');
    if (equals == std::string_view::npos) {
        fallback = parse_tolerance(argument, flag, argument);
        return;
    }
    const std::string_view column = argument.substr(0, equals);
    if (column.empty()) {
        throw std::invalid_argument(std::string(flag) + " " + std::string(argument) +
                                    ": empty column name before '='");
    }
    per_column[std::string(column)] = parse_tolerance(argument.substr(equals + 1), flag, argument);
}

}  // namespace

void CompareOptions::set_rtol(std::string_view argument)
{
    set_tolerance(argument, "--rtol", rtol, column_rtol);
}

void CompareOptions::set_atol(std::string_view argument)
{
    set_tolerance(argument, "--atol", atol, column_atol);
}

double CompareOptions::rtol_of(std::string_view column) const
{
    const auto it = column_rtol.find(column);
    return it == column_rtol.end() ? rtol : it->second;
}

double CompareOptions::atol_of(std::string_view column) const
{
    const auto it = column_atol.find(column);
    return it == column_atol.end() ? atol : it->second;
}

int compare_results(const std::filesystem::path& a, const std::filesystem::path& b,
                    const CompareOptions& options, std::ostream& out)
{
    // The differences are held until every file has been read: an unreadable one later on gives
    // its error alone, not differences without a verdict.
    std::ostringstream differences;
    Report report(differences, options.max_reported);
    std::size_t files = 0;
    std::set<std::string> differing_files;
    try {
        std::error_code error;
        const bool dir_a = std::filesystem::is_directory(a, error);
        const bool dir_b = std::filesystem::is_directory(b, error);
        for (const auto& path : {a, b}) {
            if (!std::filesystem::exists(path, error)) {
                throw CompareError("no such file or directory: " + path.string());
            }
        }
        if (dir_a != dir_b) {
            throw CompareError("cannot compare a directory with a file: " + a.string() + " and " +
                             b.string());
        }
        if (dir_a) {
            const auto names_a = csv_files(a);
            const auto names_b = csv_files(b);
            if (names_a.empty() && names_b.empty()) {
                throw CompareError("no .csv file in " + a.string() + " or " + b.string());
            }
            std::vector<std::string> names;
            std::set_union(names_a.begin(), names_a.end(), names_b.begin(), names_b.end(),
                           std::back_inserter(names));
            std::vector<Compared> all;
            for (const auto& name : names_a) all.push_back({a / name, own_file(name)});
            for (const auto& name : names_b) all.push_back({b / name, own_file(name)});
            check_tolerance_columns(options, all);
            for (const auto& name : names) {
                const bool in_a = std::binary_search(names_a.begin(), names_a.end(), name);
                const bool in_b = std::binary_search(names_b.begin(), names_b.end(), name);
                const std::size_t before = report.count();
                if (!in_a || !in_b) {
                    report.difference(name + ": file only in " + (in_a ? "A" : "B"));
                } else {
                    ++files;
                    const Table table_a = read_table(a / name);  // A's error first when both are bad
                    const Table table_b = read_table(b / name);
                    compare_tables(name, own_file(name), table_a, table_b, options, report);
                }
                if (report.count() != before) {
                    differing_files.insert(name);
                }
            }
        } else {
            files = 1;
            const bool own = a.filename() == b.filename() && own_file(a.filename().string());
            check_tolerance_columns(options, {{a, own}, {b, own}});
            const Table table_a = read_table(a);
            const Table table_b = read_table(b);
            compare_tables(a.filename().string(), own, table_a, table_b, options, report);
        }
    } catch (const CompareError&) {
        throw;
    } catch (const std::exception& error) {  // a file-system failure, as "PATH: REASON"
        throw CompareError(error_text(error));
    }
    report.finish_list();
    out << differences.str();
    const std::string tolerances =
        "(rtol " + format_number(options.rtol) + ", atol " + format_number(options.atol) + ")";
    if (report.count() == 0) {
        out << "equal: " << files << " file" << (files == 1 ? "" : "s") << " compared "
            << tolerances << '\n';
        return compare_equal;
    }
    const std::size_t differing = std::max<std::size_t>(differing_files.size(), 1);
    out << "different: " << report.count() << " difference" << (report.count() == 1 ? "" : "s")
        << " in " << differing << " file" << (differing == 1 ? "" : "s") << " " << tolerances
        << '\n';
    return compare_different;
}

}  // namespace stringbed::sweeps
