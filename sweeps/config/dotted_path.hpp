#pragma once
/// @file
/// Dotted parameter paths ("scene.mains.tension_N") and the nearest-name suggestions that go
/// with unknown keys and paths.

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace stringbed::sweeps {

/// "scene.mains.tension_N" -> {"scene", "mains", "tension_N"}. Empty segments stay empty strings
/// (so "scene..x" is recognisably malformed).
std::vector<std::string> split_path(std::string_view dotted);

/// The JSON pointer of a dotted path: "scene.mains.tension_N" -> "/scene/mains/tension_N".
std::string pointer_of(std::string_view dotted);

/// A pointer token with '~' and '/' escaped (RFC 6901).
std::string escape_token(std::string_view token);

/// Levenshtein distance between two strings.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to `name` in edits, when it is near enough to be a plausible typo (at
/// most a third of the name's length, and at least 2 edits allowed), unless it does not begin
/// with `name` and another candidate extends `name` past a separator ('-', '.' or '_': "16x19"
/// of "16x19-100", not "16x16"): then the first such; empty when there is none.
std::string nearest(std::string_view name, const std::vector<std::string>& candidates);

/// " did you mean \"X\"?" for the nearest candidate, or "" when there is none near.
std::string suggestion(std::string_view name, const std::vector<std::string>& candidates);

/// A value for messages: its JSON text, shortened to about 40 characters.
std::string describe_value(const nlohmann::json& value);

}  // namespace stringbed::sweeps
