#include "commands.hpp"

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
        std::cout << "error: " << error.what() << '\n';  // as compare_results reports what it cannot read
        return sweeps::compare_unreadable;
    }
    return sweeps::compare_results(args.a, args.b, options, std::cout);
}

}  // namespace stringbed::cli
