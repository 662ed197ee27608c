#include "bed.hpp"

#include <cmath>

namespace stringbed {

BedGeometry rectangle_bed(int mains, int crosses, double main_spacing_mm, double cross_spacing_mm,
                          double margin_x_mm, double margin_y_mm) {
    BedGeometry bed;
    const double width = 2.0 * margin_x_mm + (mains - 1) * main_spacing_mm;
    const double height = 2.0 * margin_y_mm + (crosses - 1) * cross_spacing_mm;
    bed.mains.reserve(static_cast<size_t>(mains));
    for (int m = 0; m < mains; ++m)
        bed.mains.push_back({margin_x_mm + m * main_spacing_mm, 0.0, height});
    bed.crosses.reserve(static_cast<size_t>(crosses));
    for (int c = 0; c < crosses; ++c)
        bed.crosses.push_back({margin_y_mm + c * cross_spacing_mm, 0.0, width});
    bed.area_mm2 = width * height;
    bed.frame_width_mm = width;
    bed.frame_length_mm = height;
    return bed;
}

int Topology::node(Crossing c) const {
    if (c.main < 1 || c.main > mains || c.cross < 1 || c.cross > crosses) return -1;
    return node_of[static_cast<size_t>((c.main - 1) * crosses + (c.cross - 1))];
}

bool strings_cross(const StringLine& main, const StringLine& cross) {
    const auto inside = [](double value, const StringLine& line) {
        return value > line.begin_mm && value < line.end_mm;
    };
    return inside(cross.position_mm, main) && inside(main.position_mm, cross);
}

int crossing_count(const BedGeometry& bed) {
    int count = 0;
    for (const StringLine& main : bed.mains)
        for (const StringLine& cross : bed.crosses)
            count += strings_cross(main, cross) ? 1 : 0;
    return count;
}

Topology build_topology(const BedGeometry& bed) {
    Topology t;
    t.mains = static_cast<int>(bed.mains.size());
    t.crosses = static_cast<int>(bed.crosses.size());
    t.node_of.assign(static_cast<size_t>(t.mains) * static_cast<size_t>(t.crosses), -1);
    for (int m = 0; m < t.mains; ++m) {
        for (int c = 0; c < t.crosses; ++c) {
            const StringLine& main = bed.mains[static_cast<size_t>(m)];
            const StringLine& cross = bed.crosses[static_cast<size_t>(c)];
            if (!strings_cross(main, cross)) continue;
            t.node_of[static_cast<size_t>(m * t.crosses + c)] = t.node_count();
            t.nodes.push_back({m + 1, c + 1});
            t.node_x_mm.push_back(main.position_mm);
            t.node_y_mm.push_back(cross.position_mm);
        }
    }
    const auto n = static_cast<size_t>(t.node_count());
    t.main_below.assign(n, -1);
    t.main_above.assign(n, -1);
    t.cross_left.assign(n, -1);
    t.cross_right.assign(n, -1);

    // Each string: grommet, its nodes in order along it, grommet.
    auto add_string = [&t](StringKind kind, const StringLine& line, const std::vector<int>& along,
                           const std::vector<double>& coord) {
        int prev = -1;
        double prev_coord = line.begin_mm;
        auto push = [&](int next, double next_coord) {
            const int s = static_cast<int>(t.segments.size());
            t.segments.push_back({prev, next, next_coord - prev_coord, kind});
            auto& before = kind == StringKind::main ? t.main_above : t.cross_right;
            auto& after = kind == StringKind::main ? t.main_below : t.cross_left;
            if (prev >= 0) before[static_cast<size_t>(prev)] = s;
            if (next >= 0) after[static_cast<size_t>(next)] = s;
        };
        for (size_t k = 0; k < along.size(); ++k) {
            push(along[k], coord[k]);
            prev = along[k];
            prev_coord = coord[k];
        }
        push(-1, line.end_mm);
    };
    std::vector<int> along;
    std::vector<double> coord;
    for (int m = 0; m < t.mains; ++m) {
        along.clear();
        coord.clear();
        for (int c = 0; c < t.crosses; ++c) {
            const int v = t.node_of[static_cast<size_t>(m * t.crosses + c)];
            if (v < 0) continue;
            along.push_back(v);
            coord.push_back(t.node_y_mm[static_cast<size_t>(v)]);
        }
        if (!along.empty()) add_string(StringKind::main, bed.mains[static_cast<size_t>(m)], along, coord);
    }
    for (int c = 0; c < t.crosses; ++c) {
        along.clear();
        coord.clear();
        for (int m = 0; m < t.mains; ++m) {
            const int v = t.node_of[static_cast<size_t>(m * t.crosses + c)];
            if (v < 0) continue;
            along.push_back(v);
            coord.push_back(t.node_x_mm[static_cast<size_t>(v)]);
        }
        if (!along.empty()) add_string(StringKind::cross, bed.crosses[static_cast<size_t>(c)], along, coord);
    }
    return t;
}

std::string check_geometry(const BedGeometry& bed) {
    auto check_family = [](const std::vector<StringLine>& lines, const char* name) -> std::string {
        if (lines.empty()) return std::string("the bed has no ") + name;
        for (size_t k = 0; k < lines.size(); ++k) {
            const StringLine& l = lines[k];
            const char* problem = nullptr;
            if (!std::isfinite(l.position_mm) || !std::isfinite(l.begin_mm) || !std::isfinite(l.end_mm))
                problem = "position and ends must be finite";
            else if (!(l.end_mm > l.begin_mm))
                problem = "its span has no length";
            else if (k > 0 && !(l.position_mm > lines[k - 1].position_mm))
                problem = "strings must be in increasing order of position";
            if (problem) return std::string(name) + " " + std::to_string(k + 1) + ": " + problem;
        }
        return {};
    };
    if (auto e = check_family(bed.mains, "mains"); !e.empty()) return e;
    return check_family(bed.crosses, "crosses");
}

}  // namespace stringbed
