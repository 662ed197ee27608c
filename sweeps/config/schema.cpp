#include "schema.hpp"

#include "dotted_path.hpp"

#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <stdexcept>

namespace stringbed::sweeps {

namespace {

using nlohmann::json;

const std::set<std::string, std::less<>>& known_keywords() {
    static const std::set<std::string, std::less<>> keywords = {
        "$schema", "$id", "$defs", "$ref", "title", "description", "default",
        "type", "enum", "const", "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum",
        "minLength", "maxLength", "pattern", "patternErrorMessage", "items", "minItems", "maxItems", "properties", "required",
        "additionalProperties", "oneOf", "anyOf", "allOf", "not", "if", "then", "else"};
    return keywords;
}

/// Follows "#/$defs/NAME" references and checks keywords, recursively.
json resolve(const json& node, const json& root, int depth) {
    if (depth > 32) throw std::logic_error("schema: $ref nested too deeply (a cycle?)");
    if (!node.is_object()) throw std::logic_error("schema: a node is not an object: " + node.dump());
    json out = json::object();
    if (auto ref = node.find("$ref"); ref != node.end()) {
        const std::string target = ref->get<std::string>();
        if (target.rfind("#/", 0) != 0) throw std::logic_error("schema: only local $ref: " + target);
        const json::json_pointer pointer(target.substr(1));
        if (!root.contains(pointer)) throw std::logic_error("schema: $ref does not resolve: " + target);
        out = resolve(root.at(pointer), root, depth + 1);
    }
    for (const auto& [key, value] : node.items()) {
        if (!known_keywords().contains(key))
            throw std::logic_error("schema: keyword \"" + key + "\" is outside the supported subset");
        if (key == "$ref" || key == "$defs") continue;
        if (key == "properties") {
            json properties = json::object();
            for (const auto& [name, child] : value.items()) properties[name] = resolve(child, root, depth);
            out[key] = std::move(properties);
        } else if (key == "items" || key == "not" || key == "if" || key == "then" || key == "else" ||
                   (key == "additionalProperties" && value.is_object())) {
            out[key] = resolve(value, root, depth);
        } else if (key == "oneOf" || key == "anyOf" || key == "allOf") {
            json branches = json::array();
            for (const auto& branch : value) branches.push_back(resolve(branch, root, depth));
            out[key] = std::move(branches);
        } else {
            out[key] = value;
        }
    }
    return out;
}

void collect_paths(const json& node, const std::string& prefix, std::vector<std::string>& out) {
    const auto properties = node.find("properties");
    if (properties == node.end()) return;
    for (const auto& [name, child] : properties->items()) {
        if (name == "$schema") continue;
        const std::string path = prefix.empty() ? name : prefix + "." + name;
        out.push_back(path);
        collect_paths(child, path, out);
    }
}

std::string kind_of(const json& value) {
    switch (value.type()) {
        case json::value_t::object: return "an object";
        case json::value_t::array: return "an array";
        case json::value_t::string: return "a string";
        case json::value_t::boolean: return "a boolean";
        case json::value_t::null: return "null";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned: return "an integer";
        case json::value_t::number_float: return "a number";
        default: return "an unknown value";
    }
}

bool is_integral(const json& value) {
    if (value.is_number_integer()) return true;
    if (!value.is_number_float()) return false;
    const double v = value.get<double>();
    return std::isfinite(v) && std::floor(v) == v;
}

bool has_type(const json& value, std::string_view type) {
    if (type == "object") return value.is_object();
    if (type == "array") return value.is_array();
    if (type == "string") return value.is_string();
    if (type == "boolean") return value.is_boolean();
    if (type == "null") return value.is_null();
    if (type == "number") return value.is_number();
    if (type == "integer") return is_integral(value);
    return false;
}

std::string article(std::string_view type) {
    if (type == "object" || type == "array" || type == "integer") return "an " + std::string(type);
    if (type == "null") return "null";
    return "a " + std::string(type);
}

std::string got(const json& value) { return value.is_null() ? "null" : kind_of(value) + " " + describe_value(value); }

/// In place: integer for an "integer" node, double for a "number" node.
void normalise_number(json& value, const json& types) {
    const auto lists = [&types](std::string_view t) {
        if (types.is_string()) return types.get<std::string>() == t;
        for (const auto& x : types)
            if (x.get<std::string>() == t) return true;
        return false;
    };
    if (lists("integer") && !lists("number") && value.is_number_float()) {
        const double v = value.get<double>();
        if (std::abs(v) < 9.0e18) value = static_cast<std::int64_t>(v);
    } else if (lists("number") && value.is_number_integer()) {
        value = value.get<double>();
    } else if (value.is_number_float() && value.get<double>() == 0.0) {
        value = 0.0;  // -0.0 is the same parameter as 0.0: one dump, one hash
    }
}

/// The keys each branch of a oneOf/anyOf requires; none when a branch requires none, or (with
/// `only_required`) asks for anything besides, other than a "not" (the form's exclusion of the
/// other forms' keys).
std::vector<std::vector<std::string>> required_sets(const json& branches, bool only_required) {
    std::vector<std::vector<std::string>> sets;
    for (const auto& branch : branches) {
        const auto required = branch.find("required");
        const std::size_t others = branch.size() - (branch.contains("not") ? 1 : 0);
        if (required == branch.end() || required->empty() || (only_required && others != 1)) return {};
        sets.emplace_back(required->begin(), required->end());
    }
    return sets;
}

/// The keys of `value` that mark alternatives of a oneOf whose branches only name required keys
/// (a key only one alternative names), "mains and main_offsets_mm", when they mark more than
/// one; empty otherwise.
std::string mixed_forms(const json& value, const json& branches) {
    if (!value.is_object()) return {};
    const auto sets = required_sets(branches, true);
    std::map<std::string, int, std::less<>> named;
    for (const auto& keys : sets)
        for (const auto& key : keys) ++named[key];
    std::vector<std::string> present;
    std::size_t forms = 0;
    for (const auto& keys : sets) {
        bool any = false;
        for (const auto& key : keys)
            if (named[key] == 1 && value.contains(key)) {
                present.push_back(key);
                any = true;
            }
        forms += any ? 1 : 0;
    }
    if (forms < 2) return {};
    std::string text;
    for (std::size_t k = 0; k < present.size(); ++k)
        text += (k == 0 ? "" : k + 1 == present.size() ? " and " : ", ") + present[k];
    return text;
}

/// A oneOf/anyOf whose branches only name required keys reads best as a list of alternatives:
/// "main, cross | x_mm, y_mm".
std::string alternatives(const json& branches) {
    std::string text;
    for (const auto& keys : required_sets(branches, true)) {
        if (!text.empty()) text += " | ";
        for (std::size_t k = 0; k < keys.size(); ++k) text += (k == 0 ? "" : ", ") + keys[k];
    }
    return text;
}

/// "an object with main and cross, or with x_mm and y_mm" for a node whose oneOf/anyOf branches
/// each require a set of keys; empty otherwise.
std::string object_shapes(const json& node) {
    for (const char* keyword : {"oneOf", "anyOf"}) {
        const auto branches = node.find(keyword);
        if (branches == node.end()) continue;
        std::string text;
        for (const auto& keys : required_sets(*branches, false)) {
            text += text.empty() ? "an object with " : ", or with ";
            for (std::size_t k = 0; k < keys.size(); ++k)
                text += (k == 0 ? "" : k + 1 == keys.size() ? " and " : ", ") + keys[k];
        }
        return text;
    }
    return {};
}

}  // namespace

Schema::Schema(const json& root) : m_root(resolve(root, root, 0)) { collect_paths(m_root, "", m_paths); }

const Schema& Schema::stringbed() {
    static const Schema schema(json::parse(embedded_schema_text()));
    return schema;
}

std::vector<Diagnostic> Schema::scene_problems(const json& scene) const {
    json copy = scene;
    std::vector<Diagnostic> problems;
    check(copy, *node_at("scene"), "/scene", problems);
    return problems;
}

const json* Schema::node_at(std::string_view dotted) const {
    const json* node = &m_root;
    for (const auto& part : split_path(dotted)) {
        const auto properties = node->find("properties");
        if (properties == node->end()) return nullptr;
        const auto child = properties->find(part);
        if (child == properties->end()) return nullptr;
        node = &*child;
    }
    return node;
}

void Schema::check(json& value, const json& node, const std::string& pointer,
                   std::vector<Diagnostic>& out) const {
    check_node(value, node, pointer, out, {});
}

void Schema::check_node(json& value, const json& node, const std::string& pointer, std::vector<Diagnostic>& out,
                        std::string_view also) const {
    const auto fail = [&](std::string message, const std::string& where) {
        out.push_back({where, 0, 0, std::move(message)});
    };
    if (value.is_number_float() && !std::isfinite(value.get<double>())) {
        fail("number out of range of a double", pointer);
        return;
    }
    if (auto type = node.find("type"); type != node.end()) {
        bool ok = false;
        std::string expected;
        for (const auto& t : type->is_array() ? *type : json::array({*type})) {
            const auto name = t.get<std::string>();
            ok = ok || has_type(value, name);
            expected += (expected.empty() ? "" : " or ") + article(name);
        }
        if (!ok) {
            fail("expected " + expected + ", got " + got(value), pointer);
            return;
        }
        normalise_number(value, *type);
    }
    if (auto e = node.find("enum"); e != node.end()) {
        bool ok = false;
        std::string listed;
        std::vector<std::string> names;
        for (const auto& option : *e) {
            ok = ok || option == value;
            listed += (listed.empty() ? "" : ", ") + option.dump();
            if (option.is_string()) names.push_back(option.get<std::string>());
        }
        if (!ok) {
            const std::string hint = value.is_string() ? suggestion(value.get<std::string>(), names) : "";
            const std::string other = also.empty() ? std::string() : ", or " + std::string(also);
            fail("must be one of " + listed + other + ", got " + describe_value(value) + hint, pointer);
            return;
        }
    }
    if (auto c = node.find("const"); c != node.end() && *c != value) {
        fail("must be " + c->dump() + ", got " + describe_value(value), pointer);
        return;
    }
    if (value.is_number()) {
        const double v = value.get<double>();
        const auto bound = [&](const char* keyword, const char* relation, auto violates) {
            if (auto b = node.find(keyword); b != node.end() && violates(v, b->template get<double>()))
                fail(std::string("must be ") + relation + " " + b->dump() + ", got " + describe_value(value), pointer);
        };
        bound("minimum", ">=", [](double x, double b) { return x < b; });
        bound("exclusiveMinimum", ">", [](double x, double b) { return !(x > b); });
        bound("maximum", "<=", [](double x, double b) { return x > b; });
        bound("exclusiveMaximum", "<", [](double x, double b) { return !(x < b); });
    }
    if (value.is_string()) {
        const auto& s = value.get_ref<const std::string&>();
        if (auto m = node.find("minLength"); m != node.end()) {
            std::size_t characters = 0;
            for (char ch : s) characters += (static_cast<unsigned char>(ch) & 0xC0) != 0x80;
            if (characters < m->get<std::size_t>())
                fail("must have at least " + m->dump() + " character(s), got " + describe_value(value), pointer);
        }
        bool too_long = false;
        if (auto m = node.find("maxLength"); m != node.end()) {
            std::size_t characters = 0;
            for (char ch : s) characters += (static_cast<unsigned char>(ch) & 0xC0) != 0x80;
            too_long = characters > m->get<std::size_t>();
            if (too_long) fail("must have at most " + m->dump() + " characters, got " + std::to_string(characters), pointer);
        }
        // std::regex recurses per character: a pattern only ever sees strings of bounded length.
        if (auto p = node.find("pattern"); p != node.end() && !too_long) {
            const std::regex pattern(p->get<std::string>(), std::regex::ECMAScript);
            // "patternErrorMessage" (the message editors such as VS Code show) says in words what
            // the pattern asks for.
            if (!std::regex_search(s, pattern)) {
                const auto says = node.find("patternErrorMessage");
                fail((says != node.end() ? says->get<std::string>() : "must match the pattern " + p->get<std::string>()) +
                         ", got " + describe_value(value),
                     pointer);
            }
        }
    }
    if (value.is_array()) {
        if (auto m = node.find("minItems"); m != node.end() && value.size() < m->get<std::size_t>())
            fail("must have at least " + m->dump() + " item(s), got " + std::to_string(value.size()), pointer);
        if (auto m = node.find("maxItems"); m != node.end() && value.size() > m->get<std::size_t>())
            fail("must have at most " + m->dump() + " item(s), got " + std::to_string(value.size()), pointer);
        if (auto items = node.find("items"); items != node.end())
            for (std::size_t k = 0; k < value.size(); ++k)
                check(value[k], *items, pointer + "/" + std::to_string(k), out);
    }
    if (value.is_object()) {
        static const json no_properties = json::object();
        const auto p = node.find("properties");
        const json& properties = p == node.end() ? no_properties : *p;
        const auto extra = node.find("additionalProperties");
        std::vector<std::string> known;
        for (const auto& [name, _] : properties.items()) known.push_back(name);
        for (auto& [key, child] : value.items()) {
            const std::string where = pointer + "/" + escape_token(key);
            if (auto declared = properties.find(key); declared != properties.end()) {
                check(child, *declared, where, out);
            } else if (extra != node.end() && extra->is_boolean() && !extra->get<bool>()) {
                std::string hint = suggestion(key, known);
                if (hint.empty()) {
                    hint = "; known keys here:";
                    for (const auto& k : known) hint += " " + k;
                }
                fail("unknown key \"" + key + "\"" + hint, where);
            } else if (extra != node.end() && extra->is_object()) {
                check(child, *extra, where, out);
            }
        }
        if (auto required = node.find("required"); required != node.end())
            for (const auto& key : *required)
                if (!value.contains(key.get<std::string>()))
                    fail("required key is missing", pointer + "/" + escape_token(key.get<std::string>()));
        for (const auto& [name, declared] : properties.items()) {
            if (value.contains(name)) continue;
            if (auto d = declared.find("default"); d != declared.end()) {
                json& filled = value[name] = *d;
                check(filled, declared, pointer + "/" + escape_token(name), out);
            }
        }
    }
    if (auto all = node.find("allOf"); all != node.end())
        for (const auto& branch : *all) check(value, branch, pointer, out);
    // Whether `value` passes `sub`, checked on a copy: a "not" or an "if" neither reports nor
    // fills in.
    const auto matches = [&](const json& sub) {
        json probe = value;
        std::vector<Diagnostic> ignored;
        check(probe, sub, pointer, ignored);
        return ignored.empty();
    };
    if (auto excluded = node.find("not"); excluded != node.end() && matches(*excluded))
        fail("matches a form it must not (" + excluded->dump() + ")", pointer);
    if (auto condition = node.find("if"); condition != node.end()) {
        const bool holds = matches(*condition);
        const auto branch = node.find(holds ? "then" : "else");
        if (branch != node.end()) {
            // A value of the condition's kind that is not one of the values it lists: the list
            // alone would hide that a value of the other kind (an object) is accepted too.
            const auto other = node.find("else");
            const std::string shapes = holds && other != node.end() ? object_shapes(*other) : std::string();
            check_node(value, *branch, pointer, out, shapes);
        }
    }
    for (const char* keyword : {"oneOf", "anyOf"}) {
        const auto branches = node.find(keyword);
        if (branches == node.end()) continue;
        const bool exactly_one = std::string_view(keyword) == "oneOf";
        std::vector<json> results;
        std::vector<std::vector<Diagnostic>> problems;
        std::size_t passing = 0, first_pass = 0, fewest = 0;
        for (const auto& branch : *branches) {
            results.push_back(value);
            problems.emplace_back();
            check(results.back(), branch, pointer, problems.back());
            const std::size_t k = results.size() - 1;
            if (problems[k].empty() && passing++ == 0) first_pass = k;
            if (problems[k].size() < problems[fewest].size()) fewest = k;
        }
        const std::string listed = alternatives(*branches);
        if (passing == 0 || (exactly_one && passing > 1)) {
            if (const std::string mixed = mixed_forms(value, *branches); exactly_one && !mixed.empty()) {
                fail("has " + mixed + ", keys of different forms: must have exactly one of: " + listed, pointer);
            } else if (!listed.empty()) {
                fail(std::string(exactly_one ? "must have exactly one of: " : "must have one of: ") + listed, pointer);
            } else if (passing > 1) {
                fail("matches more than one of the " + std::to_string(branches->size()) + " alternatives", pointer);
            } else {
                out.insert(out.end(), problems[fewest].begin(), problems[fewest].end());
            }
        } else {
            value = std::move(results[first_pass]);
        }
    }
}

}  // namespace stringbed::sweeps
