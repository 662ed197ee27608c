// The stability catalogue: scenes that push every parameter to its edge and beyond. Each point
// either converges with trustworthy numbers or ends with a specific status and a message; never a
// NaN or an infinity in a row marked ok, never a crash.
#include "engine/solver/simulate.hpp"
#include "sweeps/config/config.hpp"
#include "sweeps/config/expand.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>

using namespace stringbed;
namespace fs = std::filesystem;

namespace {
std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

TEST_CASE("every scene of the stability catalogue converges or fails with a specific status") {
    const fs::path dir = fs::path(STRINGBED_SOURCE_DIR) / "tests" / "stability";
    const nlohmann::json expected = nlohmann::json::parse(read(dir / "expected.json"));
    const std::set<std::string> failures{"collapsed_segment", "ill_conditioned", "not_converged", "singular",
                                         "non_finite"};
    int files = 0, points = 0, failed = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const fs::path path = entry.path();
        if (path.extension() != ".json" || path.filename() == "expected.json") continue;
        ++files;
        const std::string name = path.filename().string();
        const sweeps::Config config = sweeps::load_config(read(path), name);
        const sweeps::Expansion expansion(config);
        for (std::size_t i = 0; i < expansion.size(); ++i) {
            CAPTURE(name);
            CAPTURE(i);
            const Result r = simulate(sweeps::to_scene(expansion.scene(i)));
            ++points;
            const std::string status = to_string(r.status);
            CAPTURE(status);
            CAPTURE(r.message);
            if (expected.contains(name) && expected[name].contains(std::to_string(i)))
                CHECK(status == expected[name][std::to_string(i)].get<std::string>());
            if (r.status == Status::ok) {
                CHECK(std::isfinite(r.stiffness_N_per_mm));
                CHECK(r.stiffness_N_per_mm > 0.0);
                CHECK(std::isfinite(r.deflection_mm));
                CHECK(std::isfinite(r.max_slide_mm));
                CHECK(r.residual <= 1e-8);
                CHECK(r.condition * std::numeric_limits<double>::epsilon() <= 1e-4);
                CHECK(std::isfinite(r.stiffness_error));
                CHECK(r.message.empty());
            } else {
                ++failed;
                CHECK(failures.count(status) == 1);
                CHECK_FALSE(r.message.empty());
            }
        }
    }
    std::printf("stability catalogue: %d files, %d points, %d ended with a failure status\n", files, points, failed);
    CHECK(files >= 6);
}

TEST_CASE("a scene scaled in its tensions and load gives the same slips, condition and residuals") {
    // scaled.json scales the specimen's tensions and load by 5e-309 and 1e300: the equations are
    // the same up to that factor, so the stiffness scales by it and nothing else may change. The
    // residual is the check's: a norm that underflows or overflows reads it as 0 or not at all.
    const fs::path dir = fs::path(STRINGBED_SOURCE_DIR) / "tests" / "stability";
    const sweeps::Config config = sweeps::load_config(read(dir / "scaled.json"), "scaled.json");
    const sweeps::Expansion expansion(config);
    REQUIRE(expansion.size() == 8);
    for (std::size_t i = 0; i < expansion.size(); ++i) {
        CAPTURE(i);
        const Scene scaled = sweeps::to_scene(expansion.scene(i));
        Scene unit = scaled;
        const double factor = scaled.load.force_N / 100.0;
        unit.mains.tension_N /= factor;
        unit.crosses.tension_N /= factor;
        unit.load.force_N = 100.0;
        REQUIRE(std::abs(unit.mains.tension_N / 200.0 - 1.0) < 1e-12);
        const Result a = simulate(scaled), b = simulate(unit);
        REQUIRE(a.status == Status::ok);
        REQUIRE(b.status == Status::ok);
        CHECK(a.slipped == b.slipped);
        CHECK(std::abs(a.stiffness_N_per_mm / (factor * b.stiffness_N_per_mm) - 1.0) < 1e-12);
        CHECK(std::abs(a.condition / b.condition - 1.0) < 1e-10);
        CHECK(a.residual > 0.0);
        CHECK(a.residual < 100.0 * b.residual);
        CHECK(b.residual < 100.0 * a.residual);
    }
}
