#include "axis_values.hpp"

#include <cmath>
#include <cstdint>
#include <utility>

namespace stringbed::sweeps {

using nlohmann::json;

AxisValues::AxisValues(std::vector<json> listed) : m_listed(std::move(listed)) {}

AxisValues::AxisValues(const Range& range, Numbers numbers) : m_computed(true), m_range(range), m_numbers(numbers) {}

std::size_t AxisValues::size() const { return m_computed ? m_range.size() : m_listed.size(); }

json AxisValues::stored(json number, Numbers numbers) {
    // The conversions of Schema::check's normalisation, for the values that pass it.
    if (numbers == Numbers::doubles && number.is_number_integer()) return number.get<double>();
    if (numbers == Numbers::integers && number.is_number_float()) {
        const double v = number.get<double>();
        if (std::abs(v) < 9.0e18) return static_cast<std::int64_t>(v);
    }
    return number;
}

json AxisValues::operator[](std::size_t k) const {
    return m_computed ? stored(m_range.value(k), m_numbers) : m_listed[k];
}

std::vector<json> AxisValues::to_vector() const {
    if (!m_computed) return m_listed;
    std::vector<json> values;
    values.reserve(size());
    for (std::size_t k = 0; k < size(); ++k) values.push_back((*this)[k]);
    return values;
}

bool operator==(const AxisValues& a, const AxisValues& b) {
    if (a.m_computed && b.m_computed && a.m_range == b.m_range && a.m_numbers == b.m_numbers) return true;
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k] != b[k]) return false;
    return true;
}

bool operator==(const AxisValues& a, const std::vector<json>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k] != b[k]) return false;
    return true;
}

}  // namespace stringbed::sweeps
