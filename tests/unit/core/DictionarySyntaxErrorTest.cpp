// Every syntax error the parser reports, with its message: the position where the faulty construct
// began (file:line:column), the entry when there is one, and what was expected and found.
#include <catch2/catch.hpp>
#include <string>

#include "core/Dictionary.hpp"

using mps::Dictionary;

namespace {

std::string parseError(const std::string& text, const std::string& file = "system/mpsSolution") {
  try {
    Dictionary::parse(text, file);
  } catch (const mps::Error& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("An unterminated block comment is reported where it began", "[Dictionary]") {
  CHECK(parseError("a 1;\n  /* never\n closed") ==
        "system/mpsSolution:2:3: unterminated comment: '/*' is not closed by '*/'");
}

TEST_CASE("An unterminated string is reported where it began", "[Dictionary]") {
  CHECK(parseError("a \"open") == "system/mpsSolution:1:3: unterminated string: '\"' is not closed");
  CHECK(parseError("a 1;\nb \"open\nc 2;") ==
        "system/mpsSolution:2:3: unterminated string: '\"' is not closed on its line");
}

TEST_CASE("An unterminated list is reported where it began", "[Dictionary]") {
  CHECK(parseError("p\n{\n  a (1 2\n}") ==
        "system/mpsSolution:3:5: entry 'p.a': unterminated list: '(' is not closed by ')' (found '}' at line "
        "4, "
        "column 1)");
  CHECK(
      parseError("a (1 (2 3);") ==
      "system/mpsSolution:1:3: entry 'a': unterminated list: '(' is not closed by ')' (found ';' at line 1, "
      "column 11)");
  CHECK(parseError("a (1 2") ==
        "system/mpsSolution:1:3: entry 'a': unterminated list: '(' is not closed by ')' (found the end of "
        "the file)");
}

TEST_CASE("An unterminated dictionary is reported at its keyword", "[Dictionary]") {
  CHECK(
      parseError("p\n{\n  solver PCG;\n  inner { a 1; }\n") ==
      "system/mpsSolution:1:1: unterminated dictionary system/mpsSolution/p: '{' is not closed by '}' before "
      "the end of the file");
  CHECK(parseError("regions ( { a 1; ") ==
        "system/mpsSolution:1:11: unterminated dictionary system/mpsSolution/regions/0: '{' is not closed by "
        "'}' "
        "before the end of the file");
}

TEST_CASE("An unbalanced closing brace is an error", "[Dictionary]") {
  CHECK(parseError("p { a 1; }\n}\n") == "system/mpsSolution:2:1: unbalanced '}': no '{' to close");
}

TEST_CASE("A missing semicolon is reported at the entry it ends", "[Dictionary]") {
  CHECK(parseError("a 1;\nb 2") ==
        "system/mpsSolution:2:1: entry 'b': missing ';' at the end of its value (found the end of the file)");
  CHECK(parseError("p\n{\n    tolerance 1e-8\n}\n") ==
        "system/mpsSolution:3:5: entry 'p.tolerance': missing ';' at the end of its value (found '}' at line "
        "4, "
        "column 1)");
}

TEST_CASE("A brace inside a value is an error", "[Dictionary]") {
  CHECK(parseError("a b { c 1; }") ==
        "system/mpsSolution:1:5: entry 'a': unexpected '{' inside a value (a sub-dictionary is written "
        "'keyword { ... }')");
}

TEST_CASE("A closing parenthesis or bracket without its opening one is an error", "[Dictionary]") {
  CHECK(parseError("a 1 );") == "system/mpsSolution:1:5: entry 'a': unexpected ')' at line 1, column 5");
  CHECK(parseError("a 1 ];") == "system/mpsSolution:1:5: entry 'a': unexpected ']' at line 1, column 5");
}

TEST_CASE("Something other than a keyword where a keyword belongs is an error", "[Dictionary]") {
  CHECK(parseError("(1 2);") ==
        "system/mpsSolution:1:1: expected a keyword in dictionary system/mpsSolution, found '(' at line 1, "
        "column 1");
}

TEST_CASE("A counted list whose count does not match is an error at the count", "[Dictionary]") {
  CHECK(parseError("p { points 3(1 2); }") ==
        "system/mpsSolution:1:12: entry 'p.points': the list count 3 does not match the 2 items in the list");
  CHECK(parseError("a 99999999999999999999999(1);") ==
        "system/mpsSolution:1:3: entry 'a': list count '99999999999999999999999' is too large");
}

TEST_CASE("A uniform list must hold one value then a closing brace", "[Dictionary]") {
  CHECK(parseError("a 3{1 2};") ==
        "system/mpsSolution:1:3: entry 'a': a uniform list '3{value}' must hold one value then '}' (found "
        "'2' at "
        "line 1, column 7)");
  CHECK(parseError("a 3{};") ==
        "system/mpsSolution:1:3: entry 'a': a uniform list '3{value}' must hold one value then '}' (found "
        "'}' at "
        "line 1, column 5)");
}

TEST_CASE("Unterminated dimension brackets are an error where they began", "[Dictionary]") {
  CHECK(parseError("nu [0 2 -1 0 0 1e-6;") ==
        "system/mpsSolution:1:4: entry 'nu': unterminated dimensions: '[' is not closed by ']' (found ';' at "
        "line "
        "1, column 20)");
}

TEST_CASE("A word with an unclosed parenthesis is an error", "[Dictionary]") {
  CHECK(parseError("div(phi, U) Gauss linear;") ==
        "system/mpsSolution:1:1: 'div(phi,' has an unclosed '(' (a keyword or word holding spaces must be "
        "quoted)");
}

TEST_CASE("An unknown directive is an error naming the supported ones", "[Dictionary]") {
  CHECK(parseError("#inputMode overwrite") ==
        "system/mpsSolution:1:1: unknown directive '#inputMode' (supported: #include #includeIfPresent)");
  CHECK(parseError("a 1;\n# b") ==
        "system/mpsSolution:2:1: '#' must be followed by a directive such as #include");
  CHECK(parseError("#include ;") ==
        "system/mpsSolution:1:1: #include must be followed by a file name in quotes, found ';' at line 1, "
        "column 10");
  CHECK(parseError("a #include \"x\";") ==
        "system/mpsSolution:1:3: entry 'a': unexpected '#include' at line 1, column 3");
}

TEST_CASE("An undefined variable is an error naming the entry and where it was looked for", "[Dictionary]") {
  CHECK(parseError("p { tolerance $tol; }") ==
        "system/mpsSolution:1:15: entry 'p.tolerance': '$tol' is not defined (no earlier entry 'tol' in "
        "system/mpsSolution/p or the dictionaries around it)");
  CHECK(
      parseError("a $b;\nb 1;") ==
      "system/mpsSolution:1:3: entry 'a': '$b' is not defined (no earlier entry 'b' in system/mpsSolution or "
      "the dictionaries around it)");
  CHECK(parseError("x 1; p { a $.x; }") ==
        "system/mpsSolution:1:12: entry 'p.a': '$.x' is not defined (no earlier entry 'x' in "
        "system/mpsSolution/p)");
  CHECK(parseError("s { x 1; } a $s.y;") ==
        "system/mpsSolution:1:14: entry 'a': '$s.y' is not defined (no entry 'y' in system/mpsSolution/s)");
}

TEST_CASE("A scoped variable through a value, above the top or malformed is an error", "[Dictionary]") {
  CHECK(parseError("s 1; a $s.y;") == "system/mpsSolution:1:8: entry 'a': '$s.y': 's' is not a dictionary");
  CHECK(parseError("a $../x;") ==
        "system/mpsSolution:1:3: entry 'a': '$../x' goes above the top-level dictionary");
  CHECK(parseError("a $x..y;") == "system/mpsSolution:1:3: entry 'a': '$x..y' is not a valid variable name");
  CHECK(parseError("a $;") == "system/mpsSolution:1:3: '$' must be followed by the name of an earlier entry");
  CHECK(parseError("a ${x;") == "system/mpsSolution:1:3: '${x' is not closed by '}'");
}

TEST_CASE("$name in place of a keyword must name a dictionary", "[Dictionary]") {
  CHECK(parseError("a 1;\np { $a; }") ==
        "system/mpsSolution:2:5: '$a' in place of a keyword must name a dictionary to copy, but 'a' is not a "
        "dictionary");
}

TEST_CASE("An error in a value read through a variable points at the variable", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("word abc;\np\n{\n    tolerance $word;\n}", "system/mpsSolution");
  try {
    d.subDict("p").get<double>("tolerance");
    FAIL("no error");
  } catch (const mps::Error& error) {
    CHECK(std::string(error.what()) ==
          "system/mpsSolution:4:15: entry 'p.tolerance': expected a number, found 'abc'");
  }
}
