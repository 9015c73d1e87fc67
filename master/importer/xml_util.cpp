#include "xml_util.hpp"

#include <sys/stat.h>

#include "flexflight/master/error.hpp"

namespace flexflight::master::detail {

namespace {

struct CtxtDeleter {
  void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

std::string lastErrorText(xmlParserCtxt* ctxt, const std::string& name) {
  const xmlError* e = xmlCtxtGetLastError(ctxt);
  if (!e) return name + ": not well-formed XML";
  std::string msg = e->message ? e->message : "not well-formed XML";
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
  return name + ":" + std::to_string(e->line) + ": " + msg;
}

}  // namespace

std::string baseName(const std::string& path) {
  auto p = path.find_last_of('/');
  return p == std::string::npos ? path : path.substr(p + 1);
}

XmlDocPtr readXmlFile(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw Error(path + ": no such file");
  if (!S_ISREG(st.st_mode)) throw Error(path + ": not a regular file");
  std::unique_ptr<xmlParserCtxt, CtxtDeleter> ctxt(xmlNewParserCtxt());
  if (!ctxt) throw Error(path + ": cannot create an XML parser (out of memory)");
  XmlDocPtr doc(xmlCtxtReadFile(ctxt.get(), path.c_str(), nullptr, kXmlParseOptions));
  if (!doc || !ctxt->wellFormed) throw Error(lastErrorText(ctxt.get(), path));
  return doc;
}

XmlDocPtr readXmlMemory(const std::string& xml, const std::string& name) {
  std::unique_ptr<xmlParserCtxt, CtxtDeleter> ctxt(xmlNewParserCtxt());
  if (!ctxt) throw Error(name + ": cannot create an XML parser (out of memory)");
  XmlDocPtr doc(xmlCtxtReadMemory(ctxt.get(), xml.data(), static_cast<int>(xml.size()), name.c_str(), nullptr,
                                  kXmlParseOptions));
  if (!doc || !ctxt->wellFormed) throw Error(lastErrorText(ctxt.get(), name));
  return doc;
}

}  // namespace flexflight::master::detail
