#pragma once
/// @file
/// A shard of a sweep: shard K of N runs the points whose index mod N == K (0 <= K < N), so the
/// shards of one config cover every point exactly once, whatever N.

#include <cstddef>
#include <string>
#include <string_view>

namespace stringbed::sweeps {

struct Shard {
    std::size_t index = 0;  ///< K, 0-based
    std::size_t count = 1;  ///< N >= 1

    /// True when this shard runs point `point`.
    [[nodiscard]] bool owns(std::size_t point) const { return point % count == index; }
    /// How many of `points` points this shard runs.
    [[nodiscard]] std::size_t size(std::size_t points) const
    {
        return points > index ? (points - index - 1) / count + 1 : 0;  // no overflow near SIZE_MAX
    }
    /// The point of the shard's j-th row.
    [[nodiscard]] std::size_t point(std::size_t j) const { return index + j * count; }
    /// "shard-K-of-N": the shard's folder inside the run's output directory.
    [[nodiscard]] std::string dir_name() const;
    /// "K/N", as --shard takes it.
    [[nodiscard]] std::string spec() const;

    friend bool operator==(const Shard&, const Shard&) = default;
};

/// Parses "K/N". Throws std::invalid_argument with a one-line message (expects 0 <= K < N).
Shard parse_shard(std::string_view text);

/// The shard of a Slurm array task: K = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN (0 when unset),
/// N = SLURM_ARRAY_TASK_COUNT. Throws std::invalid_argument when they are unset or inconsistent
/// (an array with a step, such as --array=0-9:2, is refused).
Shard shard_from_slurm();

/// Parses "shard-K-of-N" as Shard::dir_name writes it; false when `name` is not one.
bool parse_shard_dir_name(std::string_view name, Shard& shard);

}  // namespace stringbed::sweeps
