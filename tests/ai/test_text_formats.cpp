// Brain and fact files as editors write them (BOM, CRLF), hostile bytes in messages, and absurd nesting.
#include <catch2/catch.hpp>

#include <string>

#include "deixis/ai/rules.hpp"

using namespace deixis::ai;

namespace {

CompiledBrain compile(const std::string& text) {
    CompileOptions opt;
    opt.fileName = "b.pl";
    return compileBrain(text, opt);
}

std::string windows(const std::string& unix) {
    std::string out = "\xEF\xBB\xBF";
    for (char c : unix) out += c == '\n' ? std::string("\r\n") : std::string(1, c);
    return out;
}

}  // namespace

TEST_CASE("diagnostics escape control bytes, invalid UTF-8 and bidi controls, and keep valid text", "[diagnostic]") {
    CHECK(printable("plain ASCII, \\+ and 'quotes'") == "plain ASCII, \\+ and 'quotes'");
    CHECK(printable("caf\xC3\xA9 \xE2\x86\x92 \xF0\x9F\x91\xBB") == "caf\xC3\xA9 \xE2\x86\x92 \xF0\x9F\x91\xBB");
    CHECK(printable("a\nb\tc\rd") == "a\\nb\\tc\\rd");
    CHECK(printable(std::string("\x00\x01\x1b[2J\x7f", 7)) == "\\x00\\x01\\x1b[2J\\x7f");
    CHECK(printable("\xff\xfe") == "\\xff\\xfe");
    CHECK(printable("\xC0\xAF") == "\\xc0\\xaf");            // overlong '/'
    CHECK(printable("\xED\xA0\x80") == "\\xed\\xa0\\x80");   // a UTF-16 surrogate
    CHECK(printable("\xE2\x82") == "\\xe2\\x82");            // cut short
    CHECK(printable("\xC2\x85") == "\\u{0085}");             // C1 next line
    CHECK(printable("abc\xE2\x80\xAE" "cba") == "abc\\u{202e}cba");  // right-to-left override
    const Diagnostic d{"bin\x01.lvl", 3, 7, Severity::Error, "unknown key '\x1b]0;pwned\x07'"};
    CHECK(format(d) == "bin\\x01.lvl:3:7: error: unknown key '\\x1b]0;pwned\\x07'");
}

TEST_CASE("a brain saved with a byte-order mark and CRLF compiles the same, errors at the same columns", "[rules][text]") {
    const std::string unix =
        ":- sensor([hero/1, visible/1]).\n"
        "chase(X) :- hero(X),\n    visible(X).\n"
        "goal(chase, 1.0, true).\n";
    const CompiledBrain a = compile(unix), b = compile(windows(unix));
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(b.diagnostics.empty());
    CHECK(a.program.dump(a.spec) == b.program.dump(b.spec));

    // An error on the first line: the BOM is no column.
    const CompiledBrain e = compile("\xEF\xBB\xBF" "p(X) :- q(X) r(X).\n");
    REQUIRE(e.diagnostics.size() == 1);
    CHECK(format(e.diagnostics[0]).rfind("b.pl:1:14: error: expected an operator or '.'", 0) == 0);
    // A quoted atom continued on the next line with a backslash before CRLF.
    const CompiledBrain q = compile(":- sensor('he\\\r\nro'/1).\np(X) :- hero(X).\n");
    CHECK(q.ok());
    CHECK(q.spec.findPredicate("hero") >= 0);
}

TEST_CASE("brain eval reads facts saved with a BOM and CRLF like plain ones", "[rules][text][eval]") {
    const std::string rules = "flee(X) :- hero(X), \\+ brave(X).\n";
    const std::string facts = "hero(h1).\nhero(h2).\nbrave(h2).\n";
    const EvalResult a = evalRulesAndFacts(rules, "r.pl", facts, "f.pl");
    const EvalResult b = evalRulesAndFacts(windows(rules), "r.pl", windows(facts), "f.pl");
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(a.lines == b.lines);
    CHECK(a.lines == std::vector<std::string>{"brave(h2).", "flee(h1).", "hero(h1).", "hero(h2)."});
    const EvalResult bad = evalRulesAndFacts(rules, "r.pl", windows("hero(h1).\nhero(X).\n"), "f.pl");
    REQUIRE(bad.diagnostics.size() == 1);
    CHECK(format(bad.diagnostics[0]) == "f.pl:2:6: error: a fact must be ground: variable X");
}

TEST_CASE("absurdly nested terms are an error, not a stack overflow, and long rule bodies still compile", "[rules][text]") {
    const CompiledBrain deep = compile("p :- " + std::string(100000, '(') + "q.\n");
    REQUIRE_FALSE(deep.ok());
    CHECK_THAT(format(deep.diagnostics[0]), Catch::Contains("term nested too deeply (more than 1000 levels"));
    std::string chain = "p(X) :- q(X)";
    for (int i = 0; i < 100000; ++i) chain += "-q(X)";  // left-nested: deep without recursion in the reader
    const CompiledBrain left = compile(chain + ".\n");
    CHECK_FALSE(left.ok());
    CHECK_THAT(format(left.diagnostics[0]), Catch::Contains("nested too deeply"));
    std::string negations = "p :- ";
    for (int i = 0; i < 100000; ++i) negations += "\\+ ";
    CHECK_FALSE(compile(negations + "q.\n").ok());

    std::string body = "p(X) :- q0(X)";
    for (int i = 1; i < 900; ++i) body += ", q" + std::to_string(i) + "(X)";
    const CompiledBrain wide = compile(body + ".\n");
    CHECK(wide.ok());
    CHECK(wide.program.rules.size() == 1);
}
