// stringbed bed: where a scene's strings lie, for plots.

#include "commands.hpp"
#include "load.hpp"

#include "sweeps/config/expand.hpp"
#include "sweeps/io/partial_file.hpp"
#include "sweeps/io/csv.hpp"

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace stringbed::cli {

int bed_command(const BedArgs& args) {
    const std::optional<sweeps::Config> config = load_config_or_report(args.config);
    if (!config) return exit_usage;
    const sweeps::Expansion expansion(*config);
    if (args.point >= expansion.size()) {
        report_error("--point " + std::to_string(args.point) + ": the sweep has " + count_of(expansion.size(), "point") +
                     ", numbered from 0");
        return exit_usage;
    }
    // Only the bed: a point whose load misses it (a head map's corners) still has one to draw.
    BedGeometry bed;
    try {
        bed = sweeps::to_bed(expansion.scene(args.point));
    } catch (const sweeps::ConfigError& error) {
        report_scene_error(*config, args.point, error);
        return exit_usage;
    }
    std::string text = sweeps::csv_row({"family", "index", "position_mm", "begin_mm", "end_mm"});
    auto add = [&text](const char* family, const std::vector<StringLine>& lines) {
        for (size_t k = 0; k < lines.size(); ++k)
            text += sweeps::csv_row({family, std::to_string(k + 1), sweeps::format_number(lines[k].position_mm),
                                     sweeps::format_number(lines[k].begin_mm), sweeps::format_number(lines[k].end_mm)});
    };
    add("main", bed.mains);
    add("cross", bed.crosses);
    if (args.out.empty() || args.out == "-") {
        std::cout << text;
        return exit_ok;
    }
    const std::filesystem::path out(args.out);
    // A folder that is a file, lies under one or is a link to nothing: a bad option, as with run.
    if (out.has_parent_path()) {
        try {
            sweeps::check_output_directory(out.parent_path());
        } catch (const sweeps::OutputPathUnusable& error) {
            report_error(error.what());
            return exit_usage;
        }
    }
    if (!out.has_filename()) {
        report_error("--out " + args.out + ": expected a file name, got a folder");
        return exit_usage;
    }
    std::error_code ignored;
    if (std::filesystem::is_directory(out, ignored)) {
        report_error("--out " + args.out + ": expected a file name, got a folder");
        return exit_usage;
    }
    const std::filesystem::file_status status = std::filesystem::symlink_status(out, ignored);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        // A link, a pipe or a device (/dev/stdout) is written through, not replaced.
        errno = 0;
        std::ofstream through(out, std::ios::binary);
        through << text;
        through.close();
        if (through.fail()) {
            const int reason = errno;  // what the failed open, write or close left
            report_error("cannot write " + args.out + (reason != 0 ? ": " + std::string(std::strerror(reason)) : ""));
            return exit_io;
        }
        return exit_ok;
    }
    // A regular file (or none) is written aside and renamed, so that a failed write leaves an
    // earlier file as it was.
    try {
        sweeps::write_file_aside(out.has_parent_path() ? out.parent_path() : std::filesystem::path("."),
                                 out.filename().string(), text);
    } catch (const std::runtime_error& error) {
        report_error(sweeps::error_text(error));
        return exit_io;
    }
    return exit_ok;
}

}  // namespace stringbed::cli
