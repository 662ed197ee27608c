#include "dotted_path.hpp"

#include <algorithm>
#include <numeric>

namespace stringbed::sweeps {

std::vector<std::string> split_path(std::string_view dotted) {
    std::vector<std::string> parts;
    std::size_t begin = 0;
    while (true) {
        const std::size_t dot = dotted.find('.', begin);
        parts.emplace_back(dotted.substr(begin, dot - begin));
        if (dot == std::string_view::npos) break;
        begin = dot + 1;
    }
    return parts;
}

std::string escape_token(std::string_view token) {
    std::string out;
    for (char c : token) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

std::string pointer_of(std::string_view dotted) {
    std::string out;
    for (const auto& part : split_path(dotted)) {
        out += '/';
        out += escape_token(part);
    }
    return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string nearest(std::string_view name, const std::vector<std::string>& candidates) {
    const auto begins = [name](const std::string& c) {
        return !name.empty() && c.size() > name.size() && c.compare(0, name.size(), name) == 0;
    };
    const std::size_t allowed = std::max<std::size_t>(2, name.size() / 3);
    std::string best;
    std::size_t best_distance = allowed + 1;
    for (const auto& c : candidates) {
        const std::size_t d = edit_distance(name, c);
        if (d < best_distance) {
            best_distance = d;
            best = c;
        }
    }
    // The nearest in edits, when it is the name with something added ("main" of "mains"). Else a
    // candidate that extends the name past a separator ("16x19" of "16x19-100", where "16x16" is
    // nearer in edits but another thing): the first such, in the order given.
    if (!best.empty() && begins(best)) return best;
    for (const auto& c : candidates)
        if (begins(c) && std::string_view("-._").find(c[name.size()]) != std::string_view::npos) return c;
    return best;
}

std::string suggestion(std::string_view name, const std::vector<std::string>& candidates) {
    const std::string best = nearest(name, candidates);
    return best.empty() ? std::string() : "; did you mean \"" + best + "\"?";
}

std::string describe_value(const nlohmann::json& value) {
    std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return text;
}

}  // namespace stringbed::sweeps
