// The syntax a Dictionary understands: entries, header, sub-dictionaries, values of several tokens,
// comments, strings, lists (counted, uniform, of dictionaries), duplicates and $variables.
#include <array>
#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"

using mps::Dictionary;
using Words = std::vector<std::string>;
using Numbers = std::vector<double>;

TEST_CASE("A dictionary reads keyword value entries and keeps their order", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("b 2;\na 1;\n c   three ;", "test");
  CHECK(d.keys() == Words{"b", "a", "c"});
  CHECK(d.size() == 3);
  CHECK(d.found("a"));
  CHECK_FALSE(d.found("d"));
  CHECK_FALSE(d.isDict("a"));
  CHECK(d.get<int>("b") == 2);
  CHECK(d.get<std::string>("c") == "three");
  CHECK(d.name() == "test");
  CHECK(d.keyword().empty());
}

TEST_CASE("An empty text gives an empty dictionary", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("  // nothing\n/* at all */\n", "empty");
  CHECK(d.size() == 0);
  CHECK(d.keys().empty());
}

TEST_CASE("The FoamFile header is kept as a sub-dictionary but not listed or counted", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object mpsSolution;\n}\n"
      "p { solver PCG; }\n",
      "system/mpsSolution");
  CHECK(d.keys() == Words{"p"});
  CHECK(d.size() == 1);
  REQUIRE(d.isDict("FoamFile"));
  CHECK(d.subDict("FoamFile").get<std::string>("object") == "mpsSolution");
  CHECK(d.subDict("FoamFile").get<double>("version") == 2.0);
  std::ostringstream warnings;
  CHECK(d.warnUnknown({"p"}, warnings) == 0);
}

TEST_CASE("Sub-dictionaries nest and are named by the file and their keywords", "[Dictionary]") {
  const Dictionary d =
      Dictionary::parse("p\n{\n  solver PCG;\n  inner { tolerance 1e-8; }\n}\n", "system/mpsSolution");
  REQUIRE(d.isDict("p"));
  const Dictionary& p = d.subDict("p");
  CHECK(p.name() == "system/mpsSolution/p");
  CHECK(p.keyword() == "p");
  CHECK(p.keys() == Words{"solver", "inner"});
  const Dictionary& inner = p.subDict("inner");
  CHECK(inner.name() == "system/mpsSolution/p/inner");
  CHECK(inner.keyword() == "inner");
  CHECK(inner.get<double>("tolerance") == 1e-8);
}

TEST_CASE("A missing sub-dictionary can be read as an empty one with the right name", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("a 1;", "system/controlDict");
  const Dictionary empty = d.subDictOrEmpty("options");
  CHECK(empty.size() == 0);
  CHECK(empty.name() == "system/controlDict/options");
  CHECK(empty.keyword() == "options");
  CHECK(empty.getOrDefault<int>("n", 7) == 7);
}

TEST_CASE("A present sub-dictionary is returned whole by subDictOrEmpty", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("options { n 3; }", "system/controlDict");
  const Dictionary options = d.subDictOrEmpty("options");
  CHECK(options.get<int>("n") == 3);
  CHECK(options.name() == "system/controlDict/options");
}

TEST_CASE("A value may hold several tokens and a word may hold parentheses", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "div(phi,U) Gauss linear;\nlaplacian((nu*rho),U) Gauss linear corrected;\ninterpolate(U) linear;",
      "schemes");
  CHECK(d.keys() == Words{"div(phi,U)", "laplacian((nu*rho),U)", "interpolate(U)"});
  CHECK(d.get<Words>("div(phi,U)") == Words{"Gauss", "linear"});
  CHECK(d.get<Words>("laplacian((nu*rho),U)") == Words{"Gauss", "linear", "corrected"});
  CHECK(d.get<std::string>("interpolate(U)") == "linear");
}

TEST_CASE("Dimension brackets before a value are skipped", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "g [0 1 -2 0 0 0 0] (0 -9.81 0);\nnu [0 2 -1 0 0 0 0] 1e-6;\n"
      "rho [kg m^-3] 1000;",
      "constant/g");
  CHECK(d.get<std::array<double, 3>>("g") == std::array<double, 3>{0, -9.81, 0});
  CHECK(d.get<double>("nu") == 1e-6);
  CHECK(d.get<double>("rho") == 1000);
}

TEST_CASE("Comments of both kinds are ignored wherever they stand", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "// a line comment\n"
      "a 1; // after an entry\n"
      "b/* inside */2;\n"
      "/* a comment\n   over lines */ c (1 /* in a list */ 2);\n"
      "d 4;// touching\n",
      "comments");
  CHECK(d.keys() == Words{"a", "b", "c", "d"});
  CHECK(d.get<int>("b") == 2);
  CHECK(d.get<Numbers>("c") == Numbers{1, 2});
  CHECK(d.get<int>("d") == 4);
}

TEST_CASE("Quoted strings keep spaces and punctuation and resolve escapes", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "title \"a b; {c} (d) // e\";\n"
      "quote \"say \\\"hi\\\"\";\n"
      "escapes \"tab\\tnewline\\nbackslash\\\\ other\\q\";\n"
      "joined \"one \\\ntwo\";\n"
      "\"quoted key\" 5;\n"
      "files (\"a b\" c);\n",
      "strings");
  CHECK(d.get<std::string>("title") == "a b; {c} (d) // e");
  CHECK(d.get<std::string>("quote") == "say \"hi\"");
  CHECK(d.get<std::string>("escapes") == "tab\tnewline\nbackslash\\ other\\q");
  CHECK(d.get<std::string>("joined") == "one two");
  CHECK(d.get<int>("quoted key") == 5);
  CHECK(d.get<Words>("files") == Words{"a b", "c"});
}

TEST_CASE("Lists nest and hold numbers, words and strings", "[Dictionary]") {
  const Dictionary d =
      Dictionary::parse("points ((0 0) (1 2) (3.5 -4));\nnames (a \"b\" c);\nempty ();\n", "lists");
  CHECK(d.numberLists("points") == std::vector<Numbers>{{0, 0}, {1, 2}, {3.5, -4}});
  CHECK(d.get<Words>("names") == Words{"a", "b", "c"});
  CHECK(d.get<Numbers>("empty").empty());
  CHECK(d.numberLists("empty").empty());
}

TEST_CASE("A counted list holds as many items as its count says", "[Dictionary]") {
  const Dictionary d =
      Dictionary::parse("a 3(1 2 3);\nb 2\n(\n(0 1)\n(2 3)\n);\nc 0();\nd (2(1 2) 1(3));", "counted");
  CHECK(d.get<Numbers>("a") == Numbers{1, 2, 3});
  CHECK(d.numberLists("b") == std::vector<Numbers>{{0, 1}, {2, 3}});
  CHECK(d.get<Numbers>("c").empty());
  CHECK(d.numberLists("d") == std::vector<Numbers>{{1, 2}, {3}});
}

TEST_CASE("A number and a list on one line are two items, not a counted list", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("edges (arc 1 5 (1.1 0 0));\nsizes (2 (1 2 3));", "blockMeshDict");
  // Read as words, the fourth item is found to be a list of three: so '5' was kept as a word.
  CHECK_THROWS_WITH(
      d.get<Words>("edges"),
      "blockMeshDict:1:16: entry 'edges': expected a word or a quoted string, found a list of 3 items");
  CHECK_THROWS_WITH(d.numberLists("sizes"),
                    "blockMeshDict:2:8: entry 'sizes': expected a list of numbers, found '2'");
}

TEST_CASE("A uniform list N{value} is N copies of the value", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("a 4{0.5};\nb 2{(1 2)};\nc 0{7};\nnames 2{wall};", "uniform");
  CHECK(d.get<Numbers>("a") == Numbers{0.5, 0.5, 0.5, 0.5});
  CHECK(d.numberLists("b") == std::vector<Numbers>{{1, 2}, {1, 2}});
  CHECK(d.get<Numbers>("c").empty());
  CHECK(d.get<Words>("names") == Words{"wall", "wall"});
}

TEST_CASE("A list may hold named and unnamed dictionaries", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "regions\n(\n  column { type box; min (0 0); max (1 2); }\n  { type tank; }\n  tank\n  {\n    type "
      "tank;\n  }\n);\n",
      "system/blockParticlesDict");
  const std::vector<Dictionary> regions = d.dictList("regions");
  REQUIRE(regions.size() == 3);
  CHECK(regions[0].keyword() == "column");
  CHECK(regions[0].name() == "system/blockParticlesDict/regions/column");
  CHECK(regions[0].get<std::string>("type") == "box");
  CHECK(regions[0].get<std::array<double, 2>>("max") == std::array<double, 2>{1, 2});
  CHECK(regions[1].keyword().empty());
  CHECK(regions[1].name() == "system/blockParticlesDict/regions/1");
  CHECK(regions[2].keyword() == "tank");
  CHECK(regions[2].get<std::string>("type") == "tank");
  CHECK(d.dictList("regions")[0].keys() == Words{"type", "min", "max"});
}

TEST_CASE("A later duplicate key overrides the earlier value in the earlier place", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("a 1;\nb 2;\na 3;\nc { x 1; }\nc 4;", "duplicates");
  CHECK(d.keys() == Words{"a", "b", "c"});
  CHECK(d.get<int>("a") == 3);
  CHECK(d.position("a").line == 3);
  CHECK_FALSE(d.isDict("c"));
  CHECK(d.get<int>("c") == 4);
}

TEST_CASE("A sub-dictionary written twice is merged, the later entries overriding", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "p { solver PCG; tolerance 1e-6; }\np { tolerance 1e-8; maxIter 50; }", "system/mpsSolution");
  const Dictionary& p = d.subDict("p");
  CHECK(p.keys() == Words{"solver", "tolerance", "maxIter"});
  CHECK(p.get<std::string>("solver") == "PCG");
  CHECK(p.get<double>("tolerance") == 1e-8);
  CHECK(p.get<int>("maxIter") == 50);
}

TEST_CASE("A variable expands to the value of an earlier entry", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "l0 0.01;\nspacing $l0;\nbraced ${l0};\nbox (0 $l0 1);\nscheme Gauss linear;\ncopy $scheme;\n", "vars");
  CHECK(d.get<double>("spacing") == 0.01);
  CHECK(d.get<double>("braced") == 0.01);
  CHECK(d.get<Numbers>("box") == Numbers{0, 0.01, 1});
  CHECK(d.get<Words>("copy") == Words{"Gauss", "linear"});
  CHECK(d.position("spacing").line == 2);
}

TEST_CASE("A variable is looked up in the enclosing dictionaries and by scope", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "top 1;\n"
      "a { x 2; b { x 3; fromOutside $top; nearest $x; parent $..x; parentPath $../x; grand $...top; root "
      "$:top; "
      "self $.x; } }\n"
      "scoped $a.b.x;\n"
      "fromTop $:a.x;\n",
      "scopes");
  const Dictionary& b = d.subDict("a").subDict("b");
  CHECK(b.get<int>("fromOutside") == 1);
  CHECK(b.get<int>("nearest") == 3);
  CHECK(b.get<int>("parent") == 2);
  CHECK(b.get<int>("parentPath") == 2);
  CHECK(b.get<int>("grand") == 1);
  CHECK(b.get<int>("root") == 1);
  CHECK(b.get<int>("self") == 3);
  CHECK(d.get<int>("scoped") == 3);
  CHECK(d.get<int>("fromTop") == 2);
}

TEST_CASE("key $sub; copies a sub-dictionary under the new key", "[Dictionary]") {
  const Dictionary d =
      Dictionary::parse("defaults { solver PCG; tolerance 1e-6; }\np $defaults;\n", "system/mpsSolution");
  REQUIRE(d.isDict("p"));
  const Dictionary& p = d.subDict("p");
  CHECK(p.name() == "system/mpsSolution/p");
  CHECK(p.keyword() == "p");
  CHECK(p.get<std::string>("solver") == "PCG");
  CHECK(p.position("solver").line == 1);
}

TEST_CASE("$sub; in place of a keyword merges the sub-dictionary's entries", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "defaults { solver PCG; tolerance 1e-6; }\np { $defaults; tolerance 1e-8; }\nq { $defaults }\n",
      "system/mpsSolution");
  const Dictionary& p = d.subDict("p");
  CHECK(p.keys() == Words{"solver", "tolerance"});
  CHECK(p.get<double>("tolerance") == 1e-8);
  CHECK(d.subDict("q").get<std::string>("solver") == "PCG");
}

TEST_CASE("Dictionaries copied into a list by a variable keep their contents", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("wall { type box; }\nregions ($wall { type tank; });", "blocks");
  const std::vector<Dictionary> regions = d.dictList("regions");
  REQUIRE(regions.size() == 2);
  CHECK(regions[0].get<std::string>("type") == "box");
  CHECK(regions[0].name() == "blocks/regions/wall");
  CHECK(regions[1].name() == "blocks/regions/1");
}

TEST_CASE("Copies of a dictionary are independent and moves keep the contents", "[Dictionary]") {
  Dictionary original = Dictionary::parse("p { solver PCG; }", "a");
  Dictionary copy = original;
  copy = Dictionary::parse("q 1;", "b");
  CHECK(original.subDict("p").get<std::string>("solver") == "PCG");
  CHECK(copy.get<int>("q") == 1);
  Dictionary moved = std::move(original);
  CHECK(moved.subDict("p").name() == "a/p");
  Dictionary assigned;
  assigned = std::move(moved);
  CHECK(assigned.keys() == Words{"p"});
}

TEST_CASE("A large dictionary of ten thousand lines parses whole", "[Dictionary]") {
  std::string text = "FoamFile { version 2.0; format ascii; class dictionary; object big; }\n";
  for (int block = 0; block < 1000; ++block) {
    text += "block" + std::to_string(block) +
            "\n{\n  type box;\n  min (0 0 0);\n  max (1 2 3);\n  n 10;\n"
            "  // comment\n  value $n;\n}\n";
  }
  const Dictionary d = Dictionary::parse(text, "big");
  CHECK(d.size() == 1000);
  CHECK(d.subDict("block999").get<int>("value") == 10);
  CHECK(d.subDict("block500").get<std::array<double, 3>>("max") == std::array<double, 3>{1, 2, 3});
}
