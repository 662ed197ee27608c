#pragma once
/// @file
/// The values of a range axis: {"from", "to", "step"} or {"from", "to", "count"}.
///
/// step:  from + k * step for k = 0, 1, ... while the value has not passed `to`; `to` itself is
///        included when the range lands within a relative 1e-9 of a step of it, and is then taken
///        exactly. Each value is computed from k, never by adding steps up, so no error accumulates.
/// count: from + k * (to - from) / (count - 1) for k = 0 .. count - 1; the last value is `to`.
/// When from, to and step are all integers (from and to, with (to - from) divisible by count - 1,
/// for count) the values are integers. Otherwise every value is rounded to the shortest decimal
/// within 1e-9 of a step of it, so that 1.2 + 1 * 0.1 reads 1.3, not 1.2999999999999998; the
/// value simulated is the value printed.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace stringbed::sweeps {

/// A range axis kept as its rule (a few numbers), each value computed from its index on demand:
/// value(k) is always the same JSON value for the same axis and k, so memory does not grow with
/// the number of values and any value comes straight from its index.
class Range {
public:
    /// An empty range (size 0).
    Range() = default;

    /// Reads an axis with from/to and step or count (as the schema shaped it). size() is 0 when
    /// the axis is malformed (then `error` says why: a zero step, a step pointing away from `to`,
    /// ...) and max_values + 1 when it has more than max_values values (counted no further).
    Range(const nlohmann::json& axis, std::size_t max_values, std::string& error);

    /// Number of values (see the constructor for 0 and max_values + 1).
    [[nodiscard]] std::size_t size() const { return m_size; }

    /// Value k (k < size()): an integer when the range is of integers, else a double.
    [[nodiscard]] nlohmann::json value(std::size_t k) const;

    /// True when every value is an integer (value(k).is_number_integer()).
    [[nodiscard]] bool integers() const;

    /// True when every value is finite and lies between value(0) and value(size() - 1), both
    /// included, so that a bound that holds at both ends holds for every value. The values are
    /// monotone in k: from + k * step is, and rounding each to a decimal within 1e-9 of a step
    /// cannot cross a neighbour a step away. False only for ranges whose arithmetic overflows.
    [[nodiscard]] bool within_ends() const;

    /// Same rule, hence the same values.
    friend bool operator==(const Range&, const Range&) = default;

private:
    enum class Rule {
        single,    ///< count 1: `from` as given
        integer,   ///< m_first + k * m_integer_step
        count,     ///< shortest_near(m_from + k * m_step), the last value m_to
        step,      ///< shortest_near(m_from + k * m_step), the last m_to when it lands there
    };
    Rule m_rule = Rule::single;
    std::size_t m_size = 0;
    nlohmann::json m_single;
    std::int64_t m_first = 0;
    std::int64_t m_integer_step = 0;
    double m_from = 0.0;
    double m_to = 0.0;
    double m_step = 0.0;
};

/// Number of values a range axis has (or would have), without making them: Range(...).size().
std::size_t range_size(const nlohmann::json& axis, std::size_t max_values, std::string& error);

/// The values of a range axis with range_size() values, at most max_values (none when it is
/// malformed or has more).
std::vector<nlohmann::json> range_values(const nlohmann::json& axis, std::size_t max_values, std::string& error);

/// The shortest decimal within `tolerance` of `value` (at most 17 significant digits).
double shortest_near(double value, double tolerance);

}  // namespace stringbed::sweeps
