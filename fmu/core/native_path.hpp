#pragma once

#include <string>

namespace vh::fmu {

// Paths as the host platform spells them, for the FMU's resources: on Windows a drive letter
// ("C:/", "C:\") or a UNC share ("\\server\share") makes a path absolute, on every other platform
// a leading '/'.
bool isAbsoluteNativePath(const std::string& path);

// The path without separators at its end (a root, "/" or "C:/", stays).
std::string withoutTrailingSeparators(std::string path);

// The path of a file URI's path part ("/C:/dir" on Windows gives "C:/dir"; elsewhere unchanged).
std::string nativePathOfUriPath(std::string uri_path);

}  // namespace vh::fmu
