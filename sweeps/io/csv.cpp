#include "csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace stringbed::sweeps {

std::string format_number(double value)
{
    if (std::isnan(value)) {
        return {};
    }
    if (std::isinf(value)) {
        return value > 0 ? "inf" : "-inf";
    }
    // The shortest round-trip form of any double fits in 32 characters ("-2.2250738585072014e-308").
    std::array<char, 32> buffer{};
    const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (error != std::errc{}) {
        throw std::logic_error("format_number: std::to_chars failed for a double");
    }
    return {buffer.data(), end};
}

std::string format_number(long long value)
{
    std::array<char, 24> buffer{};
    const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (error != std::errc{}) {
        throw std::logic_error("format_number: std::to_chars failed for an integer");
    }
    return {buffer.data(), end};
}

namespace {

/// Appends the field as quote_field gives it, without a string of its own.
void append_field(std::string& out, std::string_view field)
{
    if (field.find_first_of(",\"\r\n") == std::string_view::npos) {
        out += field;
        return;
    }
    out.push_back('"');
    for (const char c : field) {
        if (c == '"') {
            out.push_back('"');
        }
        out.push_back(c);
    }
    out.push_back('"');
}

}  // namespace

std::string quote_field(std::string_view field)
{
    std::string quoted;
    append_field(quoted, field);
    return quoted;
}

void append_csv_row(std::string& row, const std::vector<std::string>& fields)
{
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i > 0) {
            row.push_back(',');
        }
        append_field(row, fields[i]);
    }
    row.push_back('\n');
}

std::string csv_row(const std::vector<std::string>& fields)
{
    std::string row;
    append_csv_row(row, fields);
    return row;
}

CsvReader::CsvReader(std::istream& in) : m_in(in) {}

bool CsvReader::next(std::vector<std::string>& fields)
{
    fields.clear();
    using traits = std::istream::traits_type;
    int c = m_in.get();
    if (c == traits::eof()) {
        m_unterminated = false;
        return false;
    }
    m_record_line = m_line;
    m_unterminated = true;
    std::string field;
    bool in_quotes = false;
    bool field_was_quoted = false;
    for (;; c = m_in.get()) {
        if (c == traits::eof()) {
            if (in_quotes) {
                throw CsvError(m_record_line,
                               "unterminated quoted field (opened on this line, still open at the end of the input)");
            }
            fields.push_back(std::move(field));
            return true;
        }
        const char ch = traits::to_char_type(c);
        if (in_quotes) {
            if (ch == '"') {
                if (m_in.peek() == '"') {
                    m_in.get();
                    field.push_back('"');
                } else {
                    in_quotes = false;
                }
            } else {
                if (ch == '\n') {
                    ++m_line;
                }
                field.push_back(ch);
            }
            continue;
        }
        if (ch == ',') {
            fields.push_back(std::move(field));
            field.clear();
            field_was_quoted = false;
        } else if (ch == '\n' || (ch == '\r' && m_in.peek() == '\n')) {
            if (ch == '\r') {
                m_in.get();
            }
            ++m_line;
            m_unterminated = false;
            fields.push_back(std::move(field));
            return true;
        } else if (ch == '"' && field.empty() && !field_was_quoted) {
            in_quotes = true;
            field_was_quoted = true;
        } else {
            // Lenient outside quotes: a stray '"' or lone CR inside an unquoted field is kept as is.
            field.push_back(ch);
        }
    }
}

}  // namespace stringbed::sweeps
