#include "expand.hpp"

#include "dotted_path.hpp"
#include "hash.hpp"
#include "sweep_spec.hpp"

#include <algorithm>
#include <atomic>
#include <set>
#include <stdexcept>

namespace stringbed::sweeps {

namespace {

/// The pointer inside the scene object of a "scene."-prefixed path.
nlohmann::json::json_pointer scene_pointer(const std::string& path) {
    return nlohmann::json::json_pointer(pointer_of(path.substr(std::string_view("scene.").size())));
}

/// What a value contributes to the kind of its scene (Expansion::representatives).
std::string scene_kind_of(const nlohmann::json& value) {
    if (value.is_number()) return "#";
    if (value.is_object()) {
        std::string kind = "{";
        for (const auto& [key, member] : value.items()) kind += nlohmann::json(key).dump() + ":" + scene_kind_of(member) + ",";
        return kind + "}";
    }
    if (value.is_array()) {
        std::string kind = "[";
        for (const auto& member : value) kind += scene_kind_of(member) + ",";
        return kind + "]";
    }
    return value.dump();
}

/// The first index of each distinct kind among `count` items, kind(k) giving item k's.
template <class Kind>
std::vector<std::size_t> first_of_each_kind(std::size_t count, Kind kind) {
    std::set<std::string> seen;
    std::vector<std::size_t> first;
    for (std::size_t k = 0; k < count; ++k)
        if (seen.insert(kind(k)).second) first.push_back(k);
    return first;
}

/// The first index of each kind of value of one axis; a range has numbers only.
std::vector<std::size_t> first_of_each_kind(const AxisValues& values) {
    if (values.computed()) return {0};
    return first_of_each_kind(values.size(), [&values](std::size_t k) { return scene_kind_of(values[k]); });
}

}  // namespace

Expansion::Expansion(const Config& config)
    : m_scene(config.document.at("scene")), m_sweep(config.sweep), m_paths(swept_paths(config.sweep)) {
    const std::size_t list_paths = m_paths.size() - m_sweep.zip.size() - m_sweep.grid.size();
    for (std::size_t k = 0; k < list_paths; ++k) {
        m_list_pointers.push_back(scene_pointer(m_paths[k]));
        const auto& p = m_list_pointers.back();
        m_list_base.push_back(m_scene.contains(p) ? m_scene.at(p) : nlohmann::json());
    }
    for (const auto& axis : m_sweep.zip) m_zip_pointers.push_back(scene_pointer(axis.path));
    for (const auto& axis : m_sweep.grid) m_grid_pointers.push_back(scene_pointer(axis.path));
    m_size = point_count(m_sweep);
    for (const auto& axis : m_sweep.grid) m_grid_size *= axis.values.size();
    for (const std::string& path : m_paths) {
        const std::string top = split_path(path.substr(std::string_view("scene.").size())).front();
        if (std::find(m_touched.begin(), m_touched.end(), top) == m_touched.end()) m_touched.push_back(top);
    }
    static std::atomic<std::uint64_t> next_id{1};
    m_id = next_id++;
}

std::size_t Expansion::size() const { return m_size; }

const std::vector<std::string>& Expansion::paths() const { return m_paths; }

Expansion::Digits Expansion::digits(std::size_t index) const {
    if (index >= m_size)
        throw std::out_of_range("point " + std::to_string(index) + " of a sweep of " + std::to_string(m_size));
    Digits d;
    std::size_t grid = index % m_grid_size;
    const std::size_t rest = index / m_grid_size;
    const std::size_t zip_size = m_sweep.zip.empty() ? 1 : m_sweep.zip.front().values.size();
    d.zip = rest % zip_size;
    d.list = rest / zip_size;
    d.grid.resize(m_sweep.grid.size());
    for (std::size_t k = m_sweep.grid.size(); k-- > 0;) {
        const std::size_t n = m_sweep.grid[k].values.size();
        d.grid[k] = grid % n;
        grid /= n;
    }
    return d;
}

std::vector<nlohmann::json> Expansion::values(const Digits& d) const {
    std::vector<nlohmann::json> out;
    out.reserve(m_paths.size());
    for (std::size_t k = 0; k < m_list_pointers.size(); ++k) {
        const auto& entry = m_sweep.list[d.list];
        const auto set = entry.find(m_paths[k]);
        out.push_back(set == entry.end() ? m_list_base[k] : *set);
    }
    for (const auto& axis : m_sweep.zip) out.push_back(axis.values[d.zip]);
    for (std::size_t k = 0; k < m_sweep.grid.size(); ++k) out.push_back(m_sweep.grid[k].values[d.grid[k]]);
    return out;
}

void Expansion::apply(const Digits& d, const std::vector<nlohmann::json>& values, nlohmann::json& scene) const {
    std::size_t column = 0;
    if (!m_sweep.list.empty()) {
        const auto& entry = m_sweep.list[d.list];
        for (std::size_t k = 0; k < m_list_pointers.size(); ++k, ++column)
            if (entry.contains(m_paths[k])) scene[m_list_pointers[k]] = values[column];
    }
    for (const auto& pointer : m_zip_pointers) scene[pointer] = values[column++];
    for (const auto& pointer : m_grid_pointers) scene[pointer] = values[column++];
}

std::vector<nlohmann::json> Expansion::values(std::size_t index) const { return values(digits(index)); }

nlohmann::json Expansion::scene(std::size_t index) const {
    const Digits d = digits(index);
    nlohmann::json scene = m_scene;
    apply(d, values(d), scene);
    return scene;
}

std::string Expansion::parameter_hash(std::size_t index) const { return fnv1a_hex(scene(index).dump()); }

Expansion::Point Expansion::point(std::size_t index) const {
    Point p;
    point_into(index, p);
    return p;
}

void Expansion::point_into(std::size_t index, Point& reuse) const {
    const Digits d = digits(index);
    if (reuse.made_by != m_id || !reuse.scene.is_object()) {
        reuse.scene = m_scene;
        reuse.made_by = m_id;
    } else {
        // Every value the last point set lies under one of these members: put them back.
        for (const std::string& key : m_touched) {
            const auto base = m_scene.find(key);
            if (base != m_scene.end())
                reuse.scene[key] = *base;
            else
                reuse.scene.erase(key);
        }
    }
    reuse.values = values(d);
    apply(d, reuse.values, reuse.scene);
    reuse.parameter_hash = fnv1a_hex(reuse.scene.dump());
}

std::vector<std::size_t> Expansion::representatives(std::size_t limit) const {
    const std::vector<std::size_t> entries =
        m_sweep.list.empty() ? std::vector<std::size_t>{0}
                             : first_of_each_kind(m_sweep.list.size(), [this](std::size_t l) {
                                   return scene_kind_of(m_sweep.list[l]);
                               });
    const std::size_t zip_size = m_sweep.zip.empty() ? 1 : m_sweep.zip.front().values.size();
    std::vector<std::size_t> zips{0};
    if (!m_sweep.zip.empty()) {
        // Zip axes move together: a kind is the kinds of all their values at one index. Only
        // listed axes can have more than one kind, so only their values are looked at.
        zips = first_of_each_kind(zip_size, [this](std::size_t z) {
            std::string kind;
            for (const auto& axis : m_sweep.zip) kind += (axis.values.computed() ? "#" : scene_kind_of(axis.values[z])) + ";";
            return kind;
        });
    }
    std::vector<std::vector<std::size_t>> grid;
    for (const auto& axis : m_sweep.grid) grid.push_back(first_of_each_kind(axis.values));

    std::vector<std::size_t> points;
    std::vector<std::size_t> at(grid.size(), 0);  // a counter over the grid axes' kinds
    for (const std::size_t l : entries) {
        for (const std::size_t z : zips) {
            std::fill(at.begin(), at.end(), 0);
            while (points.size() < limit) {
                std::size_t g = 0;
                for (std::size_t k = 0; k < grid.size(); ++k) g = g * m_sweep.grid[k].values.size() + grid[k][at[k]];
                points.push_back((l * zip_size + z) * m_grid_size + g);
                std::size_t k = grid.size();
                while (k > 0 && ++at[k - 1] == grid[k - 1].size()) at[--k] = 0;
                if (k == 0) break;
            }
        }
    }
    std::sort(points.begin(), points.end());
    return points;
}

}  // namespace stringbed::sweeps
