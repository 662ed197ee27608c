#include "prefix_scan.hpp"

#include "../io/csv.hpp"

#include <charconv>
#include <fstream>
#include <stdexcept>

namespace stringbed::sweeps {
namespace {

/// True when the next bytes of `raw` are exactly `expected`.
bool raw_matches(std::istream& raw, const std::string& expected)
{
    std::string buffer(expected.size(), '\0');
    raw.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    return raw.gcount() == static_cast<std::streamsize>(expected.size()) && buffer == expected;
}

}  // namespace

bool parse_index(const std::string& cell, std::size_t& value)
{
    if (cell.empty()) {
        return false;
    }
    const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
    return error == std::errc{} && end == cell.data() + cell.size();
}

PrefixScan scan_prefix(const std::filesystem::path& file, const std::vector<std::string>& header,
                       const std::function<bool(const std::vector<std::string>&)>& accept)
{
    PrefixScan scan;
    std::ifstream in(file, std::ios::binary);
    std::ifstream raw(file, std::ios::binary);
    if (!in || !raw) {
        return scan;
    }
    CsvReader reader(in);
    std::vector<std::string> fields;
    const auto next = [&]() {
        try {
            if (!reader.next(fields)) {
                return false;
            }
        } catch (const std::runtime_error&) {
            scan.torn = true;  // an unterminated quote: the writer stopped inside a field
            return false;
        }
        if (reader.last_unterminated()) {
            scan.torn = true;
            return false;
        }
        return true;
    };

    if (!next() || fields != header || !raw_matches(raw, csv_row(header))) {
        scan.torn = false;
        return scan;
    }
    scan.header_ok = true;
    scan.bytes = csv_row(header).size();
    while (next()) {
        const std::string row = csv_row(fields);
        if (!raw_matches(raw, row) || !accept(fields)) {
            scan.stopped = true;
            break;
        }
        ++scan.rows;
        scan.bytes += row.size();
    }
    return scan;
}

}  // namespace stringbed::sweeps
