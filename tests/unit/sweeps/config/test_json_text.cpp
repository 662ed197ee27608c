// Malformed text: each refusal names its line and column, and nothing reaches a recursion or a
// non-finite number.
#include "config_test_support.hpp"
#include "sweeps/config/json_text.hpp"

#include <limits>
#include <string>

using namespace stringbed::sweeps;
using namespace stringbed::sweeps::testing;

namespace {
Diagnostic only_problem(const std::string& text) {
    const auto problems = problems_of(text);
    REQUIRE(problems.size() == 1);
    return problems.front();
}
}  // namespace

TEST_CASE("a syntax error gives the line and column of the offending character") {
    // Line 3 is `  "scene": }`: the parser fails at the '}' in column 12.
    const auto d = only_problem("{\n  \"name\": \"t\",\n  \"scene\": }\n}");
    CHECK(d.line == 3);
    CHECK(d.column == 12);
    CHECK(d.pointer.empty());
    CHECK(contains(d.message, "invalid JSON"));
    CHECK(d.to_string("c.json").rfind("c.json:3:12: invalid JSON", 0) == 0);
}

TEST_CASE("columns count characters, not bytes") {
    // "é" is two bytes; the stray x after the string is the 13th character of line 1.
    const auto d = only_problem("{\"name\": \"\xC3\xA9\"x}");
    CHECK(d.line == 1);
    CHECK(d.column == 13);
    CHECK(position_of("a\n\xC3\xA9z", 4).column == 2);
    CHECK(position_of("a\n\xC3\xA9z", 4).line == 2);
}

TEST_CASE("NaN and Infinity are refused by name, with their position") {
    const auto nan = only_problem("{\"name\": \"t\",\n \"x\": NaN}");
    CHECK(nan.line == 2);
    CHECK(nan.column == 7);
    CHECK(contains(nan.message, "NaN is not a JSON number"));
    const auto inf = only_problem("{\"x\": -Infinity}");
    CHECK(inf.column == 8);
    CHECK(contains(inf.message, "Infinity is not a JSON number"));
    // Inside a string the word is just text.
    std::vector<Diagnostic> out;
    CHECK(parse_json_text("{\"x\": \"NaN\"}", out).has_value());
    CHECK(out.empty());
}

TEST_CASE("a number beyond the range of a double is an error, not infinity") {
    const auto d = only_problem("{\"name\": \"t\",\n \"force_N\": 1e400}");
    CHECK(d.line == 2);
    CHECK(d.column == 13);
    CHECK(d.message == "number 1e400 is beyond the range of a double");
    // Placed at the number itself, not where its text first appears inside an earlier number
    // (0.00...01e400, with 99 zeros, is 1e300, a double).
    const auto later = only_problem("{\"name\": \"t\",\n \"mu\": 0." + std::string(99, '0') +
                                    "1e400,\n \"alpha\": 1e400}");
    CHECK(later.line == 3);
    CHECK(later.column == 11);
    CHECK(later.message == "number 1e400 is beyond the range of a double");
}

TEST_CASE("a number below the smallest normal double is an error, not 0 or a few digits, while zeros are numbers") {
    // 1e-400 and 2.4e-324 round to 0 (the smallest double is 4.9e-324, and a value below half
    // of it rounds down): read silently, a friction of 1e-400 would become none at all.
    const auto d = only_problem("{\"name\": \"t\",\n \"mu\": [1, -1e-400]}");
    CHECK(d.line == 2);
    CHECK(d.column == 12);  // the '-': ' "mu": [1, ' is 11 characters
    CHECK(d.message == "number -1e-400 is too small for a double and would read as 0 (a number that is not 0 must "
                       "be at least 2.2250738585072014e-308 in magnitude)");
    std::vector<Diagnostic> out;
    CHECK_FALSE(parse_json_text("[2.4e-324, 1E-999]", out).has_value());
    CHECK(out.size() == 2);  // each such number is reported
    out.clear();
    // Ten are listed, the rest counted in one more line.
    std::string many = "[";
    for (int k = 0; k < 12; ++k) many += (k ? ", " : "") + std::string("1e-400");
    CHECK_FALSE(parse_json_text(many + "]", out).has_value());
    REQUIRE(out.size() == 11);
    CHECK(out.back().message == "... and 2 more numbers too small for a double");
    out.clear();
    // Subnormal: a double holds 1e-320 as 9.99989e-321, three digits, and 4.9e-324 as the
    // smallest double, one.
    CHECK_FALSE(parse_json_text("[4.9e-324, 3e-324, 1e-320, -2.2e-308]", out).has_value());
    REQUIRE(out.size() == 4);
    CHECK(out[2].message == "number 1e-320 is too small for a double to hold in full precision (a number that is "
                            "not 0 must be at least 2.2250738585072014e-308 in magnitude)");
    CHECK(out[3].column == 28);  // the '-'
    out.clear();
    // The smallest normal double and above, or zero however written; inside a string it is text.
    const auto parsed = parse_json_text(
        R"([2.2250738585072014e-308, 2.3e-308, 0e-999, -0.000e-500, 0, "1e-400", {"2e-999": 1}])", out);
    REQUIRE(parsed.has_value());
    CHECK(out.empty());
    CHECK((*parsed)[0].get<double>() == std::numeric_limits<double>::min());
    CHECK((*parsed)[1].get<double>() > 0.0);
    CHECK((*parsed)[2].get<double>() == 0.0);
}

TEST_CASE("bytes that are not UTF-8 are refused with their position") {
    const auto d = only_problem("{\"name\": \"a\xFFz\"}");
    CHECK(d.line == 1);
    CHECK(d.column == 12);
    CHECK(contains(d.message, "invalid UTF-8 byte 0xFF"));
    // An overlong encoding of '/' and a lone surrogate are not UTF-8 either.
    CHECK(contains(only_problem("{\"name\": \"\xC0\xAF\"}").message, "UTF-8"));
    CHECK(contains(only_problem("{\"name\": \"\xED\xA0\x80\"}").message, "UTF-8"));
    CHECK(contains(only_problem("{\"name\": \"\xE2\x82\"}").message, "UTF-8"));  // truncated
}

TEST_CASE("deep nesting is refused before the parser sees it") {
    const std::string ok = std::string(64, '[') + std::string(64, ']');
    std::vector<Diagnostic> out;
    CHECK(parse_json_text(ok, out).has_value());
    // A million levels would overflow the stack of a recursive reader.
    const std::string deep = std::string(1'000'000, '[') + std::string(1'000'000, ']');
    const auto d = only_problem(deep);
    CHECK(d.line == 1);
    CHECK(d.column == 65);
    CHECK(contains(d.message, "nesting deeper than 64"));
    // Brackets inside strings do not count.
    out.clear();
    CHECK(parse_json_text("{\"x\": \"" + std::string(100, '[') + "\"}", out).has_value());
}

TEST_CASE("a file above 16 MiB is refused without parsing") {
    std::string huge = "{\"name\": \"" + std::string(16u << 20, 'a') + "\"}";
    const auto d = only_problem(huge);
    CHECK(contains(d.message, "the file has more than 16777216 bytes"));
    CHECK(contains(d.message, "16 MiB"));
}

TEST_CASE("a key given twice in one object is an error at its pointer and at its second occurrence") {
    const auto d = only_problem("{\"name\": \"t\", \"scene\": {\"load\": {\"x\": 1, \"x\": 2}}}");
    CHECK(d.pointer == "/scene/load/x");
    CHECK(contains(d.message, "twice"));
    CHECK(d.line == 1);
    CHECK(d.column == 42);  // the second "x"
    const auto in_array = only_problem("{\"a\": [1, {\"k\": 1},\n {\"k\": 1, \"k\": 1}]}");
    CHECK(in_array.pointer == "/a/2/k");
    CHECK(in_array.line == 2);
    CHECK(in_array.column == 11);
    // The same key in another object before it is not the repeat; an escaped key is the same key.
    const auto escaped = only_problem("{\"k\": {\"k\": 0}, \"o\": {\"k\": 1, \"\\u006b\": 2}}");
    CHECK(escaped.pointer == "/o/k");
    CHECK(escaped.line == 1);
    CHECK(escaped.column == 31);
    // A byte-order mark before the document takes no column.
    const auto bom = only_problem("\xEF\xBB\xBF{\"x\": 1, \"x\": 2}");
    CHECK(bom.pointer == "/x");
    CHECK(bom.line == 1);
    CHECK(bom.column == 10);
}

TEST_CASE("empty and truncated texts are syntax errors") {
    CHECK(contains(only_problem("").message, "invalid JSON"));
    const auto d = only_problem("{\"name\": \"t\",\n");
    CHECK(d.line == 2);
}

TEST_CASE("locate: the offset of the value a pointer names, or of its deepest existing parent") {
    const std::string text = R"({"a": {"b": [10, {"c": true}]}, "x\/y": 1})";
    CHECK(locate(text, "") == 0);
    CHECK(locate(text, "/a") == 6);
    CHECK(locate(text, "/a/b/0") == 13);
    CHECK(locate(text, "/a/b/1/c") == 23);
    CHECK(locate(text, "/a/missing") == 6);
    CHECK(locate(text, "/a/b/7") == 12);
    CHECK(locate(text, "/x~1y") == 40);
}

TEST_CASE("problems in well-formed text carry the line and column of the value") {
    const std::string text = "{\n  \"name\": \"t\",\n  \"scene\": {\n"
                             "    \"bed\": {\"shape\": \"rectangle\", \"mains\": 0, \"crosses\": 16,\n"
                             "            \"main_spacing_mm\": 12, \"cross_spacing_mm\": 12},\n"
                             "    \"load\": {\"at\": {\"main\": 8}}\n  }\n}";
    const auto problems = problems_of(text);
    const auto mains = problem_at(problems, "/scene/bed/mains");
    CHECK(mains.line == 4);
    CHECK(mains.column == 44);
    // A missing key: the object that lacks it.
    const auto cross = problem_at(problems, "/scene/load/at/cross");
    CHECK(cross.line == 6);
    CHECK(cross.column == 20);
}

TEST_CASE("escapes inside strings: an escaped quote does not end the string") {
    std::vector<Diagnostic> out;
    const auto parsed = parse_json_text(R"({"a": "x\"NaN[[[", "b": "\\"})", out);
    REQUIRE(parsed.has_value());
    CHECK((*parsed)["a"] == "x\"NaN[[[");
    CHECK((*parsed)["b"] == "\\");
    CHECK(out.empty());
}
