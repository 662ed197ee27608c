// GCC 12 at -O3 reports a false -Warray-bounds inside nlohmann::json's DOM parser (in the
// std::map it builds); the warning is attributed to the headers, so it is silenced for this file.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#include "manifest.hpp"

#include "../config/dotted_path.hpp"
#include "../config/json_text.hpp"
#include "../config/schema.hpp"

#include <chrono>
#include <ctime>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#ifndef STRINGBED_VERSION
#error "STRINGBED_VERSION must be defined by the build (PROJECT_VERSION)"
#endif

namespace stringbed::sweeps {

std::vector<std::string> result_files(const Config& config, bool shard) {
    std::vector<std::string> names{"field.csv", "curve.csv"};
    if (shard) return names;
    names.emplace_back("summary.csv");
    for (const TableSpec& table : config.tables) names.push_back(table.name + ".csv");
    return names;
}

std::vector<std::string> result_files(const Manifest& manifest) {
    if (manifest.shard) return {"field.csv", "curve.csv"};  // a shard writes no tables
    std::vector<std::string> names{"field.csv", "curve.csv", "summary.csv"};
    const auto tables = manifest.config.find("tables");
    if (tables == manifest.config.end() || !tables->is_array()) return names;
    const Schema& schema = Schema::stringbed();
    const nlohmann::json& name_node = schema.root()["properties"]["tables"]["items"]["properties"]["name"];
    for (const auto& table : *tables) {
        if (!table.is_object() || !table.contains("name")) continue;
        nlohmann::json name = table["name"];
        std::vector<Diagnostic> problems;
        schema.check(name, name_node, "", problems);
        if (problems.empty()) names.push_back(name.get<std::string>() + ".csv");
    }
    return names;
}

std::optional<std::string> unmergeable(const Manifest& manifest) {
    if (manifest.merged_shards > 0) return std::nullopt;
    return manifest.shard ? "is a shard's folder" : "holds an unsharded run's results";
}

std::string manifest_text(const Manifest& m)
{
    nlohmann::ordered_json j;
    j["tool"] = "stringbed";
    j["tool_version"] = m.tool_version;
    j["config_name"] = m.config_name;
    j["config_hash"] = m.config_hash;
    j["started_utc"] = m.started_utc;
    j["finished_utc"] = m.finished_utc;
    j["threads"] = m.threads;
    j["total_points"] = m.total_points;
    j["points"] = m.points;
    j["failures"] = m.failures;
    j["resumed_points"] = m.resumed_points;
    if (m.shard) {
        j["shard"] = {{"index", m.shard->index}, {"count", m.shard->count}};
    } else {
        j["shard"] = nullptr;
    }
    j["merged_shards"] = m.merged_shards;
    nlohmann::ordered_json plans = nlohmann::ordered_json::object();
    for (const auto& [plan, count] : m.plans) {
        plans[plan] = count;
    }
    j["plans"] = plans;
    j["config"] = nlohmann::ordered_json::parse(m.config.dump());
    return j.dump(2) + "\n";
}

namespace {

/// The fields of a manifest, read with a located message for the first one that is missing or of
/// the wrong type: "FILE:LINE:COLUMN: POINTER: not a stringbed manifest: expected ...".
class ManifestReader {
public:
    ManifestReader(const std::filesystem::path& file, std::string text, nlohmann::json document)
        : m_file(file), m_text(std::move(text)), m_document(std::move(document)) {}

    const nlohmann::json& value(const std::string& pointer, nlohmann::json::value_t type,
                                const char* expected) const {
        const nlohmann::json::json_pointer at(pointer);
        if (!m_document.contains(at)) fail(pointer, "missing");
        const nlohmann::json& v = m_document.at(at);
        const bool unsigned_ok = type == nlohmann::json::value_t::number_unsigned;
        if (unsigned_ok ? !v.is_number_unsigned() : v.type() != type) {
            fail(pointer, std::string("expected ") + expected + ", found " + v.type_name());
        }
        return v;
    }
    std::string text(const std::string& pointer) const {
        return value(pointer, nlohmann::json::value_t::string, "a string").get<std::string>();
    }
    std::size_t count(const std::string& pointer) const {
        return value(pointer, nlohmann::json::value_t::number_unsigned, "a count (0 or more)")
            .get<std::size_t>();
    }
    [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
        const TextPosition at = position_of(m_text, locate(m_text, pointer));
        const Diagnostic d{pointer, at.line, at.column, "not a stringbed manifest: " + what};
        throw std::runtime_error(d.to_string(m_file.string()));
    }
    const nlohmann::json& document() const { return m_document; }

private:
    std::filesystem::path m_file;
    std::string m_text;
    nlohmann::json m_document;
};

}  // namespace

Manifest read_manifest(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw std::runtime_error(file.string() + ": cannot read");
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    std::string text = std::move(buffer).str();
    std::vector<Diagnostic> problems;
    std::optional<nlohmann::json> parsed = parse_json_text(text, problems, TextLimit::none);
    if (!parsed) {
        Diagnostic d = problems.front();
        d.message = "not a stringbed manifest: " + d.message;
        throw std::runtime_error(d.to_string(file.string()));
    }
    const ManifestReader r(file, std::move(text), std::move(*parsed));
    if (!r.document().is_object()) r.fail("", "expected an object");
    Manifest m;
    m.config = r.value("/config", nlohmann::json::value_t::object, "an object");
    m.config_name = r.text("/config_name");
    m.config_hash = r.text("/config_hash");
    m.tool_version = r.text("/tool_version");
    m.started_utc = r.text("/started_utc");
    m.finished_utc = r.text("/finished_utc");
    const std::size_t threads = r.count("/threads");
    if (threads > std::numeric_limits<unsigned>::max()) r.fail("/threads", "too many threads");
    m.threads = static_cast<unsigned>(threads);
    m.total_points = r.count("/total_points");
    m.points = r.count("/points");
    m.failures = r.count("/failures");
    m.resumed_points = r.count("/resumed_points");
    if (!r.document().contains("shard")) r.fail("/shard", "missing");
    if (!r.document()["shard"].is_null()) {
        r.value("/shard", nlohmann::json::value_t::object, "an object or null");
        m.shard = Shard{r.count("/shard/index"), r.count("/shard/count")};
    }
    m.merged_shards = r.count("/merged_shards");
    for (const auto& [plan, count] :
         r.value("/plans", nlohmann::json::value_t::object, "an object").items()) {
        m.plans[plan] = r.count("/plans/" + escape_token(plan));
    }
    return m;
}

std::string utc_now()
{
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

const char* tool_version() { return STRINGBED_VERSION; }

Manifest manifest_for(const Config& config) {
    Manifest manifest;
    manifest.config = config.document;
    manifest.config_name = config.name;
    manifest.config_hash = config.hash;
    manifest.tool_version = tool_version();
    return manifest;
}

}  // namespace stringbed::sweeps
#pragma GCC diagnostic pop
