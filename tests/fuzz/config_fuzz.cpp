// libFuzzer target: arbitrary bytes as a config file.
//
// A config either loads or is refused with a ConfigError; anything else (another exception, a
// crash, a sanitizer report, a hang) is a bug. A config that loads must expand, and the scenes of
// its first and last points must build (to_scene may still refuse a point beyond the first
// 10,000, which load_config does not check, with a ConfigError).

#include "sweeps/config/config.hpp"
#include "sweeps/config/expand.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {

/// Points checked at each end of the sweep.
constexpr std::size_t points_per_end = 3;

void check_point(const stringbed::sweeps::Expansion& expansion, std::size_t index) {
    const nlohmann::json scene = expansion.scene(index);
    (void)expansion.values(index);
    (void)expansion.parameter_hash(index);
    try {
        (void)stringbed::sweeps::to_scene(scene);
    } catch (const stringbed::sweeps::ConfigError&) {
        // A point the up-front check did not reach may be refused on its own.
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const stringbed::sweeps::Config config = stringbed::sweeps::load_config(text, "fuzz-input");
        const stringbed::sweeps::Expansion expansion(config);
        const std::size_t n = expansion.size();
        for (std::size_t i = 0; i < std::min(n, points_per_end); ++i) check_point(expansion, i);
        for (std::size_t i = std::max(n, 2 * points_per_end) - points_per_end; i < n; ++i)
            check_point(expansion, i);
    } catch (const stringbed::sweeps::ConfigError&) {
        // A refused config: the expected outcome for most inputs.
    }
    return 0;
}
