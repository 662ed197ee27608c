#include "range.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace stringbed::sweeps {

namespace {

using nlohmann::json;

constexpr double landing = 1e-9;  ///< relative to a step: how close to `to` counts as landing on it

bool integer(const json& v) { return v.is_number_integer(); }

}  // namespace

double shortest_near(double value, double tolerance) {
    char buffer[64];
    for (int digits = 1; digits <= 17; ++digits) {
        const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value,
                                             std::chars_format::general, digits);
        if (ec != std::errc()) break;
        double candidate = 0.0;
        std::from_chars(buffer, end, candidate);
        if (std::abs(candidate - value) <= tolerance) return candidate;
    }
    return value;
}

Range::Range(const json& axis, std::size_t max_values, std::string& error) {
    const json& from = axis.at("from");
    const json& to = axis.at("to");
    m_from = from.get<double>();
    m_to = to.get<double>();
    if (axis.contains("count")) {
        const auto count = axis.at("count").get<std::int64_t>();
        if (count < 1) {
            error = "count must be >= 1";
            return;
        }
        if (count == 1 && m_from != m_to) {
            error = "count 1 gives only `from`; use count >= 2, or to = from";
            return;
        }
        if (count > 1 && m_from == m_to) {
            error = "from = to: count " + std::to_string(count) + " gives the value " + std::to_string(count) +
                    " times, and an axis takes each value once; use count 1 (a constant belongs in the scene), or "
                    "to != from";
            return;
        }
        if (static_cast<std::uint64_t>(count) > max_values) {
            m_size = max_values + 1;
            return;
        }
        m_size = static_cast<std::size_t>(count);
        if (count == 1) {
            m_rule = Rule::single;
            m_single = from;
            return;
        }
        const std::int64_t intervals = count - 1;
        if (integer(from) && integer(to) && (to.get<std::int64_t>() - from.get<std::int64_t>()) % intervals == 0) {
            m_rule = Rule::integer;
            m_first = from.get<std::int64_t>();
            m_integer_step = (to.get<std::int64_t>() - m_first) / intervals;
            return;
        }
        m_rule = Rule::count;
        // Each end divided first, so that a span wider than the largest double still has a step.
        m_step = m_to / static_cast<double>(intervals) - m_from / static_cast<double>(intervals);
        return;
    }
    const json& step = axis.at("step");
    m_step = step.get<double>();
    if (!(m_step != 0.0)) {
        error = "step must not be 0";
        return;
    }
    const double steps = (m_to - m_from) / m_step;
    if (steps < -landing) {
        error = "step " + step.dump() + " leads away from `to`: the range would not end";
        return;
    }
    if (!std::isfinite(steps) || steps + 1.0 > static_cast<double>(max_values)) {
        m_size = max_values + 1;
        return;
    }
    m_size = static_cast<std::size_t>(std::floor(steps + landing)) + 1;
    if (integer(from) && integer(to) && integer(step)) {
        m_rule = Rule::integer;
        m_first = from.get<std::int64_t>();
        m_integer_step = step.get<std::int64_t>();
        return;
    }
    m_rule = Rule::step;
}

bool Range::integers() const {
    return m_rule == Rule::integer || (m_rule == Rule::single && integer(m_single));
}

bool Range::within_ends() const {
    if (m_size == 0) return true;
    const double last = static_cast<double>(m_size - 1);
    switch (m_rule) {
        case Rule::single:
            return true;
        case Rule::integer:
            // Exact in int64 when |first| + (size - 1) * |step| stays well inside its range.
            return std::abs(static_cast<double>(m_first)) + last * std::abs(static_cast<double>(m_integer_step)) < 4.0e18;
        case Rule::count:  // the last value is `to` itself
            return std::isfinite(m_step) && std::isfinite(m_from) && std::isfinite(m_to);
        case Rule::step:
            return std::isfinite(m_step) && std::isfinite(m_from + last * m_step);
    }
    return false;
}

json Range::value(std::size_t k) const {
    switch (m_rule) {
        case Rule::single:
            return m_single;
        case Rule::integer:
            return m_first + static_cast<std::int64_t>(k) * m_integer_step;
        case Rule::count:
            if (k + 1 == m_size) return m_to;
            return shortest_near(m_from + static_cast<double>(k) * m_step, landing * std::abs(m_step));
        case Rule::step: {
            const double v = m_from + static_cast<double>(k) * m_step;
            if (k + 1 == m_size && std::abs(v - m_to) <= landing * std::abs(m_step)) return m_to;
            return shortest_near(v, landing * std::abs(m_step));
        }
    }
    return {};
}

std::size_t range_size(const json& axis, std::size_t max_values, std::string& error) {
    return Range(axis, max_values, error).size();
}

std::vector<json> range_values(const json& axis, std::size_t max_values, std::string& error) {
    const Range range(axis, max_values, error);
    std::vector<json> values;
    if (range.size() == 0 || range.size() > max_values) return values;
    values.reserve(range.size());
    for (std::size_t k = 0; k < range.size(); ++k) values.push_back(range.value(k));
    return values;
}

}  // namespace stringbed::sweeps
