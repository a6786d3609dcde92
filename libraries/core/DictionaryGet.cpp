// Typed look-up: converts an entry's tokens to the type asked for, with messages that say what was
// expected and what was found, at the position of the offending token.
#include <algorithm>
#include <array>
#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/Dictionary.hpp"
#include "core/DictionaryTree.hpp"

namespace mps {

namespace {

template <class T>
struct IsVector : std::false_type {};
template <class E>
struct IsVector<std::vector<E>> : std::true_type {};

template <class T>
struct IsArray : std::false_type {};
template <class E, std::size_t N>
struct IsArray<std::array<E, N>> : std::true_type {};

template <class T>
std::string typeName() {
  if constexpr (std::is_same_v<T, int>)
    return "int";
  else if constexpr (std::is_same_v<T, long>)
    return "long";
  else if constexpr (std::is_same_v<T, long long>)
    return "long long";
  else if constexpr (std::is_same_v<T, unsigned>)
    return "unsigned";
  else if constexpr (std::is_same_v<T, std::size_t>)
    return "std::size_t";
  else if constexpr (std::is_same_v<T, float>)
    return "float";
  else
    return "double";
}

// What the message says was expected.
template <class T>
std::string expected() {
  if constexpr (std::is_same_v<T, bool>) {
    return "a bool (true false yes no on off)";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "a number";
  } else if constexpr (std::is_unsigned_v<T>) {
    return "a non-negative integer";
  } else if constexpr (std::is_integral_v<T>) {
    return "an integer";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "a word or a quoted string";
  } else if constexpr (IsArray<T>::value) {
    return "a list of " + std::to_string(std::tuple_size_v<T>) + " numbers";
  } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    return "a list of words or quoted strings";
  } else if constexpr (std::is_same_v<T, std::vector<int>>) {
    return "a list of integers";
  } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
    return "a list of number lists";
  } else if constexpr (std::is_same_v<T, std::vector<Dictionary>>) {
    return "a list of dictionaries";
  } else {
    static_assert(std::is_same_v<T, std::vector<double>>);
    return "a list of numbers";
  }
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case Token::Kind::word:
      return "'" + token.text + "'";
    case Token::Kind::string:
      return "the string \"" + token.text + "\"";
    case Token::Kind::list:
      return "a list of " + std::to_string(token.items.size()) + " items";
    case Token::Kind::dictionary:
      return "a dictionary";
  }
  return {};
}

// The entry being converted, for messages.
struct Site {
  std::string entry;  // "p.solver"
  Error fail(const Token& at, const std::string& what) const {
    return entryErrorAt(at.position, entry, what);
  }
  Error unexpected(const Token& at, const std::string& wanted) const {
    return fail(at, "expected " + wanted + ", found " + describe(at));
  }
};

// The sign and digits before from_chars, which would also take "inf", "nan" and leave '+' unread.
bool looksNumeric(const std::string& text) {
  std::size_t i = (text[0] == '-' || text[0] == '+') ? 1 : 0;
  if (i < text.size() && text[i] == '.') ++i;
  return i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]));
}

template <class T>
T readReal(const Token& token, const Site& site) {
  if (token.kind != Token::Kind::word || !looksNumeric(token.text))
    throw site.unexpected(token, expected<T>());
  const std::string& text = token.text;
  const char* begin = text.data() + (text[0] == '+' ? 1 : 0);
  const char* end = text.data() + text.size();
  double value = 0;
  const auto [stop, status] = std::from_chars(begin, end, value);
  if (stop != end) throw site.unexpected(token, expected<T>());
  const bool tooLarge = std::is_same_v<T, float> && std::abs(value) > FLT_MAX;
  if (status == std::errc::result_out_of_range || tooLarge) {
    throw site.fail(token, "'" + text + "' is out of range for " + typeName<T>());
  }
  return static_cast<T>(value);
}

template <class T>
T readInteger(const Token& token, const Site& site) {
  if (token.kind != Token::Kind::word || !looksNumeric(token.text))
    throw site.unexpected(token, expected<T>());
  const std::string& text = token.text;
  const char* begin = text.data() + (text[0] == '+' ? 1 : 0);
  const char* end = text.data() + text.size();
  const bool negative = text[0] == '-';
  T value = 0;
  const auto [stop, status] = std::from_chars(begin, end, value);
  const bool negativeForUnsigned = std::is_unsigned_v<T> && negative;
  if (status == std::errc::result_out_of_range || negativeForUnsigned) {
    if (std::all_of(begin + (negative ? 1 : 0), end,
                    [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
      throw site.fail(token, "'" + text + "' is out of range for " + typeName<T>() + " (" +
                                 std::to_string(std::numeric_limits<T>::min()) + " to " +
                                 std::to_string(std::numeric_limits<T>::max()) + ")");
    }
  }
  if (stop != end || status != std::errc()) throw site.unexpected(token, expected<T>());
  return value;
}

bool readBool(const Token& token, const Site& site) {
  if (token.kind == Token::Kind::word) {
    const std::string& word = token.text;
    if (word == "true" || word == "yes" || word == "on") return true;
    if (word == "false" || word == "no" || word == "off") return false;
    throw site.fail(token, "'" + word + "' is not one of: true false yes no on off");
  }
  throw site.unexpected(token, expected<bool>());
}

std::string readText(const Token& token, const Site& site) {
  if (token.kind != Token::Kind::word && token.kind != Token::Kind::string) {
    throw site.unexpected(token, expected<std::string>());
  }
  return token.text;
}

template <class T>
T convert(const Token& token, const Site& site) {
  if constexpr (std::is_same_v<T, bool>) {
    return readBool(token, site);
  } else if constexpr (std::is_floating_point_v<T>) {
    return readReal<T>(token, site);
  } else if constexpr (std::is_integral_v<T>) {
    return readInteger<T>(token, site);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return readText(token, site);
  } else if constexpr (std::is_same_v<T, std::vector<Dictionary>>) {
    if (token.kind != Token::Kind::list) throw site.unexpected(token, expected<T>());
    T dictionaries;
    for (const Token& item : token.items) {
      if (item.kind != Token::Kind::dictionary) throw site.unexpected(item, "a dictionary in the list");
      dictionaries.push_back(*item.dictionary);
    }
    return dictionaries;
  } else if constexpr (IsVector<T>::value) {
    if (token.kind != Token::Kind::list) throw site.unexpected(token, expected<T>());
    T values;
    values.reserve(token.items.size());
    for (const Token& item : token.items) values.push_back(convert<typename T::value_type>(item, site));
    return values;
  } else {
    static_assert(IsArray<T>::value);
    if (token.kind != Token::Kind::list || token.items.size() != std::tuple_size_v<T>) {
      throw site.unexpected(token, expected<T>());
    }
    T values{};
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = convert<typename T::value_type>(token.items[i], site);
    return values;
  }
}

// The one token that the entry's value must be.
const Token& singleValue(const DictionaryAccess::Impl& dictionary, const std::string& key,
                         const std::string& wanted) {
  const DictionaryEntry* entry = dictionary.find(key);
  if (!entry) throw missingEntryError(dictionary, key);
  const std::string scoped = dictionary.scoped(key);
  if (entry->dictionary)
    throw entryErrorAt(entry->position, scoped, "expected " + wanted + ", found a dictionary");
  if (entry->value.empty())
    throw entryErrorAt(entry->position, scoped, "expected " + wanted + ", found no value");
  if (entry->value.size() > 1) {
    const Token& extra = entry->value[1];
    throw entryErrorAt(extra.position, scoped,
                       "expected " + wanted + " then ';', found more: " + describe(extra));
  }
  return entry->value.front();
}

template <class T>
T lookUp(const DictionaryAccess::Impl& dictionary, const std::string& key) {
  if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    // The words of a value of several words (`div(phi,U) Gauss linear;`), as well as a list.
    const DictionaryEntry* entry = dictionary.find(key);
    if (entry && entry->value.size() > 1) {
      const Site site{dictionary.scoped(key)};
      T words;
      for (const Token& token : entry->value) words.push_back(readText(token, site));
      return words;
    }
  }
  const Token& token = singleValue(dictionary, key, expected<T>());
  return convert<T>(token, Site{dictionary.scoped(key)});
}

}  // namespace

template <class T>
T Dictionary::get(const std::string& key) const {
  return lookUp<T>(*impl_, key);
}

template <class T>
T Dictionary::getOrDefault(const std::string& key, const T& fallback) const {
  return found(key) ? get<T>(key) : fallback;
}

std::string Dictionary::getWord(const std::string& key, const std::vector<std::string>& allowed) const {
  std::string choices;
  for (const std::string& choice : allowed) choices += " " + choice;
  const Token& token = singleValue(*impl_, key, "one of:" + choices);
  const Site site{impl_->scoped(key)};
  std::string word = readText(token, site);
  if (std::find(allowed.begin(), allowed.end(), word) == allowed.end()) {
    throw site.fail(token, "'" + word + "' is not one of:" + choices);
  }
  return word;
}

std::string Dictionary::getWordOrDefault(const std::string& key, const std::vector<std::string>& allowed,
                                         const std::string& fallback) const {
  return found(key) ? getWord(key, allowed) : fallback;
}

std::vector<Dictionary> Dictionary::dictList(const std::string& key) const {
  return lookUp<std::vector<Dictionary>>(*impl_, key);
}

std::vector<std::vector<double>> Dictionary::numberLists(const std::string& key) const {
  return lookUp<std::vector<std::vector<double>>>(*impl_, key);
}

using Numbers2 = std::array<double, 2>;
using Numbers3 = std::array<double, 3>;
using Numbers = std::vector<double>;
using Integers = std::vector<int>;
using Words = std::vector<std::string>;

#define MPS_DICTIONARY_GET(T)                              \
  template T Dictionary::get<T>(const std::string&) const; \
  template T Dictionary::getOrDefault<T>(const std::string&, const T&) const;

MPS_DICTIONARY_GET(double)
MPS_DICTIONARY_GET(float)
MPS_DICTIONARY_GET(int)
MPS_DICTIONARY_GET(long)
MPS_DICTIONARY_GET(long long)
MPS_DICTIONARY_GET(unsigned)
MPS_DICTIONARY_GET(std::size_t)
MPS_DICTIONARY_GET(bool)
MPS_DICTIONARY_GET(std::string)
MPS_DICTIONARY_GET(Numbers)
MPS_DICTIONARY_GET(Integers)
MPS_DICTIONARY_GET(Words)
MPS_DICTIONARY_GET(Numbers2)
MPS_DICTIONARY_GET(Numbers3)

#undef MPS_DICTIONARY_GET

}  // namespace mps
