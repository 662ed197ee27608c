#include "config.hpp"

#include "expand.hpp"
#include "dotted_path.hpp"
#include "hash.hpp"
#include "json_text.hpp"
#include "schema.hpp"
#include "sweep_spec.hpp"

#include <algorithm>
#include <cctype>
#include <exception>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <thread>
#include <utility>

#include <tbb/info.h>

namespace stringbed::sweeps {

namespace {

using nlohmann::json;

/// Points whose scenes load_config builds to find what only a whole scene shows; a larger sweep
/// has its first points checked here and the rest when they run.
constexpr std::size_t points_checked = 10000;

/// Kinds of point (Expansion::representatives) checked against the whole schema; in a sweep of
/// more kinds, the rest are checked only as far as building their scenes shows.
constexpr std::size_t kinds_checked = 10000;

/// Distinct whole-scene problems reported before the rest are summarised.
constexpr std::size_t max_point_problems = 10;

std::string join_lines(const std::string& source, const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const auto& d : diagnostics) text += (text.empty() ? "" : "\n") + d.to_string(source);
    return text;
}

/// Applies one --set PATH=VALUE to the document; returns the pointer it set, or "" after
/// reporting why it could not.
std::string apply_set(json& document, const std::string& set, const Schema& schema, std::vector<Diagnostic>& out) {
    const auto fail = [&](const std::string& message) {
        Diagnostic d{"", 0, 0, "--set " + set + ": " + message};
        d.in_set_argument = true;
        out.push_back(std::move(d));
        return std::string();
    };
    const auto equals = set.find('=');
    if (equals == std::string::npos || equals == 0) return fail("expected PATH=VALUE, e.g. scene.load.angle_deg=30");
    const std::string path = set.substr(0, equals);
    const std::string text = set.substr(equals + 1);
    if (schema.node_at(path) == nullptr) {
        // A path through an array ("sweep.grid.0.values") names no key: the array is set whole.
        const auto parts = split_path(path);
        const auto item = std::find_if(parts.begin(), parts.end(), [](const std::string& part) {
            return !part.empty() && std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
        });
        if (item != parts.end() && item != parts.begin()) {
            std::string whole;
            for (auto p = parts.begin(); p != item; ++p) whole += (whole.empty() ? "" : ".") + *p;
            const json* array = schema.node_at(whole);
            if (array != nullptr && (array->value("type", json()) == "array" || array->contains("items")))
                return fail("unknown path \"" + path + "\": an array's items cannot be set one by one; set the whole array (" +
                            whole + "=[...])");
        }
        return fail("unknown path \"" + path + "\"" + suggestion(path, schema.paths()));
    }
    static const std::regex json_number(R"(\s*-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?\s*)");
    std::vector<Diagnostic> not_json;
    const auto parsed = parse_json_text(text, not_json);
    // Not JSON: the text itself, a string (--set scene.bed.preset=16x19-100), unless it was
    // meant as JSON: an object, an array, a quoted string or a number the parser refused.
    const std::size_t first = text.find_first_not_of(" \t");
    const bool meant_as_json =
        first != std::string::npos &&
        (std::string_view("{[\"").find(text[first]) != std::string_view::npos ||
         std::regex_match(text, json_number));
    if (!parsed && meant_as_json && !not_json.empty()) {
        std::string why = not_json.front().message;
        if (why.rfind("invalid JSON: ", 0) == 0) why.erase(0, std::string_view("invalid JSON: ").size());
        // A number beyond what a double holds is JSON: the message says what is wrong with it.
        if (why.rfind("number ", 0) == 0) return fail(why);
        return fail("the value is not valid JSON: " + why);
    }
    const json value = parsed ? *parsed : json(text);
    if (!document.is_object()) return fail("the document is not an object");
    json* node = &document;
    const auto parts = split_path(path);
    std::string pointer;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
        pointer += '/';
        pointer += escape_token(parts[k]);
        json& child = (*node)[parts[k]];
        if (child.is_null()) child = json::object();
        if (!child.is_object()) return fail(pointer + " is " + describe_value(child) + ", not an object");
        node = &child;
    }
    (*node)[parts.back()] = value;
    return pointer + "/" + escape_token(parts.back());
}

/// The place in the config of what sets the value at `pointer` (a pointer into a point's document)
/// of point `index`: the point's list entry, a zip axis or a grid axis whose path is that value,
/// lies inside it or holds it; failing that, one that sets a value beside it (a swept shape, for
/// a key that shape requires; only with `beside`). Empty when the sweep sets none of these.
std::string sweep_source(const Config& config, std::size_t points, std::size_t index, const std::string& pointer,
                         bool beside_too = true) {
    const auto under = [](const std::string& a, const std::string& b) {
        return a.size() > b.size() && a.compare(0, b.size(), b) == 0 && a[b.size()] == '/';
    };
    const std::string parent = pointer.substr(0, pointer.rfind('/'));
    const SweepSpec& sweep = config.sweep;
    for (const bool beside : {false, true}) {
        if (beside && !beside_too) break;
        const auto related = [&](const std::string& path) {
            const std::string p = pointer_of(path);
            return beside ? under(p, parent) : pointer == p || under(pointer, p) || under(p, pointer);
        };
        if (!sweep.list.empty()) {
            const std::size_t entry = index / (points / sweep.list.size());
            for (const auto& [path, _] : sweep.list[entry].items())
                if (related(path)) return "/sweep/list/" + std::to_string(entry) + "/" + escape_token(path);
        }
        for (std::size_t k = 0; k < sweep.zip.size(); ++k)
            if (related(sweep.zip[k].path)) return "/sweep/zip/" + std::to_string(k) + "/path";
        for (std::size_t k = 0; k < sweep.grid.size(); ++k)
            if (related(sweep.grid[k].path)) return "/sweep/grid/" + std::to_string(k) + "/path";
    }
    return {};
}

/// Builds the scenes of the first points, and checks one point of each kind the sweep makes
/// (Expansion::representatives) against the whole schema: a swept key that the point's bed shape
/// or load position does not take (scene.bed.mains on a preset) is refused there, as it is in
/// the base. Reports each distinct problem once, with the first point that shows it. The scenes
/// are built on up to `max_threads` threads (a sweep's loading is otherwise work for one thread
/// while the others wait) and their problems gathered in point order, so the report does not
/// depend on how the points were shared.
void check_points(const Config& config, std::size_t max_threads, std::vector<Diagnostic>& out) {
    const Expansion expansion(config);
    // Two list entries that differ as written can make one scene: {} and {"scene.friction.mu": 0.2}
    // on a base whose mu is 0.2. Every point of the second would repeat one of the first (the
    // list is the outermost digit of a point's index), the same row twice in every table.
    if (const std::size_t entries = config.sweep.list.size(); entries > 1 && expansion.size() > 0) {
        const std::size_t per_entry = expansion.size() / entries;
        std::map<std::string, std::size_t> scenes;  // parameter hash -> its first entry
        for (std::size_t k = 0; k < entries; ++k) {
            const auto [first, inserted] = scenes.emplace(expansion.parameter_hash(k * per_entry), k);
            // Equal hashes of unequal scenes are told apart by the scenes themselves.
            if (!inserted && expansion.scene(k * per_entry) == expansion.scene(first->second * per_entry))
                out.push_back({"/sweep/list/" + std::to_string(k), 0, 0,
                               "this entry makes the same scene as /sweep/list/" + std::to_string(first->second) +
                                   " (what one sets, the other leaves at the base's value)"});
        }
    }
    struct Seen {
        std::size_t first = 0;
        std::size_t more = 0;
        bool of_a_kind = false;  ///< found by the schema on a point that stands for its kind
        std::string message;     ///< as the first point that shows it words it
        bool varied = false;     ///< a later point words it with other numbers
    };
    // Problems whose messages differ only in numbers ("the bed has 1 main", "... 4 mains") are of
    // one kind: reported once, with the first point. A count's noun may be singular or plural.
    const auto kind_of = [](const std::string& message) {
        std::string kind;
        const auto digit = [&](std::size_t k) { return message[k] >= '0' && message[k] <= '9'; };
        for (std::size_t k = 0; k < message.size(); ++k) {
            if (!digit(k)) {
                kind += message[k];
                continue;
            }
            while (k + 1 < message.size() && digit(k + 1)) ++k;
            kind += '#';
            if (k + 1 < message.size() && message[k + 1] == ' ') {  // the noun after it, without a plural s
                std::size_t end = k + 2;
                while (end < message.size() && std::isalpha(static_cast<unsigned char>(message[end]))) ++end;
                const std::size_t stem = end > k + 2 && message[end - 1] == 's' ? end - 1 : end;
                kind.append(message, k + 1, stem - (k + 1));
                k = end - 1;
            }
        }
        return kind;
    };
    std::map<std::pair<std::string, std::string>, Seen> seen;
    std::vector<std::pair<std::string, std::string>> order;
    std::vector<std::pair<std::string, std::string>> point_only;  // the first one found
    std::string point_only_message;
    const std::size_t first_points = std::min(expansion.size(), points_checked);
    std::vector<std::size_t> kinds;
    if (!expansion.paths().empty()) kinds = expansion.representatives(kinds_checked);
    std::vector<std::size_t> checked(first_points);
    for (std::size_t i = 0; i < first_points; ++i) checked[i] = i;
    for (const std::size_t i : kinds)
        if (i >= first_points) checked.push_back(i);  // ascending: kinds is sorted
    const std::size_t n = checked.size();
    const Schema& schema = Schema::stringbed();
    struct Outcome {
        bool failed = false;
        bool of_a_kind = false;
        std::vector<Diagnostic> diagnostics;
    };
    std::vector<Outcome> outcomes(n);
    auto check_range = [&](std::size_t begin, std::size_t end) {
        Expansion::Point point;
        for (std::size_t k = begin; k < end; ++k) {
            const std::size_t i = checked[k];
            try {
                expansion.point_into(i, point);
                if (std::binary_search(kinds.begin(), kinds.end(), i)) {
                    std::vector<Diagnostic> problems = schema.scene_problems(point.scene);
                    if (!problems.empty()) {
                        outcomes[k] = {true, true, std::move(problems)};
                        continue;
                    }
                }
                (void)to_scene(point.scene);
            } catch (const ConfigError& e) {
                outcomes[k] = {true, false, e.diagnostics()};
            }
        }
    };
    // Plain threads, joined before the outcomes are read: a few hundred points each at least.
    // The errors outlive the threads: a thread that cannot start leaves the others joined (by
    // jthread) before anything they write to is gone.
    const std::size_t threads = std::clamp<std::size_t>(max_threads, 1, std::max<std::size_t>(1, n / 512));
    std::vector<std::exception_ptr> errors(threads);
    std::vector<std::jthread> helpers;
    for (std::size_t t = 1; t < threads; ++t)
        helpers.emplace_back([&, t] {
            try {
                check_range(n * t / threads, n * (t + 1) / threads);
            } catch (...) {
                errors[t] = std::current_exception();
            }
        });
    try {
        check_range(0, n / threads);
    } catch (...) {
        errors[0] = std::current_exception();
    }
    for (auto& helper : helpers) helper.join();
    for (const auto& error : errors)
        if (error) std::rethrow_exception(error);
    std::size_t built = 0;
    for (std::size_t k = 0; k < n; ++k) {
        if (!outcomes[k].failed) {
            ++built;
            continue;
        }
        const std::size_t i = checked[k];
        const std::vector<Diagnostic>& problems = outcomes[k].diagnostics;
        const bool alone = std::all_of(problems.begin(), problems.end(),
                                       [](const Diagnostic& d) { return d.point_only; });
        for (const auto& d : problems) {
            const auto key = std::make_pair(d.pointer, kind_of(d.message));
            if (alone) {
                if (point_only.empty()) {
                    point_only.push_back(key);
                    point_only_message = d.message;
                }
                continue;
            }
            auto [it, inserted] = seen.emplace(key, Seen{i, 0, outcomes[k].of_a_kind, d.message});
            if (inserted) {
                order.push_back(key);
            } else {
                ++it->second.more;
                it->second.varied = it->second.varied || d.message != it->second.message;
            }
        }
    }
    // Points that fail alone are left to the run, unless no point would run at all.
    if (built == 0 && order.empty() && !point_only.empty()) {
        seen.emplace(point_only.front(), Seen{0, n - 1, false, point_only_message});
        order.push_back(point_only.front());
    }
    // Whether the base scene, without the sweep, has this very problem itself, worded alike: one
    // that every point words alike is then the base's, and its numbers need no point to explain
    // them. One the sweep brings in (every point sets a bed too small for the load, or one smaller
    // than the base's) needs the point.
    std::optional<std::vector<Diagnostic>> base_problems;
    const auto in_base = [&](const std::pair<std::string, std::string>& key, const std::string& message) {
        if (!base_problems) {
            base_problems.emplace();
            try {
                (void)to_scene(config.document.at("scene"));
            } catch (const ConfigError& e) {
                base_problems = e.diagnostics();
            }
        }
        return std::any_of(base_problems->begin(), base_problems->end(), [&](const Diagnostic& d) {
            return d.pointer == key.first && d.message == message;
        });
    };
    std::size_t reported = 0;
    for (const auto& key : order) {
        if (++reported > max_point_problems) {
            out.push_back({"/sweep", 0, 0, "... and " + std::to_string(order.size() - max_point_problems) +
                                               " more kinds of invalid points"});
            break;
        }
        const Seen& s = seen[key];
        std::string message = s.message;
        // Not a problem of every point, or one the schema found on a point standing for its kind
        // (which says nothing of how many points there are of that kind).
        // Nor one every point words alike that the base scene has too: its numbers are the base's.
        if (!expansion.paths().empty() && (s.of_a_kind || s.more + 1 < n || s.varied || !in_base(key, s.message))) {
            message += " (at point " + std::to_string(s.first);
            const auto values = expansion.values(s.first);
            for (std::size_t k = 0; k < values.size(); ++k)
                message += (k == 0 ? ": " : ", ") + expansion.paths()[k] + "=" + describe_value(values[k]);
            if (s.of_a_kind) {
                message += ", and every point that differs from it only in numbers";
            } else if (s.more > 0) {
                message += "; and " + std::to_string(s.more) + (s.more == 1 ? " more point" : " more points");
            }
            message += ")";
        }
        Diagnostic d{key.first, 0, 0, std::move(message)};
        // Placed where the sweep sets the value, when it does: the base value may be a good one.
        // A whole-scene problem takes only what sets that value itself (a key beside it, such as
        // a swept mu beside post_slip_mm, is no cause of it).
        if (!expansion.paths().empty())
            d.source_pointer = sweep_source(config, expansion.size(), s.first, key.first, s.of_a_kind);
        out.push_back(std::move(d));
    }
}

}  // namespace

std::string Diagnostic::to_string(std::string_view source) const {
    std::string text(source);
    if (line > 0) {
        if (!text.empty()) text += ':';
        text += std::to_string(line);
        if (column > 0) {
            text += ':';
            text += std::to_string(column);
        }
    }
    if (!pointer.empty()) text += (text.empty() ? "" : ": ") + pointer;
    text += (text.empty() ? "" : ": ") + message;
    return one_line(text);
}

std::string one_line(std::string_view text) {
    std::string line;
    line.reserve(text.size());
    static constexpr char hex[] = "0123456789abcdef";
    const auto escape = [&line](unsigned code) {
        line += "\\u00";
        line += hex[code >> 4];
        line += hex[code & 15];
    };
    for (std::size_t k = 0; k < text.size(); ++k) {
        const auto byte = static_cast<unsigned char>(text[k]);
        if (byte < 0x20 || byte == 0x7f) {
            escape(byte);
        } else if (byte == 0xc2 && k + 1 < text.size() && static_cast<unsigned char>(text[k + 1]) >= 0x80 &&
                   static_cast<unsigned char>(text[k + 1]) <= 0x9f) {
            escape(static_cast<unsigned char>(text[++k]));  // U+0080..U+009F, the C1 controls
        } else {
            line += text[k];
        }
    }
    return line;
}

ConfigError::ConfigError(std::string source, std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_lines(source, diagnostics)),
      m_source(std::move(source)),
      m_diagnostics(std::move(diagnostics)) {}

Config load_config(std::string_view text, std::string_view source, const LoadOptions& options) {
    const std::string name(source);
    std::vector<Diagnostic> problems;
    auto parsed = parse_json_text(text, problems);
    if (!parsed) throw ConfigError(name, std::move(problems));
    json document = std::move(*parsed);
    const Schema& schema = Schema::stringbed();

    std::vector<std::string> set_pointers;
    for (const auto& set : options.sets)
        if (auto pointer = apply_set(document, set, schema, problems); !pointer.empty())
            set_pointers.push_back(std::move(pointer));

    schema.check(document, schema.root(), "", problems);
    Config config;
    config.source = name;
    // The sweep and the tables are read only when the schema found the sweep well formed, and
    // the scenes are built only when nothing else is wrong: later checks rely on earlier ones.
    const auto clean = [&problems](std::string_view prefix) {
        return std::none_of(problems.begin(), problems.end(), [prefix](const Diagnostic& d) {
            return d.pointer.rfind(prefix, 0) == 0 && (d.pointer.size() == prefix.size() || d.pointer[prefix.size()] == '/');
        });
    };
    if (document.is_object()) {
        if (clean("/sweep")) config.sweep = read_sweep(document, schema, options, problems);
        // A table's rows and columns are checked against the swept paths only when those are
        // known: the sweep has no problem, and no unknown key was meant for it ("sweeps"). So a
        // typo is reported once, and never offered as the fix of a table's key.
        // An unknown top-level key that the schema answers with "did you mean sweep" (the nearest
        // of its root's keys).
        bool sweep_misspelt = false;
        if (!document.contains("sweep")) {
            const json& properties = schema.root().at("properties");
            std::vector<std::string> known;
            for (const auto& [key, _] : properties.items()) known.push_back(key);
            for (const auto& [key, _] : document.items())
                if (!properties.contains(key) && nearest(key, known) == "sweep") sweep_misspelt = true;
        }
        config.tables = read_tables(document, config.sweep, problems, clean("/sweep") && !sweep_misspelt);
    }
    const bool document_problems = !problems.empty();
    if (problems.empty()) {
        // Notes for editors and readers: where the file lies or how it is described must not
        // change the config's identity.
        document.erase("$schema");
        document.erase("description");
        config.name = document.at("name").get<std::string>();
        config.document = document;
        // By default the threads the runner takes: the CPUs the process may use (its affinity mask).
        check_points(config,
                     options.threads > 0 ? options.threads
                                         : static_cast<std::size_t>(tbb::info::default_concurrency()),
                     problems);
    }
    if (!problems.empty()) {
        for (auto& d : problems) {
            if (d.in_set_argument) continue;
            const bool from_set = std::any_of(set_pointers.begin(), set_pointers.end(), [&d](const std::string& p) {
                return d.pointer == p || d.pointer.rfind(p + "/", 0) == 0;
            });
            if (from_set) {
                d.message += " (from --set)";
            } else if (d.line == 0) {
                // Where the value (or, for a key the text omits, its nearest enclosing value) is.
                const TextPosition at =
                    position_of(text, locate(text, d.source_pointer.empty() ? d.pointer : d.source_pointer));
                d.line = at.line;
                d.column = at.column;
            }
        }
        // The document's problems in the order of the text, those of --set arguments (which have
        // no place in it) first. The points' problems keep theirs: first found first, and the
        // line that counts the rest last.
        if (document_problems)
            std::stable_sort(problems.begin(), problems.end(), [](const Diagnostic& a, const Diagnostic& b) {
                return std::pair(a.line, a.column) < std::pair(b.line, b.column);
            });
        throw ConfigError(name, std::move(problems));
    }
    config.hash = fnv1a_hex(config.document.dump());
    return config;
}

}  // namespace stringbed::sweeps
