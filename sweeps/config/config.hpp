#pragma once
/// @file
/// A config file: parsed, checked against configs/schema/stringbed.schema.json, defaults filled
/// in, --set overrides applied. Every problem is collected before anything runs.

#include "axis_values.hpp"
#include "engine/scene.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace stringbed::sweeps {

/// One problem in a config, located by its JSON pointer (and line and column when the text
/// itself is malformed).
struct Diagnostic {
    std::string pointer;  ///< e.g. "/scene/mains/tension_N"; empty for the document as a whole
    int line = 0;         ///< 1-based; 0 when unknown
    int column = 0;
    std::string message;  ///< what was expected and what was found
    /// A problem of one point of a sweep that does not make the sweep wrong: a load on a crossing
    /// outside a head's outline, which a map over every (main, cross) of a head has at its
    /// corners. load_config refuses the config for it only when every point it checks has it;
    /// otherwise such points fail alone when they run, as invalid_scene rows.
    bool point_only = false;
    /// A problem of a --set argument itself (its syntax, its path): it has no place in the text.
    bool in_set_argument = false;
    /// Where in the text the problem comes from when that is not at `pointer`: the sweep's axis
    /// or list entry that set a point's value. Empty: at `pointer`.
    std::string source_pointer{};

    /// "SOURCE:LINE:COLUMN: POINTER: MESSAGE" (the parts that are known), one line.
    [[nodiscard]] std::string to_string(std::string_view source) const;
};

/// `text` with every control character (C0, DEL and C1) as a \u00XX escape: one line, with no
/// terminal escape in it, whatever a key, a path or an argument held.
[[nodiscard]] std::string one_line(std::string_view text);

/// Thrown when a config has one or more problems; carries all of them.
class ConfigError : public std::runtime_error {
public:
    ConfigError(std::string source, std::vector<Diagnostic> diagnostics);
    [[nodiscard]] const std::vector<Diagnostic>& diagnostics() const { return m_diagnostics; }
    [[nodiscard]] const std::string& source() const { return m_source; }

private:
    std::string m_source;
    std::vector<Diagnostic> m_diagnostics;
};

/// One swept parameter: a dotted path into the document ("scene.mains.tension_N") and its values
/// (a range's computed on demand, see axis_values.hpp).
struct Axis {
    std::string path;
    AxisValues values;
};

/// The `sweep` block. Points are the product list x zip x grid (see docs/config.md).
struct SweepSpec {
    std::vector<Axis> grid;                 ///< cartesian product, last axis fastest
    std::vector<Axis> zip;                  ///< varied together, equal lengths
    std::vector<nlohmann::json> list;       ///< explicit points: objects {dotted path: value}
};

/// An aggregated table declared in the config.
struct TableSpec {
    std::string name;     ///< file name stem: NAME.csv
    std::string value;    ///< output column aggregated, e.g. "stiffness_N_per_mm"
    std::string rows;     ///< parameter path down the rows
    std::string columns;  ///< parameter path across (empty: a single value column)
    std::string reduce = "mean";  ///< mean | min | max | sum | count
};

struct Config {
    std::string name;
    std::string source;         ///< file name, or "<embedded default>"
    nlohmann::json document;    ///< after --set, with every default filled in ("$schema" and "description" dropped)
    SweepSpec sweep;
    std::vector<TableSpec> tables;
    std::string hash;           ///< 16 hex digits of a 64-bit FNV-1a over document.dump()
};

struct LoadOptions {
    std::vector<std::string> sets;      ///< "PATH=VALUE" overrides, applied before validation
    std::size_t max_points = 1000000;   ///< a sweep with more points is refused ...
    bool allow_large = false;           ///< ... unless this is set
    std::size_t threads = 0;            ///< threads that check the points' scenes (0: the CPUs the process may use)
};

/// Parses and checks a config. Throws ConfigError listing every problem found.
Config load_config(std::string_view text, std::string_view source, const LoadOptions& options = {});

/// The embedded default config (the paper's specimen), as JSON text.
std::string_view default_config_text();

/// Turns a checked scene object (document["scene"], possibly with sweep values applied) into the
/// engine's Scene. Throws ConfigError for what only the whole scene can tell (a load on a
/// crossing that does not exist, ...).
Scene to_scene(const nlohmann::json& scene);

/// The bed of a checked scene object alone: a scene whose load misses the bed still has one.
/// Throws ConfigError (at /scene/bed) for numbers that together make no bed.
BedGeometry to_bed(const nlohmann::json& scene);

}  // namespace stringbed::sweeps
