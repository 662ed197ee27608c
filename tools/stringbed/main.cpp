// stringbed: runs string-bed sweeps from JSON configs into CSV tables.
//
//   stringbed run [CONFIG] [--out DIR] [--set PATH=VALUE ...] [--jobs N] [--resume]
//                 [--shard K/N|slurm] [--max-points N] [--allow-large]
//   stringbed merge DIR
//   stringbed plan [CONFIG] [--set PATH=VALUE ...] [--jobs N]
//   stringbed compare A B [--rtol X|COLUMN=X ...] [--atol X|COLUMN=X ...] [--max-reported N]
//   stringbed bed [CONFIG] [--set PATH=VALUE ...] [--point N] [--out FILE]
//   stringbed converge [CONFIG] [--set PATH=VALUE ...] [--out DIR]
//
// The options and files are described in docs/running.md.

#include "commands.hpp"
#include "load.hpp"

#include "sweeps/run/manifest.hpp"

#include <CLI/CLI.hpp>

#include <charconv>
#include <exception>
#include <limits>
#include <system_error>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace stringbed::cli;

/// Whether `value` is a count as the options take one: digits only (CLI11 would read "-1" into an
/// unsigned as its largest value), without a leading zero (CLI11 would read "012" as octal, 10).
bool is_count(const std::string& value)
{
    return !value.empty() && value.find_first_not_of("0123456789") == std::string::npos &&
           !(value.size() > 1 && value[0] == '0');
}

/// A count (is_count) that fits the option's std::size_t (CLI11 would read a larger one as the
/// largest), and with `positive`, not zero.
CLI::Validator count_check(bool positive = false)
{
    return CLI::Validator(
        [positive](std::string& value) {
            std::size_t n = 0;
            const bool fits = is_count(value) &&
                              std::from_chars(value.data(), value.data() + value.size(), n).ec == std::errc{};
            if (is_count(value) && !fits) {
                return "expected a count of at most " + std::to_string(std::numeric_limits<std::size_t>::max()) +
                       ", got '" + value + "'";
            }
            return fits && !(positive && n == 0) ? std::string()
                   : positive                    ? "expected a positive integer, got '" + value + "'"
                                                 : "expected a count (0 or more), got '" + value + "'";
        },
        positive ? "N >= 1" : "N >= 0");
}

/// A number of threads: a count (is_count) from 1 to 4096 (the help shows the type as
/// "N in 1..4096").
void thread_count_checks(CLI::Option& option)
{
    option.type_name("N in 1..4096")->check(CLI::Validator(
        [](std::string& value) {
            const unsigned long n = is_count(value) && value.size() <= 4 ? std::stoul(value) : 0;
            return n >= 1 && n <= 4096 ? std::string()
                                       : "expected a number of threads from 1 to 4096, got '" + value + "'";
        },
        ""));
}

/// A path given as an empty string would mean the default one: refused instead.
/// An option's value that may not be empty (an unset variable): `what` names what it expects.
CLI::Validator non_empty_check(const char* what = "a directory", const char* name = "DIR")
{
    return CLI::Validator(
        [what](std::string& value) {
            return value.empty() ? "expected " + std::string(what) + ", got an empty string" : std::string();
        },
        name);
}

void add_config_options(CLI::App& command, ConfigArgs& args, bool size_limits)
{
    // An empty CONFIG (an unset shell variable) is refused: it would silently mean the default.
    command.add_option("CONFIG", args.config_path, "JSON config (default: the embedded paper specimen)")
        ->check(CLI::Validator(
            [](std::string& value) {
                return value.empty() ? std::string("expected a config file, got an empty string (give no CONFIG "
                                                   "for the embedded default)")
                                     : std::string();
            },
            ""));
    command.add_option("--set", args.sets, "Override a value before checking: PATH=VALUE (repeatable)")
        ->allow_extra_args(false);
    if (size_limits) {
        command.add_option("--max-points", args.max_points, "Refuse a sweep with more points (default 1000000)")
            ->check(count_check(true));
        command.add_flag("--allow-large", args.allow_large, "Run a sweep over --max-points points");
    } else {
        args.allow_large = true;  // the command runs no sweep, so no sweep is too large for it
    }
}

}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{"stringbed: string-bed stiffness and slip sweeps"};
    app.set_version_flag("--version", std::string("stringbed ") + stringbed::sweeps::tool_version());
    app.require_subcommand(1);

    RunArgs run;
    CLI::App* run_cmd = app.add_subcommand("run", "Run a sweep into an output directory");
    add_config_options(*run_cmd, run.config, true);
    run_cmd->add_option("--out", run.out_dir, "Output directory (default: results/runs/<config name>)")
        ->check(non_empty_check());
    thread_count_checks(*run_cmd->add_option("--jobs", run.jobs, "Worker threads (default: the CPUs the process may use)"));
    CLI::Option* resume = run_cmd->add_flag("--resume", run.resume, "Continue an interrupted run in --out");
    run_cmd
        ->add_flag("--replace", run.replace,
                   "Remove the run in --out (the files it wrote, finished or not) and run afresh")
        ->excludes(resume);
    run_cmd->add_flag("--failed-points-ok", run.failed_points_ok,
                      "Exit 0, not 1, when the sweep is complete but some points failed (their rows hold the status)");
    run_cmd->add_option("--shard", run.shard, "Run shard K of N (K/N, 0 <= K < N) or the Slurm array task (slurm)");

    std::string merge_dir;
    CLI::App* merge_cmd = app.add_subcommand("merge", "Merge DIR/shard-K-of-N/ into DIR");
    merge_cmd->add_option("DIR", merge_dir, "Directory holding the shard folders")->required();

    PlanArgs plan;
    CLI::App* plan_cmd = app.add_subcommand("plan", "Show the axes, the points and an estimated run time");
    add_config_options(*plan_cmd, plan.config, true);
    thread_count_checks(
        *plan_cmd->add_option("--jobs", plan.jobs, "Threads the estimate assumes (default: the CPUs this process may use)"));

    CompareArgs compare;
    CLI::App* compare_cmd = app.add_subcommand("compare", "Compare two result files or directories");
    compare_cmd->add_option("A", compare.a, "First CSV file or result directory")->required();
    compare_cmd->add_option("B", compare.b, "Second CSV file or result directory")->required();
    compare_cmd->add_option("--rtol", compare.rtol, "Relative tolerance: X, or COLUMN=X (repeatable; default 1e-9)")
        ->allow_extra_args(false);
    compare_cmd->add_option("--atol", compare.atol, "Absolute tolerance: X, or COLUMN=X (repeatable; default 1e-12)")
        ->allow_extra_args(false);
    compare_cmd->add_option("--max-reported", compare.max_reported, "Difference lines printed (default 20; the rest are counted)")
        ->check(count_check());

    BedArgs bed;
    CLI::App* bed_cmd = app.add_subcommand("bed", "Write where one point's strings lie, as CSV (for plots)");
    add_config_options(*bed_cmd, bed.config, false);
    bed_cmd->add_option("--point", bed.point, "Sweep point whose scene is written (default 0)")
        ->check(count_check());
    bed_cmd->add_option("--out", bed.out, "Output file (default: stdout)")->check(non_empty_check("a file or -", "FILE"));

    ConvergeArgs converge;
    CLI::App* converge_cmd =
        app.add_subcommand("converge", "Measure stiffness error against run time for the base scene");
    add_config_options(*converge_cmd, converge.config, false);
    converge_cmd->add_option("--out", converge.out_dir, "Output directory (default: results/runs/<config name>-converge)")
        ->check(non_empty_check());

    // A first word that is neither an option nor a command: name the commands.
    if (argc > 1 && argv[1][0] != '-') {
        const std::string word = argv[1];
        std::string commands;
        bool known = false;
        for (const CLI::App* command : app.get_subcommands({})) {
            commands += (commands.empty() ? "" : ", ") + command->get_name();
            known = known || command->get_name() == word;
        }
        if (!known) {
            report_error("unknown command \"" + word + "\"; the commands are " + commands + " (stringbed --help)");
            return exit_usage;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        if (error.get_exit_code() == 0) {  // --help, --version: what CLI11 prints for them
            return app.exit(error) == 0 ? exit_ok : exit_usage;
        }
        // One line, as every other error of the tool.
        report_error(std::string(error.what()) + " (stringbed --help)");
        return exit_usage;
    }

    const auto dispatch = [&]() {
        if (run_cmd->parsed()) {
            run.command_line.assign(argv, argv + argc);
            return run_command(run);
        }
        if (merge_cmd->parsed()) return merge_command(merge_dir);
        if (plan_cmd->parsed()) return plan_command(plan);
        if (bed_cmd->parsed()) return bed_command(bed);
        if (converge_cmd->parsed()) return converge_command(converge);
        return compare_command(compare);
    };
    // Each command reports what it can diagnose itself; anything else is a defect of the tool,
    // reported in one line too rather than by std::terminate.
    try {
        const int code = dispatch();
        // What the command printed may still sit in the buffer: a full disk or device behind
        // stdout shows only when it is flushed, and must not pass for success.
        std::cout.flush();
        if (std::cout) return code;
        report_error("cannot write to standard output (a full disk or device?)");
        return exit_io;
    } catch (const std::exception& error) {
        report_error(std::string("internal error: ") + error.what() + " (please report it with the config)");
        return exit_internal;
    }
}
