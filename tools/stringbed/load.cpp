#include "load.hpp"

#include "sweeps/config/json_text.hpp"

#include <algorithm>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

namespace stringbed::cli {

void report_error(const std::string& message) { std::cerr << "stringbed: " << sweeps::one_line(message) << '\n'; }

std::string count_of(std::size_t n, const char* one) { return std::to_string(n) + " " + one + (n == 1 ? "" : "s"); }

void report_scene_error(const sweeps::Config& config, std::optional<std::size_t> point,
                        const sweeps::ConfigError& error)
{
    const std::string source =
        config.source + (point ? ": point " + std::to_string(*point) : std::string());
    for (const sweeps::Diagnostic& d : error.diagnostics()) {
        std::cerr << d.to_string(source) << '\n';
    }
}

std::optional<sweeps::Config> load_config_or_report(const ConfigArgs& args, unsigned threads)
{
    std::string text;
    std::string source;
    if (args.config_path.empty()) {
        text = std::string(sweeps::default_config_text());
        source = "<embedded default>";
    } else {
        std::error_code kind;
        if (std::filesystem::is_directory(args.config_path, kind)) {
            report_error(args.config_path + ": cannot read the config file: it is a directory");
            return std::nullopt;
        }
        errno = 0;
        std::ifstream in(args.config_path, std::ios::binary);
        if (!in) {
            report_error(args.config_path + ": cannot read the config file" +
                         (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()));
            return std::nullopt;
        }
        // At most one byte beyond the limit is read: /dev/zero or a pipe that never ends is
        // refused by its size, not read until memory runs out.
        constexpr std::size_t limit = sweeps::max_text_bytes;
        std::vector<char> chunk(1u << 16);
        while (text.size() <= limit &&
               in.read(chunk.data(), static_cast<std::streamsize>(std::min(chunk.size(), limit + 1 - text.size())))
                       .gcount() > 0) {
            text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
        }
        if (in.bad()) {
            report_error(args.config_path + ": cannot read the config file");
            return std::nullopt;
        }
        if (text.size() > limit) {
            std::cerr << sweeps::one_line(args.config_path) << ": " << sweeps::too_large_message() << '\n';
            return std::nullopt;
        }
        source = args.config_path;
    }
    sweeps::LoadOptions options;
    options.sets = args.sets;
    options.max_points = args.max_points;
    options.allow_large = args.allow_large;
    options.threads = threads;
    try {
        return sweeps::load_config(text, source, options);
    } catch (const sweeps::ConfigError& error) {
        for (const sweeps::Diagnostic& d : error.diagnostics()) {
            std::cerr << d.to_string(error.source()) << '\n';
        }
        if (error.diagnostics().empty()) {
            std::cerr << error.source() << ": " << error.what() << '\n';
        }
        return std::nullopt;
    }
}

}  // namespace stringbed::cli
