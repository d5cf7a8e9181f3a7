#include "fmu/core/native_path.hpp"

namespace vh::fmu {
namespace {

bool isSeparator(char ch) {
#ifdef _WIN32
  return ch == '/' || ch == '\\';
#else
  return ch == '/';
#endif
}

#ifdef _WIN32
bool startsWithDrive(const std::string& path, std::size_t at) {
  if (path.size() < at + 2 || path[at + 1] != ':') return false;
  const char letter = path[at];
  return (letter >= 'A' && letter <= 'Z') || (letter >= 'a' && letter <= 'z');
}
#endif

std::size_t rootLength(const std::string& path) {
#ifdef _WIN32
  if (startsWithDrive(path, 0)) return path.size() > 2 && isSeparator(path[2]) ? 3 : 2;
#endif
  return !path.empty() && isSeparator(path[0]) ? 1 : 0;
}

}  // namespace

bool isAbsoluteNativePath(const std::string& path) {
#ifdef _WIN32
  if (startsWithDrive(path, 0)) return path.size() > 2 && isSeparator(path[2]);
  return path.size() > 2 && isSeparator(path[0]) && isSeparator(path[1]);
#else
  return !path.empty() && path[0] == '/';
#endif
}

std::string withoutTrailingSeparators(std::string path) {
  const std::size_t root = rootLength(path);
  while (path.size() > root && isSeparator(path.back())) path.pop_back();
  return path;
}

std::string nativePathOfUriPath(std::string uri_path) {
#ifdef _WIN32
  // RFC 8089: file:///C:/dir has the path "/C:/dir", whose drive letter names the volume.
  if (!uri_path.empty() && uri_path[0] == '/' && startsWithDrive(uri_path, 1)) uri_path.erase(0, 1);
#endif
  return uri_path;
}

}  // namespace vh::fmu
