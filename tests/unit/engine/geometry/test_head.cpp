// The superellipse head: string ends on the outline, symmetric placement, true segment lengths,
// the area formula against closed forms and a quadrature, and the errors of check_head_bed.
#include "engine/geometry/head.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

using namespace stringbed;

namespace {

/// Gauss-Legendre, 5 points, on n equal panels of [lo, hi].
template <typename F>
double integrate(F f, double lo, double hi, int n) {
    static const double x[] = {0.0, 0.5384693101056831, 0.9061798459386640};
    static const double w[] = {0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
    const double h = (hi - lo) / n;
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
        const double mid = lo + (k + 0.5) * h;
        double panel = w[0] * f(mid);
        for (int q = 1; q < 3; ++q)
            panel += w[q] * (f(mid - 0.5 * h * x[q]) + f(mid + 0.5 * h * x[q]));
        sum += 0.5 * h * panel;
    }
    return sum;
}

/// Area of |x/a|^p + |y/b|^p <= 1 by quadrature, independent of the Gamma formula. The quarter
/// is split at the diagonal point x/a = y/b = 2^(-1/p) so that neither integrand has the infinite
/// slope the boundary has where it meets an axis.
double quadrature_area(double a, double b, double p) {
    const double t = std::pow(2.0, -1.0 / p);
    auto y_of_x = [&](double x) { return b * std::pow(1.0 - std::pow(x / a, p), 1.0 / p); };
    auto x_of_y = [&](double y) { return a * std::pow(1.0 - std::pow(y / b, p), 1.0 / p); };
    const double quarter =
        integrate(y_of_x, 0.0, t * a, 200) + integrate(x_of_y, 0.0, t * b, 200) - (t * a) * (t * b);
    return 4.0 * quarter;
}

/// The segments of each string of a family, in the order of the topology.
std::vector<std::vector<double>> segment_lengths(const Topology& t, StringKind kind) {
    std::vector<std::vector<double>> strings;
    for (const Segment& s : t.segments) {
        if (s.kind != kind) continue;
        if (s.i < 0) strings.emplace_back();
        strings.back().push_back(s.length_mm);
    }
    return strings;
}

const HeadOutline ellipse{330.0, 250.0, 2.0};

}  // namespace

TEST_CASE("an elliptic head puts every string end on the ellipse") {
    const BedGeometry bed = head_bed(ellipse, centred_offsets(16, 12.5), centred_offsets(19, 13.0));
    const double a = 125.0, b = 165.0;
    auto on_ellipse = [&](double x, double y) {
        return std::abs((x - a) * (x - a) / (a * a) + (y - b) * (y - b) / (b * b) - 1.0);
    };
    double worst = 0.0;
    for (const StringLine& m : bed.mains)
        worst = std::max(
            {worst, on_ellipse(m.position_mm, m.begin_mm), on_ellipse(m.position_mm, m.end_mm)});
    for (const StringLine& c : bed.crosses)
        worst = std::max(
            {worst, on_ellipse(c.begin_mm, c.position_mm), on_ellipse(c.end_mm, c.position_mm)});
    CHECK(worst < 1e-12);
    CHECK(bed.area_mm2 == doctest::Approx(M_PI * a * b).epsilon(1e-14));
}

TEST_CASE("strings are placed symmetrically about the centre lines, outer strings shorter") {
    for (const double p : {2.0, 2.3, 3.0}) {
        CAPTURE(p);
        const HeadOutline outline{320.0, 240.0, p};
        const double a = 120.0, b = 160.0;
        for (const int mains : {15, 16}) {
            const BedGeometry bed =
                head_bed(outline, centred_offsets(mains, 12.0), centred_offsets(19, 13.0));
            const auto m = bed.mains.size();
            REQUIRE(m == static_cast<size_t>(mains));
            for (size_t k = 0; k < m; ++k) {
                const StringLine& left = bed.mains[k];
                const StringLine& right = bed.mains[m - 1 - k];
                CHECK(std::abs((left.position_mm - a) + (right.position_mm - a)) < 1e-12);
                CHECK(std::abs(left.begin_mm - right.begin_mm) < 1e-12);
                CHECK(std::abs(left.end_mm - right.end_mm) < 1e-12);
                CHECK(std::abs((left.begin_mm - b) + (left.end_mm - b)) <
                      1e-12);       // centred on y = b
                if (2 * k + 2 < m)  // moving in towards the centre line the chord grows
                    CHECK(left.end_mm - left.begin_mm <
                          bed.mains[k + 1].end_mm - bed.mains[k + 1].begin_mm);
            }
            const auto c = bed.crosses.size();
            for (size_t k = 0; k < c; ++k) {
                CHECK(std::abs((bed.crosses[k].position_mm - b) +
                               (bed.crosses[c - 1 - k].position_mm - b)) < 1e-12);
                CHECK(std::abs(bed.crosses[k].begin_mm - bed.crosses[c - 1 - k].begin_mm) < 1e-12);
                if (2 * k + 2 < c)
                    CHECK(bed.crosses[k].end_mm - bed.crosses[k].begin_mm <
                          bed.crosses[k + 1].end_mm - bed.crosses[k + 1].begin_mm);
            }
        }
    }
}

TEST_CASE("segments have their true lengths and sum to the string's chord") {
    for (const double p : {2.0, 2.5}) {
        CAPTURE(p);
        const HeadOutline outline{330.0, 250.0, p};
        const double a = 125.0, b = 165.0;
        const std::vector<double> mains = centred_offsets(16, 12.5);
        const std::vector<double> crosses = centred_offsets(19, 13.0);
        const Topology t = build_topology(head_bed(outline, mains, crosses));
        // Chord of the outline at an offset, written out here rather than taken from the bed.
        auto chord = [p](double d, double across, double along) {
            return 2.0 * along * std::pow(1.0 - std::pow(std::abs(d) / across, p), 1.0 / p);
        };
        auto inside = [&](double d, double e) {
            return std::pow(std::abs(d) / a, p) + std::pow(std::abs(e) / b, p) < 1.0;
        };
        const auto main_segments = segment_lengths(t, StringKind::main);
        REQUIRE(main_segments.size() == mains.size());  // every main crosses something
        for (size_t k = 0; k < mains.size(); ++k) {
            CAPTURE(k);
            const std::vector<double>& s = main_segments[k];
            double sum = 0.0;
            for (const double l : s) sum += l;
            CHECK(sum == doctest::Approx(chord(mains[k], a, b)).epsilon(1e-13));
            // Crosses inside the outline on this main: the interior gaps are the cross spacing,
            // the end segments run from the outermost of them to the outline.
            double lo = INFINITY, hi = -INFINITY;
            int count = 0;
            for (const double e : crosses)
                if (inside(mains[k], e)) lo = std::min(lo, e), hi = std::max(hi, e), ++count;
            REQUIRE(s.size() == static_cast<size_t>(count + 1));
            const double half = 0.5 * chord(mains[k], a, b);
            CHECK(s.front() == doctest::Approx(lo + half).epsilon(1e-12));
            CHECK(s.back() == doctest::Approx(half - hi).epsilon(1e-12));
            for (size_t q = 1; q + 1 < s.size(); ++q)
                CHECK(s[q] == doctest::Approx(13.0).epsilon(1e-12));
        }
        const auto cross_segments = segment_lengths(t, StringKind::cross);
        REQUIRE(cross_segments.size() == crosses.size());
        for (size_t k = 0; k < crosses.size(); ++k) {
            double sum = 0.0;
            for (const double l : cross_segments[k]) sum += l;
            CHECK(sum == doctest::Approx(chord(crosses[k], b, a)).epsilon(1e-13));
        }
    }
}

TEST_CASE("a crossing exists exactly where its point lies inside the outline") {
    for (const double p : {2.0, 2.2, 4.0}) {
        CAPTURE(p);
        const HeadOutline outline{300.0, 230.0, p};
        const std::vector<double> mains = centred_offsets(18, 11.2);
        const std::vector<double> crosses = centred_offsets(20, 13.4);
        const Topology t = build_topology(head_bed(outline, mains, crosses));
        int expected = 0;
        for (size_t m = 0; m < mains.size(); ++m) {
            for (size_t c = 0; c < crosses.size(); ++c) {
                const bool in = std::pow(std::abs(mains[m]) / 115.0, p) +
                                    std::pow(std::abs(crosses[c]) / 150.0, p) <
                                1.0;
                expected += in;
                CHECK((t.node({static_cast<int>(m) + 1, static_cast<int>(c) + 1}) >= 0) == in);
            }
        }
        CHECK(t.node_count() == expected);
        CHECK(crossing_count(head_bed(outline, mains, crosses)) == expected);
        // The corner crossing (95.2, 127.3) from the centre: (95.2/115)^p + (127.3/150)^p is 1.41
        // for p = 2, 1.36 for p = 2.2 (corners cut off) and 0.99 for p = 4 (the whole grid fits).
        if (p < 3.0)
            CHECK(expected < 18 * 20);
        else
            CHECK(expected == 18 * 20);
    }
}

TEST_CASE("outline area: closed forms and quadrature") {
    const double a = 122.0, b = 163.0;
    CHECK(outline_area_mm2({2 * b, 2 * a, 2.0}) == doctest::Approx(M_PI * a * b).epsilon(1e-14));
    CHECK(outline_area_mm2({2 * b, 2 * a, 1.0}) == doctest::Approx(2.0 * a * b).epsilon(1e-14));
    CHECK(outline_area_mm2({2 * b, 2 * a, 400.0}) == doctest::Approx(4.0 * a * b).epsilon(5e-3));
    for (const double p : {2.0, 2.5, 3.3}) {
        CAPTURE(p);
        CHECK(outline_area_mm2({2 * b, 2 * a, p}) ==
              doctest::Approx(quadrature_area(a, b, p)).epsilon(1e-11));
    }
}

TEST_CASE("outline_from_area gives the head size and the ratio asked for") {
    for (const double p : {2.0, 2.2, 2.5}) {
        for (const double ratio : {1.25, 1.33, 1.4}) {
            const HeadOutline o = outline_from_area(100.0, ratio, p);
            CHECK(outline_area_mm2(o) == doctest::Approx(100.0 * 645.16).epsilon(1e-14));
            CHECK(o.length_mm / o.width_mm == doctest::Approx(ratio).epsilon(1e-14));
            CHECK(o.exponent == p);
        }
    }
    // An ellipse of 100 sq in and ratio 4/3: pi/4 L W = 64516 mm^2, W = sqrt(64516 * 3 / pi).
    const HeadOutline e = outline_from_area(100.0, 4.0 / 3.0, 2.0);
    CHECK(e.width_mm == doctest::Approx(std::sqrt(64516.0 * 3.0 / M_PI)).epsilon(1e-14));
    CHECK_THROWS_AS(outline_from_area(0.0, 1.3, 2.0), std::invalid_argument);
    CHECK_THROWS_AS(outline_from_area(100.0, -1.0, 2.0), std::invalid_argument);
    CHECK_THROWS_AS(outline_from_area(100.0, 1.3, 0.5), std::invalid_argument);
    CHECK_THROWS_AS(outline_from_area(NAN, 1.3, 2.0), std::invalid_argument);
}

TEST_CASE("centred offsets are exact mirror images") {
    const std::vector<double> even = centred_offsets(4, 12.0);
    CHECK(even == std::vector<double>{-18.0, -6.0, 6.0, 18.0});
    const std::vector<double> odd = centred_offsets(3, 13.0);
    CHECK(odd == std::vector<double>{-13.0, 0.0, 13.0});
    const std::vector<double> many = centred_offsets(19, 13.469);
    for (size_t k = 0; k < many.size(); ++k) CHECK(many[k] == -many[many.size() - 1 - k]);
    CHECK(centred_offsets(1, 5.0) == std::vector<double>{0.0});
    CHECK_THROWS_AS(centred_offsets(0, 12.0), std::invalid_argument);
    CHECK_THROWS_AS(centred_offsets(16, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(centred_offsets(16, INFINITY), std::invalid_argument);
}

TEST_CASE("check_head_bed names the string that does not fit") {
    const std::vector<double> crosses = centred_offsets(19, 13.0);
    auto error = [&](const HeadOutline& o, const std::vector<double>& m,
                     const std::vector<double>& c) { return check_head_bed(o, m, c); };
    CHECK(error(ellipse, centred_offsets(16, 12.5), crosses).empty());
    // a = 125: a main at -125 touches the outline, which is not inside it
    const std::string wide = error(ellipse, {-125.0, 0.0}, crosses);
    CHECK(wide.find("main 1 at offset -125 mm: outside the outline's half width 125 mm") == 0);
    CHECK(error(ellipse, {0.0}, {-10.0, 170.0}).find("cross 2 at offset 170 mm") == 0);
    CHECK(error(ellipse, {0.0, -5.0}, crosses).find("main 2") == 0);
    CHECK(error(ellipse, {0.0, 0.0}, crosses).find("strictly increasing") != std::string::npos);
    CHECK(error(ellipse, {}, crosses) == "the head has no mains");
    CHECK(error(ellipse, {0.0}, {}) == "the head has no crosses");
    CHECK(error(ellipse, {NAN}, crosses).find("main 1: offset must be finite") == 0);
    CHECK(error({330.0, -1.0, 2.0}, {0.0}, crosses).find("width_mm") == 0);
    CHECK(error({330.0, 250.0, 0.9}, {0.0}, crosses).find("exponent") == 0);
    // Inside the outline but past the end of the only cross: at 117 mm its half chord is
    // 125 sqrt(1 - (117/165)^2) = 88.1 mm < 120 mm.
    CHECK(error(ellipse, {0.0, 120.0}, {117.0}).find("main 2 at offset 120 mm: crosses no cross") ==
          0);
    // A cross at 164 mm has half chord 125 sqrt(1 - (164/165)^2) = 13.7 mm < 20 mm.
    CHECK(error(ellipse, {-20.0, 20.0}, {0.0, 164.0})
              .find("cross 2 at offset 164 mm: crosses no main") == 0);
    CHECK_THROWS_WITH_AS(head_bed(ellipse, {-130.0}, crosses),
                         "main 1 at offset -130 mm: outside the outline's half width 125 mm",
                         std::invalid_argument);
}

TEST_CASE("pattern statistics") {
    const PatternStats r = pattern_stats(rectangle_bed(16, 19, 12.0, 13.0, 12.0, 13.0));
    CHECK(r.mains == 16);
    CHECK(r.crosses == 19);
    CHECK(r.crossings == 16 * 19);
    CHECK(r.mean_main_spacing_mm == doctest::Approx(12.0).epsilon(1e-14));
    CHECK(r.mean_cross_spacing_mm == doctest::Approx(13.0).epsilon(1e-14));
    CHECK(r.area_mm2 == doctest::Approx((17 * 12.0) * (20 * 13.0)).epsilon(1e-14));
    // Uneven gaps: the mean is the outer distance over the number of gaps.
    const PatternStats h =
        pattern_stats(head_bed(ellipse, {-20.0, -8.0, 0.0, 8.0, 20.0}, {-30.0, 30.0}));
    CHECK(h.mean_main_spacing_mm == doctest::Approx(10.0).epsilon(1e-14));
    CHECK(h.mean_cross_spacing_mm == doctest::Approx(60.0).epsilon(1e-14));
    CHECK(h.crossings == 10);
    CHECK(h.area_mm2 == doctest::Approx(M_PI * 125.0 * 165.0).epsilon(1e-14));
    CHECK(std::isnan(pattern_stats(head_bed(ellipse, {0.0}, {0.0})).mean_main_spacing_mm));
}
