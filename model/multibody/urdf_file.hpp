// Reading a URDF file the way a master may hand one over: any path at all. Only a regular file
// of bounded size is read, and it is opened without blocking, so a FIFO, a device (/dev/zero)
// or a directory is refused with a message instead of hanging or exhausting memory.
#pragma once

#include <cstddef>
#include <string>

namespace vh {

// A body's URDF is tens of kilobytes (ours: 33 kB); a file above this is not one.
inline constexpr std::size_t kMaxUrdfBytes = 16u << 20;

// Empty if `path` names a readable regular file of at most kMaxUrdfBytes; else why not, naming
// the path. Never blocks.
std::string urdfFileProblem(const std::string& path);

// The file's text; throws ModelError with urdfFileProblem's reason.
std::string readUrdfFile(const std::string& path);

}  // namespace vh
