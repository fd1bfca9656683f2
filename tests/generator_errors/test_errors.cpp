// borg-gen given bad input.
//
// Each case feeds a behaviors.config, written inline as a raw string, to
// borg::gen::generate() and checks that it is refused: no header, no graph,
// and exactly the expected errors, each at its LINE:COL (columns count
// characters from 1; an error in a condition points at the character inside
// the TOML string) with a distinctive part of its message. The positive cases
// at the end give valid configs with the same tricky spellings, so that each
// rule is shown from both sides.
//
// A config starts on the line after R"~( : the helpers drop that first
// newline. with_schema() appends a [types] and [memory] schema after the
// text, so that the positions in the text are those of the raw string.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "generate.hpp"

namespace {

constexpr std::string_view file_name = "behaviors.config";

struct expected_error {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
    std::string_view message;  // a distinctive part of the message
};

struct reported_error {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
    std::string message;
    std::string source;  // the line printed under the message
    std::string caret;   // the caret line
};

std::string config_text(std::string_view raw) {
    if (!raw.empty() && raw.front() == '\n') raw.remove_prefix(1);
    return std::string(raw);
}

/// The schema the conditions of most cases refer to. It follows the case's
/// text, so it shifts no position.
std::string with_schema(std::string_view raw) {
    return config_text(raw) + R"~(
[types]
location = ["kitchen", "living room", "hallway"]
color    = ["red", "green", "blue"]

[memory]
"cup.holding"   = "bool"
"cup.visible"   = "bool"
emptytable      = "bool"
locations       = "location"
paint           = "color"
"robot.battery" = "float"
"robot.stalled" = "bool"
"objects.count" = "int"
"person.name"   = "string"
)~";
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::size_t begin = 0;
    while (begin <= text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(begin, end - begin);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        out.push_back(std::move(line));
        begin = end + 1;
    }
    return out;
}

std::uint32_t parse_number(const std::string& s, std::size_t& at) {
    std::uint32_t n = 0;
    while (at < s.size() && s[at] >= '0' && s[at] <= '9') n = n * 10 + static_cast<std::uint32_t>(s[at++] - '0');
    return n;
}

/// The errors of generate()'s text: `FILE:LINE:COL: error: MESSAGE`, the
/// source line, the caret line; or `FILE: error: MESSAGE` without a place.
std::vector<reported_error> parse_errors(const std::string& errors) {
    std::vector<reported_error> out;
    const std::vector<std::string> lines = lines_of(errors);
    const std::string prefix = std::string(file_name) + ":";
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& l = lines[i];
        if (l.rfind(prefix, 0) != 0) continue;
        reported_error e;
        std::size_t at = prefix.size();
        if (l.compare(at, 8, " error: ") == 0) {
            e.message = l.substr(at + 8);
            out.push_back(std::move(e));
            continue;
        }
        e.line = parse_number(l, at);
        if (at < l.size() && l[at] == ':') ++at;
        e.column = parse_number(l, at);
        if (l.compare(at, 9, ": error: ") != 0) continue;
        e.message = l.substr(at + 9);
        if (i + 2 < lines.size()) {
            e.source = lines[i + 1];
            e.caret = lines[i + 2];
            i += 2;
        }
        out.push_back(std::move(e));
    }
    return out;
}

std::size_t characters(std::string_view s) {
    std::size_t n = 0;
    for (char c : s)
        if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++n;
    return n;
}

/// generate() refuses `text` with exactly the errors `want`, in this order.
void expect_errors_in(const std::string& text, const std::vector<expected_error>& want,
                      const borg::gen::generate_options& options = {}) {
    const borg::gen::generate_result r = borg::gen::generate(std::string(file_name), text, options);
    INFO("config:\n", text);
    INFO("errors:\n", r.errors);
    CHECK_FALSE(r.ok());
    CHECK(r.header.empty());
    CHECK(r.dot.empty());
    CHECK(r.error_count == want.size());
    const std::vector<reported_error> got = parse_errors(r.errors);
    CHECK(got.size() == r.error_count);
    const std::vector<std::string> source = lines_of(text);
    for (std::size_t i = 0; i < want.size() && i < got.size(); ++i) {
        CAPTURE(i);
        CAPTURE(got[i].message);
        CHECK(got[i].line == want[i].line);
        CHECK(got[i].column == want[i].column);
        CHECK_MESSAGE(got[i].message.find(want[i].message) != std::string::npos,
                      "expected the message to contain: ", want[i].message);
        if (got[i].line == 0) continue;
        // The line as written, and a caret under the column.
        REQUIRE(got[i].line <= source.size());
        const std::string& line = source[got[i].line - 1];
        CHECK(got[i].source == line);
        CHECK(!got[i].caret.empty());
        if (got[i].caret.empty()) continue;
        CHECK(got[i].caret.back() == '^');
        const std::size_t before = got[i].caret.size() - 1;
        CHECK(before == std::min<std::size_t>(got[i].column - 1, characters(line)));
    }
}

void expect_errors(std::string_view raw, const std::vector<expected_error>& want) {
    expect_errors_in(config_text(raw), want);
}

/// generate() accepts `text`.
void expect_ok_in(const std::string& text) {
    const borg::gen::generate_result r = borg::gen::generate(std::string(file_name), text);
    INFO("config:\n", text);
    INFO("errors:\n", r.errors);
    CHECK(r.ok());
    CHECK(r.error_count == 0);
    CHECK(r.errors.empty());
    CHECK(!r.header.empty());
    CHECK(!r.dot.empty());
}

void expect_ok(std::string_view raw) { expect_ok_in(config_text(raw)); }

/// `condition` as the postcondition of a behavior with a parameter and a
/// child, with the schema.
std::string postcondition(std::string_view condition) {
    return with_schema(R"~(
[close_gripper]
postcondition = "m.isnow(cup.holding == true)"

[b]
params = { target = "location", speed = "float" }
postcondition = ")~" + std::string(condition) + R"~("

[b.implementations.b_1]
children = [ { name = "grab", behavior = "close_gripper" } ]
)~");
}

}  // namespace

// ============================================================ TOML syntax

TEST_SUITE("toml syntax") {
    TEST_CASE("an unterminated string is reported at the end of its line") {
        expect_errors(R"~(
[b]
postcondition = "m.isnow(cup.holding == true)
timeout = 5.0
)~",
                      {{2, 46, "unterminated string: the closing quote is missing"}});
    }

    TEST_CASE("an unterminated string at the end of the file") {
        expect_errors_in("[b]\npostcondition = \"True", {{2, 22, "unterminated string"}});
    }

    TEST_CASE("a table header without its ']'") {
        expect_errors(R"~(
[grab_object
postcondition = "True"
)~",
                      {{1, 13, "TOML syntax: Error while parsing table header"}});
    }

    TEST_CASE("a table header with one ']' too many") {
        expect_errors(R"~(
[b]]
postcondition = "True"
)~",
                      {{1, 4, "TOML syntax"}});
    }

    TEST_CASE("a duplicate key") {
        expect_errors(R"~(
[b]
postcondition = "True"
postcondition = "False"
)~",
                      {{3, 17, "cannot redefine existing string 'postcondition'"}});
    }

    TEST_CASE("a table defined twice") {
        expect_errors(R"~(
[b]
postcondition = "True"

[b]
timeout = 1.0
)~",
                      {{4, 1, "cannot redefine existing table 'b'"}});
    }

    TEST_CASE("a condition without quotes") {
        expect_errors(R"~(
[b]
postcondition = m.isnow(cup.holding == true)
)~",
                      {{2, 17, "a condition is a quoted string"}});
    }

    TEST_CASE("a Python True as a TOML value of a condition") {
        expect_errors(R"~(
[b]
postcondition = True
)~",
                      {{2, 17, "a condition is a quoted string"}});
    }

    TEST_CASE("a list of conditions without quotes") {
        expect_errors(R"~(
[b]
postcondition = "True"
exceptions = [m.isnow(robot.stalled)]
)~",
                      {{3, 15, "conditions are quoted strings"}});
    }

    TEST_CASE("a Python True as a TOML boolean") {
        expect_errors(R"~(
[b]
postcondition = "True"

[b.implementations.b_1]
children = [ { name = "x", behavior = "c", stop_on_exception = True } ]
)~",
                      {{5, 64, "TOML's booleans are true and false, in lower case"}});
    }

    TEST_CASE("an inline table over several lines") {
        expect_errors(R"~(
[b]
postcondition = "True"

[b.implementations.b_1]
children = [
  { name = "x",
    behavior = "c" },
]
)~",
                      {{6, 16, "must be written on one line"}});
    }

    TEST_CASE("'==' between a key and its value") {
        expect_errors(R"~(
[b]
postcondition == "True"
)~",
                      {{2, 16, "one '=' goes between a key and its value"}});
    }

    TEST_CASE("a TOML syntax error is the only error reported") {
        // The undeclared key on line 2 is not reported: nothing is read.
        expect_errors(R"~(
[b]
postcondition = "m.isnow(foo == true)"
timeout = 
)~",
                      {{3, 11, "TOML syntax"}});
    }
}

// ============================================================ condition syntax

TEST_SUITE("condition syntax") {
    TEST_CASE("the seed's '=' for '=='") {
        expect_errors(R"~(
[b]
postcondition = "self.alreadyGrabbed = F"
)~",
                      {{2, 38, "'=' is assignment, not a comparison; write '==' to compare"}});
    }

    TEST_CASE("'=' inside a memory query") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(cup.holding = true)"
)~"),
                      {{2, 38, "write '==' to compare"}});
    }

    TEST_CASE("an unclosed '('") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "(cup.holding and (emptytable)"
)~"),
                      {{2, 18, "'(' is never closed"}});
    }

    TEST_CASE("an unclosed '(' of m.isnow") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(cup.holding == true"
)~"),
                      {{2, 25, "'(' of m.isnow is never closed"}});
    }

    TEST_CASE("a ')' too many") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(cup.holding == true))"
)~"),
                      {{2, 46, "unexpected ')' after the end of the condition"}});
    }

    TEST_CASE("a trailing 'and'") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(cup.holding) and"
)~"),
                      {{2, 42, "the condition ends where a value was expected"}});
    }

    TEST_CASE("a trailing '+' and a trailing '=='") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "objects.count +"
[b]
postcondition = "cup.holding =="
)~"),
                      {{2, 33, "the condition ends where a value was expected"},
                       {4, 32, "the condition ends where a value was expected"}});
    }

    TEST_CASE("a leading operator") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "and cup.holding"
)~"),
                      {{2, 18, "expected a value before 'and'"}});
    }

    TEST_CASE("an empty condition and a blank one") {
        expect_errors(R"~(
[a]
postcondition = ""
[b]
postcondition = "   "
)~",
                      {{2, 18, "empty condition"}, {4, 18, "empty condition"}});
    }

    TEST_CASE("empty parentheses") {
        expect_errors(R"~(
[b]
postcondition = "True and ()"
)~",
                      {{2, 28, "empty parentheses"}});
    }

    TEST_CASE("a chained comparison") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "1 < objects.count < 3"
)~"),
                      {{2, 36, "comparisons cannot be chained"}});
    }

    TEST_CASE("an unknown character") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "cup.holding $ emptytable"
)~"),
                      {{2, 30, "unexpected character '$' in condition"}});
    }

    TEST_CASE("'&&', '||' and '!'") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "cup.holding && emptytable"
[b]
postcondition = "cup.holding || emptytable"
[c]
postcondition = "!cup.holding"
)~"),
                      {{2, 30, "'&' is not an operator here; write 'and'"},
                       {4, 30, "'|' is not an operator here; write 'or'"},
                       {6, 18, "'!' is not an operator here; write 'not'"}});
    }

    TEST_CASE("Python's 'is'") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "cup.holding is True"
)~"),
                      {{2, 30, "'is' is not an operator; write '=='"}});
    }

    TEST_CASE("an unterminated string literal") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(locations == 'kitchen)"
)~"),
                      {{2, 39, "unterminated string literal"}});
    }

    TEST_CASE("an unknown escape in a string literal") {
        // A TOML literal string keeps the backslash for the condition.
        expect_errors(with_schema(R"~(
[b]
postcondition = 'person.name == "a\q"'
)~"),
                      {{2, 35, "unknown escape '\\q' in string literal"}});
    }

    TEST_CASE("a malformed number") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "robot.battery > 1.2.3"
[b]
postcondition = "objects.count == 3x"
)~"),
                      {{2, 34, "malformed number '1.2.3'"}, {4, 35, "malformed number '3x'"}});
    }

    TEST_CASE("an integer literal out of range") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "objects.count == 99999999999999999999"
)~"),
                      {{2, 35, "integer literal 99999999999999999999 is out of range (64-bit)"}});
    }

    TEST_CASE("a float literal out of range") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "robot.battery < 1e999"
)~"),
                      {{2, 34, "float literal 1e999 is out of range"}});
    }

    TEST_CASE("a non-ASCII character and a typographic quote") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "cup.holding and émptytable"
[b]
postcondition = "m.isnow(locations == ‘kitchen’)"
)~"),
                      {{2, 34, "unexpected character 'é' in condition"},
                       {4, 39, "typographic quote '‘' in condition"}});
    }

    TEST_CASE("a name after '.' is missing") {
        expect_errors(R"~(
[b]
postcondition = "self."
)~",
                      {{2, 23, "expected a name after '.'"}});
    }

    TEST_CASE("m.isnow without parentheses, or with nothing inside") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "m.isnow"
[b]
postcondition = "m.wasever()"
)~"),
                      {{2, 25, "m.isnow needs a condition in parentheses"},
                       {4, 28, "m.wasever(...) needs a condition inside the parentheses"}});
    }

    TEST_CASE("a memory query that does not exist") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.now(cup.holding)"
)~"),
                      {{2, 18, "'m.now' is not a memory query; use m.isnow(...) or m.wasever(...)"}});
    }

    TEST_CASE("calls that are not a status") {
        expect_errors(postcondition("grab.finished(1) and grab.done()"),
                      {{6, 32, "'finished()' takes no arguments"}});
        expect_errors(postcondition("grab.done()"), {{6, 27, "'grab.done' cannot be called"}});
    }

    TEST_CASE("a condition nested too deeply") {
        // Refused at the 101st '(' (it was the 51st: '(' counted twice).
        const std::string parens = std::string(101, '(') + "True" + std::string(101, ')');
        expect_errors_in("[b]\npostcondition = \"" + parens + "\"\n",
                         {{2, 118, "condition is nested too deeply"}});
    }

    TEST_CASE("a chain of operators too long to check") {
        // A chain is as deep as it is long: 101 'and's are refused at the
        // right operand of the 101st, the 102nd "True" (column 18 + 101 * 9).
        // 20000 '+' overflowed the stack of the checker's recursion.
        std::string chain = "True";
        for (int i = 0; i != 101; ++i) chain += " and True";
        expect_errors_in("[b]\npostcondition = \"" + chain + "\"\n", {{2, 927, "condition is nested too deeply"}});
        std::string sum = "1";
        for (int i = 0; i != 20000; ++i) sum += " + 1";
        const auto r = borg::gen::generate("behaviors.config", "[b]\npostcondition = \"" + sum + " > 0\"\n");
        CHECK(r.error_count == 1);
        CHECK(r.errors.find("nested too deeply") != std::string::npos);
    }
}

// ============================================================ undeclared names

TEST_SUITE("undeclared names") {
    TEST_CASE("a memory key with a typo gets a suggestion") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(cup.holdng == true)"
)~"),
                      {{2, 26, "undeclared memory key 'cup.holdng'; did you mean 'cup.holding'?"}});
    }

    TEST_CASE("a memory key nothing like a declared one") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(foo == true)"
)~"),
                      {{2, 26, "undeclared memory key 'foo'; declare it in [memory]"}});
    }

    TEST_CASE("a parameter with a typo gets a suggestion") {
        expect_errors(postcondition("m.isnow(locations == self.tagret)"),
                      {{6, 39, "undeclared parameter 'self.tagret' of behavior 'b'; did you mean 'self.target'?"}});
    }

    TEST_CASE("a parameter of a behavior without parameters") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(locations == self.location)"
)~"),
                      {{2, 39, "behavior 'b' declares no parameters"}});
    }

    TEST_CASE("a parameter written without self") {
        expect_errors(postcondition("target == 'kitchen'"),
                      {{6, 18, "did you mean the parameter 'self.target'?"}});
    }

    TEST_CASE("a memory key written under self") {
        expect_errors(postcondition("self.cup.holding"), {{6, 18, "memory keys are not under 'self'; write 'cup.holding'"}});
    }

    TEST_CASE("a type with a typo in [memory], in params, in a declaration table") {
        expect_errors(R"~(
[types]
location = ["kitchen", "hallway"]

[memory]
"cup.holding" = "bol"
place         = { type = "locaton" }

[b]
params = { target = "locatoin" }
postcondition = "True"
)~",
                      {{5, 17, "unknown type 'bol'; did you mean 'bool'?"},
                       {6, 26, "unknown type 'locaton'; did you mean 'location'?"},
                       {9, 21, "unknown type 'locatoin'; did you mean 'location'?"}});
    }

    TEST_CASE("type names of other languages") {
        expect_errors(R"~(
[memory]
a = "integer"
b = "double"
c = "str"
d = "boolean"
)~",
                      {{2, 5, "did you mean 'int'?"},
                       {3, 5, "did you mean 'float'?"},
                       {4, 5, "did you mean 'string'?"},
                       {5, 5, "did you mean 'bool'?"}});
    }

    TEST_CASE("a child of an undeclared behavior gets a suggestion") {
        expect_errors(R"~(
[grab_object]
postcondition = "True"

[walk_and_grab]
postcondition = "grab.finished()"

[walk_and_grab.implementations.walk_and_grab_1]
children = [ { name = "grab", behavior = "grab_objet" } ]
)~",
                      {{8, 42, "child 'grab' uses undeclared behavior 'grab_objet'; did you mean 'grab_object'?"}});
    }

    TEST_CASE("an unknown key in a behavior gets a suggestion") {
        expect_errors(R"~(
[b]
postcondtion = "True"
)~",
                      {{1, 2, "behavior 'b' has no postcondition"},
                       {2, 1, "unknown key 'postcondtion' in behavior 'b'; did you mean 'postcondition'?"}});
    }

    TEST_CASE("other misspelt keys of a behavior and of a child") {
        expect_errors(R"~(
[b]
postcondition = "True"
exeption = "True"
timout = 3.0
implementation = ["b_1"]

[c]
postcondition = "True"
[c.implementations.c_1]
children = [ { name = "x", behavior = "b", precondtion = "True" } ]
)~",
                      {{3, 1, "unknown key 'exeption' in behavior 'b'; did you mean 'exception'?"},
                       {4, 1, "did you mean 'timeout'?"},
                       {5, 1, "did you mean 'implementations'?"},
                       {10, 44, "unknown key 'precondtion' in a child of implementation 'c_1'; did you mean 'precondition'?"}});
    }

    TEST_CASE("a child status naming a child the implementation lacks") {
        expect_errors(R"~(
[approach_object]
postcondition = "True"

[grab_object]
postcondition = "closegripper.finished()"

[grab_object.implementations.grab_object_1]
children = [ { name = "approach", behavior = "approach_object" } ]
)~",
                      {{5, 18, "the postcondition of behavior 'grab_object' names child 'closegripper', which "
                               "implementation 'grab_object_1' does not have (its children: approach)"}});
    }

    TEST_CASE("a child status naming a child one of two implementations lacks") {
        expect_errors(R"~(
[c]
postcondition = "True"

[b]
postcondition = "True"
exception = "grab.failed()"

[b.implementations.b_1]
children = [ { name = "grab", behavior = "c" } ]
[b.implementations.b_2]
children = [ { name = "take", behavior = "c" } ]
)~",
                      {{6, 14, "the exception of behavior 'b' names child 'grab', which implementation 'b_2' does not have"}});
    }

    TEST_CASE("a precondition naming a sibling that does not exist") {
        expect_errors(R"~(
[c]
postcondition = "True"

[b]
postcondition = "True"

[b.implementations.b_1]
children = [
  { name = "approach", behavior = "c" },
  { name = "close",    behavior = "c", precondition = "aproach.finished()" },
]
)~",
                      {{10, 56, "implementation 'b_1' has no child 'aproach'; did you mean 'approach'?"}});
    }

    TEST_CASE("an enumeration member without quotes") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "m.isnow(locations == kitchen)"
[b]
postcondition = "m.isnow(locations == location.living_room)"
)~"),
                      {{2, 39, "undeclared memory key 'kitchen'; 'kitchen' is a member of enumeration 'location': "
                               "write it in quotes, 'kitchen'"},
                       {4, 39, "'living room' is a member of enumeration 'location': write it in quotes, 'living room'"}});
    }

    TEST_CASE("an enumeration member in its C++ spelling") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(locations == 'living_room')"
)~"),
                      {{2, 39, "'living_room' is not a member of enumeration 'location' (kitchen, living room, hallway); "
                               "did you mean 'living room'?"}});
    }

    TEST_CASE("a precondition on a behavior") {
        expect_errors(R"~(
[b]
postcondition = "True"
precondition = "True"
)~",
                      {{3, 1, "unknown key 'precondition' in behavior 'b'; did you mean 'postcondition'? (a precondition "
                              "belongs to a child"}});
    }

    TEST_CASE("a misspelt reserved table") {
        expect_errors(R"~(
[memroy]
"cup.holding" = "bool"
)~",
                      {{1, 2, "did you mean the reserved table [memory]?"},
                       {2, 1, "unknown key 'cup.holding' in behavior 'memroy'"}});
    }
}

// ============================================================ types

TEST_SUITE("type mismatches") {
    TEST_CASE("bool compared with a string") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(cup.holding == 'kitchen')"
)~"),
                      {{2, 41, "type mismatch: '==' compares bool 'cup.holding' with the string 'kitchen'"}});
    }

    TEST_CASE("a string that is not a member of the enumeration") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "m.isnow(locations == 'garage')"
[b]
postcondition = "m.isnow(locations == 'kitchn')"
[c]
postcondition = "m.isnow('hallwy' != locations)"
)~"),
                      {{2, 39, "'garage' is not a member of enumeration 'location' (kitchen, living room, hallway)"},
                       {4, 39, "'kitchn' is not a member of enumeration 'location' (kitchen, living room, hallway); "
                               "did you mean 'kitchen'?"},
                       {6, 26, "did you mean 'hallway'?"}});
    }

    TEST_CASE("a parameter's enumeration checks its literal too") {
        expect_errors(postcondition("self.target == 'garage'"),
                      {{6, 33, "'garage' is not a member of enumeration 'location'"}});
    }

    TEST_CASE("'and' and 'or' on a number") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "m.isnow(objects.count and cup.holding)"
[b]
postcondition = "m.isnow(cup.holding or robot.battery)"
)~"),
                      {{2, 26, "'and' needs true or false on both sides, but int 'objects.count' is not"},
                       {4, 41, "'or' needs true or false on both sides, but float 'robot.battery' is not"}});
    }

    TEST_CASE("'<' on a bool and on a string") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "m.isnow(cup.holding < 1)"
[b]
postcondition = "m.isnow(person.name >= 'b')"
)~"),
                      {{2, 26, "'<' compares numbers only, but bool 'cup.holding' is not a number"},
                       {4, 26, "'>=' compares numbers only, but string 'person.name' is not a number"}});
    }

    TEST_CASE("arithmetic on a bool") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "m.isnow(cup.holding + 1 == 2)"
[b]
postcondition = "m.isnow(-cup.holding)"
)~"),
                      {{2, 26, "'+' needs numbers (int or float), but bool 'cup.holding' is not a number"},
                       {4, 27, "unary '-' needs a number, but bool 'cup.holding' is not"}});
    }

    TEST_CASE("'not' on an int") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(not objects.count)"
)~"),
                      {{2, 30, "'not' needs true or false, but int 'objects.count' is not"}});
    }

    TEST_CASE("conditions that are not bool") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "robot.battery + 1"
exception = "objects.count"

[b]
postcondition = "True"
[b.implementations.b_1]
children = [ { name = "x", behavior = "a", precondition = "person.name" } ]
)~"),
                      {{2, 18, "a postcondition must be true or false, but this condition is float"},
                       {3, 14, "an exception must be true or false, but this condition is int"},
                       {8, 60, "a precondition must be true or false, but this condition is string"}});
    }

    TEST_CASE("an enumeration compared with another enumeration") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(locations == paint)"
)~"),
                      {{2, 39, "type mismatch: '==' compares enumeration 'location' 'locations' with enumeration "
                               "'color' 'paint'"}});
    }

    TEST_CASE("int compared with bool") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(objects.count == cup.holding)"
)~"),
                      {{2, 43, "type mismatch: '==' compares int 'objects.count' with bool 'cup.holding'"}});
    }

    TEST_CASE("a memory query around a number") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(objects.count)"
)~"),
                      {{2, 26, "m.isnow(...) needs a condition that is true or false, but this is int"}});
    }

    TEST_CASE("capitalized TRUE is not a literal") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(cup.holding == TRUE)"
)~"),
                      {{2, 41, "undeclared memory key 'TRUE'; did you mean 'True'?"}});
    }
}

// ============================================================ memory queries

TEST_SUITE("memory queries") {
    TEST_CASE("m.isnow around something that reads no memory") {
        expect_errors(postcondition("m.isnow(True)"), {{6, 18, "m.isnow(...) reads no memory key"}});
        expect_errors(postcondition("m.isnow(self.target == 'kitchen')"),
                      {{6, 18, "m.isnow(...) reads no memory key: 'self.target == 'kitchen'' does not depend on memory"}});
        expect_errors(postcondition("m.wasever(1 < 2)"), {{6, 18, "m.wasever(...) reads no memory key"}});
    }

    TEST_CASE("a memory query inside another") {
        expect_errors(with_schema(R"~(
[b]
postcondition = "m.isnow(m.wasever(cup.holding))"
)~"),
                      {{2, 26, "m.wasever(...) cannot stand inside another memory query"}});
    }

    TEST_CASE("a child status inside a memory query") {
        expect_errors(postcondition("m.isnow(grab.finished())"),
                      {{6, 26, "a child's status cannot stand inside m.isnow(...)"}});
        expect_errors(postcondition("m.wasever(cup.holding and grab.failed())"),
                      {{6, 44, "a child's status cannot stand inside m.wasever(...)"}});
    }

    TEST_CASE("m and self alone") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "m"
[b]
postcondition = "self"
[c]
postcondition = "m.cup.holding"
)~"),
                      {{2, 18, "'m' is the memory; query it with m.isnow(...) or m.wasever(...)"},
                       {4, 18, "'self' alone is not a value"},
                       {6, 18, "'m.cup.holding' is not a memory query"}});
    }
}

// ============================================================ duplicates

TEST_SUITE("duplicates") {
    TEST_CASE("a duplicate member of an enumeration") {
        expect_errors(R"~(
[types]
location = ["kitchen", "hallway", "kitchen"]
)~",
                      {{2, 35, "duplicate member 'kitchen' in enumeration 'location'"}});
    }

    TEST_CASE("two members of an enumeration with the same C++ name") {
        expect_errors(R"~(
[types]
location = ["living room", "living_room"]
)~",
                      {{2, 28, "members 'living room' and 'living_room' of enumeration 'location' both become the C++ "
                               "name 'living_room'"}});
    }

    TEST_CASE("a duplicate implementation name") {
        expect_errors(R"~(
[b]
postcondition = "True"
implementations = ["b_fast", "b_slow", "b_fast"]
)~",
                      {{3, 40, "duplicate implementation 'b_fast' in behavior 'b'"}});
    }

    TEST_CASE("one implementation name in two behaviors is one error") {
        expect_errors(R"~(
[a]
postcondition = "True"
implementations = ["direct"]
[b]
postcondition = "True"
implementations = ["direct"]
)~",
                      {{6, 20, "the C++ name 'direct' of implementation 'direct' of behavior 'b' clashes with "
                               "implementation 'direct' of behavior 'a'"}});
    }

    TEST_CASE("a duplicate child name") {
        expect_errors(R"~(
[c]
postcondition = "True"
[b]
postcondition = "True"
[b.implementations.b_1]
children = [ { name = "x", behavior = "c" }, { name = "x", behavior = "c" } ]
)~",
                      {{6, 55, "duplicate child 'x' in implementation 'b_1'"}});
    }

    TEST_CASE("two memory keys with the same C++ name") {
        expect_errors(R"~(
[memory]
"cup.holding" = "bool"
cup_holding   = "bool"
)~",
                      {{3, 1, "memory keys 'cup.holding' and 'cup_holding' both become the C++ name 'cup_holding'"}});
    }

    TEST_CASE("one memory key declared twice, as a dotted name and in a table") {
        expect_errors(R"~(
[memory]
"cup.holding" = "bool"
cup = { holding = "bool" }
)~",
                      {{3, 9, "memory key 'cup.holding' is declared twice (first on line 2)"}});
    }

    TEST_CASE("a behavior named like an implementation of another") {
        expect_errors(R"~(
[a]
postcondition = "True"
implementations = ["b"]
[b]
postcondition = "True"
)~",
                      {{4, 2, "the C++ name 'b' of behavior 'b' clashes with implementation 'b' of behavior 'a'"}});
    }

    TEST_CASE("a behavior named like an enumeration") {
        expect_errors(R"~(
[types]
location = ["kitchen"]
[location]
postcondition = "True"
)~",
                      {{3, 2, "the C++ name 'location' of behavior 'location' clashes with enumeration 'location'"}});
    }
}

// ============================================================ reserved names

TEST_SUITE("reserved names") {
    TEST_CASE("[memory], [types] and [borg] holding a behavior's keys") {
        expect_errors(R"~(
[memory]
postcondition = "True"
)~",
                      {{2, 17, "'memory' is a reserved table (the memory schema); a behavior cannot be named 'memory'"}});
        expect_errors(R"~(
[types]
timeout = 3.0
)~",
                      {{2, 11, "'types' is a reserved table (the enumerations)"}});
        expect_errors(R"~(
[borg]
postcondition = "True"
)~",
                      {{2, 17, "'borg' is a reserved table (options of the generator)"}});
    }

    TEST_CASE("a behavior named like a C++ keyword") {
        expect_errors(R"~(
[class]
postcondition = "True"
[and]
postcondition = "True"
)~",
                      {{1, 2, "behavior name 'class' is a C++ keyword"}, {3, 2, "behavior name 'and' is a C++ keyword"}});
    }

    TEST_CASE("a behavior with a bad name is still known to its parents") {
        // Only the name is wrong: the child naming it is not "undeclared".
        expect_errors(R"~(
[goto]
postcondition = "True"
[b]
postcondition = "True"
[b.implementations.b_1]
children = [ { name = "x", behavior = "goto" } ]
)~",
                      {{1, 2, "behavior name 'goto' is a C++ keyword"}});
    }

    TEST_CASE("a behavior named like a word of the condition language") {
        expect_errors(R"~(
[self]
postcondition = "True"
)~",
                      {{1, 2, "behavior name 'self' is a word of the condition language"}});
    }

    TEST_CASE("behaviors named like generated names") {
        expect_errors(R"~(
[ab]
postcondition = "True"
[keys]
postcondition = "True"
[memory_schema]
postcondition = "True"
)~",
                      {{1, 2, "the C++ name 'ab' of behavior 'ab' clashes with the behavior catalog"},
                       {3, 2, "clashes with the namespace of memory key declarations"},
                       {5, 2, "clashes with the memory schema"}});
    }

    TEST_CASE("a behavior named like another's parameters") {
        expect_errors(R"~(
[b]
postcondition = "True"
[b_params]
postcondition = "True"
)~",
                      {{3, 2, "the C++ name 'b_params' of behavior 'b_params' clashes with the parameters of behavior 'b'"}});
    }

    TEST_CASE("names that are not C++ names") {
        expect_errors(R"~(
[grab-object]
postcondition = "True"
["grab object"]
postcondition = "True"
[__b]
postcondition = "True"
)~",
                      {{1, 2, "behavior name 'grab-object' is not a name"},
                       {3, 2, "behavior name 'grab object' is not a name"},
                       {5, 2, "reserved in C++"}});
    }

    TEST_CASE("parameters, children and implementations with bad names") {
        expect_errors(R"~(
[b]
params = { class = "int", self = "int" }
postcondition = "True"
[b.implementations.b_1]
children = [ { name = "new", behavior = "c" } ]
[c]
postcondition = "True"
implementations = ["fast-one"]
)~",
                      {{2, 12, "parameter name 'class' is a C++ keyword"},
                       {2, 27, "parameter name 'self' is a word of the condition language"},
                       {5, 23, "child name 'new' is a C++ keyword"},
                       {8, 20, "implementation name 'fast-one' is not a name"}});
    }

    TEST_CASE("memory keys that are words of the condition language or C++ keywords") {
        expect_errors(R"~(
[memory]
m        = "bool"
"self.x" = "bool"
"a.true" = "bool"
class    = "bool"
"1cup"   = "bool"
)~",
                      {{2, 1, "memory key 'm' uses 'm', a word of the condition language"},
                       {3, 1, "memory key 'self.x' uses 'self'"},
                       {4, 1, "memory key 'a.true' uses 'true'"},
                       {5, 1, "memory key 'class' becomes the C++ name 'class', which is a C++ keyword"},
                       {6, 1, "memory key '1cup' is not a dotted name"}});
    }

    TEST_CASE("a top-level value that is not a table") {
        expect_errors(R"~(
timeout = 3.0
)~",
                      {{1, 1, "top-level key 'timeout' is not a behavior"}});
    }

    TEST_CASE("an invalid namespace option") {
        borg::gen::generate_options options;
        options.namespace_name = "my::class";
        expect_errors_in("[b]\npostcondition = \"True\"\n", {{0, 0, "invalid --namespace 'my::class': 'class' is a C++ keyword"}},
                         options);
    }
}

// ============================================================ names of the generated header

TEST_SUITE("names the generated header relies on") {
    TEST_CASE("a name that would hide namespace std, boost or borg") {
        expect_errors(R"~(
[types]
borg = ["a"]
[memory]
std = "bool"
[std]
postcondition = "True"
[boost]
postcondition = "True"
[b]
params = { borg = "int" }
postcondition = "True"
implementations = ["boost"]
[c]
postcondition = "True"
[c.implementations.c_1]
children = [ { name = "std", behavior = "b" } ]
)~",
                      {{2, 1, "enumeration name 'borg' is the name of namespace borg, which it would hide in the generated header"},
                       {4, 1, "memory key 'std' becomes the C++ name 'std', which is the name of namespace std, which it would hide"},
                       {5, 2, "behavior name 'std' is the name of namespace std, which it would hide in the generated header"},
                       {7, 2, "behavior name 'boost' is the name of namespace boost"},
                       {10, 12, "parameter name 'borg' is the name of namespace borg"},
                       {12, 20, "implementation name 'boost' is the name of namespace boost"},
                       {16, 23, "child name 'std' is the name of namespace std"}});
    }

    TEST_CASE("an implementation named like a hook, or one edit from one") {
        // The class's own name is a member of it for C++ (the injected class
        // name): borg's hook check would take it for the hook or a misspelt one.
        expect_errors(R"~(
[a]
postcondition = "True"
implementations = ["on_start", "udpate", "onStop", "update_1", "updates_x"]
[b]
postcondition = "True"
implementations = ["Update", "on_stp"]
)~",
                      {{3, 20, "implementation name 'on_start' is, or is one edit from, the hook name 'on_start'"},
                       {3, 32, "implementation name 'udpate' is, or is one edit from, the hook name 'update'"},
                       {3, 42, "implementation name 'onStop' is, or is one edit from, the hook name 'on_stop'"},
                       {6, 20, "implementation name 'Update' is, or is one edit from, the hook name 'update'"},
                       {6, 30, "implementation name 'on_stp' is, or is one edit from, the hook name 'on_stop'"}});
    }

    TEST_CASE("a behavior named like a member of every behavior's struct") {
        expect_errors(R"~(
[name]
postcondition = "True"
[description]
postcondition = "True"
[reward]
postcondition = "True"
[implementations]
postcondition = "True"
[timeout]
postcondition = "True"
)~",
                      {{1, 2, "behavior name 'name' is a member of every behavior's struct (name, description, params_type, "
                              "memory_schema, self, postcondition, exceptions, timeout, selector, reward, retry_next, "
                              "implementations); a struct cannot have a member of its own name"},
                       {3, 2, "behavior name 'description' is a member of every behavior's struct"},
                       {5, 2, "behavior name 'reward' is a member of every behavior's struct"},
                       {7, 2, "behavior name 'implementations' is a member of every behavior's struct"},
                       {9, 2, "behavior name 'timeout' is a member of every behavior's struct"}});
    }

    TEST_CASE("a memory key named like a member of every key's struct") {
        expect_errors(R"~(
[memory]
type  = "int"
index = "int"
name  = "string"
"a.b" = "bool"
a_b_c = "bool"
freshness = "float"
)~",
                      {{2, 1, "memory key 'type' becomes the C++ name 'type', a member of every memory key's struct "
                              "(name, type, freshness, index); a struct cannot have a member of its own name"},
                       {3, 1, "memory key 'index' becomes the C++ name 'index', a member of every memory key's struct"},
                       {4, 1, "memory key 'name' becomes the C++ name 'name', a member of every memory key's struct"},
                       {7, 13, "'freshness' in [memory] is the default freshness of the keys, a number of seconds "
                               "(freshness = 5.0); a memory key cannot be named 'freshness'"}});
    }

    TEST_CASE("a parameter named like its own struct") {
        expect_errors(R"~(
[b]
params = { b_params = "int", c_params = "int" }
postcondition = "True"
)~",
                      {{2, 12, "parameter name 'b_params' is the name of the struct it is a member of, the parameters "
                               "of behavior 'b'; a struct cannot have a member of its own name"}});
    }

    TEST_CASE("names of the namespace: children, the namespace itself") {
        borg::gen::generate_options options;
        options.namespace_name = "robot::arm";
        expect_errors_in(config_text(R"~(
[children]
postcondition = "True"
[robot]
postcondition = "True"
[b]
postcondition = "True"
implementations = ["arm"]
[c]
postcondition = "True"
[types]
c_params = ["x"]
)~"),
                         {{1, 2, "the C++ name 'children' of behavior 'children' clashes with the namespace of the children as values"},
                          {3, 2, "the C++ name 'robot' of behavior 'robot' clashes with the generated namespace 'robot' (--namespace robot::arm)"},
                          {7, 20, "the C++ name 'arm' of implementation 'arm' of behavior 'b' clashes with the generated namespace 'arm'"},
                          {8, 2, "the C++ name 'c_params' of the parameters of behavior 'c' clashes with enumeration 'c_params'"}},
                         options);
    }

    TEST_CASE("macros of the standard library, the system headers, the compilers and borg") {
        expect_errors(R"~(
[INT64_MAX]
postcondition = "True"
[WEOF]
postcondition = "True"
[BORG_ENTRY]
postcondition = "True"
[UINT8_C]
postcondition = "True"
[errno]
postcondition = "True"
[EOF]
postcondition = "True"
[b]
params = { SIZE_MAX = "int", NAN = "float", BOOST_PP_X = "int" }
postcondition = "True"
implementations = ["math_errhandling", "linux", "st_mtime", "BORG_MINE"]
[types]
NULL = ["a"]
[memory]
"stdin" = "bool"
"unix.x" = "bool"
)~",
                      {{1, 2, "behavior name 'INT64_MAX' is a macro of the C and C++ standard library headers"},
                       {3, 2, "behavior name 'WEOF' is a macro of the C and C++ standard library headers"},
                       {5, 2, "behavior name 'BORG_ENTRY' is in the prefix BORG_, which borg's headers keep for their macros"},
                       {7, 2, "behavior name 'UINT8_C' is a macro of the C and C++ standard library headers"},
                       {9, 2, "behavior name 'errno' is a macro of the C and C++ standard library headers"},
                       {11, 2, "behavior name 'EOF' is a macro"},
                       {14, 12, "parameter name 'SIZE_MAX' is a macro"},
                       {14, 30, "parameter name 'NAN' is a macro"},
                       {14, 45, "parameter name 'BOOST_PP_X' is in the prefix BOOST_, which Boost's headers keep for their macros"},
                       {16, 20, "implementation name 'math_errhandling' is a macro of the C and C++ standard library headers"},
                       {16, 40, "implementation name 'linux' is a macro g++ and clang predefine with -std=gnu++20 and gnu++23 (CMake's default)"},
                       {16, 49, "implementation name 'st_mtime' is a macro of the system headers that borg's headers include"},
                       {16, 61, "implementation name 'BORG_MINE' is in the prefix BORG_"},
                       {18, 1, "enumeration name 'NULL' is a macro"},
                       {20, 1, "memory key 'stdin' becomes the C++ name 'stdin', which is a macro"}});
    }

    TEST_CASE("a keyword of the GNU modes") {
        expect_errors(R"~(
[typeof]
postcondition = "True"
)~",
                      {{1, 2, "behavior name 'typeof' is a C++ keyword"}});
    }

    TEST_CASE("enumeration members in a macro prefix, or made one C++ name") {
        expect_errors(R"~(
[types]
e = ["BORG_X", "BOOST_Y", "a b", "a  b", "__", "_"]
)~",
                      {{2, 6, "member 'BORG_X' of enumeration 'e' becomes the C++ name 'BORG_X', which is in the prefix BORG_"},
                       {2, 16, "member 'BOOST_Y' of enumeration 'e' becomes the C++ name 'BOOST_Y', which is in the prefix BOOST_"},
                       {2, 34, "members 'a b' and 'a  b' of enumeration 'e' both become the C++ name 'a_b'"},
                       {2, 48, "members '__' and '_' of enumeration 'e' both become the C++ name '_'"}});
    }

    TEST_CASE("members that are keywords or macros get a trailing '_', which may clash") {
        expect_errors(R"~(
[types]
e = ["NULL", "NULL_", "linux", "class"]
)~",
                      {{2, 14, "members 'NULL' and 'NULL_' of enumeration 'e' both become the C++ name 'NULL_'"}});
    }

    TEST_CASE("a key's options under a table of keys") {
        expect_errors(R"~(
[memory.robot]
type      = "int"
freshness = 0.5
[memory]
"cup.visible".type = "bool"
"cup.visible".freshness = 0.5
)~",
                      {{3, 13, "'robot.freshness' is read as a memory key: under [memory.robot] or a dotted key, each "
                               "name is a key; a key's options go in an inline table, robot = { type = \"...\", "
                               "freshness = ... }"},
                       {6, 27, "'cup.visible.freshness' is read as a memory key"}});
    }
}

// ============================================================ containment

TEST_SUITE("containment") {
    TEST_CASE("a behavior that contains itself") {
        expect_errors(R"~(
[b]
postcondition = "True"
[b.implementations.b_1]
children = [ { name = "again", behavior = "b" } ]
)~",
                      {{4, 43, "behavior 'b' contains itself: b -> b (through child 'again' of implementation 'b_1')"}});
    }

    TEST_CASE("a behavior that contains itself through another") {
        expect_errors(R"~(
[a]
postcondition = "True"
[a.implementations.a_1]
children = [ { name = "x", behavior = "b" } ]

[b]
postcondition = "True"
[b.implementations.b_1]
children = [ { name = "y", behavior = "a", precondition = "True" } ]
)~",
                      {{9, 39, "behavior 'a' contains itself: a -> b -> a (through child 'y' of implementation 'b_1')"}});
    }

    TEST_CASE("a cycle of three behaviors") {
        expect_errors(R"~(
[a]
postcondition = "True"
[a.implementations.a_1]
children = [ { name = "x", behavior = "b" } ]
[b]
postcondition = "True"
[b.implementations.b_1]
children = [ { name = "y", behavior = "c" } ]
[c]
postcondition = "True"
[c.implementations.c_1]
children = [ { name = "z", behavior = "a" } ]
)~",
                      {{12, 39, "behavior 'a' contains itself: a -> b -> c -> a"}});
    }
}

// ============================================================ the seed

TEST_CASE("the seed's example file: three undeclared names, no crash") {
    // tests/configs/seed.config as written.
    expect_errors(R"~(
[goto_location]
postcondition = "m.isnow(locations == self.location) "
description = "Some optional but recommended informative description."

[grab_object]
postcondition = "closegripper.finished() "
exception = "m.isnow(emptytable == true) "

[walk_and_grab]
postcondition = "walkToLocations.finished() "

[follow_me]
postcondition = "False"
)~",
                  {{2, 26, "undeclared memory key 'locations'"},
                   {2, 39, "undeclared parameter 'self.location' of behavior 'goto_location'"},
                   {7, 22, "undeclared memory key 'emptytable'"}});
}

// ============================================================ child parameters

namespace {

/// A behavior with parameters of every kind, and `children` of `p_1`.
std::string with_children(std::string_view children) {
    return with_schema(R"~(
[go_to]
params = { target = "location", speed = { type = "float", default = 1.0 }, label = { type = "string", capacity = 4, default = "" } }
postcondition = "m.isnow(locations == self.target)"

[p]
postcondition = "True"
[p.implementations.p_1]
children = [ )~" + std::string(children) + R"~( ]
)~");
}

}  // namespace

TEST_SUITE("child parameters") {
    TEST_CASE("an unknown parameter gets a suggestion") {
        expect_errors(with_children(R"~({ name = "g", behavior = "go_to", params = { target = "kitchen", sped = 2.0 } })~"),
                      {{8, 79, "behavior 'go_to' has no parameter 'sped'; did you mean 'speed'?"}});
    }

    TEST_CASE("a parameter of the wrong type") {
        expect_errors(with_children(R"~({ name = "g", behavior = "go_to", params = { target = "kitchen", speed = "fast" } })~"),
                      {{8, 87, "parameter 'speed' of child 'g' must be a float"}});
        expect_errors(with_children(R"~({ name = "g", behavior = "go_to", params = { target = 3 } })~"),
                      {{8, 68, "parameter 'target' of child 'g' must be a member of enumeration 'location'"}});
    }

    TEST_CASE("a required parameter is missing") {
        expect_errors(with_children(R"~({ name = "g", behavior = "go_to", params = { speed = 2.0 } })~"),
                      {{8, 23, "child 'g' (behavior 'go_to') needs parameter 'target', which has no default"}});
        expect_errors(with_children(R"~({ name = "g", behavior = "go_to" })~"),
                      {{8, 23, "needs parameter 'target'"}});
    }

    TEST_CASE("an enumeration value that is not a member") {
        expect_errors(with_children(R"~({ name = "g", behavior = "go_to", params = { target = "garage" } })~"),
                      {{8, 68, "'garage' is not a member of enumeration 'location'"}});
        expect_errors(with_children(R"~({ name = "g", behavior = "go_to", params = { target = "kitchn" } })~"),
                      {{8, 68, "'kitchn' is not a member of enumeration 'location'; did you mean 'kitchen'?"}});
    }

    TEST_CASE("a string too long for its capacity") {
        expect_errors(with_children(R"~({ name = "g", behavior = "go_to", params = { target = "kitchen", label = "abcde" } })~"),
                      {{8, 87, "parameter 'label' of child 'g' is 5 characters long, more than the string capacity of 4"}});
    }

    TEST_CASE("a capacity counts bytes, not characters") {
        expect_errors(with_children(R"~({ name = "g", behavior = "go_to", params = { target = "kitchen", label = "éééé" } })~"),
                      {{8, 87, "is 8 bytes long in UTF-8 (4 characters), more than the string capacity of 4 bytes"}});
    }

    TEST_CASE("a default of the wrong type") {
        expect_errors(R"~(
[types]
location = ["kitchen"]
[b]
params = { n = { type = "int", default = "3" }, at = { type = "location", default = "kitchn" } }
postcondition = "True"
)~",
                      {{4, 42, "the default of parameter 'n' must be an int"},
                       {4, 85, "'kitchn' is not a member of enumeration 'location'; did you mean 'kitchen'?"}});
    }
}

// ============================================================ bad values

TEST_SUITE("bad values") {
    TEST_CASE("a timeout that is not a positive number") {
        expect_errors(R"~(
[a]
postcondition = "True"
timeout = -1
[b]
postcondition = "True"
timeout = 0
[c]
postcondition = "True"
timeout = "5s"
[d]
postcondition = "True"
timeout = nan
)~",
                      {{3, 11, "timeout must be a positive number of seconds"},
                       {6, 11, "timeout must be a positive number of seconds"},
                       {9, 11, "timeout must be a positive number of seconds"},
                       {12, 11, "timeout must be a positive number of seconds"}});
    }

    TEST_CASE("an unknown selector") {
        expect_errors(R"~(
[a]
postcondition = "True"
selector = "ucb"
[b]
postcondition = "True"
selector = "random"
[c]
postcondition = "True"
selector = 3
)~",
                      {{3, 12, "unknown selector 'ucb'; did you mean 'ucb1'?"},
                       {6, 12, "unknown selector 'random' (the selectors are interval_estimation, ucb1, thompson, "
                               "epsilon_greedy, round_robin, fixed)"},
                       {9, 12, "unknown selector (the selectors are"}});
    }

    TEST_CASE("a postcondition that is not a string") {
        expect_errors(R"~(
[a]
postcondition = true
[b]
postcondition = ["True"]
)~",
                      {{2, 17, "postcondition must be a string holding a condition"},
                       {4, 17, "postcondition must be a string holding a condition"}});
    }

    TEST_CASE("exceptions that are not a list of strings") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "True"
exceptions = "m.isnow(robot.stalled)"
[b]
postcondition = "True"
exceptions = ["m.isnow(robot.stalled)", 3]
[c]
postcondition = "True"
exception = "m.isnow(robot.stalled)"
exceptions = ["m.isnow(cup.holding)"]
)~"),
                      {{3, 14, "exceptions must be a list of conditions"},
                       {6, 41, "each exception must be a string holding a condition"},
                       {10, 14, "behavior 'c' has both 'exception' and 'exceptions'"}});
    }

    TEST_CASE("a freshness that is not positive") {
        expect_errors(R"~(
[memory]
freshness = 0
a = { type = "bool", freshness = -0.5 }
b = { type = "bool", freshness = "1s" }
)~",
                      {{2, 13, "freshness must be a positive number of seconds"},
                       {3, 34, "freshness must be a positive number of seconds"},
                       {4, 34, "freshness must be a positive number of seconds"}});
    }

    TEST_CASE("a misspelt option of a memory declaration") {
        // Still a declaration, not a table of the keys x.type and x.fresh.
        expect_errors(R"~(
[memory]
x = { type = "bool", fresh = 1 }
)~",
                      {{2, 22, "unknown key 'fresh' in memory key 'x'"}});
    }

    TEST_CASE("a memory key without a type") {
        expect_errors(R"~(
[memory]
x = {}
y = true
)~",
                      {{2, 1, "memory key 'x' has no type"}, {3, 5, "expected a type name such as \"bool\""}});
    }

    TEST_CASE("bad capacities, rewards, retries, implementations") {
        expect_errors(R"~(
[borg]
string_capacity = 0
[memory]
x = { type = "int", capacity = 3 }
[a]
postcondition = "True"
reward = "speed"
retry_next = -1
[b]
postcondition = "True"
implementations = []
)~",
                      {{2, 19, "string_capacity must be an integer from 1 to 4096"},
                       {4, 32, "'capacity' applies to strings only"},
                       {7, 10, "reward must be \"success\" or \"success_per_second\""},
                       {8, 14, "retry_next must be an integer from 0 to 1000"},
                       {11, 19, "behavior 'b' lists no implementations"}});
    }

    TEST_CASE("values of the wrong shape") {
        expect_errors(R"~(
[borg]
strin_capacity = 8
[c]
postcondition = "True"
[b]
postcondition = "True"
implementations = "b_1"
description = 3
exception = ["True"]
[d]
postcondition = "True"
[d.implementations.d_1]
children = [ { name = "x", behavior = "c", params = "cup" } ]
)~",
                      {{2, 1, "unknown key 'strin_capacity' in [borg] (the options are: string_capacity); did you mean "
                              "'string_capacity'?"},
                       {7, 19, "implementations must be a list of names"},
                       {8, 15, "description must be a string"},
                       {9, 13, "exception must be one condition; write a list as exceptions = ["},
                       {13, 53, "params of a child must be a table"}});
    }

    TEST_CASE("bad enumerations") {
        expect_errors(R"~(
[types]
e = []
f = [1]
g = "a"
h = [""]
int = ["a"]
)~",
                      {{2, 5, "enumeration 'e' has no members"},
                       {3, 6, "members of enumeration 'f' must be strings"},
                       {4, 5, "enumeration 'g' must be a list of member names"},
                       {5, 6, "empty member name in enumeration 'h'"},
                       {6, 1, "enumeration name 'int' is a C++ keyword"}});
    }

    TEST_CASE("bad children") {
        expect_errors(R"~(
[c]
postcondition = "True"
[a]
postcondition = "True"
[a.implementations.a_1]
children = { name = "x", behavior = "c" }
[b]
postcondition = "True"
[b.implementations.b_1]
children = [ "c", { behavior = "c" }, { name = "y" }, { name = "z", behavior = "c", stop_on_exception = "yes" } ]
)~",
                      {{6, 12, "children must be a list of tables"},
                       {10, 14, "each child must be a table"},
                       {10, 19, "a child needs a name"},
                       {10, 48, "child 'y' needs a behavior"},
                       {10, 105, "stop_on_exception must be true or false"}});
    }
}

// ============================================================ many errors

TEST_SUITE("many errors") {
    TEST_CASE("all errors are reported, sorted by position") {
        // Found in another order: the loader (timeout, selector) before the
        // checker (conditions, children).
        const std::string text = with_schema(R"~(
[b]
postcondition = "m.isnow(foo) and m.isnow(bar)"
timeout = -3
selector = "ucb"
[b.implementations.b_1]
children = [ { name = "x", behavior = "nothing" } ]
)~");
        expect_errors_in(text, {{2, 26, "undeclared memory key 'foo'"},
                                {2, 43, "undeclared memory key 'bar'"},
                                {3, 11, "timeout must be a positive number"},
                                {4, 12, "unknown selector 'ucb'"},
                                {6, 39, "child 'x' uses undeclared behavior 'nothing'"}});
    }

    TEST_CASE("one error is counted once") {
        const auto r = borg::gen::generate("behaviors.config", "[b]\npostcondition = \"m.isnow(foo)\"\n");
        CHECK(r.error_count == 1);
        CHECK(r.errors.find("error:") == r.errors.rfind("error:"));
        CHECK(r.errors.rfind("behaviors.config:2:26: error: undeclared memory key 'foo'", 0) == 0);
        CHECK(r.header.empty());
        CHECK(r.dot.empty());
    }
}

// ============================================================ how a condition is written in TOML

TEST_SUITE("positions in TOML strings") {
    TEST_CASE("a literal string '...'") {
        expect_errors(with_schema(R"~(
[b]
postcondition = 'm.isnow(cup.holdin == true)'
)~"),
                      {{2, 26, "did you mean 'cup.holding'?"}});
    }

    TEST_CASE("a multi-line basic string") {
        expect_errors(with_schema(R"~(
[b]
postcondition = """
  m.isnow(cup.holding) and
  m.isnow(foo)"""
)~"),
                      {{4, 11, "undeclared memory key 'foo'"}});
    }

    TEST_CASE("a multi-line literal string") {
        expect_errors(with_schema(R"~(
[b]
postcondition = '''m.isnow(cup.holding) and
    m.isnow(foo)'''
)~"),
                      {{3, 13, "undeclared memory key 'foo'"}});
    }

    TEST_CASE("a line-ending backslash in a multi-line string") {
        expect_errors(with_schema(R"~(
[b]
postcondition = """m.isnow(cup.holding) and \
      m.isnow(foo)"""
)~"),
                      {{3, 15, "undeclared memory key 'foo'"}});
    }

    TEST_CASE("escapes before the error count as written") {
        expect_errors(with_schema(R"~(
[a]
postcondition = "person.name == \"ab\" and foo"
[b]
postcondition = "person.name == \u0027ab\u0027 and foo"
[c]
postcondition = "person.name == \"\U0001F600\" and foo"
)~"),
                      {{2, 44, "undeclared memory key 'foo'"},
                       {4, 52, "undeclared memory key 'foo'"},
                       {6, 52, "undeclared memory key 'foo'"}});
    }

    TEST_CASE("children as an array of tables, behaviors as dotted keys and inline tables") {
        expect_errors(with_schema(R"~(
d.postcondition = "m.isnow(fo)"
e = { postcondition = "m.isnow(ba)" }

[c]
postcondition = "True"
[b]
postcondition = "True"
[[b.implementations.b_1.children]]
name         = "x"
behavior     = "c"
precondition = "m.isnow(cup.holdin)"
)~"),
                      {{1, 28, "undeclared memory key 'fo'"},
                       {2, 32, "undeclared memory key 'ba'"},
                       {11, 25, "undeclared memory key 'cup.holdin'; did you mean 'cup.holding'?"}});
    }

    TEST_CASE("a tab is one column") {
        expect_errors_in(with_schema("[b]\npostcondition\t=\t\"cup.holding\tand\tfoo\"\n"),
                         {{2, 34, "undeclared memory key 'foo'"}});
    }

    TEST_CASE("UTF-8 before the error counts characters") {
        expect_errors(with_schema(R"~(
[b]
description = "Prend la tasse à café ☕"
postcondition = "person.name == 'café' and fo"
)~"),
                      {{3, 44, "undeclared memory key 'fo'"}});
    }

    TEST_CASE("CRLF line endings") {
        expect_errors_in("[memory]\r\n\"cup.holding\" = \"bool\"\r\n\r\n[b]\r\npostcondition = \"cup.holding and foo\"\r\n",
                         {{5, 34, "undeclared memory key 'foo'"}});
        expect_errors_in("[memory]\r\n\"cup.holding\" = \"bool\"\r\n[b]\r\npostcondition = \"\"\"cup.holding and\r\n  foo\"\"\"\r\n",
                         {{5, 3, "undeclared memory key 'foo'"}});
        expect_errors_in("[b]\r\npostcondition = \"True\r\ntimeout = 1\r\n", {{2, 22, "unterminated string"}});
    }

    TEST_CASE("a byte order mark does not shift the first line") {
        expect_errors_in("\xEF\xBB\xBF[b]\npostcondition = \"foo\"\n", {{2, 18, "undeclared memory key 'foo'"}});
    }

    TEST_CASE("an error in a child's precondition") {
        expect_errors(with_children(R"~({ name = "g", behavior = "go_to", params = { target = "kitchen" }, precondition = "m.isnow(cup.visibel)" })~"),
                      {{8, 105, "undeclared memory key 'cup.visibel'; did you mean 'cup.visible'?"}});
    }
}

// ============================================================ valid configs

TEST_SUITE("accepted") {
    TEST_CASE("the architecture's example file") {
        expect_ok(R"~(
[types]
location = ["kitchen", "living room", "hallway"]

[memory]
freshness = 5.0
"cup.holding"     = "bool"
"cup.visible"     = { type = "bool", freshness = 0.5 }
emptytable        = "bool"
locations         = "location"
"robot.battery"   = "float"
"robot.stalled"   = { type = "bool", freshness = 0.3 }

[goto_location]
params          = { location = "location" }
postcondition   = "m.isnow(locations == self.location)"
exception       = "m.isnow(robot.stalled == true)"
timeout         = 60.0
implementations = ["goto_location_direct", "goto_location_waypoints"]

[grab_object]
params          = { object = "string" }
postcondition   = "closegripper.finished()"
exception       = "m.isnow(emptytable == true)"

[grab_object.implementations.grab_object_1]
children = [
  { name = "approach",     behavior = "approach_object", params = { object = "cup" }, precondition = "m.isnow(cup.visible == true)" },
  { name = "closegripper", behavior = "close_gripper",   precondition = "approach.finished()" },
]

[approach_object]
params        = { object = "string" }
postcondition = "m.isnow(cup.visible == true) and m.wasever(cup.holding == false)"

[close_gripper]
postcondition = "m.isnow(cup.holding == true)"

[walk_and_grab]
postcondition = "walk_to_kitchen.finished()"
exceptions    = ["m.isnow(robot.battery < 11.0)"]

[walk_and_grab.implementations.walk_and_grab_1]
children = [
  { name = "grab",            behavior = "grab_object",   params = { object = "cup" },        precondition = "m.isnow(cup.visible == true)", stop_on_exception = true },
  { name = "walk_to_kitchen", behavior = "goto_location", params = { location = "kitchen" }, precondition = "self.grab.is_finished()" },
]

[follow_me]
postcondition = "False"
)~");
    }

    TEST_CASE("an empty file and a file of comments") {
        expect_ok_in("");
        expect_ok("\n# no behaviors yet\n\n   # indented comment\n");
    }

    TEST_CASE("True, False, true, false") {
        for (const char* c : {"True", "False", "true", "false", "m.isnow(cup.holding == True)",
                              "m.isnow(cup.holding != False) or not True"})
            expect_ok_in(postcondition(c));
    }

    TEST_CASE("the spellings of a child's status") {
        for (const char* c : {"grab.finished()", "grab.is_finished()", "self.grab.finished()",
                              "self.grab.is_finished()", "grab.finished", "self.grab.is_failed",
                              "grab.failed() or grab.running()", "grab.finished() == True",
                              "m.isnow(cup.holding) and grab.finished()"})
            expect_ok_in(postcondition(c));
    }

    TEST_CASE("comparisons and arithmetic") {
        for (const char* c : {"m.isnow(locations == self.target)", "m.isnow('kitchen' == locations)",
                              "m.isnow(locations != \\\"living room\\\")", "m.isnow(robot.battery * 2 >= self.speed - 1)",
                              "m.isnow(objects.count == 3) and m.wasever(objects.count > -2)",
                              "m.isnow(robot.battery < 1.5e1)", "m.isnow(person.name == 'cup')",
                              "m.isnow(not (cup.holding and emptytable))", "objects.count + 1 > 2"})
            expect_ok_in(postcondition(c));
    }

    TEST_CASE("100 operators in a chain are accepted") {
        std::string chain = "True";
        for (int i = 0; i != 100; ++i) chain += " and True";
        expect_ok_in("[b]\npostcondition = \"" + chain + "\"\n");
    }

    TEST_CASE("98 nested parentheses are accepted") {
        expect_ok_in("[b]\npostcondition = \"" + std::string(98, '(') + "True" + std::string(98, ')') + "\"\n");
    }

    TEST_CASE("spaces inside names and calls") {
        for (const char* c : {"m.isnow (cup.holding)", "m . isnow( cup . holding )", "grab . finished ( )",
                              "  m.isnow(cup.holding)  "})
            expect_ok_in(postcondition(c));
    }

    TEST_CASE("TOML literal, multi-line and escaped strings") {
        expect_ok(with_schema(R"~(
[a]
postcondition = 'm.isnow(locations == "living room")'
[b]
postcondition = """
  m.isnow(cup.holding) and
  m.isnow(person.name == "x")"""
[c]
postcondition = '''m.isnow(locations == 'hallway')'''
[d]
postcondition = "m.isnow(person.name == \"a\\\"b\") and m.isnow(person.name == \u0027caf\u00e9\u0027)"
[e]
postcondition = """m.isnow(cup.holding) and \
                   m.isnow(emptytable)"""
)~"));
    }

    TEST_CASE("tabs, UTF-8 and CRLF") {
        expect_ok_in(with_schema("[b]\ndescription\t=\t\"à la café ☕\"\npostcondition\t=\t\"cup.holding\tand\temptytable\"\n"));
        expect_ok_in("[memory]\r\n\"cup.holding\" = \"bool\"\r\n\r\n[b]\r\npostcondition = \"m.isnow(cup.holding)\"\r\n"
                     "exception = \"\"\"m.isnow(\r\n  cup.holding == false)\"\"\"\r\n");
        expect_ok_in("\xEF\xBB\xBF[b]\npostcondition = \"True\"\n");
    }

    TEST_CASE("memory keys as nested tables and declaration tables") {
        expect_ok(R"~(
[memory]
cup = { holding = "bool", visible = { type = "bool", freshness = 0.5 } }
[memory.robot]
battery = "float"
name    = { type = "string", capacity = 8, description = "its name" }

[b]
postcondition = "m.isnow(cup.holding and cup.visible) and robot.battery > 11 and robot.name == 'r2'"
)~");
    }

    TEST_CASE("child parameters with defaults, an int for a float, UTF-8 within capacity") {
        expect_ok(with_children(R"~({ name = "g", behavior = "go_to", params = { target = "living room", speed = 2, label = "éé" } })~"));
        expect_ok(with_children(R"~({ name = "g", behavior = "go_to", params = { target = "hallway" } })~"));
    }

    TEST_CASE("reserved words inside longer names") {
        expect_ok(R"~(
[memory]
"a.class" = "bool"
selfish   = "bool"
mode      = "bool"
[classify]
postcondition = "m.isnow(a.class and selfish and mode)"
[keys_of_b]
postcondition = "True"
)~");
    }

    TEST_CASE("params as a table, an integer timeout, every key of a behavior") {
        expect_ok(with_schema(R"~(
[go_to]
description = "Drive somewhere."
postcondition = "m.isnow(locations == self.target)"
exceptions = ["m.isnow(robot.stalled)", "m.isnow(robot.battery < self.minimum)"]
timeout = 60
selector = "ucb1"
reward = "success_per_second"
retry_next = 2
implementations = ["go_to_direct", "go_to_waypoints"]

[go_to.params]
target  = "location"
minimum = { type = "float", default = 11.0, description = "volts" }
)~"));
    }

    TEST_CASE("children as an array of tables") {
        expect_ok(with_schema(R"~(
[c]
postcondition = "True"
[b]
postcondition = "x.finished() and y.finished()"
[[b.implementations.b_1.children]]
name         = "x"
behavior     = "c"
precondition = "m.isnow(cup.holding)"
[[b.implementations.b_1.children]]
name              = "y"
behavior          = "c"
precondition      = "x.finished()"
stop_on_exception = true
)~"));
    }

    TEST_CASE("every selector") {
        for (const char* s : {"interval_estimation", "ucb1", "thompson", "epsilon_greedy", "round_robin", "fixed"})
            expect_ok_in(std::string("[b]\npostcondition = \"True\"\nselector = \"") + s + "\"\ntimeout = 0.5\n");
    }

    TEST_CASE("memory keys named like the keys of a behavior, and bare dotted keys") {
        expect_ok(R"~(
[memory]
timeout         = "float"
params          = "bool"
postcondition   = "bool"
exception       = "bool"
exceptions      = "int"
implementations = "bool"
robot.type      = "int"
robot.name      = { type = "string", capacity = 8 }
[types]
timeout = ["short", "long"]
[b]
postcondition = "m.isnow(timeout > 1.0 and params and postcondition and exception and exceptions > 1 and implementations)"
exception     = "m.isnow(robot.type == 3 and robot.name == 'r2')"
)~");
    }

    TEST_CASE("names next to the generated ones, macros and keywords") {
        expect_ok(R"~(
[types]
color = ["NULL", "linux", "class", "EOF", "std", "typeof"]
[memory]
type_ = "bool"
std_  = "bool"
keys  = "bool"
[linux_x]
params = { name = "int", type = "int", index = "color", timeout = "float", std_ = "bool" }
postcondition = "m.isnow(type_ and std_ and keys) and self.index == 'NULL'"
implementations = ["EOF_", "errno_1", "unix_1"]
[name_]
postcondition = "True"
[main]
postcondition = "True"
[main.implementations.main_1]
children = [ { name = "type", behavior = "name_" }, { name = "index", behavior = "name_", precondition = "type.finished()" } ]
)~");
    }

    TEST_CASE("enumeration members become C++ names that are never reserved") {
        const std::string text = config_text(R"~(
[types]
e = ["__x", "_Upper", "a__b", "x__", "-Up", "über", "naïve", "say \"hi\"", "north - east", "日本", "1st", "NULL", "class", "linux"]
)~");
        const borg::gen::generate_result r = borg::gen::generate(std::string(file_name), text);
        INFO("errors:\n", r.errors);
        REQUIRE(r.ok());
        CHECK(r.header.find("enum class e : std::uint8_t { _x, Upper, a_b, x_, Up, _ber, na_ve, say_hi_, north_east, _, _1st, "
                            "NULL_, class_, linux_ };") != std::string::npos);
    }

    TEST_CASE("a description with every awkward character stays in its comment") {
        const std::string text = config_text(R"~(
[b]
description = "one\ntwo ends in a backslash \\\nthree\rfour \u0000 ??/ ??= \u202E\t\u0007 caf\u00e9\r\n\\"
postcondition = "True"
[b.implementations.b_1]
description = "x\\"
children = [ { name = "grab", behavior = "c" } ]
[c]
postcondition = "True"
)~");
        const borg::gen::generate_result r = borg::gen::generate(std::string(file_name), text);
        INFO("errors:\n", r.errors);
        REQUIRE(r.ok());
        INFO("header:\n", r.header);
        CHECK(r.header.find("/// one\n/// \"two ends in a backslash \\\"\n/// three\n/// four   ?\\?/ ?\\?= <U+202E>   caf\xC3\xA9\n"
                            "/// \"\\\"\nstruct b {\n") != std::string::npos);
        // The text itself is kept whole, with its NUL.
        CHECK(r.header.find("description = std::string_view{\"one\\ntwo ends in a backslash \\\\\\nthree\\rfour \\000 "
                            "\\?\\?/ \\?\\?= \\342\\200\\256\\t\\007 caf\xC3\xA9\\r\\n\\\\\", 65};") != std::string::npos);
        // No line but a comment holds a character a compiler would take badly.
        for (const std::string& line : lines_of(r.header)) {
            CAPTURE(line);
            CHECK(line.find('\r') == std::string::npos);
            CHECK(line.find('\0') == std::string::npos);
            CHECK(line.find("\xE2\x80\xAE") == std::string::npos);
            if (!line.empty()) CHECK(line.back() != '\\');
        }
        // The children as values.
        CHECK(r.header.find("namespace children {\n\nnamespace b_1 {\ninline constexpr borg::expr::child_ref<\"grab\"> grab{};\n"
                            "}  // namespace b_1\n\n}  // namespace children\n") != std::string::npos);
    }

    TEST_CASE("a diamond is not a cycle") {
        expect_ok(R"~(
[leaf]
postcondition = "True"
[left]
postcondition = "True"
[left.implementations.left_1]
children = [ { name = "x", behavior = "leaf" } ]
[right]
postcondition = "True"
[right.implementations.right_1]
children = [ { name = "x", behavior = "leaf" } ]
[top]
postcondition = "l.finished() and r.finished()"
[top.implementations.top_1]
children = [ { name = "l", behavior = "left" }, { name = "r", behavior = "right", precondition = "l.finished()" } ]
)~");
    }
}

// ============================================================ how many errors are printed

TEST_SUITE("error limit") {
    /// `n` behaviors, each with a postcondition that reads an undeclared key
    /// (one error each, on lines 2, 5, 8, ...).
    std::string config_with_errors(int n) {
        std::string text;
        for (int i = 0; i != n; ++i)
            text += "[b" + std::to_string(i) + "]\npostcondition = \"m.isnow(nosuch.key == true)\"\n\n";
        return with_schema(text);
    }

    TEST_CASE("past max_errors the errors are counted, not printed, and a note says how many") {
        const borg::gen::generate_result r = borg::gen::generate(std::string(file_name), config_with_errors(25));
        INFO("errors:\n", r.errors);
        CHECK_FALSE(r.ok());
        CHECK(r.header.empty());
        CHECK(r.error_count == 25);
        const std::vector<reported_error> got = parse_errors(r.errors);
        REQUIRE(got.size() == 20);  // the default limit
        for (std::size_t i = 0; i != got.size(); ++i) {
            CAPTURE(i);
            CHECK(got[i].line == 2 + 3 * i);  // the first ones, in file order
            CHECK(got[i].message.find("undeclared memory key 'nosuch.key'") != std::string::npos);
        }
        CHECK(r.errors.find("borg-gen: 5 more errors not shown (--max-errors 0 shows every error)\n") !=
              std::string::npos);
    }

    /// generate() on config_with_errors(errors), printing at most max_errors.
    borg::gen::generate_result generate_limited(int errors, std::size_t max_errors) {
        borg::gen::generate_options options;
        options.max_errors = max_errors;
        return borg::gen::generate(std::string(file_name), config_with_errors(errors), options);
    }

    TEST_CASE("one error past the limit is named in the singular") {
        const borg::gen::generate_result r = generate_limited(4, 3);
        CHECK(r.error_count == 4);
        CHECK(parse_errors(r.errors).size() == 3);
        CHECK(r.errors.find("borg-gen: 1 more error not shown") != std::string::npos);
    }

    TEST_CASE("max_errors 0 prints every error; at the limit there is no note") {
        struct limit_case {
            int errors;
            std::size_t max_errors;
        };
        for (const limit_case c : {limit_case{25, 0}, limit_case{3, 3}}) {
            CAPTURE(c.errors);
            CAPTURE(c.max_errors);
            const borg::gen::generate_result r = generate_limited(c.errors, c.max_errors);
            CHECK(r.error_count == static_cast<std::size_t>(c.errors));
            CHECK(parse_errors(r.errors).size() == static_cast<std::size_t>(c.errors));  // all printed
            CHECK(r.errors.find("not shown") == std::string::npos);
        }
    }
}

// ============================================================ array memory keys

namespace {

/// `condition` as the postcondition (line 8, its first character in column
/// 18) of a behavior with an int and a float parameter, over an array key.
std::string array_postcondition(std::string_view condition) {
    return config_text(R"~(
[memory]
"robot.sonar" = "float[16]"
which = "int"
held = "bool"

[b]
params = { side = "int", speed = "float" }
postcondition = ")~") + std::string(condition) + "\"\n";
}

/// A memory key `x` of type `type` (line 2, the type's first character in column 6).
std::string array_type(std::string_view type) {
    return config_text(R"~(
[memory]
x = ")~") + std::string(type) + "\"\n\n[b]\npostcondition = \"True\"\n";
}

}  // namespace

TEST_SUITE("array memory keys") {
    TEST_CASE("a length that is not 1 to 256 is refused at the length") {
        expect_errors_in(array_type("float[0]"), {{2, 12, "the length of array type 'float[0]' must be from 1 to 256, not 0"}});
        expect_errors_in(array_type("float[-3]"), {{2, 12, "must be from 1 to 256, not -3"}});
        expect_errors_in(array_type("int[257]"), {{2, 10, "must be from 1 to 256, not 257"}});
        expect_errors_in(array_type("float[100000]"), {{2, 12, "must be from 1 to 256, not 100000"}});
        expect_errors_in(array_type("float[x]"), {{2, 12, "must be an integer from 1 to 256, not 'x'"}});
        expect_errors_in(array_type("float[1.5]"), {{2, 12, "must be an integer from 1 to 256, not '1.5'"}});
        expect_errors_in(array_type("float[]"), {{2, 12, "array type 'float[]' has no length"}});
    }
    TEST_CASE("arrays of arrays, unclosed brackets, strings and unknown element types") {
        expect_errors_in(array_type("float[2][3]"), {{2, 14, "arrays of arrays are not supported"}});
        expect_errors_in(array_type("float[2]x"), {{2, 14, "unexpected 'x' after array type 'float[2]'"}});
        expect_errors_in(array_type("int[4"), {{2, 9, "'[' of array type 'int[4' is never closed"}});
        expect_errors_in(array_type("float]"), {{2, 11, "']' without '[' in type 'float]'"}});
        expect_errors_in(array_type("[3]"), {{2, 6, "names no element type"}});
        expect_errors_in(array_type("string[3]"), {{2, 6, "arrays of strings are not supported"}});
        expect_errors_in(array_type("flot[3]"), {{2, 6, "unknown type 'flot'; did you mean 'float'?"}});
        // In a declaration table, the position is the type's, inside its string.
        expect_errors(R"~(
[memory]
x = { type = "bool[0]", freshness = 1.0 }

[b]
postcondition = "True"
)~",
                      {{2, 20, "must be from 1 to 256, not 0"}});
    }
    TEST_CASE("a parameter cannot be an array") {
        expect_errors(R"~(
[b]
params = { p = "int[3]" }
postcondition = "True"
)~",
                      {{2, 20, "type 'int[3]' is an array; only memory keys can be arrays"}});
    }
    TEST_CASE("an array key without an index is refused where it stands") {
        expect_errors_in(array_postcondition("m.isnow(robot.sonar < 0.4)"),
                         {{8, 26, "'robot.sonar' is an array key (float[16]); a condition reads one element of it"}});
        expect_errors_in(array_postcondition("robot.sonar[robot.sonar] < 1"), {{8, 30, "is an array key (float[16])"}});
    }
    TEST_CASE("a literal index outside the array is an error at the literal") {
        expect_errors_in(array_postcondition("m.isnow(robot.sonar[16] < 0.4)"),
                         {{8, 38, "index 16 is outside the array: 'robot.sonar' (float[16]) has elements 0 to 15"}});
        expect_errors_in(array_postcondition("robot.sonar[-1] < 0.4"), {{8, 30, "index -1 is outside the array"}});
        expect_errors_in(array_postcondition("robot.sonar[99999999999] < 0.4"), {{8, 30, "index 99999999999 is outside"}});
    }
    TEST_CASE("an index that is not an int, or not a literal, parameter or key") {
        expect_errors_in(array_postcondition("robot.sonar[self.speed] < 1"),
                         {{8, 30, "an index must be an int, but float 'self.speed' is not"}});
        expect_errors_in(array_postcondition("robot.sonar[held] < 1"), {{8, 30, "an index must be an int, but bool 'held' is not"}});
        expect_errors_in(array_postcondition("robot.sonar[2.0] < 1"), {{8, 30, "an index must be an int, but float '2.0' is not"}});
        expect_errors_in(array_postcondition("robot.sonar[which + 1] < 1"), {{8, 30, "not an expression: 'which + 1'"}});
        expect_errors_in(array_postcondition("robot.sonar[self.nope] < 1"), {{8, 30, "undeclared parameter 'self.nope'"}});
    }
    TEST_CASE("indexing what is not an array key") {
        expect_errors_in(array_postcondition("held[0] == true"),
                         {{8, 18, "'held' (bool) is not an array memory key; only a key declared with a length"}});
        expect_errors_in(array_postcondition("self.side[0] == 1"), {{8, 18, "'self.side' is not an array memory key"}});
        expect_errors_in(array_postcondition("robot.snar[0] < 1"), {{8, 18, "undeclared memory key 'robot.snar'; did you mean 'robot.sonar'?"}});
    }
    TEST_CASE("the syntax of an index: one, closed, not empty") {
        expect_errors_in(array_postcondition("robot.sonar[0][1] < 1"), {{8, 32, "takes one index; arrays of arrays are not supported"}});
        expect_errors_in(array_postcondition("robot.sonar[] < 1"), {{8, 30, "'[]' needs an index inside"}});
        expect_errors_in(array_postcondition("robot.sonar[1 < 1"), {{8, 29, "'[' is never closed"}});
        expect_errors_in(array_postcondition("robot.sonar[1) < 1"), {{8, 31, "expected ']' but found ')'"}});
        expect_errors_in(array_postcondition("robot.sonar]0] < 1"), {{8, 29, "unexpected ']' after the end of the condition"}});
    }
    TEST_CASE("an element is typed as the array's elements; m.wasever cannot read a parameter index") {
        expect_errors_in(array_postcondition("robot.sonar[0] == true"),
                         {{8, 36, "type mismatch: '==' compares float 'robot.sonar[0]' with bool 'true'"}});
        expect_errors_in(array_postcondition("m.wasever(robot.sonar[self.side] < 0.4)"),
                         {{8, 40, "m.wasever(...) cannot read a parameter"}});
    }
    TEST_CASE("valid: literal indices at both ends, a parameter, an int key, bool and enumeration elements") {
        const borg::gen::generate_result r = borg::gen::generate(std::string(file_name), config_text(R"~(
[types]
place = ["kitchen", "hall"]

[memory]
"robot.sonar" = { type = "float[16]", freshness = 0.5 }
"door.open"   = " bool [ 3 ] "
"seen.at"     = "place[2]"
"one"         = "int[1]"
"wide"        = "bool[256]"
which         = "int"

[b]
params        = { side = "int" }
postcondition = "m.isnow(robot.sonar[0] < 0.4 and robot.sonar[15] > 0.1) and robot.sonar[self.side] < 1"
exception     = "m.wasever(door.open[which] == true) or seen.at[1] == 'hall' or one[0] == -1 or wide[255]"
)~"));
        INFO(r.errors);
        REQUIRE(r.ok());
        CHECK(r.header.find("static constexpr std::size_t extent = 16;") != std::string::npos);
        CHECK(r.header.find("static constexpr std::size_t extent = 3;") != std::string::npos);
        CHECK(r.header.find("static constexpr std::size_t extent = 256;") != std::string::npos);
        CHECK(r.header.find("::borg_behaviors::mem::robot_sonar[borg::index<15>]") != std::string::npos);
        CHECK(r.header.find("::borg_behaviors::mem::robot_sonar[borg::param<\"side\", &::borg_behaviors::b_params::side>]") !=
              std::string::npos);
        CHECK(r.header.find("::borg_behaviors::mem::door_open[::borg_behaviors::mem::which]") != std::string::npos);
    }
}
