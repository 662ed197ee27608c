#include "shard.hpp"

#include <charconv>
#include <cstdlib>
#include <stdexcept>

namespace stringbed::sweeps {
namespace {

bool parse_size(std::string_view text, std::size_t& value)
{
    if (text.empty()) {
        return false;
    }
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size();
}

std::size_t slurm_number(const char* name, bool required, std::size_t fallback)
{
    const char* text = std::getenv(name);
    if (text == nullptr || *text == '\0') {
        if (required) {
            throw std::invalid_argument(std::string("--shard slurm: ") + name +
                                        " is not set (run inside a Slurm job array of N tasks: sbatch --array=0-(N-1))");
        }
        return fallback;
    }
    std::size_t value = 0;
    if (!parse_size(text, value)) {
        throw std::invalid_argument(std::string("--shard slurm: ") + name + "='" + text +
                                    "' is not a non-negative integer");
    }
    return value;
}

}  // namespace

std::string Shard::dir_name() const
{
    return "shard-" + std::to_string(index) + "-of-" + std::to_string(count);
}

std::string Shard::spec() const
{
    return std::to_string(index) + "/" + std::to_string(count);
}

Shard parse_shard(std::string_view text)
{
    const auto slash = text.find('/');
    Shard shard;
    if (slash == std::string_view::npos || !parse_size(text.substr(0, slash), shard.index) ||
        !parse_size(text.substr(slash + 1), shard.count)) {
        throw std::invalid_argument("--shard: expected K/N (e.g. 0/4) or slurm, got '" +
                                    std::string(text) + "'");
    }
    if (shard.count == 0 || shard.index >= shard.count) {
        throw std::invalid_argument("--shard: expected 0 <= K < N, got '" + std::string(text) + "'");
    }
    return shard;
}

Shard shard_from_slurm()
{
    const std::size_t id = slurm_number("SLURM_ARRAY_TASK_ID", true, 0);
    const std::size_t count = slurm_number("SLURM_ARRAY_TASK_COUNT", true, 0);
    const std::size_t min = slurm_number("SLURM_ARRAY_TASK_MIN", false, 0);
    const std::size_t max = slurm_number("SLURM_ARRAY_TASK_MAX", false, min + count - 1);
    if (count == 0 || id < min || id - min >= count || max - min + 1 != count) {
        throw std::invalid_argument(
            "--shard slurm: task " + std::to_string(id) + " of an array of " + std::to_string(count) +
            " tasks from " + std::to_string(min) + " to " + std::to_string(max) +
            " is not one of N consecutive tasks (submit with sbatch --array=0-" +
            std::to_string(count == 0 ? 0 : count - 1) + ")");
    }
    return Shard{id - min, count};
}

bool parse_shard_dir_name(std::string_view name, Shard& shard)
{
    const std::string_view written = name;
    constexpr std::string_view prefix = "shard-";
    constexpr std::string_view middle = "-of-";
    if (name.substr(0, prefix.size()) != prefix) {
        return false;
    }
    name.remove_prefix(prefix.size());
    const auto at = name.find(middle);
    if (at == std::string_view::npos) {
        return false;
    }
    Shard parsed;
    if (!parse_size(name.substr(0, at), parsed.index) ||
        !parse_size(name.substr(at + middle.size()), parsed.count) || parsed.count == 0 ||
        parsed.index >= parsed.count || parsed.dir_name() != written) {  // "shard-01-of-3" is no run's
        return false;
    }
    shard = parsed;
    return true;
}

}  // namespace stringbed::sweeps
