// An FMU's files on disk: the .fmu (a zip) unpacked into a private temporary directory that is
// removed again when the archive object goes away. A directory (an already unpacked FMU) is
// used in place and left alone.
#pragma once

#include <string>

namespace flexflight::master {

class FmuArchive {
 public:
  // Throws Error naming the path if it is missing, not a zip, or holds an entry with an absolute
  // path or a ".." component (which would escape the directory).
  explicit FmuArchive(const std::string& fmuPath);
  ~FmuArchive();
  FmuArchive(const FmuArchive&) = delete;
  FmuArchive& operator=(const FmuArchive&) = delete;

  const std::string& fmuPath() const { return fmuPath_; }
  const std::string& directory() const { return dir_; }  // absolute, no trailing '/'
  std::string modelDescriptionPath() const { return dir_ + "/modelDescription.xml"; }
  std::string resourcesDirectory() const { return dir_ + "/resources"; }
  // "file:///abs/dir/resources" (percent-encoded), as fmi2Instantiate expects.
  std::string resourcesUri() const;
  bool isTemporary() const { return owned_; }

 private:
  std::string fmuPath_;
  std::string dir_;
  bool owned_ = false;
};

// True if a zip entry name is safe to extract below a directory (relative, no "..").
bool isSafeEntryName(const std::string& name);

}  // namespace flexflight::master
