#pragma once
/// @file
/// The values of one sweep axis: the list a config gives, or a range's values computed from their
/// index on demand, so that an axis of a million values costs a few numbers, not a million JSON
/// values.

#include "range.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <vector>

namespace stringbed::sweeps {

class AxisValues {
public:
    /// How a range's values are stored, as the schema node of the axis's path normalises numbers
    /// (Schema::check): unchanged, every integer as a double ("number" nodes), or every double
    /// as an integer ("integer" nodes, whose values have no fractional part).
    enum class Numbers { as_computed, doubles, integers };

    /// No values.
    AxisValues() = default;

    /// The values a config lists, in its order.
    explicit AxisValues(std::vector<nlohmann::json> listed);

    /// The values of `range` (size() <= max_axis_values), stored as `numbers` says.
    AxisValues(const Range& range, Numbers numbers);

    [[nodiscard]] std::size_t size() const;
    [[nodiscard]] bool empty() const { return size() == 0; }

    /// Value k (k < size()), the same JSON value on every call. For a range, computed: a call
    /// costs a few floating-point operations and, for a range of doubles, a shortest-decimal
    /// search (shortest_near).
    [[nodiscard]] nlohmann::json operator[](std::size_t k) const;

    /// Every value, in order (a range's values made one by one: memory grows with size()).
    [[nodiscard]] std::vector<nlohmann::json> to_vector() const;
    /// The same, for code that takes the values as a vector.
    // NOLINTNEXTLINE(google-explicit-constructor): an axis reads like the list of its values
    operator std::vector<nlohmann::json>() const { return to_vector(); }

    /// True for a range (values computed), false for listed values.
    [[nodiscard]] bool computed() const { return m_computed; }

    /// `number` stored as `numbers` says.
    [[nodiscard]] static nlohmann::json stored(nlohmann::json number, Numbers numbers);

    /// Equal values in the same order, whether listed or computed.
    friend bool operator==(const AxisValues& a, const AxisValues& b);
    friend bool operator==(const AxisValues& a, const std::vector<nlohmann::json>& b);

private:
    bool m_computed = false;
    std::vector<nlohmann::json> m_listed;
    Range m_range;
    Numbers m_numbers = Numbers::as_computed;
};

}  // namespace stringbed::sweeps
