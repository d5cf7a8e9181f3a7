#include "multibody/urdf_file.hpp"

#ifdef _WIN32
#include <filesystem>
#include <fstream>
#include <system_error>
#else
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

#include <cerrno>
#include <cstring>

#include "multibody/model_error.hpp"

namespace vh {
namespace {

std::string tooLarge(const std::string& path, unsigned long long bytes) {
  return "URDF file '" + path + "' has " + std::to_string(bytes) + " bytes, more than the " +
         std::to_string(kMaxUrdfBytes) + " a URDF may have";
}

#ifdef _WIN32

// Windows: the path is UTF-8 (FMI's resource locations are); what it names is checked, then read.
// No FIFOs there; a device (NUL, CON) is not a regular file.
std::string checkedSize(const std::string& path, std::size_t& size) {
  if (path.find('\0') != std::string::npos) return "URDF path contains a NUL character";
  std::error_code error;
  const auto file = std::filesystem::u8path(path);
  const auto status = std::filesystem::status(file, error);
  if (error) return "cannot open URDF file '" + path + "': " + error.message();
  if (!std::filesystem::is_regular_file(status))
    return "URDF file '" + path + "' is not a regular file (a directory or device)";
  const auto bytes = std::filesystem::file_size(file, error);
  if (error) return "cannot stat URDF file '" + path + "': " + error.message();
  if (bytes > kMaxUrdfBytes) return tooLarge(path, bytes);
  size = static_cast<std::size_t>(bytes);
  return "";
}

}  // namespace

std::string urdfFileProblem(const std::string& path) {
  std::size_t size = 0;
  return checkedSize(path, size);
}

std::string readUrdfFile(const std::string& path) {
  std::size_t size = 0;
  const std::string problem = checkedSize(path, size);
  if (!problem.empty()) throw ModelError(problem);
  std::ifstream in(std::filesystem::u8path(path), std::ios::binary);
  if (!in) throw ModelError("cannot open URDF file '" + path + "'");
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));  // it may have shrunk meanwhile
  return text;
}

#else

// Closes the descriptor on every path out.
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Opens without blocking (O_NONBLOCK: a FIFO without a writer does not wait) and checks what
// the descriptor refers to, not the path, so the file cannot change between check and read.
std::string openChecked(const std::string& path, FileDescriptor& file, std::size_t& size) {
  if (path.find('\0') != std::string::npos) return "URDF path contains a NUL character";
  file.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (file.fd < 0) return "cannot open URDF file '" + path + "': " + std::strerror(errno);
  struct stat info {};
  if (::fstat(file.fd, &info) != 0)
    return "cannot stat URDF file '" + path + "': " + std::strerror(errno);
  if (!S_ISREG(info.st_mode))
    return "URDF file '" + path + "' is not a regular file (a directory, FIFO or device)";
  if (info.st_size < 0 || static_cast<unsigned long long>(info.st_size) > kMaxUrdfBytes)
    return tooLarge(path, static_cast<unsigned long long>(info.st_size));
  size = static_cast<std::size_t>(info.st_size);
  return "";
}

}  // namespace

std::string urdfFileProblem(const std::string& path) {
  FileDescriptor file{-1};
  std::size_t size = 0;
  return openChecked(path, file, size);
}

std::string readUrdfFile(const std::string& path) {
  FileDescriptor file{-1};
  std::size_t size = 0;
  const std::string problem = openChecked(path, file, size);
  if (!problem.empty()) throw ModelError(problem);
  std::string text(size, '\0');
  std::size_t done = 0;
  // A regular file never returns EAGAIN; it may still shrink while being read.
  while (done < size) {
    const ssize_t got = ::read(file.fd, &text[done], size - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw ModelError("cannot read URDF file '" + path + "': " + std::strerror(errno));
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  text.resize(done);
  return text;
}

#endif

}  // namespace vh
