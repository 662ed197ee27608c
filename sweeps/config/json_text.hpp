#pragma once
/// @file
/// JSON text to a document, refusing what the JSON parser should never be given: files above
/// max_text_bytes, bytes that are not UTF-8, nesting deeper than max_depth, NaN and Infinity;
/// and what it would read wrongly: a repeated key, a number too large for a double or too small
/// for one (but 0). Every refusal and syntax error names its line and column.

#include "config.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stringbed::sweeps {

inline constexpr std::size_t max_text_bytes = 16u << 20;  ///< 16 MiB
inline constexpr int max_depth = 64;                       ///< nested arrays and objects

/// What a config above max_text_bytes is told, wherever its size is found.
std::string too_large_message();

/// 1-based line and column (in characters, not bytes) of byte `offset` of `text`; a leading
/// byte-order mark takes no column.
struct TextPosition {
    int line = 1;
    int column = 1;
};
TextPosition position_of(std::string_view text, std::size_t offset);

/// Byte offset in `text` (well-formed JSON) of the value a JSON pointer names; when the pointer
/// goes further than the text (a key the text omits), of the deepest value on its way.
std::size_t locate(std::string_view text, std::string_view pointer);

/// Whether a text is held to max_text_bytes: a config is; a file the tool wrote itself (a
/// manifest, which holds the config with every default filled in) is not.
enum class TextLimit { config, none };

/// Parses `text`. On failure appends one Diagnostic (with line and column) to `out`, or one per
/// number too small for a double (the first ten, then a count), and returns nothing. A duplicated
/// key in an object is also a failure (the parser would keep only one).
std::optional<nlohmann::json> parse_json_text(std::string_view text, std::vector<Diagnostic>& out,
                                             TextLimit limit = TextLimit::config);

}  // namespace stringbed::sweeps
