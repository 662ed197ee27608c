#pragma once
/// @file
/// Loading a config for a command: the file (or the embedded default), --set, the size limit.

#include "commands.hpp"
#include "sweeps/config/config.hpp"

#include <optional>
#include <string>

namespace stringbed::cli {

/// Loads and checks the config. On failure prints each problem on its own line to stderr (one
/// diagnostic per line, located) and returns nullopt: the caller exits with exit_usage. The
/// points' scenes are checked on `threads` threads (0: the CPUs the process may use).
std::optional<sweeps::Config> load_config_or_report(const ConfigArgs& args, unsigned threads = 0);

/// Prints "stringbed: MESSAGE" on stderr.
void report_error(const std::string& message);

/// "1 point", "4 points": `n` and the noun `one`, plural but for 1.
std::string count_of(std::size_t n, const char* one);

/// Prints each problem of a scene built from the config, one line each, as
/// "SOURCE: point N: POINTER: MESSAGE" (without "point N" for the config's own scene).
void report_scene_error(const sweeps::Config& config, std::optional<std::size_t> point,
                        const sweeps::ConfigError& error);

}  // namespace stringbed::cli
