// GCC 12 at -O3 reports a false -Warray-bounds inside nlohmann::json (JSON_DIAGNOSTICS) when a
// json is built from a string literal.
#pragma GCC diagnostic ignored "-Warray-bounds"

// manifest.json on its own: what manifest_text writes reads back whole, and what is not a
// manifest is refused with the file and the key.
#include "run_fixture.hpp"
#include "sweeps/run/manifest.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <ctime>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

using namespace stringbed;
using namespace stringbed::sweeps;
using namespace stringbed::sweeps::test;

namespace fs = std::filesystem;

namespace {

/// A manifest with every field set to a value unlike its default and unlike the others.
Manifest sample()
{
    Manifest m;
    m.config = nlohmann::json::parse(R"({"name": "m", "scene": {"mains": {"tension_N": 210.5}}, "list": [1, 2]})");
    m.config_name = "m";
    m.config_hash = "0123456789abcdef";
    m.tool_version = "9.8.7";
    m.started_utc = "2026-12-12T15:04:05Z";
    m.finished_utc = "2026-12-12T16:05:06Z";
    m.threads = 3;
    m.total_points = 18;
    m.points = 9;
    m.failures = 2;
    m.resumed_points = 4;
    m.shard = Shard{1, 2};
    m.merged_shards = 5;
    // "" is the plan of failed scenes; "a/b~c" needs escaping in a JSON pointer.
    m.plans = {{"", 2}, {"xz-paper", 4}, {"z-linear", 3}, {"a/b~c", 1}};
    return m;
}

void check_same(const Manifest& read, const Manifest& written)
{
    CHECK(read.config == written.config);
    CHECK(read.config_name == written.config_name);
    CHECK(read.config_hash == written.config_hash);
    CHECK(read.tool_version == written.tool_version);
    CHECK(read.started_utc == written.started_utc);
    CHECK(read.finished_utc == written.finished_utc);
    CHECK(read.threads == written.threads);
    CHECK(read.total_points == written.total_points);
    CHECK(read.points == written.points);
    CHECK(read.failures == written.failures);
    CHECK(read.resumed_points == written.resumed_points);
    REQUIRE(read.shard.has_value() == written.shard.has_value());
    if (written.shard) {
        CHECK(read.shard->index == written.shard->index);
        CHECK(read.shard->count == written.shard->count);
    }
    CHECK(read.merged_shards == written.merged_shards);
    CHECK(read.plans == written.plans);
}

/// The message read_manifest throws for `file`, or "no error".
std::string read_error(const fs::path& file)
{
    try {
        (void)read_manifest(file);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "no error";
}

/// The message read_manifest throws for `document` written to DIR/manifest.json, or "no error".
std::string read_error(const ScratchDir& dir, const nlohmann::ordered_json& document)
{
    return read_error(dir.write("manifest.json", document.dump(2)));
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("a manifest reads back with every field it was written with")
{
    ScratchDir dir;
    SUBCASE("a shard's, with plans")
    {
        const Manifest written = sample();
        const Manifest read = read_manifest(dir.write("manifest.json", manifest_text(written)));
        check_same(read, written);
    }
    SUBCASE("an unsharded run's, with no plans")
    {
        Manifest written = sample();
        written.shard.reset();
        written.merged_shards = 0;
        written.plans.clear();
        const Manifest read = read_manifest(dir.write("manifest.json", manifest_text(written)));
        check_same(read, written);
    }
}

TEST_CASE("manifest text is JSON indented by two spaces, ending in one newline")
{
    const std::string text = manifest_text(sample());
    // Re-indenting the parsed text by two spaces (keys kept in their order) changes nothing.
    const auto parsed = nlohmann::ordered_json::parse(text);
    CHECK(text == parsed.dump(2) + "\n");
    CHECK(text.rfind("{\n  \"", 0) == 0);
    CHECK(text.size() >= 3);
    CHECK(text.substr(text.size() - 3) == "\n}\n");
    CHECK_FALSE(contains(text, "\t"));
    // A nested object is one level deeper: four spaces.
    CHECK(contains(text, "\n  \"shard\": {\n    \"index\": 1,\n    \"count\": 2\n  },\n"));
}

TEST_CASE("a manifest with a key missing is refused, naming the file and the key")
{
    ScratchDir dir;
    const auto complete = nlohmann::ordered_json::parse(manifest_text(sample()));
    const std::string file = (dir / "manifest.json").string();
    SUBCASE("each key of the top level")
    {
        // Every key read_manifest reads ("tool" is written for people and not read back).
        for (const char* key : {"config", "config_name", "config_hash", "tool_version", "started_utc",
                                "finished_utc", "threads", "total_points", "points", "failures", "resumed_points",
                                "shard", "merged_shards", "plans"}) {
            CAPTURE(key);
            auto document = complete;
            REQUIRE(document.erase(key) == 1);
            const std::string message = read_error(dir, document);
            // "FILE:LINE:COLUMN: POINTER: MESSAGE" (Diagnostic::to_string), one line.
            CHECK(message.rfind(file + ":", 0) == 0);
            CHECK(contains(message, std::string(" /") + key + ": "));
            CHECK(contains(message, "missing"));
            CHECK_FALSE(contains(message, "\n"));
        }
    }
    SUBCASE("a key of the shard")
    {
        auto document = complete;
        document["shard"].erase("count");
        const std::string message = read_error(dir, document);
        CHECK(message.rfind(file + ":", 0) == 0);
        CHECK(contains(message, " /shard/count: "));
    }
    SUBCASE("no file at all")
    {
        CHECK(read_error(dir / "absent.json").rfind((dir / "absent.json").string() + ":", 0) == 0);
    }
}

TEST_CASE("a manifest with a malformed value is refused, naming the file and the key")
{
    ScratchDir dir;
    const auto complete = nlohmann::ordered_json::parse(manifest_text(sample()));
    const std::string file = (dir / "manifest.json").string();
    struct Case {
        const char* pointer;
        nlohmann::ordered_json value;
    };
    const std::vector<Case> cases{
        {"/config", "a config"},             // an object
        {"/config_name", 7},                 // a string
        {"/config_hash", nullptr},
        {"/tool_version", nlohmann::ordered_json::array()},
        {"/started_utc", 20261212},
        {"/finished_utc", false},
        {"/threads", "3"},                   // a count: an integer 0 or more
        {"/threads", 4294967296ULL},         // more than an unsigned holds
        {"/total_points", -1},
        {"/points", 9.5},
        {"/failures", "two"},
        {"/resumed_points", nullptr},
        {"/shard", "1/2"},                   // an object or null
        {"/shard/index", -1},
        {"/shard/count", 2.0},
        {"/merged_shards", true},
        {"/plans", nlohmann::ordered_json::array()},  // an object
        {"/plans/xz-paper", "four"},
        {"/plans/a~1b~0c", -3},             // the plan "a/b~c", escaped as a JSON pointer
    };
    for (const Case& c : cases) {
        CAPTURE(c.pointer);
        CAPTURE(c.value.dump());
        auto document = complete;
        document[nlohmann::ordered_json::json_pointer(c.pointer)] = c.value;
        const std::string message = read_error(dir, document);
        CHECK(message.rfind(file + ":", 0) == 0);
        CHECK(contains(message, std::string(" ") + c.pointer + ": "));
        CHECK_FALSE(contains(message, "\n"));
    }
    // Not JSON, and not an object: the file is named all the same.
    CHECK(read_error(dir, nlohmann::ordered_json::array()).rfind(file + ":", 0) == 0);
    CHECK(read_error(dir.write("manifest.json", "{\"tool\": ")).rfind(file + ":", 0) == 0);
}

TEST_CASE("utc_now is the current time in UTC, ISO 8601 to the second")
{
    // A zone 5:30 ahead of UTC (POSIX form, no time zone database needed): local time would differ.
    const char* saved = std::getenv("TZ");
    const std::string saved_tz = saved ? saved : "";
    ::setenv("TZ", "XST-05:30", 1);
    ::tzset();
    const std::time_t before = std::time(nullptr);
    const std::string now = utc_now();
    const std::time_t after = std::time(nullptr);
    if (saved) {
        ::setenv("TZ", saved_tz.c_str(), 1);
    } else {
        ::unsetenv("TZ");
    }
    ::tzset();

    CAPTURE(now);
    REQUIRE(std::regex_match(now, std::regex(R"(\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}Z)")));
    std::tm parsed{};
    parsed.tm_year = std::stoi(now.substr(0, 4)) - 1900;
    parsed.tm_mon = std::stoi(now.substr(5, 2)) - 1;
    parsed.tm_mday = std::stoi(now.substr(8, 2));
    parsed.tm_hour = std::stoi(now.substr(11, 2));
    parsed.tm_min = std::stoi(now.substr(14, 2));
    parsed.tm_sec = std::stoi(now.substr(17, 2));
    const std::time_t at = ::timegm(&parsed);  // read as UTC
    CHECK(at >= before - 1);
    CHECK(at <= after + 1);
}

TEST_CASE("manifest_for names the config and this build's version, and leaves the run's numbers to the caller")
{
    const Config config = small_config();
    const Manifest m = manifest_for(config);
    CHECK(m.config == config.document);
    CHECK(m.config_name == "run-test");  // the "name" of small_sweep
    CHECK(m.config_hash == config.hash);
    CHECK(m.config_hash.size() == 16);
    CHECK(m.tool_version == std::string(tool_version()));

    // The version is the project's, as the top-level CMakeLists.txt declares it.
    const std::string cmake = read_text(fs::path(STRINGBED_SOURCE_DIR) / "CMakeLists.txt");
    std::smatch version;
    REQUIRE(std::regex_search(cmake, version, std::regex(R"(project\(stringbed\s+VERSION\s+([0-9][0-9.]*))")));
    CHECK(m.tool_version == version[1].str());

    CHECK(m.started_utc.empty());
    CHECK(m.finished_utc.empty());
    CHECK(m.threads == 0);
    CHECK(m.total_points == 0);
    CHECK(m.points == 0);
    CHECK(m.failures == 0);
    CHECK(m.resumed_points == 0);
    CHECK_FALSE(m.shard.has_value());
    CHECK(m.merged_shards == 0);
    CHECK(m.plans.empty());
}
