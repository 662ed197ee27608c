#pragma once
/// @file
/// The `sweep` and `tables` blocks of a document that passed the schema: axes resolved to
/// values, every value checked against the schema node of its path, contradictions found.

#include "config.hpp"
#include "schema.hpp"

#include <cstddef>
#include <vector>

namespace stringbed::sweeps {

/// Most values one axis may have, whatever LoadOptions::allow_large says.
inline constexpr std::size_t max_axis_values = 10'000'000;

/// Number of points of a sweep: list x zip x grid, each factor at least 1. Saturates at SIZE_MAX.
std::size_t point_count(const SweepSpec& sweep);

/// Reads document["sweep"] (absent: no sweep). Values given in `values` are normalised in the
/// document itself (as the schema does for the scene). Appends every problem to `out`.
SweepSpec read_sweep(nlohmann::json& document, const Schema& schema, const LoadOptions& options,
                     std::vector<Diagnostic>& out);

/// The swept paths in column order: list paths (in order of first appearance; within one entry,
/// in the alphabetical order the document keeps), then zip paths, then grid paths.
std::vector<std::string> swept_paths(const SweepSpec& sweep);

/// Reads document["tables"]: names unique, values columns of points.csv, rows and columns among
/// the swept paths. Without `swept_known` (the sweep has problems of its own) the checks that
/// need the swept paths are left out: rows, columns, and a value that names a parameter.
std::vector<TableSpec> read_tables(const nlohmann::json& document, const SweepSpec& sweep,
                                   std::vector<Diagnostic>& out, bool swept_known = true);

}  // namespace stringbed::sweeps
