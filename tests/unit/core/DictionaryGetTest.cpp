// Typed look-up: every supported type, defaults, allowed words, positions, warnings for unknown
// keys, and the message of every look-up error (file:line:column, the scoped entry, expected/found).
#include <array>
#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ErrorOf.hpp"
#include "core/Dictionary.hpp"

using mps::Dictionary;
using mps::test::errorOf;
using Words = std::vector<std::string>;

TEST_CASE("Numbers are read as every floating and integer type", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "a 1.5; b -2e-3; c +3; d .25; e 7; f -12; g 3000000000; h 4000000000; i 1e300;", "numbers");
  CHECK(d.get<double>("a") == 1.5);
  CHECK(d.get<double>("b") == -2e-3);
  CHECK(d.get<double>("c") == 3);
  CHECK(d.get<double>("d") == 0.25);
  CHECK(d.get<double>("e") == 7);
  CHECK(d.get<float>("a") == 1.5f);
  CHECK(d.get<int>("e") == 7);
  CHECK(d.get<int>("f") == -12);
  CHECK(d.get<int>("c") == 3);
  CHECK(d.get<long>("g") == 3000000000L);
  CHECK(d.get<long long>("g") == 3000000000LL);
  CHECK(d.get<unsigned>("g") == 3000000000U);
  CHECK(d.get<std::size_t>("h") == 4000000000UL);
  CHECK(d.get<double>("i") == 1e300);
}

TEST_CASE("Only the six bool words are bools", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("a true; b yes; c on; d false; e no; f off; g True; h 1;", "bools");
  CHECK(d.get<bool>("a"));
  CHECK(d.get<bool>("b"));
  CHECK(d.get<bool>("c"));
  CHECK_FALSE(d.get<bool>("d"));
  CHECK_FALSE(d.get<bool>("e"));
  CHECK_FALSE(d.get<bool>("f"));
  CHECK(errorOf([&] { d.get<bool>("g"); }) ==
        "bools:1:46: entry 'g': 'True' is not one of: true false yes no on off");
  CHECK(errorOf([&] { d.get<bool>("h"); }) ==
        "bools:1:54: entry 'h': '1' is not one of: true false yes no on off");
}

TEST_CASE("Strings are read from words and quoted strings", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("a word; b \"two words\"; c (x y);", "strings");
  CHECK(d.get<std::string>("a") == "word");
  CHECK(d.get<std::string>("b") == "two words");
  CHECK(errorOf([&] { d.get<std::string>("c"); }) ==
        "strings:1:26: entry 'c': expected a word or a quoted string, found a list of 2 items");
}

TEST_CASE("Lists are read as vectors and arrays of their declared sizes", "[Dictionary]") {
  const Dictionary d =
      Dictionary::parse("v (1 2.5 -3); i (1 -2 3); w (a \"b c\"); p (1 2); q (1 2 3);", "lists");
  CHECK(d.get<std::vector<double>>("v") == std::vector<double>{1, 2.5, -3});
  CHECK(d.get<std::vector<int>>("i") == std::vector<int>{1, -2, 3});
  CHECK(d.get<Words>("w") == Words{"a", "b c"});
  CHECK(d.get<std::array<double, 2>>("p") == std::array<double, 2>{1, 2});
  CHECK(d.get<std::array<double, 3>>("q") == std::array<double, 3>{1, 2, 3});
  CHECK(errorOf([&] { d.get<std::array<double, 3>>("p"); }) ==
        "lists:1:42: entry 'p': expected a list of 3 numbers, found a list of 2 items");
  CHECK(errorOf([&] { d.get<std::vector<int>>("v"); }) ==
        "lists:1:6: entry 'v': expected an integer, found '2.5'");
  CHECK(errorOf([&] { d.get<std::vector<double>>("w"); }) ==
        "lists:1:30: entry 'w': expected a number, found 'a'");
  CHECK(errorOf([&] { d.get<std::vector<double>>("missing"); }) ==
        "lists:1:1: missing entry 'missing' in dictionary lists");
}

TEST_CASE("A value that is not one list is not a vector", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("a 1 2 3;\nb 5;", "lists");
  CHECK(errorOf([&] { d.get<std::vector<double>>("a"); }) ==
        "lists:1:5: entry 'a': expected a list of numbers then ';', found more: '2'");
  CHECK(errorOf([&] { d.get<std::vector<double>>("b"); }) ==
        "lists:2:3: entry 'b': expected a list of numbers, found '5'");
}

TEST_CASE("getOrDefault gives the fallback only for a missing entry", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("a 2; bad x;", "defaults");
  CHECK(d.getOrDefault<int>("a", 5) == 2);
  CHECK(d.getOrDefault<int>("b", 5) == 5);
  CHECK(d.getOrDefault<std::string>("b", "none") == "none");
  CHECK(d.getOrDefault<bool>("b", true));
  CHECK(d.getOrDefault<std::array<double, 2>>("b", {1, 2}) == std::array<double, 2>{1, 2});
  CHECK(errorOf([&] { d.getOrDefault<double>("bad", 1.0); }) ==
        "defaults:1:10: entry 'bad': expected a number, found 'x'");
}

TEST_CASE("getWord accepts only the allowed words and names them all", "[Dictionary]") {
  const Dictionary d =
      Dictionary::parse("p\n{\n    solver PCX;\n    preconditioner DIC;\n}\n", "system/mpsSolution");
  const Dictionary& p = d.subDict("p");
  CHECK(p.getWord("preconditioner", {"none", "DIC"}) == "DIC");
  CHECK(errorOf([&] {
          p.getWord("solver", {"PCG", "BiCGStab"});
        }) == "system/mpsSolution:3:12: entry 'p.solver': 'PCX' is not one of: PCG BiCGStab");
  CHECK(p.getWordOrDefault("missing", {"a", "b"}, "b") == "b");
  CHECK(p.getWordOrDefault("preconditioner", {"none", "DIC"}, "none") == "DIC");
  CHECK(errorOf([&] { p.getWordOrDefault("solver", {"PCG"}, "PCG"); }) ==
        "system/mpsSolution:3:12: entry 'p.solver': 'PCX' is not one of: PCG");
  CHECK(errorOf([&] {
          d.getWord("p", {"PCG", "BiCGStab"});
        }) == "system/mpsSolution:1:1: entry 'p': expected one of: PCG BiCGStab, found a dictionary");
  CHECK(errorOf([&] { p.getWord("tolerance", {"PCG"}); }) ==
        "system/mpsSolution:1:1: missing entry 'tolerance' in dictionary system/mpsSolution/p");
}

TEST_CASE("Numbers with trailing junk or that are not finite are refused", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("a 1.0x;\nb inf;\nc nan;\nd 1e;\ne \"1\";\nf -;\ng 1..2;", "n");
  CHECK(errorOf([&] { d.get<double>("a"); }) == "n:1:3: entry 'a': expected a number, found '1.0x'");
  CHECK(errorOf([&] { d.get<double>("b"); }) == "n:2:3: entry 'b': expected a number, found 'inf'");
  CHECK(errorOf([&] { d.get<double>("c"); }) == "n:3:3: entry 'c': expected a number, found 'nan'");
  CHECK(errorOf([&] { d.get<double>("d"); }) == "n:4:3: entry 'd': expected a number, found '1e'");
  CHECK(errorOf([&] { d.get<double>("e"); }) ==
        "n:5:3: entry 'e': expected a number, found the string \"1\"");
  CHECK(errorOf([&] { d.get<double>("f"); }) == "n:6:3: entry 'f': expected a number, found '-'");
  CHECK(errorOf([&] { d.get<double>("g"); }) == "n:7:3: entry 'g': expected a number, found '1..2'");
  CHECK(errorOf([&] { d.get<int>("a"); }) == "n:1:3: entry 'a': expected an integer, found '1.0x'");
}

TEST_CASE("Numbers out of their type's range are refused with the range", "[Dictionary]") {
  const Dictionary d =
      Dictionary::parse("a 3000000000;\nb -1;\nc 1e999;\nd 1e39;\ne 99999999999999999999;\nf 1e3;", "r");
  CHECK(errorOf([&] { d.get<int>("a"); }) ==
        "r:1:3: entry 'a': '3000000000' is out of range for int (-2147483648 to 2147483647)");
  CHECK(errorOf([&] { d.get<unsigned>("b"); }) ==
        "r:2:3: entry 'b': '-1' is out of range for unsigned (0 to 4294967295)");
  CHECK(errorOf([&] { d.get<std::size_t>("b"); }) ==
        "r:2:3: entry 'b': '-1' is out of range for std::size_t (0 to 18446744073709551615)");
  CHECK(errorOf([&] { d.get<double>("c"); }) == "r:3:3: entry 'c': '1e999' is out of range for double");
  CHECK(errorOf([&] { d.get<float>("d"); }) == "r:4:3: entry 'd': '1e39' is out of range for float");
  CHECK(errorOf([&] { d.get<long long>("e"); }) ==
        "r:5:3: entry 'e': '99999999999999999999' is out of range for long long "
        "(-9223372036854775808 to 9223372036854775807)");
  CHECK(errorOf([&] { d.get<int>("f"); }) == "r:6:3: entry 'f': expected an integer, found '1e3'");
  CHECK(d.get<double>("d") == 1e39);
}

TEST_CASE("A single value followed by more tokens, or by none, is an error", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("p { tolerance 1e-8 1e-6; empty ; }", "system/mpsSolution");
  const Dictionary& p = d.subDict("p");
  CHECK(errorOf([&] { p.get<double>("tolerance"); }) ==
        "system/mpsSolution:1:20: entry 'p.tolerance': expected a number then ';', found more: '1e-6'");
  CHECK(errorOf([&] { p.get<double>("empty"); }) ==
        "system/mpsSolution:1:26: entry 'p.empty': expected a number, found no value");
}

TEST_CASE("A dictionary is not a value and a value is not a dictionary", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("p { solver PCG; }\nq 1;", "system/mpsSolution");
  CHECK(errorOf([&] { d.get<double>("p"); }) ==
        "system/mpsSolution:1:1: entry 'p': expected a number, found a dictionary");
  CHECK(errorOf([&] { d.subDict("q"); }) ==
        "system/mpsSolution:2:3: entry 'q': expected a dictionary 'keyword { ... }', found a value");
  CHECK(errorOf([&] { d.subDictOrEmpty("q"); }) ==
        "system/mpsSolution:2:3: entry 'q': expected a dictionary 'keyword { ... }', found a value");
  CHECK(errorOf([&] { d.subDict("r"); }) ==
        "system/mpsSolution:1:1: missing entry 'r' in dictionary system/mpsSolution");
}

TEST_CASE("A missing entry names the entry and the dictionary at the dictionary's position", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("\n  p\n  {\n    solver PCG;\n  }\n", "system/mpsSolution");
  CHECK(errorOf([&] { d.subDict("p").get<double>("tolerance"); }) ==
        "system/mpsSolution:2:3: missing entry 'tolerance' in dictionary system/mpsSolution/p");
}

TEST_CASE("position gives where an entry's keyword was written", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("a 1;\np\n{\n    tolerance 1e-8;\n}\n", "system/mpsSolution");
  const mps::SourcePosition at = d.subDict("p").position("tolerance");
  CHECK(at.file == "system/mpsSolution");
  CHECK(at.line == 4);
  CHECK(at.column == 5);
  CHECK(d.position("p").str() == "system/mpsSolution:2:1");
  CHECK(errorOf([&] { d.position("b"); }) ==
        "system/mpsSolution:1:1: missing entry 'b' in dictionary system/mpsSolution");
}

TEST_CASE("entryError starts with the entry's position and names it with its scope", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("p\n{\n    tolerance -1;\n}\n", "system/mpsSolution");
  const Dictionary& p = d.subDict("p");
  CHECK(std::string(p.entryError("tolerance", "must be positive").what()) ==
        "system/mpsSolution:3:5: entry 'p.tolerance': must be positive");
  CHECK(std::string(p.entryError("relTol", "is required here").what()) ==
        "system/mpsSolution:1:1: entry 'p.relTol': is required here");
}

TEST_CASE("warnUnknown reports each unknown key with its position and the known ones", "[Dictionary]") {
  const Dictionary d = Dictionary::parse(
      "FoamFile { object mpsSchemes; }\ngradient CMPS;\nlaplacian HL;\n\n\n\ngradiant CMPS;\nsorce HS;",
      "system/mpsSchemes");
  std::ostringstream out;
  CHECK(d.warnUnknown({"gradient", "laplacian", "source"}, out) == 2);
  CHECK(out.str() ==
        "Warning: system/mpsSchemes:7:1: unknown entry 'gradiant' in system/mpsSchemes (known: gradient "
        "laplacian source)\n"
        "Warning: system/mpsSchemes:8:1: unknown entry 'sorce' in system/mpsSchemes (known: gradient "
        "laplacian source)\n");
  std::ostringstream none;
  CHECK(d.warnUnknown({"gradient", "laplacian", "gradiant", "sorce"}, none) == 0);
  CHECK(none.str().empty());
}

TEST_CASE("dictList and numberLists refuse items of the wrong kind", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("regions (a { x 1; } 5);\npoints ((0 0) 1);\nflat (1 2);\nsub { }",
                                         "system/blockParticlesDict");
  CHECK(errorOf([&] { d.dictList("regions"); }) ==
        "system/blockParticlesDict:1:21: entry 'regions': expected a dictionary in the list, found '5'");
  CHECK(errorOf([&] { d.numberLists("points"); }) ==
        "system/blockParticlesDict:2:15: entry 'points': expected a list of numbers, found '1'");
  CHECK(errorOf([&] { d.dictList("flat"); }) ==
        "system/blockParticlesDict:3:7: entry 'flat': expected a dictionary in the list, found '1'");
  CHECK(errorOf([&] { d.dictList("sub"); }) ==
        "system/blockParticlesDict:4:1: entry 'sub': expected a list of dictionaries, found a dictionary");
  CHECK(errorOf([&] { d.numberLists("missing"); }) ==
        "system/blockParticlesDict:1:1: missing entry 'missing' in dictionary system/blockParticlesDict");
}

TEST_CASE("Errors inside a dictionary in a list name the list entry and the index", "[Dictionary]") {
  const Dictionary d = Dictionary::parse("regions ( { n x; } column { n y; } );", "blocks");
  const std::vector<Dictionary> regions = d.dictList("regions");
  CHECK(errorOf([&] { regions[0].get<int>("n"); }) ==
        "blocks:1:15: entry 'regions.0.n': expected an integer, found 'x'");
  CHECK(errorOf([&] { regions[1].get<int>("n"); }) ==
        "blocks:1:31: entry 'regions.column.n': expected an integer, found 'y'");
}
