#include "xml_util.hpp"

#include <cstring>

#include "flexflight/master/error.hpp"

namespace flexflight::master::xml {
namespace {

struct FirstError {
  bool set = false;
  std::string file;
  int line = 0;
  std::string message;
};

// Structured error handler installed on the parser context only (no process-wide handler):
// keeps the first error, which names the real culprit; later ones are usually consequences.
void onError(void* userData, xmlError* e) {
  auto* ctxt = static_cast<xmlParserCtxt*>(userData);
  auto* first = static_cast<FirstError*>(ctxt->_private);
  if (!first || first->set || !e || e->level < XML_ERR_ERROR) return;
  first->set = true;
  first->line = e->line;
  first->message = e->message ? e->message : "unknown XML error";
  while (!first->message.empty() && (first->message.back() == '\n' || first->message.back() == ' '))
    first->message.pop_back();
}

}  // namespace

DocPtr parseFile(const std::filesystem::path& file) {
  std::unique_ptr<xmlParserCtxt, void (*)(xmlParserCtxt*)> ctxt(xmlNewParserCtxt(), xmlFreeParserCtxt);
  if (!ctxt) throw Error(file.string() + ": cannot create an XML parser (out of memory)");
  FirstError first;
  ctxt->_private = &first;
  ctxt->sax->serror = onError;
  const int options = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOWARNING;
  DocPtr doc(xmlCtxtReadFile(ctxt.get(), file.c_str(), nullptr, options));
  if (first.set || !doc || !ctxt->wellFormed) {
    std::string msg = first.set ? first.message : "not well-formed";
    throw Error(file.string() + ":" + std::to_string(first.set ? first.line : 0) + ": malformed XML: " + msg);
  }
  return doc;
}

bool is(const xmlNode* n, const char* ns, const char* name) {
  if (!n || n->type != XML_ELEMENT_NODE) return false;
  if (std::strcmp(reinterpret_cast<const char*>(n->name), name) != 0) return false;
  if (!ns) return true;
  return n->ns && n->ns->href && std::strcmp(reinterpret_cast<const char*>(n->ns->href), ns) == 0;
}

std::string localName(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }

std::string qualifiedName(const xmlNode* n) {
  std::string s;
  if (n->ns && n->ns->prefix) s = std::string(reinterpret_cast<const char*>(n->ns->prefix)) + ":";
  return s + localName(n);
}

std::vector<xmlNode*> children(xmlNode* parent) {
  std::vector<xmlNode*> out;
  for (xmlNode* c = parent ? parent->children : nullptr; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE) out.push_back(c);
  return out;
}

std::optional<std::string> attr(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetNoNsProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

std::vector<std::string> attrNames(const xmlNode* n) {
  std::vector<std::string> out;
  for (const xmlAttr* a = n->properties; a; a = a->next)
    if (!a->ns) out.emplace_back(reinterpret_cast<const char*>(a->name));
  return out;
}

SourceLocation where(const std::filesystem::path& file, const xmlNode* n) {
  return {file.string(), xmlGetLineNo(n)};
}

}  // namespace flexflight::master::xml
