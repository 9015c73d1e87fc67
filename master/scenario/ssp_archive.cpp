// SSP archives: export of a scenario as a complete .ssp, and unpacking one to run it.
#include "flexflight/master/ssp_archive.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <minizip/zip.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "flexflight/master/error.hpp"
#include "flexflight/master/fmu_archive.hpp"
#include "flexflight/master/model_description.hpp"
#include "xml/xml.hpp"

namespace fs = std::filesystem;

namespace flexflight::master {
namespace {

constexpr const char* kSsdEntry = "SystemStructure.ssd";  // SSP 1.0 section 2: the default entry point

// Files an exported archive carries: resources/<name> -> the file on disk.
class Resources {
 public:
  // The archive name of `file`, unique: an FMU or .ssv of the same name from another folder is
  // refused rather than silently replaced.
  std::string add(const fs::path& file, const std::string& what) {
    const fs::path abs = fs::absolute(file).lexically_normal();
    const std::string name = "resources/" + abs.filename().string();
    auto [it, inserted] = files_.emplace(name, abs);
    if (!inserted && it->second != abs)
      throw Error(what + ": " + abs.string() + " and " + it->second.string() +
                  " have the same file name; an SSP archive keeps them side by side in resources/, rename one");
    return name;
  }
  const std::map<std::string, fs::path>& files() const { return files_; }

 private:
  std::map<std::string, fs::path> files_;
};

std::string readBinary(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw Error(p.string() + ": cannot read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct ZipCloser {
  void operator()(void* z) const { zipClose(z, nullptr); }
};

void writeZip(const fs::path& out, const std::string& ssdText, const Resources& res) {
  const fs::path tmp = out.string() + ".tmp";
  // Entries dated now (local time, as zip stores it), not 1980.
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  tm_zip stamp{};
  stamp.tm_sec = static_cast<uInt>(tm.tm_sec);
  stamp.tm_min = static_cast<uInt>(tm.tm_min);
  stamp.tm_hour = static_cast<uInt>(tm.tm_hour);
  stamp.tm_mday = static_cast<uInt>(tm.tm_mday);
  stamp.tm_mon = static_cast<uInt>(tm.tm_mon);
  stamp.tm_year = static_cast<uInt>(tm.tm_year + 1900);
  std::unique_ptr<void, ZipCloser> z(zipOpen64(tmp.c_str(), APPEND_STATUS_CREATE));
  if (!z) throw Error(tmp.string() + ": cannot create the archive");
  auto entry = [&](const std::string& name, const std::string& bytes) {
    zip_fileinfo info{};
    info.tmz_date = stamp;
    if (zipOpenNewFileInZip64(z.get(), name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr, Z_DEFLATED,
                              Z_DEFAULT_COMPRESSION, bytes.size() > 0xffffffffu) != ZIP_OK ||
        zipWriteInFileInZip(z.get(), bytes.data(), static_cast<unsigned>(bytes.size())) != ZIP_OK ||
        zipCloseFileInZip(z.get()) != ZIP_OK)
      throw Error(tmp.string() + ": cannot write the entry " + name + " (disk full?)");
  };
  try {
    entry(kSsdEntry, ssdText);
    for (const auto& [name, file] : res.files()) entry(name, readBinary(file));
    if (zipClose(z.release(), nullptr) != ZIP_OK) throw Error(tmp.string() + ": cannot finish the archive");
  } catch (...) {
    z.reset();
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, out, ec);
  if (ec) throw Error(out.string() + ": cannot write the archive: " + ec.message());
}

xmlNode* child(xmlNode* parent, const char* local) {
  for (xmlNode* c : xml::children(parent))
    if (xml::is(c, kSsdNamespace, local)) return c;
  return nullptr;
}

// Component sources and parameter-file references -> resources/, recursively (components of
// sub-systems and their bindings included).
void pointAtResources(xmlNode* n, const fs::path& ssdDir, const Scenario& sc, Resources& res) {
  for (xmlNode* c : xml::children(n)) {
    if (xml::is(c, kSsdNamespace, "Component")) {
      const auto name = xml::attr(c, "name");
      const Component* comp = name ? sc.find(*name) : nullptr;
      if (comp) {
        const std::string ref = res.add(comp->fmuPath, "component '" + comp->name + "'");
        xmlSetProp(c, BAD_CAST "source", BAD_CAST ref.c_str());
      }
    } else if (xml::is(c, kSsdNamespace, "ParameterBinding")) {
      if (const auto source = xml::attr(c, "source")) {
        const std::string ref = res.add(ssdDir / *source, "parameter binding source=\"" + *source + "\"");
        xmlSetProp(c, BAD_CAST "source", BAD_CAST ref.c_str());
      }
    }
    pointAtResources(c, ssdDir, sc, res);
  }
}

// The org.flexflight.connections annotation goes (its connections are written out); an
// ssd:Annotations left empty goes with it (the schema wants at least one annotation).
void dropVectorAnnotation(xmlNode* system) {
  xmlNode* annotations = child(system, "Annotations");
  if (!annotations) return;
  for (xmlNode* a : xml::children(annotations))
    if (xml::is(a, kSscNamespace, "Annotation") && xml::attr(a, "type") == std::string(kConnectionsAnnotationType)) {
      xmlUnlinkNode(a);
      xmlFreeNode(a);
    }
  if (xml::children(annotations).empty()) {
    xmlUnlinkNode(annotations);
    xmlFreeNode(annotations);
  }
}

void appendConnections(xmlDoc* doc, xmlNode* system, const std::vector<Connection>& added) {
  if (added.empty()) return;
  xmlNs* ns = xmlSearchNsByHref(doc, system, BAD_CAST kSsdNamespace);
  xmlNode* connections = child(system, "Connections");
  if (!connections) {  // schema order: Connectors, Elements, Connections, ...
    connections = xmlNewDocNode(doc, ns, BAD_CAST "Connections", nullptr);
    xmlNode* elements = child(system, "Elements");
    if (elements)
      xmlAddNextSibling(elements, connections);
    else
      xmlAddChild(system, connections);
  }
  xmlAddChild(connections, xmlNewDocComment(doc, BAD_CAST " expanded from the vector connections (by base name) "));
  for (const auto& k : added) {
    xmlNode* e = xmlNewChild(connections, ns, BAD_CAST "Connection", nullptr);
    xmlSetProp(e, BAD_CAST "startElement", BAD_CAST k.startElement.c_str());
    xmlSetProp(e, BAD_CAST "startConnector", BAD_CAST k.startConnector.c_str());
    xmlSetProp(e, BAD_CAST "endElement", BAD_CAST k.endElement.c_str());
    xmlSetProp(e, BAD_CAST "endConnector", BAD_CAST k.endConnector.c_str());
  }
}

// Every input, output and parameter of each component's FMU as an ssd:Connector (those the
// .ssd declares stay as written). Optional in SSP, but importers such as OMSimulator connect
// and parameterise only declared connectors.
void declareConnectors(xmlDoc* doc, xmlNode* n, const ComponentVariables& vars) {
  for (xmlNode* c : xml::children(n)) {
    declareConnectors(doc, c, vars);
    if (!xml::is(c, kSsdNamespace, "Component")) continue;
    const auto name = xml::attr(c, "name");
    const auto it = name ? vars.find(*name) : vars.end();
    if (it == vars.end()) continue;
    xmlNs* ssd = xmlSearchNsByHref(doc, c, BAD_CAST kSsdNamespace);
    xmlNs* ssc = xmlSearchNsByHref(doc, c, BAD_CAST kSscNamespace);
    if (!ssc) ssc = xmlNewNs(xmlDocGetRootElement(doc), BAD_CAST kSscNamespace, BAD_CAST "ssc");
    xmlNode* connectors = child(c, "Connectors");
    if (!connectors) {  // schema order: the first child of a component
      connectors = xmlNewDocNode(doc, ssd, BAD_CAST "Connectors", nullptr);
      if (c->children)
        xmlAddPrevSibling(c->children, connectors);
      else
        xmlAddChild(c, connectors);
    }
    std::set<std::string> declared;
    for (xmlNode* k : xml::children(connectors))
      if (auto kn = xml::attr(k, "name")) declared.insert(*kn);
    for (const auto& v : *it->second) {
      if (v.causality != Causality::input && v.causality != Causality::output && v.causality != Causality::parameter &&
          v.causality != Causality::calculatedParameter)
        continue;
      if (!declared.insert(v.name).second) continue;
      xmlNode* k = xmlNewChild(connectors, ssd, BAD_CAST "Connector", nullptr);
      xmlSetProp(k, BAD_CAST "name", BAD_CAST v.name.c_str());
      xmlSetProp(k, BAD_CAST "kind", BAD_CAST toString(v.causality));
      xmlNewChild(k, ssc, BAD_CAST toString(v.type), nullptr);
    }
  }
}

// OMSimulator builds a system only from its own annotation (org.openmodelica, read from the
// first annotation of the system): a fixed-step master with the scenario's step.
void addOmsimulatorAnnotation(xmlDoc* doc, xmlNode* system, const Scenario& sc) {
  xmlNs* ssd = xmlSearchNsByHref(doc, system, BAD_CAST kSsdNamespace);
  xmlNs* ssc = xmlSearchNsByHref(doc, system, BAD_CAST kSscNamespace);
  if (!ssc) ssc = xmlNewNs(xmlDocGetRootElement(doc), BAD_CAST kSscNamespace, BAD_CAST "ssc");
  xmlNs* oms = xmlNewNs(xmlDocGetRootElement(doc),
                        BAD_CAST "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
                        BAD_CAST "oms");
  xmlNode* annotations = child(system, "Annotations");
  if (!annotations) annotations = xmlNewChild(system, ssd, BAD_CAST "Annotations", nullptr);
  xmlNode* a = xmlNewDocNode(doc, ssc, BAD_CAST "Annotation", nullptr);
  if (annotations->children)
    xmlAddPrevSibling(annotations->children, a);
  else
    xmlAddChild(annotations, a);
  xmlSetProp(a, BAD_CAST "type", BAD_CAST "org.openmodelica");
  xmlNode* info =
      xmlNewChild(xmlNewChild(a, oms, BAD_CAST "Annotations", nullptr), oms, BAD_CAST "SimulationInformation", nullptr);
  xmlNode* master = xmlNewChild(info, oms, BAD_CAST "FixedStepMaster", nullptr);
  xmlSetProp(master, BAD_CAST "description", BAD_CAST "oms-ma");
  char step[32];
  std::snprintf(step, sizeof step, "%.17g", sc.master.stepSize.value_or(1e-3));
  xmlSetProp(master, BAD_CAST "stepSize", BAD_CAST step);
}

}  // namespace

void exportSsp(const fs::path& ssd, const ScenarioOptions& options, const fs::path& out) {
  Scenario sc = readScenario(ssd, options);
  // The FMUs' variables: vector connections expand against them, and the whole scenario is
  // checked, so that the archive is one this master would run.
  std::map<fs::path, std::vector<VariableDescription>> byFmu;
  ComponentVariables vars;
  for (const auto& c : sc.components) {
    auto& v = byFmu[c.fmuPath];
    if (v.empty()) {
      try {
        const FmuArchive fmu(c.fmuPath.string());
        const ModelDescription md = parseModelDescription(fmu.modelDescriptionPath());
        v.assign(md.variables.begin(), md.variables.end());
      } catch (const Error& e) {
        throw Error(c.where.str() + ": component '" + c.name + "': " + e.what());
      }
    }
    vars[c.name] = &v;
  }
  const std::size_t scalar = sc.connections.size();
  expandVectorConnections(sc, vars);
  validateScenario(sc, vars);

  // Blanks dropped so that the written file is indented throughout, the added connections too.
  xml::DocPtr doc(xmlReadFile(ssd.c_str(), nullptr, xml::kParseOptions | XML_PARSE_NOBLANKS));
  if (!doc) throw Error(ssd.string() + ": cannot read the scenario (malformed XML)");
  xmlNode* root = xmlDocGetRootElement(doc.get());
  xmlNode* system = child(root, "System");
  if (!system) throw Error(ssd.string() + ": no ssd:System element");
  Resources res;
  pointAtResources(root, fs::absolute(ssd).parent_path(), sc, res);
  dropVectorAnnotation(system);
  declareConnectors(doc.get(), root, vars);
  addOmsimulatorAnnotation(doc.get(), system, sc);
  appendConnections(
      doc.get(), system,
      std::vector<Connection>(sc.connections.begin() + static_cast<std::ptrdiff_t>(scalar), sc.connections.end()));
  xmlChar* text = nullptr;
  int size = 0;
  xmlDocDumpFormatMemoryEnc(doc.get(), &text, &size, "UTF-8", 1);
  if (!text) throw Error(out.string() + ": cannot serialise the scenario");
  const std::string ssdText(reinterpret_cast<const char*>(text), static_cast<std::size_t>(size));
  xmlFree(text);
  writeZip(out, ssdText, res);
}

SspArchive::SspArchive(const fs::path& ssp) {
  try {
    zip_ = std::make_unique<FmuArchive>(ssp.string());
  } catch (const Error& e) {
    throw Error(ssp.string() + ": not an SSP archive (" + e.what() + ")");
  }
  ssd_ = fs::path(zip_->directory()) / kSsdEntry;
  if (!fs::is_regular_file(ssd_))
    throw Error(ssp.string() + ": not an SSP archive: it has no " + kSsdEntry + " at its root (SSP 1.0 section 2)");
}

SspArchive::~SspArchive() = default;

}  // namespace flexflight::master
