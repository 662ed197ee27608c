#include "json_text.hpp"

#include "dotted_path.hpp"

#include <cstdio>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <string>

namespace stringbed::sweeps {

namespace {

/// The offset just past the JSON string that opens at p (a '"'), escapes skipped.
std::size_t skip_string(std::string_view text, std::size_t p) {
    for (++p; p < text.size() && text[p] != '"'; ++p)
        if (text[p] == '\\') ++p;
    return p + 1;
}

/// Where the number `literal` stands as a whole token outside strings (not as the tail of a
/// longer number: "1e400" inside "0.0001e400").
std::size_t find_number_outside_strings(std::string_view text, std::string_view literal) {
    const auto in_number = [](char c) {
        return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
    };
    for (std::size_t k = 0; k < text.size(); ++k) {
        if (text[k] == '"') {
            k = skip_string(text, k) - 1;
        } else if (text.compare(k, literal.size(), literal) == 0 && (k == 0 || !in_number(text[k - 1])) &&
                   (k + literal.size() == text.size() || !in_number(text[k + literal.size()]))) {
            return k;
        }
    }
    return std::string_view::npos;
}

/// A number literal too small for a double to hold as written.
struct TinyNumber {
    std::string_view literal;
    bool zero;  ///< rounds to 0 (below half the smallest double, 4.9e-324); else subnormal
};

/// The number literals of well-formed JSON text that are not zero but below the smallest normal
/// double, 2.2e-308, in magnitude: the parser reads them as 0, or as a subnormal double that
/// keeps fewer digits the smaller it is (1e-320 keeps about 3), without a word.
std::vector<TinyNumber> underflowing_numbers(std::string_view text) {
    std::vector<TinyNumber> found;
    for (std::size_t k = 0; k < text.size(); ++k) {
        const char ch = text[k];
        if (ch == '"') {
            k = skip_string(text, k) - 1;
            continue;
        }
        if (ch != '-' && (ch < '0' || ch > '9')) continue;
        // Outside strings, well-formed JSON has digits and '-' only in numbers.
        std::size_t end = k;
        bool nonzero = false, exponent = false;
        for (; end < text.size(); ++end) {
            const char c = text[end];
            if (c == 'e' || c == 'E') exponent = true;
            else if (!exponent && c >= '1' && c <= '9') nonzero = true;
            else if (!(c == '-' || c == '+' || c == '.' || (c >= '0' && c <= '9'))) break;
        }
        double value = 0.0;
        const auto result = std::from_chars(text.data() + k, text.data() + end, value);
        const bool zero = result.ec == std::errc::result_out_of_range || value == 0.0;
        if (nonzero && (zero || std::abs(value) < std::numeric_limits<double>::min()))
            found.push_back({text.substr(k, end - k), zero});
        k = end - 1;
    }
    return found;
}

/// Length of the UTF-8 sequence at `p` (1..4), or 0 when the bytes there are not well-formed
/// UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_sequence_length(std::string_view text, std::size_t p) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[p + k]); };
    const unsigned char b0 = byte(0);
    if (b0 < 0x80) return 1;
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (b0 >= 0xC2 && b0 <= 0xDF) n = 2;
    else if (b0 == 0xE0) { n = 3; lo = 0xA0; }
    else if (b0 >= 0xE1 && b0 <= 0xEC) n = 3;
    else if (b0 == 0xED) { n = 3; hi = 0x9F; }
    else if (b0 >= 0xEE && b0 <= 0xEF) n = 3;
    else if (b0 == 0xF0) { n = 4; lo = 0x90; }
    else if (b0 >= 0xF1 && b0 <= 0xF3) n = 4;
    else if (b0 == 0xF4) { n = 4; hi = 0x8F; }
    else return 0;
    if (p + n > text.size()) return 0;
    if (byte(1) < lo || byte(1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k)
        if (byte(k) < 0x80 || byte(k) > 0xBF) return 0;
    return n;
}

/// Bytes of the UTF-8 byte-order mark at the start of `text` (3), or 0 when it has none.
std::size_t bom_length(std::string_view text) { return text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0; }

bool is_word_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

Diagnostic at(std::string_view text, std::size_t offset, std::string message) {
    const TextPosition p = position_of(text, offset);
    return {"", p.line, p.column, std::move(message)};
}

/// Everything the parser must not see, found in one pass over the text.
std::optional<Diagnostic> prescan(std::string_view text, bool limit_size) {
    if (limit_size && text.size() > max_text_bytes) {
        return Diagnostic{"", 0, 0, too_large_message()};
    }
    int depth = 0;
    bool in_string = false;
    bool escaped = false;
    for (std::size_t p = 0; p < text.size();) {
        const char c = text[p];
        const std::size_t n = utf8_sequence_length(text, p);
        if (n == 0) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(c));
            return at(text, p, std::string("invalid UTF-8 byte ") + hex +
                                   "; a config must be UTF-8 text");
        }
        if (in_string) {
            if (escaped) escaped = false;  // an escaped '"' does not end the string
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
            p += n;
            continue;
        }
        if (c == '"') in_string = true;
        else if (c == '[' || c == '{') {
            if (++depth > max_depth)
                return at(text, p, "nesting deeper than " + std::to_string(max_depth) +
                                       " levels of arrays and objects");
        } else if (c == ']' || c == '}') --depth;
        else if (is_word_char(c) && !(c >= '0' && c <= '9') && (p == 0 || !is_word_char(text[p - 1]))) {
            std::size_t end = p;
            while (end < text.size() && is_word_char(text[end])) ++end;
            const std::string_view word = text.substr(p, end - p);
            if (word == "NaN" || word == "nan" || word == "Infinity" || word == "inf" ||
                word == "infinity" || word == "Inf") {
                return at(text, p, std::string(word) +
                                       " is not a JSON number: a config holds finite numbers only");
            }
            p = end;
            continue;
        }
        p += n;
    }
    return std::nullopt;
}

/// nlohmann's what() is "[json.exception.parse_error.101] parse error at line L, column C: WHAT";
/// keep WHAT, since the position is computed from the text.
std::string parse_error_reason(const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    const auto colon = what.find(": ", what.find("parse error"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    return "invalid JSON: " + what;
}

/// Walks well-formed JSON text without building values.
class Scanner {
public:
    explicit Scanner(std::string_view text) : m_text(text) {}

    std::size_t skip_space(std::size_t p) const {
        while (p < m_text.size() && (m_text[p] == ' ' || m_text[p] == '\t' || m_text[p] == '\n' || m_text[p] == '\r')) ++p;
        return p;
    }

    /// The offset just past the string starting at p (a '"').
    std::size_t skip_string(std::size_t p) const { return sweeps::skip_string(m_text, p); }

    /// The offset just past the value starting at p.
    std::size_t skip_value(std::size_t p) const {
        if (p >= m_text.size()) return p;
        const char c = m_text[p];
        if (c == '"') return skip_string(p);
        if (c == '{' || c == '[') {
            int depth = 0;
            for (; p < m_text.size(); ++p) {
                const char d = m_text[p];
                if (d == '"') p = skip_string(p) - 1;
                else if (d == '{' || d == '[') ++depth;
                else if ((d == '}' || d == ']') && --depth == 0) return p + 1;
            }
            return p;
        }
        while (p < m_text.size() && m_text[p] != ',' && m_text[p] != '}' && m_text[p] != ']' &&
               m_text[p] != ' ' && m_text[p] != '\n' && m_text[p] != '\r' && m_text[p] != '\t')
            ++p;
        return p;
    }

    /// The key of the string at p, escapes resolved.
    std::string key_at(std::size_t p) const {
        const std::string_view raw = m_text.substr(p, skip_string(p) - p);
        if (raw.find('\\') == std::string_view::npos) return std::string(raw.substr(1, raw.size() - 2));
        return nlohmann::json::parse(raw).get<std::string>();
    }

    /// Offset of member `token` of the object or array at p, or npos. In an object, of the value
    /// of the `occurrence`-th member (0-based) with that key, or with `key` set, of its key.
    std::size_t child(std::size_t p, const std::string& token, int occurrence = 0, bool key = false) const {
        if (p >= m_text.size()) return std::string_view::npos;
        if (m_text[p] == '{') {
            p = skip_space(p + 1);
            while (p < m_text.size() && m_text[p] == '"') {
                const std::size_t key_offset = p;
                const bool match = key_at(p) == token;
                p = skip_space(skip_string(p));  // at ':'
                const std::size_t value = skip_space(p + 1);
                if (match && occurrence-- == 0) return key ? key_offset : value;
                p = skip_space(skip_value(value));
                if (p < m_text.size() && m_text[p] == ',') p = skip_space(p + 1);
            }
        } else if (m_text[p] == '[') {
            if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos) return std::string_view::npos;
            const std::size_t index = std::stoul(token);
            p = skip_space(p + 1);
            for (std::size_t k = 0; p < m_text.size() && m_text[p] != ']'; ++k) {
                if (k == index) return p;
                p = skip_space(skip_value(p));
                if (p < m_text.size() && m_text[p] == ',') p = skip_space(p + 1);
            }
        }
        return std::string_view::npos;
    }

private:
    std::string_view m_text;
};

/// RFC 6901 tokens of a pointer, unescaped.
std::vector<std::string> pointer_tokens(std::string_view pointer) {
    std::vector<std::string> tokens;
    std::size_t p = 0;
    while (p < pointer.size() && pointer[p] == '/') {
        const std::size_t end = std::min(pointer.find('/', p + 1), pointer.size());
        std::string token;
        for (std::size_t k = p + 1; k < end; ++k) {
            if (pointer[k] == '~' && k + 1 < end) {
                token += pointer[k + 1] == '1' ? '/' : '~';
                ++k;
            } else {
                token += pointer[k];
            }
        }
        tokens.push_back(std::move(token));
        p = end;
    }
    return tokens;
}

/// Offset of the value at `tokens` (as far as the text goes), from the document's start.
std::size_t locate_tokens(const Scanner& scanner, std::string_view text, const std::vector<std::string>& tokens) {
    std::size_t p = scanner.skip_space(bom_length(text));
    for (const auto& token : tokens) {
        const std::size_t next = scanner.child(p, token);
        if (next == std::string_view::npos) break;
        p = next;
    }
    return p;
}

/// Offset of the second occurrence of the last key of `pointer` in its object (the text is
/// well-formed JSON and has that key twice there).
std::size_t locate_repeated_key(std::string_view text, std::string_view pointer) {
    const Scanner scanner(text);
    std::vector<std::string> tokens = pointer_tokens(pointer);
    if (tokens.empty()) return locate(text, pointer);
    const std::string key = tokens.back();
    tokens.pop_back();
    const std::size_t second = scanner.child(locate_tokens(scanner, text, tokens), key, 1, true);
    return second == std::string_view::npos ? locate(text, pointer) : second;
}

}  // namespace

std::string too_large_message() {
    return "the file has more than " + std::to_string(max_text_bytes) + " bytes, the limit (16 MiB) for a config";
}

std::size_t locate(std::string_view text, std::string_view pointer) {
    return locate_tokens(Scanner(text), text, pointer_tokens(pointer));
}

TextPosition position_of(std::string_view text, std::size_t offset) {
    TextPosition p;
    if (offset > text.size()) offset = text.size();
    // A byte-order mark is not a character an editor shows: columns count from after it.
    for (std::size_t k = std::min(bom_length(text), offset); k < offset; ++k) {
        const auto b = static_cast<unsigned char>(text[k]);
        if (b == '\n') {
            ++p.line;
            p.column = 1;
        } else if ((b & 0xC0) != 0x80) {  // a continuation byte does not start a character
            ++p.column;
        }
    }
    return p;
}

std::optional<nlohmann::json> parse_json_text(std::string_view text, std::vector<Diagnostic>& out,
                                             TextLimit limit) {
    if (auto refused = prescan(text, limit == TextLimit::config)) {
        out.push_back(std::move(*refused));
        return std::nullopt;
    }
    // The callback sees every key; a repeated one would silently replace the first.
    struct Frame {
        bool object = false;
        std::set<std::string> keys;
        std::string key;
        std::size_t elements = 0;
    };
    std::vector<Frame> stack;
    std::string duplicate;
    const auto pointer = [&stack] {
        std::string s;
        for (const Frame& f : stack) {
            s += '/';
            s += f.object ? escape_token(f.key) : std::to_string(f.elements);
        }
        return s;
    };
    const auto completed = [&stack] {
        if (!stack.empty() && !stack.back().object) ++stack.back().elements;
    };
    using event = nlohmann::json::parse_event_t;
    const nlohmann::json::parser_callback_t callback = [&](int, event e, nlohmann::json& parsed) {
        switch (e) {
            case event::object_start: stack.push_back({true, {}, {}, 0}); break;
            case event::array_start: stack.push_back({false, {}, {}, 0}); break;
            case event::object_end:
            case event::array_end:
                if (!stack.empty()) stack.pop_back();
                completed();
                break;
            case event::key: {
                if (stack.empty()) break;
                auto key = parsed.get<std::string>();
                if (!stack.back().keys.insert(key).second && duplicate.empty()) {
                    stack.back().key = key;
                    duplicate = pointer();
                }
                stack.back().key = std::move(key);
                break;
            }
            case event::value: completed(); break;
        }
        return true;
    };
    try {
        auto document = nlohmann::json::parse(text.begin(), text.end(), callback);
        if (!duplicate.empty()) {
            Diagnostic d = at(text, locate_repeated_key(text, duplicate),
                              "the key appears twice in its object; keep one");
            d.pointer = duplicate;
            out.push_back(std::move(d));
            return std::nullopt;
        }
        const std::vector<TinyNumber> tiny = underflowing_numbers(text);
        constexpr std::size_t listed = 10;  // the rest are counted
        for (std::size_t k = 0; k < std::min(tiny.size(), listed); ++k)
            out.push_back(at(text, static_cast<std::size_t>(tiny[k].literal.data() - text.data()),
                             "number " + std::string(tiny[k].literal) +
                                 (tiny[k].zero ? " is too small for a double and would read as 0"
                                               : " is too small for a double to hold in full precision") +
                                 " (a number that is not 0 must be at least 2.2250738585072014e-308 in magnitude)"));
        if (tiny.size() > listed)
            out.push_back({"", 0, 0, "... and " + std::to_string(tiny.size() - listed) + " more numbers too small for a double"});
        if (!tiny.empty()) return std::nullopt;
        return document;
    } catch (const nlohmann::json::out_of_range& e) {
        // A number literal beyond the range of a double: "number overflow parsing '1e400'".
        const std::string what = e.what();
        const auto open = what.find('\'');
        const auto close = what.rfind('\'');
        const std::string literal = open < close ? what.substr(open + 1, close - open - 1) : std::string();
        const std::size_t offset = literal.empty() ? std::string_view::npos : find_number_outside_strings(text, literal);
        const std::string message = "number " + literal + " is beyond the range of a double";
        if (offset == std::string_view::npos) out.push_back({"", 0, 0, message});
        else out.push_back(at(text, offset, message));
        return std::nullopt;
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is 1-based: the position of the last character read.
        const std::size_t offset = e.byte == 0 ? 0 : e.byte - 1;
        out.push_back(at(text, offset, parse_error_reason(e)));
        return std::nullopt;
    }
}

}  // namespace stringbed::sweeps
