#include "sweeps/io/partial_file.hpp"
#include "tests/support/scratch_dir.hpp"

#include <doctest/doctest.h>

#include <fcntl.h>
#include <unistd.h>

using namespace stringbed::sweeps;
using stringbed::testing::ScratchDir;
using stringbed::testing::read_text;

TEST_CASE("a partial file appears under its name only on commit")
{
    ScratchDir dir;
    PartialFile file = PartialFile::create(dir.path(), "points.csv");
    file.append("a,b\n");
    CHECK(std::filesystem::exists(dir / ".points.csv.partial"));
    CHECK_FALSE(std::filesystem::exists(dir / "points.csv"));
    // Appends reach the file at once (nothing buffered in the process).
    CHECK(read_text(dir / ".points.csv.partial") == "a,b\n");
    file.commit();
    CHECK(read_text(dir / "points.csv") == "a,b\n");
    CHECK_FALSE(std::filesystem::exists(dir / ".points.csv.partial"));
}

TEST_CASE("reopen cuts a partial file and appends after the kept bytes")
{
    ScratchDir dir;
    {
        PartialFile file = PartialFile::create(dir.path(), "x.csv");
        file.append("head\nrow1\nrow2\nro");
    }
    PartialFile file = PartialFile::reopen(dir.path(), "x.csv", 10);
    file.append("new\n");
    file.commit();
    CHECK(read_text(dir / "x.csv") == "head\nrow1\nnew\n");
}

TEST_CASE("a partial file being written cannot be opened by a second writer")
{
    ScratchDir dir;
    PartialFile first = PartialFile::create(dir.path(), "points.csv");
    first.append("header\nrow\n");
    CHECK_THROWS_AS((void)PartialFile::create(dir.path(), "points.csv"), OutputBusy);
    CHECK_THROWS_AS((void)PartialFile::reopen(dir.path(), "points.csv", 0), OutputBusy);
    // The refused writers truncated nothing.
    CHECK(read_text(dir / ".points.csv.partial") == "header\nrow\n");
    first = PartialFile();
    CHECK_NOTHROW((void)PartialFile::reopen(dir.path(), "points.csv", 7));
}

TEST_CASE("a synced partial file stays locked until it is published, and a discarded one is gone")
{
    ScratchDir dir;
    PartialFile file = PartialFile::create(dir.path(), "points.csv");
    file.append("header\n");
    file.sync();
    CHECK_THROWS_AS((void)PartialFile::reopen(dir.path(), "points.csv", 0), OutputBusy);
    CHECK_FALSE(std::filesystem::exists(dir / "points.csv"));
    file.publish();
    CHECK(read_text(dir / "points.csv") == "header\n");
    CHECK_FALSE(std::filesystem::exists(dir / ".points.csv.partial"));
    file.discard();  // published: nothing to remove
    CHECK(std::filesystem::exists(dir / "points.csv"));

    PartialFile dropped = PartialFile::create(dir.path(), "field.csv");
    dropped.append("rows\n");
    dropped.discard();
    CHECK_FALSE(std::filesystem::exists(dir / ".field.csv.partial"));
    CHECK_FALSE(std::filesystem::exists(dir / "field.csv"));
}

TEST_CASE("a full disk is an IoError naming the file")
{
    const int fd = ::open("/dev/full", O_WRONLY);
    REQUIRE(fd >= 0);
    try {
        write_all(fd, "some bytes\n", "/results/points.csv");
        FAIL("expected an IoError");
    } catch (const IoError& error) {
        const std::string what = error.what();
        CHECK(what.find("/results/points.csv") != std::string::npos);
        CHECK(what.find("No space left on device") != std::string::npos);
    }
    ::close(fd);
}

TEST_CASE("an output directory that cannot be created is an IoError")
{
    ScratchDir dir;
    { PartialFile f = PartialFile::create(dir.path(), "file"); f.commit(); }
    CHECK_THROWS_AS(create_output_directory(dir / "file" / "sub"), IoError);
}
