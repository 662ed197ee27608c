#pragma once
/// @file
/// The subset of JSON Schema (draft 2020-12) that configs/schema/stringbed.schema.json uses, and
/// that file itself, embedded at build time. The validator is what makes the schema the one
/// source of truth: keys, types, bounds and defaults are read from it, never repeated in code.
///
/// Keywords understood: type (including "integer": a number with no fractional part), enum,
/// const, minimum, maximum, exclusiveMinimum, exclusiveMaximum, minLength, maxLength, pattern
/// (ECMAScript, only on strings within their maxLength: the schema gives every patterned string
/// one), items,
/// minItems, maxItems, properties, required, additionalProperties (false or a schema), oneOf,
/// anyOf, allOf, not, if/then/else, default, local $ref into $defs; title, description, $schema, $id and $defs are
/// annotations. A schema that uses any other keyword is refused when loaded, so a new keyword
/// cannot be silently ignored.

#include "config.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace stringbed::sweeps {

/// The text of configs/schema/stringbed.schema.json as it was at build time.
std::string_view embedded_schema_text();

class Schema {
public:
    /// Takes a schema document; resolves every $ref. Throws std::logic_error for a keyword
    /// outside the subset or a $ref that does not resolve.
    explicit Schema(const nlohmann::json& root);

    /// The embedded stringbed schema, loaded once.
    static const Schema& stringbed();

    /// The schema with every $ref replaced by its target (siblings of $ref override the target's
    /// keywords, so a property's own default and description win).
    [[nodiscard]] const nlohmann::json& root() const { return m_root; }

    /// Checks `value` against `node` (a node of root()); appends one Diagnostic per problem, its
    /// pointer prefixed by `pointer`. In place, it also fills in every absent property that has a
    /// default (and checks the default), and normalises numbers: a value of a "number" node
    /// becomes a double, an integral value of an "integer" node an integer, so that the same
    /// parameter always dumps (and hashes) the same way.
    void check(nlohmann::json& value, const nlohmann::json& node, const std::string& pointer,
               std::vector<Diagnostic>& out) const;

    /// The problems of a scene object (a point's "scene") against the schema's scene node, found
    /// on a copy (check fills in defaults), with pointers under "/scene".
    [[nodiscard]] std::vector<Diagnostic> scene_problems(const nlohmann::json& scene) const;

    /// The node a dotted path names, following "properties"; nullptr when the schema has no such key.
    [[nodiscard]] const nlohmann::json* node_at(std::string_view dotted) const;

    /// Every dotted path the schema declares, parents before children.
    [[nodiscard]] const std::vector<std::string>& paths() const { return m_paths; }

private:
    /// check, with `also` (what else the enclosing node accepts, e.g. "an object with main and
    /// cross") named after the values an enum of `node` itself lists.
    void check_node(nlohmann::json& value, const nlohmann::json& node, const std::string& pointer,
                    std::vector<Diagnostic>& out, std::string_view also) const;

    nlohmann::json m_root;
    std::vector<std::string> m_paths;
};

}  // namespace stringbed::sweeps
