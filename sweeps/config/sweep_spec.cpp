#include "sweep_spec.hpp"

#include "range.hpp"
#include "../io/row.hpp"
#include "dotted_path.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <optional>
#include <set>

namespace stringbed::sweeps {

namespace {

using nlohmann::json;

/// Problems reported for the values of one axis before the rest are summarised.
constexpr std::size_t max_value_problems = 3;

std::vector<std::string> scene_paths(const Schema& schema) {
    std::vector<std::string> paths;
    for (const auto& p : schema.paths())
        if (p.rfind("scene.", 0) == 0) paths.push_back(p);
    return paths;
}

/// The schema node of a swept path, or nullptr after reporting why there is none.
const json* node_of_path(const std::string& path, const Schema& schema, const std::string& pointer,
                         std::vector<Diagnostic>& out) {
    if (path.rfind("scene.", 0) != 0) {
        out.push_back({pointer, 0, 0, "a swept path must start with \"scene.\", got \"" + path + "\""});
        return nullptr;
    }
    const json* node = schema.node_at(path);
    if (node == nullptr)
        out.push_back({pointer, 0, 0, "unknown parameter path \"" + path + "\"" + suggestion(path, scene_paths(schema))});
    return node;
}

/// A swept path is set into the base scene of every point, so each value on its way that the
/// base already holds must be an object: with "scene.load.at": "centre" in the base,
/// scene.load.at.main has nowhere to go. Reports that at `pointer`; false when it does.
bool check_parents(const json& document, const std::string& path, const std::string& pointer,
                   std::vector<Diagnostic>& out) {
    const auto parts = split_path(path);
    const json* node = &document;
    std::string dotted;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
        dotted += (k == 0 ? "" : ".") + parts[k];
        const auto child = node->find(parts[k]);
        if (child == node->end()) return true;  // created when the point is built
        if (!child->is_object()) {
            out.push_back({pointer, 0, 0, "\"" + path + "\" cannot be set: the base " + dotted + " is " +
                                              describe_value(*child) + ", not an object; sweep " + dotted + " instead"});
            return false;
        }
        node = &*child;
    }
    return true;
}

/// True when `node` asks only for a type and bounds that, for the values of `range`, hold for
/// every value once they hold for the first and the last: a "number" (every value of a range is
/// one), or an "integer" when the range is of integers; minimum, maximum and the exclusive ones
/// (the values lie between the ends); annotations.
bool checked_at_ends(const Range& range, const json& node) {
    if (!range.within_ends() || !node.is_object()) return false;
    static const std::set<std::string> keys = {"type", "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum",
                                               "description", "title", "default"};
    for (const auto& [key, _] : node.items())
        if (keys.count(key) == 0) return false;
    const auto type = node.find("type");
    if (type == node.end() || !type->is_string()) return false;
    return *type == "number" || (*type == "integer" && range.integers());
}

/// Checks the values of a range (which have no place in the document) against `node` without
/// keeping them: at its two ends when that covers every value (checked_at_ends), else one value
/// at a time; a problem is reported at the axis, naming the value. Returns the axis's values:
/// the range itself, stored as the schema normalised every value, or (should the node normalise
/// values in a way AxisValues cannot express) the normalised values listed.
AxisValues checked_range(const Range& range, const json& node, const Schema& schema, const std::string& pointer,
                         std::vector<Diagnostic>& out) {
    if (checked_at_ends(range, node)) {
        // The storage of a value depends on the node's type and the value's kind only, and every
        // value of a range is of one kind: the ends tell it for all.
        const auto stored_as = [&](std::size_t k) -> std::optional<AxisValues::Numbers> {
            json value = range.value(k);
            std::vector<Diagnostic> problems;
            schema.check(value, node, "", problems);
            if (!problems.empty()) return std::nullopt;
            for (const auto n : {AxisValues::Numbers::as_computed, AxisValues::Numbers::doubles, AxisValues::Numbers::integers}) {
                const json s = AxisValues::stored(range.value(k), n);
                if (s.type() == value.type() && s == value) return n;
            }
            return std::nullopt;
        };
        const auto first = stored_as(0);
        const auto last = stored_as(range.size() - 1);
        if (first && last && *first == *last) return AxisValues(range, *first);
        // Otherwise every value is checked, and each problem reported, below.
    }
    std::size_t bad = 0;
    std::optional<AxisValues::Numbers> numbers;
    bool expressible = true;
    for (std::size_t k = 0; k < range.size(); ++k) {
        const json computed = range.value(k);
        json value = computed;
        std::vector<Diagnostic> problems;
        schema.check(value, node, "", problems);
        if (problems.empty()) {
            // Which storage gives this value as the schema left it (a value that the schema
            // refuses is not run, so its storage does not matter).
            std::optional<AxisValues::Numbers> fits;
            for (const auto n : {AxisValues::Numbers::as_computed, AxisValues::Numbers::doubles, AxisValues::Numbers::integers}) {
                const json s = AxisValues::stored(computed, n);
                if (s.type() == value.type() && s == value) {
                    fits = n;
                    break;
                }
            }
            if (!fits || (numbers && *numbers != *fits)) expressible = false;
            if (!numbers) numbers = fits;
            continue;
        }
        if (++bad <= max_value_problems)
            out.push_back({pointer, 0, 0, "range value " + std::to_string(k) + " (" + describe_value(value) +
                                              "): " + problems.front().message});
    }
    if (bad > max_value_problems)
        out.push_back({pointer, 0, 0, "... and " + std::to_string(bad - max_value_problems) + " more range values out of bounds"});
    if (expressible) return AxisValues(range, numbers.value_or(AxisValues::Numbers::as_computed));
    std::vector<json> listed;
    listed.reserve(range.size());
    for (std::size_t k = 0; k < range.size(); ++k) {
        json value = range.value(k);
        std::vector<Diagnostic> ignored;
        schema.check(value, node, "", ignored);
        listed.push_back(std::move(value));
    }
    return AxisValues(std::move(listed));
}

/// Paths may not repeat nor nest (scene.load and scene.load.angle_deg).
class PathRegistry {
public:
    void add(const std::string& path, const std::string& pointer, std::vector<Diagnostic>& out) {
        for (const auto& [other, where] : m_seen) {
            const bool same = other == path;
            const bool nested = !same && (path.rfind(other + ".", 0) == 0 || other.rfind(path + ".", 0) == 0);
            if (same || nested) {
                out.push_back({pointer, 0, 0, "\"" + path + "\" is " + (same ? "also swept" : "nested with \"" + other + "\", swept") +
                                                  " at " + where + "; sweep each parameter once"});
                return;
            }
        }
        m_seen.emplace_back(path, pointer);
    }

private:
    std::vector<std::pair<std::string, std::string>> m_seen;
};

std::vector<Axis> read_axes(json& axes, const std::string& pointer, const json& document, const Schema& schema,
                            PathRegistry& registry, std::vector<Diagnostic>& out) {
    std::vector<Axis> result;
    for (std::size_t k = 0; k < axes.size(); ++k) {
        json& axis = axes[k];
        const std::string where = pointer + "/" + std::to_string(k);
        Axis a;
        a.path = axis.at("path").get<std::string>();
        const json* node = node_of_path(a.path, schema, where + "/path", out);
        if (node != nullptr) {
            registry.add(a.path, where + "/path", out);
            check_parents(document, a.path, where + "/path", out);
        }
        if (axis.contains("values")) {
            json& values = axis["values"];
            std::set<std::string> seen;
            for (std::size_t j = 0; j < values.size(); ++j) {
                const std::string at = where + "/values/" + std::to_string(j);
                if (node != nullptr) schema.check(values[j], *node, at, out);
                if (!seen.insert(values[j].dump()).second)
                    out.push_back({at, 0, 0, "value " + describe_value(values[j]) + " appears twice in this axis"});
            }
            a.values = AxisValues(std::vector<json>(values.begin(), values.end()));
        } else {
            std::string error;
            const Range range(axis, max_axis_values, error);
            if (range.size() == 0) {
                out.push_back({where, 0, 0, error});
            } else if (range.size() > max_axis_values) {
                out.push_back({where, 0, 0, "the range has more than " + std::to_string(max_axis_values) +
                                                " values, the most one axis may have"});
            } else if (node != nullptr) {
                a.values = checked_range(range, *node, schema, where, out);
            } else {
                a.values = AxisValues(range, AxisValues::Numbers::as_computed);
            }
        }
        result.push_back(std::move(a));
    }
    return result;
}

std::size_t saturating_product(std::size_t a, std::size_t b) {
    if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a) return std::numeric_limits<std::size_t>::max();
    return a * b;
}

}  // namespace

std::size_t point_count(const SweepSpec& sweep) {
    std::size_t n = sweep.list.empty() ? 1 : sweep.list.size();
    if (!sweep.zip.empty()) n = saturating_product(n, sweep.zip.front().values.size());
    for (const auto& axis : sweep.grid) n = saturating_product(n, axis.values.size());
    return n;
}

std::vector<std::string> swept_paths(const SweepSpec& sweep) {
    std::vector<std::string> paths;
    std::set<std::string> seen;
    for (const auto& entry : sweep.list)
        for (const auto& [path, _] : entry.items())
            if (seen.insert(path).second) paths.push_back(path);
    for (const auto& axis : sweep.zip) paths.push_back(axis.path);
    for (const auto& axis : sweep.grid) paths.push_back(axis.path);
    return paths;
}

SweepSpec read_sweep(json& document, const Schema& schema, const LoadOptions& options, std::vector<Diagnostic>& out) {
    SweepSpec sweep;
    if (!document.contains("sweep")) return sweep;
    json& block = document["sweep"];
    PathRegistry registry;
    // In expansion order, so that a repeated path is reported where it comes second.
    if (block.contains("list")) {
        json& list = block["list"];
        std::map<std::string, std::string> entry_pointers;  // canonical entry -> where first seen
        std::map<std::string, bool> listed;                 // path -> registered
        for (std::size_t k = 0; k < list.size(); ++k) {
            const std::string where = "/sweep/list/" + std::to_string(k);
            for (auto& [path, value] : list[k].items()) {
                const std::string at = where + "/" + escape_token(path);
                const json* node = node_of_path(path, schema, at, out);
                if (node == nullptr) continue;
                schema.check(value, *node, at, out);
                if (!listed[path]) {
                    registry.add(path, at, out);
                    check_parents(document, path, at, out);
                    listed[path] = true;
                }
            }
            const auto [first, inserted] = entry_pointers.emplace(list[k].dump(), where);
            if (!inserted) out.push_back({where, 0, 0, "this entry repeats " + first->second});
            sweep.list.push_back(list[k]);
        }
    }
    if (block.contains("zip")) {
        sweep.zip = read_axes(block["zip"], "/sweep/zip", document, schema, registry, out);
        for (std::size_t k = 1; k < sweep.zip.size(); ++k) {
            const auto n = sweep.zip[k].values.size(), n0 = sweep.zip[0].values.size();
            if (n != n0 && n != 0 && n0 != 0)
                out.push_back({"/sweep/zip/" + std::to_string(k), 0, 0,
                               "has " + std::to_string(n) + " values but /sweep/zip/0 has " + std::to_string(n0) +
                                   "; zipped axes must have equal lengths"});
        }
    }
    if (block.contains("grid")) sweep.grid = read_axes(block["grid"], "/sweep/grid", document, schema, registry, out);

    const std::size_t points = point_count(sweep);
    // A point's index is a 64-bit count: a sweep that overflows it cannot be numbered, allowed or not.
    const bool saturated = points == std::numeric_limits<std::size_t>::max();
    if (saturated || (points > options.max_points && !options.allow_large)) {
        std::string factors;
        const auto factor = [&factors](const std::string& name, std::size_t n) {
            factors += (factors.empty() ? "" : " x ") + name + " " + std::to_string(n);
        };
        if (!sweep.list.empty()) factor("list", sweep.list.size());
        if (!sweep.zip.empty()) factor("zip", sweep.zip.front().values.size());
        for (const auto& axis : sweep.grid) factor(axis.path, axis.values.size());
        out.push_back({"/sweep", 0, 0,
                       saturated ? "the sweep has more points (" + factors + ") than a 64-bit index can number"
                                 : "the sweep has " + std::to_string(points) + " points (" + factors +
                                       "), more than the limit of " + std::to_string(options.max_points) +
                                       " (--max-points); --allow-large runs it anyway"});
    }
    return sweep;
}

namespace {

/// Whether a points.csv column holds numbers (or is empty): not the text columns a run writes,
/// nor a swept parameter with a value that is not a number (a shape, a method, a load position).
bool numeric_column(const SweepSpec& sweep, const std::string& column) {
    static constexpr std::array<std::string_view, 4> text = {"parameter_hash", "status", "message", "plan"};
    if (std::find(text.begin(), text.end(), column) != text.end()) return false;
    const auto numbers = [](const AxisValues& values) {
        if (values.computed()) return true;
        for (std::size_t k = 0; k < values.size(); ++k)
            if (!values[k].is_number()) return false;
        return true;
    };
    for (const auto& axis : sweep.zip)
        if (axis.path == column && !numbers(axis.values)) return false;
    for (const auto& axis : sweep.grid)
        if (axis.path == column && !numbers(axis.values)) return false;
    for (const auto& entry : sweep.list)
        if (const auto v = entry.find(column); v != entry.end() && !v->is_number()) return false;
    return true;
}

}  // namespace

std::vector<TableSpec> read_tables(const json& document, const SweepSpec& sweep, std::vector<Diagnostic>& out,
                                   bool swept_known) {
    std::vector<TableSpec> tables;
    if (!document.contains("tables")) return tables;
    const auto swept = swept_paths(sweep);
    std::string listed;
    for (const auto& p : swept) listed += (listed.empty() ? "" : ", ") + p;
    if (listed.empty()) listed = "none: the config has no sweep";
    const auto check_swept = [&](const std::string& path, const std::string& pointer) {
        if (!swept_known) return;
        // A value the schema refused already (not a dotted path) is reported once.
        if (std::any_of(out.begin(), out.end(), [&](const Diagnostic& d) { return d.pointer == pointer; })) return;
        for (const auto& p : swept)
            if (p == path) return;
        out.push_back({pointer, 0, 0, "\"" + path + "\" is not a swept parameter" + suggestion(path, swept) +
                                          " (swept: " + listed + ")"});
    };
    const std::vector<std::string> columns = points_header(swept);
    std::map<std::string, std::pair<std::string, std::string>> names;  // folded name -> where, name
    static constexpr std::array<const char*, 5> fields = {"name", "value", "rows", "columns", "reduce"};
    const json& block = document["tables"];
    if (!block.is_array()) return tables;
    for (std::size_t k = 0; k < block.size(); ++k) {
        const json& t = block[k];
        const std::string where = "/tables/" + std::to_string(k);
        // A table the schema refused has its problems reported already.
        const bool readable = t.is_object() && std::all_of(fields.begin(), fields.end(), [&t](const char* f) {
            return t.contains(f) && t[f].is_string();
        });
        if (!readable) continue;
        TableSpec spec;
        spec.name = t.at("name").get<std::string>();
        spec.value = t.at("value").get<std::string>();
        spec.rows = t.at("rows").get<std::string>();
        spec.columns = t.at("columns").get<std::string>();
        spec.reduce = t.at("reduce").get<std::string>();
        // Names are compared as a file system that ignores case would: "Points" is points.csv there.
        const std::string folded = folded_stem(spec.name);
        if (const auto [first, inserted] = names.try_emplace(folded, where, spec.name); !inserted) {
            const auto& [at, name] = first->second;
            out.push_back({where + "/name", 0, 0,
                           "table \"" + spec.name + "\" is also declared at " + at +
                               (name == spec.name ? "" : " as \"" + name + "\" (one file where case is ignored)")});
        }
        for (const std::string_view own : run_file_stems)
            if (folded == own)
                out.push_back({where + "/name", 0, 0, "\"" + spec.name + "\" is taken by the file " + std::string(own) +
                                                          ".csv that stringbed writes itself"});
        // A key the schema refused already (an empty value, an unknown reduce) is reported once.
        const auto refused = [&out](const std::string& pointer) {
            return std::any_of(out.begin(), out.end(), [&](const Diagnostic& d) { return d.pointer == pointer; });
        };
        if (refused(where + "/value")) {
            // nothing to add
        } else if (!swept_known && spec.value.rfind("scene.", 0) == 0) {
            // A parameter's column: whether the sweep has it is not known yet.
        } else if (std::find(columns.begin(), columns.end(), spec.value) == columns.end()) {
            out.push_back({where + "/value", 0, 0, "\"" + spec.value + "\" is not a column of points.csv" +
                                                       suggestion(spec.value, columns)});
        } else if (spec.value.ends_with("_ms")) {
            // points.csv is the same bytes on every run but for its timings; a table is all result
            // (even a count of timings: its column would be headed as a timing, which compare skips).
            out.push_back({where + "/value", 0, 0, "column \"" + spec.value +
                                                       "\" is a timing (its name ends in _ms), which differs from run "
                                                       "to run: a table holds results, the same on every run"});
        } else if (!refused(where + "/reduce") && spec.reduce != "count" && !numeric_column(sweep, spec.value)) {
            out.push_back({where + "/value", 0, 0, "column \"" + spec.value + "\" holds text, not numbers: reduce \"" +
                                                       spec.reduce + "\" needs a numeric column (\"count\" counts any)"});
        }
        check_swept(spec.rows, where + "/rows");
        if (!spec.columns.empty()) {
            check_swept(spec.columns, where + "/columns");
            if (spec.columns == spec.rows)
                out.push_back({where + "/columns", 0, 0, "rows and columns are the same parameter"});
        }
        tables.push_back(std::move(spec));
    }
    return tables;
}

}  // namespace stringbed::sweeps
