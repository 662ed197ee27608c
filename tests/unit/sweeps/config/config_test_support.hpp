#pragma once
// Small configs and a way to collect the problems load_config reports.
#include "sweeps/config/config.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

namespace stringbed::sweeps::testing {

/// The paper specimen with `extra` spliced in after "name" (e.g. "\"sweep\": {...},") and the
/// scene's members after `scene_extra`.
inline std::string specimen(const std::string& extra = "", const std::string& load = R"("at": {"main": 8, "cross": 8})") {
    return R"({
  "name": "t",
  )" + extra + R"(
  "scene": {
    "bed": {"shape": "rectangle", "mains": 16, "crosses": 16, "main_spacing_mm": 12.0, "cross_spacing_mm": 12.0},
    "load": {)" + load + R"(}
  }
})";
}

/// The problems of a config, or none when it loads.
inline std::vector<Diagnostic> problems_of(const std::string& text, const LoadOptions& options = {}) {
    try {
        (void)load_config(text, "t.json", options);
    } catch (const ConfigError& e) {
        return e.diagnostics();
    }
    return {};
}

/// The problems to_scene reports for a scene document, or none when it builds.
inline std::vector<Diagnostic> scene_problems_of(const nlohmann::json& scene) {
    try {
        (void)to_scene(scene);
    } catch (const ConfigError& e) {
        return e.diagnostics();
    }
    return {};
}

/// The one problem at `pointer`; fails the test when there is not exactly one.
inline Diagnostic problem_at(const std::vector<Diagnostic>& problems, const std::string& pointer) {
    std::vector<Diagnostic> found;
    for (const auto& d : problems)
        if (d.pointer == pointer) found.push_back(d);
    std::string all;
    for (const auto& d : problems) all += d.to_string("t.json") + "\n";
    INFO("looking for " << pointer << " among:\n" << all);
    REQUIRE(found.size() == 1);
    return found.front();
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace stringbed::sweeps::testing
