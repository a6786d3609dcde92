#pragma once
// Splits dictionary text into lexemes: words, "quoted strings", $variables, #directives and the
// punctuation ; { } ( ) [ ], skipping white space and // and /* */ comments, and remembering the
// line and column where each one began. Comments and strings that are not closed are errors
// pointing at where they began.
#include <cstddef>
#include <optional>
#include <string>

#include "core/Error.hpp"

namespace mps {

struct Lexeme {
  enum class Kind { word, string, variable, directive, punctuation, end };
  Kind kind = Kind::end;
  // A string without its quotes (escapes resolved), a variable without '$', a directive without '#'.
  std::string text;
  int line = 0;
  int column = 0;
  bool is(char punctuation) const { return kind == Kind::punctuation && text[0] == punctuation; }
};

class DictionaryTokenizer {
 public:
  DictionaryTokenizer(std::string text, std::string file);

  Lexeme next();
  const Lexeme& peek();

  const std::string& file() const { return file_; }
  SourcePosition where(const Lexeme& lexeme) const { return {file_, lexeme.line, lexeme.column}; }

 private:
  Lexeme read();
  void skipSpaceAndComments();
  void readWord(Lexeme& lexeme);
  void readString(Lexeme& lexeme);
  void readVariable(Lexeme& lexeme);
  void readDirective(Lexeme& lexeme);

  bool atEnd() const { return pos_ >= text_.size(); }
  char ahead(std::size_t offset) const { return pos_ + offset < text_.size() ? text_[pos_ + offset] : '\0'; }
  void advance();
  int column() const { return static_cast<int>(pos_ - lineStart_) + 1; }
  Error errorAt(const Lexeme& start, const std::string& what) const;

  std::string text_;
  std::string file_;
  std::size_t pos_ = 0;
  std::size_t lineStart_ = 0;
  int line_ = 1;
  std::optional<Lexeme> peeked_;
};

}  // namespace mps
