// SSP archives (.ssp, SSP 1.0 section 2): a zip with SystemStructure.ssd at its root and the
// files it references below resources/. The master runs a scenario from a loose .ssd; other SSP
// tools (OMSimulator, ...) import the archive, which `flexflight export` writes.
#pragma once

#include <filesystem>
#include <memory>

#include "flexflight/master/scenario.hpp"

namespace flexflight::master {

class FmuArchive;

// Writes `out` (.ssp) from the scenario `ssd`: the .ssd with its FMU and .ssv references pointed
// at copies in resources/, and its vector connections (org.flexflight.connections, which other
// tools ignore) expanded into plain ssd:Connection elements, so the archive is complete SSP 1.0.
// The master's own annotation (org.flexflight.master) stays: other tools skip it. Throws Error
// naming the file or connection at fault (the scenario is checked against the FMUs first);
// nothing is left at `out` then.
void exportSsp(const std::filesystem::path& ssd, const ScenarioOptions& options, const std::filesystem::path& out);

// An .ssp unpacked into a private temporary directory (removed with the object).
class SspArchive {
 public:
  explicit SspArchive(const std::filesystem::path& ssp);  // Error if not a zip or no SystemStructure.ssd
  ~SspArchive();
  SspArchive(const SspArchive&) = delete;
  SspArchive& operator=(const SspArchive&) = delete;
  std::filesystem::path ssd() const { return ssd_; }

 private:
  std::unique_ptr<FmuArchive> zip_;
  std::filesystem::path ssd_;
};

}  // namespace flexflight::master
