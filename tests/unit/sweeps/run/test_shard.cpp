#include "sweeps/run/shard.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <limits>
#include <set>
#include <stdexcept>

using namespace stringbed::sweeps;

TEST_CASE("shards cover every point exactly once")
{
    for (std::size_t n = 1; n <= 5; ++n) {
        for (std::size_t points : {0u, 1u, 4u, 13u}) {
            std::multiset<std::size_t> seen;
            for (std::size_t k = 0; k < n; ++k) {
                const Shard shard{k, n};
                for (std::size_t j = 0; j < shard.size(points); ++j) {
                    CHECK(shard.owns(shard.point(j)));
                    seen.insert(shard.point(j));
                }
            }
            REQUIRE(seen.size() == points);
            for (std::size_t i = 0; i < points; ++i) {
                CHECK(seen.count(i) == 1);
            }
        }
    }
}

TEST_CASE("a shard's size does not overflow for counts near the largest size_t")
{
    constexpr std::size_t most = std::numeric_limits<std::size_t>::max();
    CHECK(Shard{0, most}.size(5) == 1);
    CHECK(Shard{4, most}.size(5) == 1);
    CHECK(Shard{5, most}.size(5) == 0);
    CHECK(Shard{0, most - 1}.size(most) == 2);  // points 0 and most - 1
    CHECK(Shard{1, 2}.size(most) == most / 2);  // the odd points below most
}

TEST_CASE("--shard K/N parses and rejects")
{
    const Shard shard = parse_shard("2/5");
    CHECK(shard.index == 2);
    CHECK(shard.count == 5);
    CHECK(shard.dir_name() == "shard-2-of-5");
    CHECK_THROWS_AS((void)parse_shard("5/5"), std::invalid_argument);
    CHECK_THROWS_AS((void)parse_shard("0/0"), std::invalid_argument);
    CHECK_THROWS_AS((void)parse_shard("1"), std::invalid_argument);
    CHECK_THROWS_AS((void)parse_shard("a/2"), std::invalid_argument);
    CHECK_THROWS_AS((void)parse_shard("-1/2"), std::invalid_argument);

    Shard parsed;
    CHECK(parse_shard_dir_name("shard-3-of-4", parsed));
    CHECK(parsed.index == 3);
    CHECK(parsed.count == 4);
    CHECK_FALSE(parse_shard_dir_name("shard-4-of-4", parsed));
    CHECK_FALSE(parse_shard_dir_name("points.csv", parsed));
    // Only the names a run writes: no leading zeros, sign or space.
    REQUIRE(parse_shard_dir_name("shard-2-of-5", parsed));
    CHECK_FALSE(parse_shard_dir_name("shard-03-of-4", parsed));
    CHECK_FALSE(parse_shard_dir_name("shard-3-of-04", parsed));
    CHECK_FALSE(parse_shard_dir_name("shard-+3-of-4", parsed));
    CHECK_FALSE(parse_shard_dir_name("shard-3-of-4 ", parsed));
    CHECK(parsed.index == 2);  // untouched by a name that is not one
    CHECK(parsed.count == 5);
}

TEST_CASE("--shard slurm reads the array task")
{
    ::setenv("SLURM_ARRAY_TASK_ID", "12", 1);
    ::setenv("SLURM_ARRAY_TASK_COUNT", "8", 1);
    ::setenv("SLURM_ARRAY_TASK_MIN", "10", 1);
    ::setenv("SLURM_ARRAY_TASK_MAX", "17", 1);
    Shard shard = shard_from_slurm();
    CHECK(shard.index == 2);
    CHECK(shard.count == 8);

    ::setenv("SLURM_ARRAY_TASK_MAX", "24", 1);  // --array=10-24:2 has 8 tasks but a step
    CHECK_THROWS_AS((void)shard_from_slurm(), std::invalid_argument);

    ::unsetenv("SLURM_ARRAY_TASK_MIN");
    ::unsetenv("SLURM_ARRAY_TASK_MAX");
    ::setenv("SLURM_ARRAY_TASK_ID", "3", 1);
    shard = shard_from_slurm();
    CHECK(shard.index == 3);

    ::unsetenv("SLURM_ARRAY_TASK_ID");
    try {
        (void)shard_from_slurm();
        FAIL("expected an error");
    } catch (const std::invalid_argument& error) {
        CHECK(std::string(error.what()).find("SLURM_ARRAY_TASK_ID is not set") != std::string::npos);
    }
    ::unsetenv("SLURM_ARRAY_TASK_COUNT");
}
