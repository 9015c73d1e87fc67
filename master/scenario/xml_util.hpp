// Small libxml2 helpers of the scenario reader (private to master/scenario).
#pragma once

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flexflight/master/scenario.hpp"

namespace flexflight::master::xml {

struct DocDeleter {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using DocPtr = std::unique_ptr<xmlDoc, DocDeleter>;

// Parses a file; malformed XML -> Error "<file>:<line>: malformed XML: <libxml2 message>".
DocPtr parseFile(const std::filesystem::path& file);

bool is(const xmlNode* n, const char* ns, const char* localName);
std::string localName(const xmlNode* n);
std::string qualifiedName(const xmlNode* n);
std::vector<xmlNode*> children(xmlNode* parent);  // element children only
std::optional<std::string> attr(const xmlNode* n, const char* name);
std::vector<std::string> attrNames(const xmlNode* n);
SourceLocation where(const std::filesystem::path& file, const xmlNode* n);

}  // namespace flexflight::master::xml
