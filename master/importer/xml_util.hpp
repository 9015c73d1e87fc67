// Small libxml2 helpers shared by the importer's parser and validator (private header).
#pragma once

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace flexflight::master::detail {

struct XmlDocDeleter {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using XmlDocPtr = std::unique_ptr<xmlDoc, XmlDocDeleter>;

// Parse options: no network, line numbers beyond 65535, errors returned (not printed).
constexpr int kXmlParseOptions = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOERROR | XML_PARSE_NOWARNING;

// Throw Error("<path>: ..."/"<path>:<line>: ...") on a missing file or malformed XML.
XmlDocPtr readXmlFile(const std::string& path);
XmlDocPtr readXmlMemory(const std::string& xml, const std::string& name);

std::string baseName(const std::string& path);

// The whole file as text; Error("<path>: no such file") if it cannot be read.
std::string readTextFile(const std::string& path);

// libxml2 records the line on which an element's start tag ends; messages should name the line
// of its '<'. Searches back from that line for "<name".
class SourceLines {
 public:
  explicit SourceLines(const std::string& text);
  int startLine(int endLine, const char* elementName) const;
  int startLine(const xmlNode* n) const;

 private:
  std::vector<std::string> lines_;
};

inline bool nameIs(const xmlNode* n, const char* name) {
  return n && xmlStrEqual(n->name, reinterpret_cast<const xmlChar*>(name));
}

inline int lineOf(const xmlNode* n) {
  return n ? static_cast<int>(xmlGetLineNo(n)) : 0;
}

inline std::optional<std::string> attr(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetNoNsProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

inline std::vector<const xmlNode*> elementChildren(const xmlNode* n) {
  std::vector<const xmlNode*> out;
  if (!n) return out;
  for (const xmlNode* c = n->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE) out.push_back(c);
  return out;
}

}  // namespace flexflight::master::detail
