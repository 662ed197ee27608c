#include "aggregate.hpp"

#include "../config/dotted_path.hpp"
#include "../io/partial_file.hpp"
#include "../io/row.hpp"
#include "../io/csv.hpp"
#include "../io/parse.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>

namespace stringbed::sweeps {
namespace {

constexpr std::size_t npos = static_cast<std::size_t>(-1);

/// The header of points.csv, with the column of each name.
struct Header {
    std::string file;
    std::vector<std::string> names;
    std::unordered_map<std::string, std::size_t> index;

    [[nodiscard]] std::size_t find(const std::string& name) const
    {
        const auto it = index.find(name);
        return it == index.end() ? npos : it->second;
    }

    /// The column `name`, or an error naming the table, its key and the nearest column.
    [[nodiscard]] std::size_t require(const std::string& name, const TableSpec& table,
                                      std::string_view key) const
    {
        const std::size_t column = find(name);
        if (column != npos) {
            return column;
        }
        std::string message = "table \"" + table.name + "\": " + std::string(key) + " \"" + name +
                              "\" is not a column of " + file;
        throw std::runtime_error(message + suggestion(name, names));
    }
};

/// A compensated (Neumaier) sum, added to in order.
struct CompensatedSum {
    double sum = 0.0;
    double compensation = 0.0;  // the low-order part lost by `sum`

    void add(double value)
    {
        const double total = sum + value;
        if (std::isfinite(total)) {
            compensation += std::abs(sum) >= std::abs(value) ? (sum - total) + value : (value - total) + sum;
        }
        sum = total;
    }
    [[nodiscard]] double total() const { return std::isfinite(sum) ? sum + compensation : sum; }
};

/// Count, compensated sum and extremes of a stream of doubles; results depend only on the order
/// of the values, so the same points.csv gives the same bytes.
struct Accumulator {
    long long count = 0;
    CompensatedSum plain;
    // The same sum of value * 2^-64, exact for every value above 2^-958: the mean of values near
    // the largest double, whose plain sum overflows, is still finite.
    CompensatedSum scaled;
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
    std::string point_of_min;
    std::string point_of_max;

    void add(double value, const std::string& point = {})
    {
        if (count == 0 || value < min) {
            min = value;
            point_of_min = point;
        }
        if (count == 0 || value > max) {
            max = value;
            point_of_max = point;
        }
        ++count;
        plain.add(value);
        scaled.add(std::ldexp(value, -64));
    }

    [[nodiscard]] double total() const { return plain.total(); }
    [[nodiscard]] double mean() const
    {
        const double total = plain.total();
        if (std::isfinite(total) || !std::isfinite(min) || !std::isfinite(max)) {
            return total / static_cast<double>(count);
        }
        return std::ldexp(scaled.total() / static_cast<double>(count), 64);  // the plain sum overflowed
    }

    [[nodiscard]] std::string cell(const std::string& reduce) const
    {
        if (reduce == "count") {
            return format_number(count);
        }
        if (count == 0) {
            return {};
        }
        if (reduce == "mean") {
            return format_number(mean());
        }
        if (reduce == "min") {
            return format_number(min);
        }
        if (reduce == "max") {
            return format_number(max);
        }
        return format_number(total());  // sum
    }
};

class Pivot {
public:
    Pivot(const TableSpec& spec, const Header& header) : m_spec(spec)
    {
        m_rows_column = header.require(spec.rows, spec, "rows");
        if (!spec.columns.empty()) {
            m_columns_column = header.require(spec.columns, spec, "columns");
        }
        m_value_column = header.require(spec.value, spec, "value");
        if (spec.columns.empty()) {
            m_column_keys.emplace_back();
        }
    }

    void add(const std::vector<std::string>& fields, bool ok, const std::string& file, long line)
    {
        const std::size_t row = key_index(m_row_index, m_row_keys, fields[m_rows_column]);
        std::size_t column = 0;
        if (m_columns_column != npos) {
            column = key_index(m_column_index, m_column_keys, fields[m_columns_column]);
        }
        if (m_cells.size() <= row) {
            m_cells.resize(row + 1);
        }
        if (m_cells[row].size() <= column) {
            m_cells[row].resize(column + 1);
        }
        const std::string& cell = fields[m_value_column];
        if (!ok || cell.empty()) {
            return;
        }
        if (m_spec.reduce == "count") {
            m_cells[row][column].add(0.0);  // counting needs no number: any column can be counted
            return;
        }
        const auto value = parse_double(cell);
        if (!value) {
            throw std::runtime_error(file + ":" + std::to_string(line) + ": table \"" +
                                     m_spec.name + "\": value column \"" + m_spec.value +
                                     "\" holds \"" + cell + "\", not a number");
        }
        m_cells[row][column].add(*value);
    }

    [[nodiscard]] std::string render() const
    {
        std::vector<std::string> fields{m_spec.rows};
        if (m_columns_column == npos) {
            fields.push_back(m_spec.value);
        } else {
            for (const auto& key : m_column_keys) {
                fields.push_back(m_spec.columns + "=" + key);
            }
        }
        std::string text = csv_row(fields);
        const Accumulator empty;
        for (std::size_t row = 0; row < m_row_keys.size(); ++row) {
            fields.assign(1, m_row_keys[row]);
            for (std::size_t column = 0; column < m_column_keys.size(); ++column) {
                const bool filled = column < m_cells[row].size();
                fields.push_back((filled ? m_cells[row][column] : empty).cell(m_spec.reduce));
            }
            text += csv_row(fields);
        }
        return text;
    }

    [[nodiscard]] const TableSpec& spec() const { return m_spec; }

private:
    static std::size_t key_index(std::unordered_map<std::string, std::size_t>& index,
                                 std::vector<std::string>& keys, const std::string& key)
    {
        const auto [it, inserted] = index.try_emplace(key, keys.size());
        if (inserted) {
            keys.push_back(key);
        }
        return it->second;
    }

    TableSpec m_spec;
    std::size_t m_rows_column = npos;
    std::size_t m_columns_column = npos;
    std::size_t m_value_column = npos;
    std::unordered_map<std::string, std::size_t> m_row_index;
    std::unordered_map<std::string, std::size_t> m_column_index;
    std::vector<std::string> m_row_keys;
    std::vector<std::string> m_column_keys;
    std::vector<std::vector<Accumulator>> m_cells;
};

class Summary {
public:
    explicit Summary(const Header& header)
    {
        m_point_column = header.find("point");
        m_status_column = header.find("status");
        const std::size_t message = header.find("message");
        const std::size_t first = (message != npos ? message : m_status_column) + 1;
        for (std::size_t column = first; column < header.names.size(); ++column) {
            if (!is_timing_column(header.names[column])) {
                m_outputs.push_back({header.names[column], column, {}, true});
            }
        }
    }

    void add(const std::vector<std::string>& fields, bool ok)
    {
        ++m_status_counts[fields[m_status_column]];
        const std::string no_point;
        const std::string& point = m_point_column != npos ? fields[m_point_column] : no_point;
        for (auto& output : m_outputs) {
            const std::string& cell = fields[output.column];
            if (!output.numeric || cell.empty()) {
                continue;
            }
            // Failed points count for telling text from numbers (a failed point keeps its plan).
            const auto value = parse_double(cell);
            if (!value) {
                output.numeric = false;
            } else if (ok) {
                output.values.add(*value, point);
            }
        }
    }

    [[nodiscard]] std::string render() const
    {
        std::string text = csv_row(
            {"name", "count", "min", "mean", "max", "point_of_min", "point_of_max"});
        for (const auto& output : m_outputs) {
            if (!output.numeric) {
                continue;
            }
            const Accumulator& values = output.values;
            if (values.count == 0) {
                text += csv_row({output.name, "0", "", "", "", "", ""});
                continue;
            }
            text += csv_row({output.name, format_number(values.count), format_number(values.min),
                             format_number(values.mean()), format_number(values.max),
                             values.point_of_min, values.point_of_max});
        }
        const auto ok = m_status_counts.find("ok");
        text += csv_row({"status=ok", format_number(ok == m_status_counts.end() ? 0LL : ok->second),
                         "", "", "", "", ""});
        for (const auto& [status, count] : m_status_counts) {
            if (status != "ok") {
                text += csv_row({"status=" + status, format_number(count), "", "", "", "", ""});
            }
        }
        return text;
    }

private:
    struct Output {
        std::string name;
        std::size_t column;
        Accumulator values;
        bool numeric;  // false once a non-empty cell of any point is not a number
    };
    std::size_t m_point_column = npos;
    std::size_t m_status_column = npos;
    std::vector<Output> m_outputs;
    std::map<std::string, long long> m_status_counts;
};

void check_names(const std::vector<TableSpec>& tables)
{
    static constexpr std::string_view reduces[] = {"mean", "min", "max", "sum", "count"};
    std::vector<std::string> seen;
    for (const auto& table : tables) {
        const std::string where = "table \"" + table.name + "\": ";
        if (table.name.empty() || table.name.find_first_of("/\\") != std::string::npos ||
            table.name == "." || table.name == ".." || table.name.front() == '.') {
            throw std::runtime_error(where + "name must be a plain file name stem");
        }
        const std::string folded = folded_stem(table.name);
        if (std::find(run_file_stems.begin(), run_file_stems.end(), folded) != run_file_stems.end()) {
            throw std::runtime_error(where + "name is taken by the file " + folded + ".csv stringbed writes itself");
        }
        if (std::find(seen.begin(), seen.end(), folded) != seen.end()) {
            throw std::runtime_error(where + "name is used by two tables");
        }
        seen.push_back(folded);
        if (std::find(std::begin(reduces), std::end(reduces), table.reduce) == std::end(reduces)) {
            throw std::runtime_error(where + "reduce must be one of mean, min, max, sum, count; got \"" +
                                     table.reduce + "\"");
        }
    }
}

/// Fills in the names and their index; the file must have a status column and no name twice.
void index_header(Header& header, const std::vector<std::string>& names)
{
    header.names = names;
    for (std::size_t column = 0; column < header.names.size(); ++column) {
        if (!header.index.try_emplace(header.names[column], column).second) {
            throw std::runtime_error(header.file + ":1: column \"" + header.names[column] +
                                     "\" appears twice");
        }
    }
    if (header.find("status") == npos) {
        throw std::runtime_error(header.file + ":1: no \"status\" column");
    }
}

}  // namespace

struct TableBuilder::State {
    State(const std::vector<TableSpec>& tables, const std::vector<std::string>& names, std::string file)
        : header(make_header(names, std::move(file))), summary(header)
    {
        pivots.reserve(tables.size());
        for (const auto& table : tables) {
            pivots.emplace_back(table, header);
        }
        status_column = header.find("status");
    }

    static Header make_header(const std::vector<std::string>& names, std::string file)
    {
        Header header;
        header.file = std::move(file);
        index_header(header, names);
        return header;
    }

    Header header;
    std::vector<Pivot> pivots;
    Summary summary;
    std::size_t status_column = npos;
};

TableBuilder::TableBuilder(const std::vector<TableSpec>& tables, const std::vector<std::string>& header,
                           std::string file)
{
    check_names(tables);
    m_state = std::make_unique<State>(tables, header, std::move(file));
}

TableBuilder::TableBuilder(TableBuilder&&) noexcept = default;
TableBuilder& TableBuilder::operator=(TableBuilder&&) noexcept = default;
TableBuilder::~TableBuilder() = default;

void TableBuilder::add(const std::vector<std::string>& fields, long line)
{
    State& state = *m_state;
    const bool ok = fields[state.status_column] == "ok";
    for (auto& pivot : state.pivots) {
        pivot.add(fields, ok, state.header.file, line);
    }
    state.summary.add(fields, ok);
}

void TableBuilder::write(const std::filesystem::path& out_dir) const
{
    create_output_directory(out_dir);
    for (const auto& pivot : m_state->pivots) {
        write_file_aside(out_dir, pivot.spec().name + ".csv", pivot.render());
    }
    write_file_aside(out_dir, "summary.csv", m_state->summary.render());
}

void check_tables(const std::vector<TableSpec>& tables, const std::vector<std::string>& header)
{
    (void)TableBuilder(tables, header, "points.csv");  // its constructor makes every check
}

void write_tables(const std::vector<TableSpec>& tables, const std::filesystem::path& points_csv,
                  const std::filesystem::path& out_dir)
{
    check_names(tables);
    std::ifstream in(points_csv, std::ios::binary);
    if (!in) {
        throw std::runtime_error("cannot open " + points_csv.string());
    }
    const std::string file = points_csv.string();
    CsvReader reader(in);
    std::vector<std::string> fields;
    try {
        if (!reader.next(fields)) {
            throw std::runtime_error(file + ": is empty; expected a header line");
        }
    } catch (const CsvError& error) {
        throw std::runtime_error(error.where(file));
    }
    const std::size_t columns = fields.size();
    TableBuilder builder(tables, fields, file);
    for (;;) {
        try {
            if (!reader.next(fields)) {
                break;
            }
        } catch (const CsvError& error) {
            throw std::runtime_error(error.where(file));
        }
        const std::string where = file + ":" + std::to_string(reader.line());
        if (fields.size() != columns) {
            throw std::runtime_error(where + ": " + std::to_string(fields.size()) +
                                     " fields, the header has " + std::to_string(columns));
        }
        if (reader.last_unterminated()) {
            throw std::runtime_error(where + ": the last row has no line break (a torn write?)");
        }
        builder.add(fields, reader.line());
    }
    builder.write(out_dir);
}

void write_tables(const Config& config, const std::filesystem::path& points_csv,
                  const std::filesystem::path& out_dir)
{
    write_tables(config.tables, points_csv, out_dir);
}

}  // namespace stringbed::sweeps
