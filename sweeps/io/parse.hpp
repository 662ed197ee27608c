#pragma once
/// @file
/// Cells of a CSV read back as numbers: std::from_chars, so the locale never matters.

#include <optional>
#include <string_view>

namespace stringbed::sweeps {

/// The whole cell as a double ("1.5", "-2e-07", "inf", "-inf", "nan"); nullopt for anything
/// else, including an empty cell, a leading '+' or surrounding spaces.
[[nodiscard]] std::optional<double> parse_double(std::string_view cell);

}  // namespace stringbed::sweeps
