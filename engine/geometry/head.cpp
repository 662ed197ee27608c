#include "head.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace stringbed {

namespace {

/// Gamma(1 + 1/p)^2 / Gamma(1 + 2/p): the superellipse's area over that of its bounding box.
double area_factor(double exponent) {
    const double g1 = std::tgamma(1.0 + 1.0 / exponent);
    return g1 * g1 / std::tgamma(1.0 + 2.0 / exponent);
}

/// Half the chord at `offset_mm` from a centre line, across which the outline's half extent is
/// `half_extent_across_mm`: half_extent_along_mm (1 - |offset/across|^p)^(1/p); zero at or beyond
/// the outline.
double half_chord_mm(double offset_mm, double half_extent_across_mm, double half_extent_along_mm,
                     double exponent) {
    const double t = std::abs(offset_mm) / half_extent_across_mm;
    if (!(t < 1.0)) return 0.0;
    return half_extent_along_mm * std::pow(1.0 - std::pow(t, exponent), 1.0 / exponent);
}

std::string check_outline_numbers(double length_or_size, const char* length_name,
                                  double width_or_ratio, const char* width_name, double exponent) {
    std::ostringstream s;
    if (!std::isfinite(length_or_size) || !(length_or_size > 0.0))
        s << length_name << ": must be finite and > 0, got " << length_or_size;
    else if (!std::isfinite(width_or_ratio) || !(width_or_ratio > 0.0))
        s << width_name << ": must be finite and > 0, got " << width_or_ratio;
    else if (!std::isfinite(exponent) || !(exponent >= 1.0))
        s << "exponent: must be finite and >= 1, got " << exponent;
    return s.str();
}

std::string check_offsets(const std::vector<double>& offsets, const char* family, double limit_mm,
                          const char* limit_name) {
    std::ostringstream s;
    if (offsets.empty()) {
        s << "the head has no " << family << (family == std::string_view("cross") ? "es" : "s");
        return s.str();
    }
    for (size_t k = 0; k < offsets.size(); ++k) {
        const double d = offsets[k];
        if (!std::isfinite(d)) {
            s << family << " " << (k + 1) << ": offset must be finite, got " << d;
        } else if (k > 0 && !(d > offsets[k - 1])) {
            s << family << " " << (k + 1) << " at offset " << d
              << " mm: offsets must be strictly increasing (previous " << offsets[k - 1] << " mm)";
        } else if (!(std::abs(d) < limit_mm)) {
            s << family << " " << (k + 1) << " at offset " << d << " mm: outside the outline's "
              << limit_name << " " << limit_mm << " mm";
        }
        if (s.tellp() > 0) return s.str();
    }
    return {};
}

/// The strings as placed, without any checks.
BedGeometry place_strings(const HeadOutline& outline, const std::vector<double>& main_offsets_mm,
                          const std::vector<double>& cross_offsets_mm) {
    const double a = outline.half_width_mm();
    const double b = outline.half_length_mm();
    const double p = outline.exponent;
    BedGeometry bed;
    bed.mains.reserve(main_offsets_mm.size());
    for (const double d : main_offsets_mm) {
        const double h = half_chord_mm(d, a, b, p);
        bed.mains.push_back({a + d, b - h, b + h});
    }
    bed.crosses.reserve(cross_offsets_mm.size());
    for (const double e : cross_offsets_mm) {
        const double w = half_chord_mm(e, b, a, p);
        bed.crosses.push_back({b + e, a - w, a + w});
    }
    bed.area_mm2 = outline_area_mm2(outline);
    bed.frame_width_mm = outline.width_mm;
    bed.frame_length_mm = outline.length_mm;
    return bed;
}

}  // namespace

double outline_area_mm2(const HeadOutline& outline) {
    return outline.width_mm * outline.length_mm * area_factor(outline.exponent);
}

HeadOutline outline_from_area(double head_sq_in, double length_over_width, double exponent) {
    if (std::string e = check_outline_numbers(head_sq_in, "head_sq_in", length_over_width,
                                              "length_over_width", exponent);
        !e.empty())
        throw std::invalid_argument(e);
    const double area_mm2 = head_sq_in * mm2_per_sq_in;
    const double width_mm = std::sqrt(area_mm2 / (length_over_width * area_factor(exponent)));
    return {length_over_width * width_mm, width_mm, exponent};
}

std::vector<double> centred_offsets(int count, double spacing_mm) {
    if (count < 1) throw std::invalid_argument("count: must be >= 1, got " + std::to_string(count));
    if (!std::isfinite(spacing_mm) || !(spacing_mm > 0.0)) {
        std::ostringstream s;
        s << "spacing_mm: must be finite and > 0, got " << spacing_mm;
        throw std::invalid_argument(s.str());
    }
    std::vector<double> offsets(static_cast<size_t>(count));
    const double middle = 0.5 * (count - 1);  // an integer or a half-integer: k - middle is exact
    for (int k = 0; k < count; ++k) offsets[static_cast<size_t>(k)] = (k - middle) * spacing_mm;
    return offsets;
}

std::string check_head_bed(const HeadOutline& outline, const std::vector<double>& main_offsets_mm,
                           const std::vector<double>& cross_offsets_mm) {
    if (std::string e = check_outline_numbers(outline.length_mm, "length_mm", outline.width_mm,
                                              "width_mm", outline.exponent);
        !e.empty())
        return e;
    if (std::string e =
            check_offsets(main_offsets_mm, "main", outline.half_width_mm(), "half width");
        !e.empty())
        return e;
    if (std::string e =
            check_offsets(cross_offsets_mm, "cross", outline.half_length_mm(), "half length");
        !e.empty())
        return e;
    // Every string must cross one of the other family, tested exactly as build_topology does.
    const BedGeometry bed = place_strings(outline, main_offsets_mm, cross_offsets_mm);
    auto crosses_any = [](const StringLine& line, const std::vector<StringLine>& others) {
        for (const StringLine& other : others)
            if (strings_cross(line, other)) return true;
        return false;
    };
    auto lonely = [&crosses_any](const std::vector<StringLine>& lines,
                                 const std::vector<StringLine>& others,
                                 const std::vector<double>& offsets, const char* family,
                                 const char* other_family) -> std::string {
        for (size_t k = 0; k < lines.size(); ++k) {
            if (crosses_any(lines[k], others)) continue;
            std::ostringstream s;
            s << family << " " << (k + 1) << " at offset " << offsets[k] << " mm: crosses no "
              << other_family << " inside the outline";
            return s.str();
        }
        return {};
    };
    if (std::string e = lonely(bed.mains, bed.crosses, main_offsets_mm, "main", "cross");
        !e.empty())
        return e;
    return lonely(bed.crosses, bed.mains, cross_offsets_mm, "cross", "main");
}

BedGeometry head_bed(const HeadOutline& outline, const std::vector<double>& main_offsets_mm,
                     const std::vector<double>& cross_offsets_mm) {
    if (std::string e = check_head_bed(outline, main_offsets_mm, cross_offsets_mm); !e.empty())
        throw std::invalid_argument(e);
    return place_strings(outline, main_offsets_mm, cross_offsets_mm);
}

PatternStats pattern_stats(const BedGeometry& bed) {
    auto mean_gap = [](const std::vector<StringLine>& lines) {
        if (lines.size() < 2) return std::numeric_limits<double>::quiet_NaN();
        return (lines.back().position_mm - lines.front().position_mm) /
               static_cast<double>(lines.size() - 1);
    };
    PatternStats stats;
    stats.mains = static_cast<int>(bed.mains.size());
    stats.crosses = static_cast<int>(bed.crosses.size());
    stats.crossings = crossing_count(bed);
    stats.mean_main_spacing_mm = mean_gap(bed.mains);
    stats.mean_cross_spacing_mm = mean_gap(bed.crosses);
    stats.area_mm2 = bed.area_mm2;
    return stats;
}

}  // namespace stringbed
