#include "commands.hpp"

#include "load.hpp"
#include "sweeps/table/compare.hpp"

#include <iostream>
#include <stdexcept>

namespace stringbed::cli {

int compare_command(const CompareArgs& args)
{
    sweeps::CompareOptions options;
    options.max_reported = args.max_reported;
    try {
        for (const std::string& rtol : args.rtol) {
            options.set_rtol(rtol);
        }
        for (const std::string& atol : args.atol) {
            options.set_atol(atol);
        }
    } catch (const std::invalid_argument& error) {
        report_error(std::string(error.what()) + " (stringbed --help)");  // as a bad option of any command
        return sweeps::compare_unreadable;
    }
    try {
        return sweeps::compare_results(args.a, args.b, options, std::cout);
    } catch (const sweeps::CompareError& error) {
        report_error(std::string("compare: ") + error.what());
        return sweeps::compare_unreadable;
    }
}

}  // namespace stringbed::cli
