#include "sweeps/run/prefix_scan.hpp"
#include "tests/support/scratch_dir.hpp"

#include <doctest/doctest.h>

#include <fstream>
#include <string>
#include <vector>

using namespace stringbed::sweeps;
using stringbed::testing::ScratchDir;

TEST_CASE("prefix scan keeps canonical, accepted, complete rows")
{
    ScratchDir dir;
    const auto file = dir / "p.csv";
    const std::vector<std::string> header{"point", "v"};
    const auto accept_all = [](const std::vector<std::string>&) { return true; };
    {
        std::ofstream out(file, std::ios::binary);
        out << "point,v\n0,\"a,b\"\n1,x\n2,to";  // a torn last line
    }
    PrefixScan scan = scan_prefix(file, header, accept_all);
    CHECK(scan.header_ok);
    CHECK(scan.rows == 2);
    CHECK(scan.bytes == std::string("point,v\n0,\"a,b\"\n1,x\n").size());
    CHECK(scan.torn);

    {
        std::ofstream out(file, std::ios::binary);
        out << "point,v\n0,a\n1,\"unterminated";  // torn inside a quoted field
    }
    scan = scan_prefix(file, header, accept_all);
    CHECK(scan.rows == 1);
    CHECK(scan.torn);

    {
        std::ofstream out(file, std::ios::binary);
        out << "point,v\n0,a\n1,\"b\"\n2,c\n";  // row 1 is quoted needlessly: not what the writer writes
    }
    scan = scan_prefix(file, header, accept_all);
    CHECK(scan.rows == 1);
    CHECK(scan.stopped);

    scan = scan_prefix(file, header, [](const std::vector<std::string>& row) { return row[0] != "1"; });
    CHECK(scan.rows == 1);

    scan = scan_prefix(file, {"other", "v"}, accept_all);
    CHECK_FALSE(scan.header_ok);
    CHECK(scan.bytes == 0);

    scan = scan_prefix(dir / "missing.csv", header, accept_all);
    CHECK_FALSE(scan.header_ok);
}
