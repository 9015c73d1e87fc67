// Line-oriented tokenizer for the text formats (modal model file, FE input): skips blank lines
// and '#' comments, reports errors as "<file>:<line>: ...".
#pragma once

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flexflight/modal/modal_model.hpp"

namespace flexflight::modal {

class TextReader {
 public:
  explicit TextReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw FileError(path + ": cannot open (does the file exist?)");
  }
  // Next non-empty, non-comment line as tokens; empty vector at end of file.
  std::vector<std::string> next() {
    std::string s;
    while (std::getline(in_, s)) {
      ++line_;
      const auto hash = s.find('#');
      if (hash != std::string::npos) s.erase(hash);
      std::istringstream is(s);
      std::vector<std::string> t;
      std::string w;
      while (is >> w) t.push_back(w);
      if (!t.empty()) {
        current_ = s;
        return t;
      }
    }
    ++line_;
    current_.clear();
    return {};
  }
  // The current line after its first word.
  std::string rest() const {
    std::istringstream is(current_);
    std::string w, r;
    is >> w;
    std::getline(is, r);
    const auto b = r.find_first_not_of(" \t");
    return b == std::string::npos ? "" : r.substr(b);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw FileError(path_ + ":" + std::to_string(line_) + ": " + what);
  }
  void expectKeyword(const std::vector<std::string>& t, const char* kw, std::size_t n) const {
    if (t.empty()) fail(std::string("unexpected end of file, expected '") + kw + "'");
    if (t[0] != kw || t.size() != n) fail(std::string("expected '") + kw + "' line with " + std::to_string(n - 1) + " value(s)");
  }
  void expectCount(const std::vector<std::string>& t, std::size_t n, const char* what) const {
    if (t.empty()) fail(std::string("unexpected end of file, expected ") + what);
    if (t.size() != n) fail(std::string(what) + ": " + std::to_string(t.size()) + " values, expected " + std::to_string(n));
  }
  double toDouble(const std::string& s, const char* what) const {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0' || errno == ERANGE) fail(std::string("bad number '") + s + "' for " + what);
    return v;
  }
  long toInt(const std::string& s, const char* what) const {
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0' || errno == ERANGE) fail(std::string("bad integer '") + s + "' for " + what);
    return v;
  }
  int line() const { return line_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  int line_ = 0;
  std::string current_;
};

}  // namespace flexflight::modal
