#include "parse.hpp"

#include <charconv>
#include <system_error>

namespace stringbed::sweeps {

std::optional<double> parse_double(std::string_view cell)
{
    double value = 0.0;
    const char* const end = cell.data() + cell.size();
    const auto [stop, error] = std::from_chars(cell.data(), end, value);
    if (cell.empty() || error != std::errc{} || stop != end) {
        return std::nullopt;
    }
    return value;
}

}  // namespace stringbed::sweeps
