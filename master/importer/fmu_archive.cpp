// Unpacking with libzip into mkdtemp($TMPDIR/flexflight-fmu-XXXXXX).
#include "flexflight/master/fmu_archive.hpp"

#include <sys/stat.h>
#include <zip.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "flexflight/master/error.hpp"

namespace flexflight::master {

namespace fs = std::filesystem;

bool isSafeEntryName(const std::string& name) {
  if (name.empty() || name[0] == '/' || name[0] == '\\') return false;
  if (name.size() > 1 && name[1] == ':') return false;  // "C:..." from a Windows zipper
  std::size_t start = 0;
  while (start <= name.size()) {
    std::size_t end = name.find_first_of("/\\", start);
    if (end == std::string::npos) end = name.size();
    if (name.compare(start, end - start, "..") == 0 && end - start == 2) return false;
    start = end + 1;
  }
  return true;
}

namespace {

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

std::string makeTempDir() {
  const char* tmp = std::getenv("TMPDIR");
  std::string base = tmp && *tmp ? tmp : "/tmp";
  std::string templ = base + "/flexflight-fmu-XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw Error(base + ": cannot create a temporary directory: " + std::strerror(errno));
  return buf.data();
}

void extract(zip_t* z, const std::string& fmuPath, const std::string& dir) {
  const zip_int64_t n = zip_get_num_entries(z, 0);
  // Check every name before writing anything.
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* name = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
    if (!name) throw Error(fmuPath + ": cannot read entry " + std::to_string(i) + ": " + zip_strerror(z));
    if (!isSafeEntryName(name))
      throw Error(fmuPath + ": zip entry \"" + name +
                  "\" has an absolute path or a '..' component; refusing to unpack");
  }
  std::vector<char> buf(1 << 16);
  for (zip_int64_t i = 0; i < n; ++i) {
    const std::string name = zip_get_name(z, static_cast<zip_uint64_t>(i), 0);
    const fs::path target = fs::path(dir) / name;
    std::error_code ec;
    if (name.back() == '/') {
      fs::create_directories(target, ec);
      if (ec) throw Error(fmuPath + ": cannot create " + target.string() + ": " + ec.message());
      continue;
    }
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw Error(fmuPath + ": cannot create " + target.parent_path().string() + ": " + ec.message());
    std::unique_ptr<zip_file_t, ZipFileCloser> in(zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0));
    if (!in) throw Error(fmuPath + ": cannot open entry \"" + name + "\": " + zip_strerror(z));
    std::ofstream out(target, std::ios::binary);
    if (!out) throw Error(fmuPath + ": cannot write " + target.string());
    zip_int64_t got = 0;
    while ((got = zip_fread(in.get(), buf.data(), buf.size())) > 0) out.write(buf.data(), got);
    if (got < 0) throw Error(fmuPath + ": entry \"" + name + "\" is corrupt: " + zip_file_strerror(in.get()));
    if (!out) throw Error(fmuPath + ": cannot write " + target.string() + " (disk full?)");
  }
}

std::string percentEncode(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || std::strchr("/-._~", c))
      out += static_cast<char>(c);
    else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace

FmuArchive::FmuArchive(const std::string& fmuPath) : fmuPath_(fmuPath) {
  struct stat st {};
  if (stat(fmuPath.c_str(), &st) != 0) throw Error(fmuPath + ": no such FMU file (" + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) {
    dir_ = fs::absolute(fmuPath).lexically_normal().string();
    while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
    return;
  }
  int err = 0;
  std::unique_ptr<zip_t, ZipCloser> z(zip_open(fmuPath.c_str(), ZIP_RDONLY, &err));
  if (!z) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw Error(fmuPath + ": not an FMU (cannot open as a zip archive: " + why + ")");
  }
  dir_ = fs::absolute(makeTempDir()).string();
  owned_ = true;
  try {
    extract(z.get(), fmuPath, dir_);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
    throw;
  }
}

FmuArchive::~FmuArchive() {
  if (owned_) {
    std::error_code ec;  // never throw from a destructor; a leftover temp dir is harmless
    fs::remove_all(dir_, ec);
  }
}

std::string FmuArchive::resourcesUri() const {
  return "file://" + percentEncode(resourcesDirectory());
}

}  // namespace flexflight::master
