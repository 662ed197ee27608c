#pragma once
/// @file
/// `stringbed compare A B`: are two result files (or two result directories) the same, within
/// stated tolerances? The rules are listed in docs/tables.md.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace stringbed::sweeps {

struct CompareOptions {
    /// Floats a and b are equal when |a - b| <= atol + rtol * max(|a|, |b|).
    double rtol = 1e-9;
    double atol = 1e-12;
    std::map<std::string, double, std::less<>> column_rtol;  ///< overrides rtol for a column
    std::map<std::string, double, std::less<>> column_atol;  ///< overrides atol for a column
    std::size_t max_reported = 20;  ///< difference lines printed; the rest are only counted

    /// Parses a --rtol argument: "X" sets the default, "COLUMN=X" the column's tolerance.
    /// X must be a finite number >= 0. Throws std::invalid_argument with a one-line message.
    void set_rtol(std::string_view argument);
    /// Same for --atol.
    void set_atol(std::string_view argument);

    [[nodiscard]] double rtol_of(std::string_view column) const;
    [[nodiscard]] double atol_of(std::string_view column) const;
};

/// Exit codes of compare_results (and of `stringbed compare`; compare_unreadable for a
/// CompareError or a bad option).
inline constexpr int compare_equal = 0;
inline constexpr int compare_different = 1;
inline constexpr int compare_unreadable = 2;

/// Input that compare_results cannot read: a missing path, a file against a directory,
/// malformed CSV, a row with the wrong number of fields, no .csv file in either directory, a
/// per-column tolerance for a column no file has. what() says where ("FILE:LINE: ...").
struct CompareError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Compares two CSV files, or two directories (then every *.csv directly inside either; a file
/// present in only one is a difference). Writes one line per difference, at most
/// options.max_reported of them, then a count of the rest, then a verdict line starting
/// "equal:" or "different:". Throws CompareError for input it cannot read, after the
/// differences found before it (no verdict).
/// Known limitation: both files of a pair are held in memory while they are compared.
/// @return compare_equal or compare_different
int compare_results(const std::filesystem::path& a, const std::filesystem::path& b,
                    const CompareOptions& options, std::ostream& out);

}  // namespace stringbed::sweeps
