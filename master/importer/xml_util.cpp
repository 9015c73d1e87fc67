#include "xml_util.hpp"

#include <sys/stat.h>

#include <fstream>
#include <sstream>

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

std::string readTextFile(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw Error(path + ": no such file");
  if (!S_ISREG(st.st_mode)) throw Error(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

SourceLines::SourceLines(const std::string& text) {
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines_.push_back(text.substr(start, end - start));
    start = end + 1;
  }
}

int SourceLines::startLine(int endLine, const char* elementName) const {
  if (endLine < 1 || static_cast<std::size_t>(endLine) > lines_.size() || !elementName) return endLine;
  const std::string open = std::string("<") + elementName;
  for (int l = endLine; l >= 1 && l > endLine - 200; --l) {
    const std::string& line = lines_[static_cast<std::size_t>(l - 1)];
    for (std::size_t p = line.find(open); p != std::string::npos; p = line.find(open, p + 1)) {
      const std::size_t after = p + open.size();
      if (after == line.size() || line[after] == ' ' || line[after] == '>' || line[after] == '/' ||
          line[after] == '\t' || line[after] == '\r')
        return l;
    }
  }
  return endLine;
}

int SourceLines::startLine(const xmlNode* n) const {
  if (!n) return 0;
  return startLine(lineOf(n), reinterpret_cast<const char*>(n->name));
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
  XmlDocPtr doc(
      xmlCtxtReadMemory(ctxt.get(), xml.data(), static_cast<int>(xml.size()), name.c_str(), nullptr, kXmlParseOptions));
  if (!doc || !ctxt->wellFormed) throw Error(lastErrorText(ctxt.get(), name));
  return doc;
}

}  // namespace flexflight::master::detail
