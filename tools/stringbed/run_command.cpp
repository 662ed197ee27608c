#include "commands.hpp"
#include "load.hpp"

#include "sweeps/run/merge.hpp"
#include "sweeps/io/partial_file.hpp"
#include "sweeps/run/runner.hpp"
#include "sweeps/table/aggregate.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <unistd.h>

namespace stringbed::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_stderr_is_terminal{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_stop_signal(int signal_number)
{
    g_stop.store(true);
    // On a terminal the progress line is open: end it first.
    constexpr char message[] =
        "\nstringbed: stopping: finishing the points in flight (send the signal again to abort)\n";
    const bool terminal = g_stderr_is_terminal.load();
    [[maybe_unused]] const auto written =
        ::write(STDERR_FILENO, message + (terminal ? 0 : 1), sizeof message - (terminal ? 1 : 2));
    std::signal(signal_number, SIG_DFL);  // a second signal ends the process at once
}

/// Installs the SIGINT/SIGTERM handlers for the lifetime of a sweep.
class StopSignals {
public:
    StopSignals()
    {
        g_stop.store(false);
        g_stderr_is_terminal.store(::isatty(STDERR_FILENO) == 1);
        struct sigaction action {};
        action.sa_handler = on_stop_signal;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &m_old_int);
        sigaction(SIGTERM, &action, &m_old_term);
    }
    ~StopSignals()
    {
        sigaction(SIGINT, &m_old_int, nullptr);
        sigaction(SIGTERM, &m_old_term, nullptr);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

private:
    struct sigaction m_old_int {};
    struct sigaction m_old_term {};
};

/// `word` as the shell reads it back: as it is when it holds only characters the shell leaves
/// alone; in single quotes (a single quote inside as '\'') when it holds no control character;
/// else as $'...' with escapes, so that the hint stays one line.
std::string shell_word(const std::string& word)
{
    const bool plain = !word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                                "0123456789_-+./:=,@%") == std::string::npos;
    if (plain) {
        return word;
    }
    const bool controls = std::any_of(word.begin(), word.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (!controls) {
        std::string quoted = "'";
        for (const char c : word) {
            quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        }
        return quoted + "'";
    }
    std::string quoted = "$'";
    for (const char c : word) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '\'' || c == '\\') {
            quoted += '\\';
            quoted += c;
        } else if (byte < 0x20 || byte == 0x7f) {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\x%02x", byte);
            quoted += escape;
        } else {
            quoted += c;
        }
    }
    return quoted + "'";
}

std::string resume_hint(const std::vector<std::string>& command_line, const std::filesystem::path& out)
{
    std::string hint;
    bool has_out = false;
    bool has_resume = false;
    for (const std::string& word : command_line) {
        if (word == "--replace" || word.starts_with("--replace=")) continue;  // continuing keeps the rows written
        has_out = has_out || word == "--out" || word.rfind("--out=", 0) == 0;
        has_resume = has_resume || word == "--resume";
        hint += (hint.empty() ? "" : " ") + shell_word(word);
    }
    if (!has_out) {
        hint += " --out " + shell_word(out.string());
    }
    if (!has_resume) {
        hint += " --resume";
    }
    return hint;
}

/// Writes the config's tables (and summary.csv) next to a finished points.csv.
int write_tables_or_report(const sweeps::Config& config, const std::filesystem::path& dir)
{
    try {
        sweeps::write_tables(config, dir / "points.csv", dir);
    } catch (const std::exception& error) {
        report_error("tables: " + sweeps::error_text(error));
        return exit_io;
    }
    return exit_ok;
}

}  // namespace

int run_command(const RunArgs& args)
{
    sweeps::RunOptions options;
    try {
        if (args.shard == "slurm") {
            options.shard = sweeps::shard_from_slurm();
        } else if (!args.shard.empty()) {
            options.shard = sweeps::parse_shard(args.shard);
        }
    } catch (const std::invalid_argument& error) {
        // A value of K/N that is not one is a bad option, reported as the parser reports one.
        report_error(std::string(error.what()) + (args.shard == "slurm" ? "" : " (stringbed --help)"));
        return exit_usage;
    }
    // Checking the config's points takes no more threads than the run is given.
    const std::optional<sweeps::Config> config = load_config_or_report(args.config, args.jobs);
    if (!config) {
        return exit_usage;
    }
    options.out_dir = args.out_dir.empty() ? std::filesystem::path("results/runs") / config->name
                                           : std::filesystem::path(args.out_dir);
    options.jobs = args.jobs;
    options.resume = args.resume;
    options.replace = args.replace;
    options.progress = ::isatty(STDERR_FILENO) == 1;
    options.stop = &g_stop;

    const auto start = std::chrono::steady_clock::now();
    sweeps::RunSummary summary;
    try {
        const StopSignals signals;
        summary = sweeps::run_sweep(*config, options);
    } catch (const std::logic_error&) {
        throw;  // a broken assumption of the code, not of the output: main reports it (exit 4)
    } catch (const sweeps::OutputExists& error) {
        report_error(error.what());
        return exit_usage;
    } catch (const sweeps::OutputBusy& error) {
        report_error(error.what());
        return exit_usage;
    } catch (const sweeps::OutputPathUnusable& error) {
        report_error(error.what());
        return exit_usage;
    } catch (const std::exception& error) {  // IoError and any other failure to write
        report_error(sweeps::error_text(error));
        return exit_io;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    if (summary.interrupted) {
        report_error("interrupted after " + count_of(summary.points, "point") + "; the rows so far are in " +
                     sweeps::partial_path(summary.dir, "points.csv").string());
        std::cerr << "stringbed: continue with: " << resume_hint(args.command_line, options.out_dir) << '\n';
        return exit_interrupted;
    }
    if (!summary.tables_error.empty()) {
        report_error("tables: " + summary.tables_error);
        return exit_io;
    }
    if (summary.already_complete && !options.shard) {  // a run that stopped before its tables
        if (const int code = write_tables_or_report(*config, summary.dir); code != exit_ok) {
            return code;
        }
    }
    std::cout << (summary.already_complete ? "already complete: " : "wrote ")
              << sweeps::one_line((summary.dir / "points.csv").string()) << ": " << count_of(summary.points, "point") << ", "
              << summary.failures << " failed";
    if (summary.resumed_points > 0 && !summary.already_complete) {
        std::cout << " (" << summary.resumed_points << " kept from the interrupted run)";
    }
    if (!summary.already_complete) {
        char elapsed[32];
        std::snprintf(elapsed, sizeof elapsed, seconds < 100.0 ? "%.3g s" : "%.0f s", seconds);
        std::cout << ", " << count_of(static_cast<std::size_t>(summary.threads), "thread") << ", " << elapsed;
    }
    std::cout << '\n';
    return summary.failures > 0 && !args.failed_points_ok ? exit_points_failed : exit_ok;
}

int merge_command(const std::string& dir)
{
    sweeps::MergeSummary summary;
    try {
        summary = sweeps::merge_shards(dir);
    } catch (const std::logic_error&) {
        throw;  // a broken assumption of the code: main reports it (exit 4)
    } catch (const sweeps::MergeError& error) {
        report_error(std::string("merge: ") + error.what());
        return exit_usage;
    } catch (const sweeps::OutputBusy& error) {
        report_error(std::string("merge: ") + error.what());
        return exit_usage;
    } catch (const std::exception& error) {  // IoError and any other failure to write
        report_error("merge: " + sweeps::error_text(error));
        return exit_io;
    }
    if (const int code = write_tables_or_report(summary.config, dir); code != exit_ok) {
        return code;
    }
    std::cout << "merged " << count_of(summary.shards, "shard") << " into "
              << sweeps::one_line((std::filesystem::path(dir) / "points.csv").string()) << ": "
              << count_of(summary.points, "point") << ", " << summary.failures << " failed\n";
    return summary.failures > 0 ? exit_points_failed : exit_ok;
}

}  // namespace stringbed::cli
