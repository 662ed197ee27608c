#pragma once
/// @file
/// CSV as spreadsheets read it: RFC 4180 quoting, '.' decimals whatever the locale, numbers
/// printed shortest round-trip with std::to_chars, lines ending in LF.

#include <istream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace stringbed::sweeps {

/// Shortest text that reads back to the same double; "" for NaN (an empty cell), "inf"/"-inf".
std::string format_number(double value);
std::string format_number(long long value);

/// The field as it must appear in a row: quoted (with '"' doubled) when it holds ',', '"', CR or
/// LF, unchanged otherwise.
std::string quote_field(std::string_view field);

/// Fields quoted as needed, joined by ',', ending in '\n'.
std::string csv_row(const std::vector<std::string>& fields);

/// csv_row(fields) appended to `row`, reusing its storage.
void append_csv_row(std::string& row, const std::vector<std::string>& fields);

/// A malformed record: what() is "line N: REASON"; a caller that knows the file says where().
struct CsvError : std::runtime_error {
    CsvError(long line_number, std::string why)
        : std::runtime_error("line " + std::to_string(line_number) + ": " + why), line(line_number), reason(std::move(why)) {}
    /// "FILE:N: REASON".
    [[nodiscard]] std::string where(const std::string& file) const { return file + ":" + std::to_string(line) + ": " + reason; }
    long line;
    std::string reason;
};

/// Reads RFC 4180 records one at a time (quoted fields may hold commas and line breaks).
class CsvReader {
public:
    explicit CsvReader(std::istream& in);
    /// Reads the next record into `fields`. Returns false at the end of the input.
    /// Throws CsvError naming the line for a malformed record (an unterminated quote).
    bool next(std::vector<std::string>& fields);
    /// 1-based line on which the last record read started.
    [[nodiscard]] long line() const { return m_record_line; }
    /// True when the last record read ended without a line break (a possibly torn last row).
    [[nodiscard]] bool last_unterminated() const { return m_unterminated; }

private:
    std::istream& m_in;
    long m_line = 1;
    long m_record_line = 0;
    bool m_unterminated = false;
};

}  // namespace stringbed::sweeps
