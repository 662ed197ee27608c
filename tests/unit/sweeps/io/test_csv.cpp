#include "sweeps/io/csv.hpp"
#include "tests/support/csv_records.hpp"

#include <doctest/doctest.h>

#include <bit>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

using namespace stringbed::sweeps;
using stringbed::testing::read_records_of_text;

TEST_CASE("format_number: random bit patterns, subnormals included, read back bit for bit")
{
    std::mt19937_64 generator(20180712);
    int checked = 0;
    for (int i = 0; i < 200000; ++i) {
        std::uint64_t bits = generator();
        if (i % 4 == 1) {
            bits &= 0x800F'FFFF'FFFF'FFFFULL;  // exponent field zero: a subnormal (or zero)
        }
        const double value = std::bit_cast<double>(bits);
        if (!std::isfinite(value)) {
            continue;
        }
        const std::string text = format_number(value);
        double back = 0.0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), back);
        if (error != std::errc{} || end != text.data() + text.size() ||
            std::bit_cast<std::uint64_t>(back) != bits) {
            FAIL("'", text, "' does not read back as the same double");
        }
        ++checked;
    }
    CHECK(checked > 190000);
}

TEST_CASE("format_number: shortest forms, special values and integers")
{
    CHECK(format_number(0.1) == "0.1");
    CHECK(format_number(1.0) == "1");
    CHECK(format_number(-2.5) == "-2.5");
    CHECK(format_number(0.0) == "0");
    CHECK(format_number(-0.0) == "-0");
    CHECK(format_number(1e300) == "1e+300");
    CHECK(format_number(std::numeric_limits<double>::denorm_min()) == "5e-324");
    CHECK(format_number(std::numeric_limits<double>::quiet_NaN()).empty());
    CHECK(format_number(std::numeric_limits<double>::infinity()) == "inf");
    CHECK(format_number(-std::numeric_limits<double>::infinity()) == "-inf");
    CHECK(format_number(0LL) == "0");
    CHECK(format_number(-42LL) == "-42");
    CHECK(format_number(std::numeric_limits<long long>::min()) == "-9223372036854775808");
    CHECK(format_number(std::numeric_limits<long long>::max()) == "9223372036854775807");
}

TEST_CASE("format_number ignores the C locale's decimal comma")
{
    // A locale whose decimal point is ',' shows the difference; build one when none is installed.
    const char* const name = "de_DE.UTF-8";
    bool have_locale = std::setlocale(LC_ALL, name) != nullptr;
    const auto locale_dir = std::filesystem::temp_directory_path() /
                            ("stringbed-test-locale-" + std::to_string(::getpid()));
    if (!have_locale) {
        std::filesystem::create_directories(locale_dir);
        const std::string command = "localedef -i de_DE -f UTF-8 '" + (locale_dir / name).string() +
                                    "' >/dev/null 2>&1";
        if (std::system(command.c_str()) == 0) {
            ::setenv("LOCPATH", locale_dir.c_str(), 1);
            have_locale = std::setlocale(LC_ALL, name) != nullptr;
        }
    }
    if (have_locale) {
        char printed[16];
        std::snprintf(printed, sizeof printed, "%.1f", 2.5);
        CHECK_MESSAGE(std::string(printed) == "2,5", "the locale really uses a decimal comma");
    } else {
        MESSAGE("no decimal-comma locale available; checking formatting under the C locale only");
    }
    CHECK(format_number(2.5) == "2.5");
    CHECK(format_number(-1234.0625) == "-1234.0625");
    CHECK(format_number(1e-7) == "1e-07");
    CHECK(csv_row({format_number(0.5), format_number(3LL)}) == "0.5,3\n");
    std::setlocale(LC_ALL, "C");
    ::unsetenv("LOCPATH");
    std::error_code ignored;
    std::filesystem::remove_all(locale_dir, ignored);
}

TEST_CASE("quote_field and csv_row: RFC 4180 quoting")
{
    CHECK(quote_field("plain") == "plain");
    CHECK(quote_field("") == "");
    CHECK(quote_field("a,b") == "\"a,b\"");
    CHECK(quote_field("say \"hi\"") == "\"say \"\"hi\"\"\"");
    CHECK(quote_field("two\nlines") == "\"two\nlines\"");
    CHECK(quote_field("cr\r") == "\"cr\r\"");
    CHECK(quote_field(" spaces kept ") == " spaces kept ");
    CHECK(csv_row({}) == "\n");
    CHECK(csv_row({""}) == "\n");
    CHECK(csv_row({"", ""}) == ",\n");
    CHECK(csv_row({"a", "b,c", "\""}) == "a,\"b,c\",\"\"\"\"\n");
}

TEST_CASE("CsvReader: what csv_row writes reads back unchanged")
{
    const std::vector<std::vector<std::string>> records = {
        {"point", "message", "value"},
        {"0", "ok", "1.5"},
        {"1", "diverged, step \"3\"\nafter 2 cuts", ""},
        {"2", "", "-inf"},
        {"", "", ""},
        {"\r\n", ",", "\"\""},
    };
    std::string text;
    for (const auto& record : records) {
        text += csv_row(record);
    }
    CHECK(read_records_of_text(text) == records);
}

TEST_CASE("CsvReader: CRLF and LF line ends, last line with or without a break")
{
    CHECK(read_records_of_text("a,b\r\nc,d\r\n") == std::vector<std::vector<std::string>>{{"a", "b"}, {"c", "d"}});
    CHECK(read_records_of_text("a,b\nc,d") == std::vector<std::vector<std::string>>{{"a", "b"}, {"c", "d"}});
    CHECK(read_records_of_text("").empty());
    CHECK(read_records_of_text("\n") == std::vector<std::vector<std::string>>{{""}});
    CHECK(read_records_of_text("x,\"q\r\nr\"\r\n") == std::vector<std::vector<std::string>>{{"x", "q\r\nr"}});

    std::istringstream in("h1,h2\n1,2\n3,4");
    CsvReader reader(in);
    std::vector<std::string> fields;
    REQUIRE(reader.next(fields));
    CHECK(reader.line() == 1);
    CHECK_FALSE(reader.last_unterminated());
    REQUIRE(reader.next(fields));
    CHECK(reader.line() == 2);
    CHECK_FALSE(reader.last_unterminated());
    REQUIRE(reader.next(fields));
    CHECK(fields == std::vector<std::string>{"3", "4"});
    CHECK(reader.line() == 3);
    CHECK(reader.last_unterminated());
    CHECK_FALSE(reader.next(fields));
    CHECK(fields.empty());
}

TEST_CASE("CsvReader: line numbers count the breaks inside quoted fields")
{
    std::istringstream in("a\n\"one\ntwo\nthree\",b\nlast\n");
    CsvReader reader(in);
    std::vector<std::string> fields;
    REQUIRE(reader.next(fields));
    CHECK(reader.line() == 1);
    REQUIRE(reader.next(fields));
    CHECK(reader.line() == 2);
    CHECK(fields == std::vector<std::string>{"one\ntwo\nthree", "b"});
    REQUIRE(reader.next(fields));
    CHECK(reader.line() == 5);
    CHECK(fields == std::vector<std::string>{"last"});
}

TEST_CASE("CsvReader: an unterminated quote is an error naming the line it opened on")
{
    std::istringstream in("a,b\nc,d\ne,\"open\nstill open\n");
    CsvReader reader(in);
    std::vector<std::string> fields;
    REQUIRE(reader.next(fields));
    REQUIRE(reader.next(fields));
    try {
        reader.next(fields);
        FAIL("expected an error");
    } catch (const std::runtime_error& error) {
        const std::string message = error.what();
        CHECK_MESSAGE(message.find("line 3") != std::string::npos, message);
        CHECK_MESSAGE(message.find("unterminated") != std::string::npos, message);
    }
}
