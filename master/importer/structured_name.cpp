// The structured-name grammar of FMI 2.0 section 2.2.9 (variableNamingConvention="structured"),
// checked by the prose rules (validate_rules.cpp).
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <string>

#include "flexflight/master/validate.hpp"

namespace flexflight::master {

namespace {

// FMI 2.0 section 2.2.9, variableNamingConvention="structured":
//   name       = identifier | "der(" identifier ["," unsignedInteger] ")"
//   identifier = B-name [arrayIndices] {"." B-name [arrayIndices]}
//   B-name     = nondigit {digit | nondigit} | Q-name
//   Q-name     = "'" (Q-char | escape) {Q-char | escape} "'"
//   arrayIndices = "[" unsignedInteger {"," unsignedInteger} "]"
// Returns what is wrong (empty if the name is structured). Indices and the derivative order
// must fit in 32 bits: they become ints in every tool that reads them.
class StructuredName {
 public:
  explicit StructuredName(const std::string& s) : s_(s) {}
  std::string check() {
    if (s_.compare(0, 4, "der(") == 0) {
      pos_ = 4;
      if (!identifier()) return error_;
      if (peek() == ',') {
        ++pos_;
        if (!unsignedInteger("derivative order")) return error_;
      }
      if (peek() != ')') return at("expected ')' closing der(");
      ++pos_;
    } else if (!identifier()) {
      return error_;
    }
    if (pos_ != s_.size()) return at("unexpected character");
    return "";
  }

 private:
  const std::string& s_;
  std::size_t pos_ = 0;
  std::string error_;

  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  bool nul() const { return pos_ >= s_.size(); }
  std::string at(const std::string& what) {
    error_ = what + " at character " + std::to_string(pos_ + 1);
    return error_;
  }
  static bool nondigit(char c) { return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
  static bool digit(char c) { return c >= '0' && c <= '9'; }
  bool identifier() {
    for (;;) {
      if (!bName()) return false;
      if (peek() == '[' && !arrayIndices()) return false;
      if (peek() != '.') return true;
      ++pos_;
    }
  }
  bool bName() {
    if (peek() == '\'') return qName();
    if (nul() || !nondigit(peek())) {
      at(nul() ? "a name part is missing" : "a name part must start with a letter or '_'");
      return false;
    }
    while (!nul() && (nondigit(peek()) || digit(peek()))) ++pos_;
    return true;
  }
  bool qName() {
    static const std::string qchar = "!#$%&()*+,-./:;<>=?@[]^{}|~ ";
    ++pos_;
    std::size_t n = 0;
    while (!nul() && peek() != '\'') {
      const char c = peek();
      if (c == '\\') {
        ++pos_;
        if (nul() || std::string("'\"?\\abfnrtv").find(peek()) == std::string::npos) {
          at("bad escape in a quoted name");
          return false;
        }
      } else if (!nondigit(c) && !digit(c) && qchar.find(c) == std::string::npos) {
        at("character not allowed in a quoted name");
        return false;
      }
      ++pos_;
      ++n;
    }
    if (nul() || n == 0) {
      at(nul() ? "quoted name is not closed" : "empty quoted name");
      return false;
    }
    ++pos_;
    return true;
  }
  bool arrayIndices() {
    ++pos_;
    for (;;) {
      if (!unsignedInteger("array index")) return false;
      if (peek() == ']') {
        ++pos_;
        return true;
      }
      if (peek() != ',') {
        at("expected ',' or ']' in array indices");
        return false;
      }
      ++pos_;
    }
  }
  bool unsignedInteger(const char* what) {
    const std::size_t b = pos_;
    while (!nul() && digit(peek())) ++pos_;
    if (b == pos_) {
      at(std::string("expected an unsigned integer (") + what + ")");
      return false;
    }
    if (pos_ - b > 10 || std::stoull(s_.substr(b, pos_ - b)) > 4294967295ull) {
      pos_ = b;
      at(std::string(what) + " " + s_.substr(b, 20) + " does not fit in 32 bits");
      return false;
    }
    return true;
  }
};

}  // namespace

std::string structuredNameError(const std::string& name) {
  return StructuredName(name).check();
}

}  // namespace flexflight::master
