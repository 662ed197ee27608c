#pragma once
/// @file
/// The points of a sweep. A point's index depends only on the config, never on threads or shards.
///
/// Order: list (outermost) x zip x grid, the last grid axis fastest. With L list entries (1 when
/// there is no list), Z zip values (1 without zip) and grid axes of n_1 .. n_G values, point
///   index = ((l * Z) + z) * (n_1 * ... * n_G) + g,  g = ((g_1 * n_2 + g_2) * n_3 + g_3) ...
/// Points are computed from these digits on demand; none is stored, and neither are the values
/// of a range axis (axis_values.hpp), so a sweep of a million points costs the memory of its
/// listed values only.

#include "config.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace stringbed::sweeps {

class Expansion {
public:
    /// Keeps copies of what it needs: the Config may go away.
    explicit Expansion(const Config& config);

    /// Number of points (1 when the config has no sweep).
    [[nodiscard]] std::size_t size() const;

    /// The swept parameter paths, in the order of their columns in points.csv.
    [[nodiscard]] const std::vector<std::string>& paths() const;

    /// The values of the swept parameters of point `index`, in the order of paths(): list
    /// paths (in order of first appearance; within an entry, alphabetically), then zip paths,
    /// then grid paths, each group in the order of the config. A list path that the point's
    /// entry does not set holds the base value (null when the base has none).
    /// Throws std::out_of_range when index >= size().
    [[nodiscard]] std::vector<nlohmann::json> values(std::size_t index) const;

    /// The scene object of point `index`: document["scene"] with the point's values applied.
    [[nodiscard]] nlohmann::json scene(std::size_t index) const;

    /// 16 hex digits identifying the point's parameters (hash of its canonical scene dump).
    /// fnv1a_hex(scene(index).dump()): nlohmann dumps object keys sorted and numbers shortest
    /// round-trip, and the schema normalised every number, so equal parameters hash equally.
    [[nodiscard]] std::string parameter_hash(std::size_t index) const;

    /// Everything a run needs of one point, each part made once: values(index), scene(index)
    /// and parameter_hash(index), equal to what those give.
    struct Point {
        std::vector<nlohmann::json> values;
        nlohmann::json scene;
        std::string parameter_hash;
        std::uint64_t made_by = 0;  ///< the id of the Expansion whose scene `scene` holds; 0: none

        /// Whether the scene sets output.`key` ("field", "curve") true: for a point whose
        /// scene builds, whether its results include that output.
        [[nodiscard]] bool asks_for(const char* key) const
        {
            const auto output = scene.find("output");
            if (output == scene.end() || !output->is_object()) return false;
            const auto value = output->find(key);
            return value != output->end() && *value == true;
        }
        /// The scene's full load, F: the force of the last row of its curve.
        [[nodiscard]] double load_force_N() const { return scene.at("load").at("force_N").get<double>(); }
    };
    /// Throws std::out_of_range when index >= size().
    [[nodiscard]] Point point(std::size_t index) const;

    /// point(index) into `reuse`, with the same result. When `reuse` holds a point of this
    /// Expansion, only the top-level members of the scene that the sweep sets are copied afresh
    /// from the base (a few JSON nodes instead of the whole scene); a runner's worker keeps one
    /// Point and so allocates a few nodes a point instead of the scene's hundred.
    void point_into(std::size_t index, Point& reuse) const;

    /// The first point of each kind of scene the sweep makes, in ascending order: points whose
    /// swept values differ only in numbers are of one kind (strings, booleans and null count by
    /// value, objects by their keys, recursively). Checking one point of each kind against the
    /// schema checks which keys every point has; a range's values are all numbers. At most
    /// `limit` points, the first kinds in the order of the grid's digits.
    [[nodiscard]] std::vector<std::size_t> representatives(std::size_t limit) const;

private:
    struct Digits {
        std::size_t list = 0;
        std::size_t zip = 0;
        std::vector<std::size_t> grid;
    };
    [[nodiscard]] Digits digits(std::size_t index) const;
    /// The values of the point with these digits, in the order of paths().
    [[nodiscard]] std::vector<nlohmann::json> values(const Digits& digits) const;
    /// Sets `values` (those of the point with these digits) into `scene`: every zip and grid
    /// value, and the list values that the point's entry sets.
    void apply(const Digits& digits, const std::vector<nlohmann::json>& values, nlohmann::json& scene) const;

    nlohmann::json m_scene;
    SweepSpec m_sweep;
    std::vector<std::string> m_paths;
    std::vector<nlohmann::json::json_pointer> m_list_pointers;  ///< per path of m_paths in the list
    std::vector<nlohmann::json::json_pointer> m_zip_pointers;
    std::vector<nlohmann::json::json_pointer> m_grid_pointers;
    std::vector<nlohmann::json> m_list_base;  ///< base value of each list path (null if absent)
    std::vector<std::string> m_touched;       ///< top-level scene members some swept path is in
    std::uint64_t m_id = 0;                   ///< unique among the process's Expansions
    std::size_t m_grid_size = 1;
    std::size_t m_size = 1;
};

}  // namespace stringbed::sweeps
