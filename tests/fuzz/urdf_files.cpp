#include "urdf_files.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vh::fuzz {
namespace {

void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) fail("cannot write " + path);
}

// Replaces the number that starts at or after `at` by an odd one.
void replaceNumber(std::string& text, std::size_t at, Prng& prng) {
  static const std::vector<std::string> odd = {
      "nan",    "inf", "-inf", "-1",      "0",    "-0",    "1e308",    "1e-300",
      "-1e308", "abc", "",     "1e99999", "0x10", "3.4.5", "4.9e-324", "100000000"};
  std::size_t begin = at;
  while (begin < text.size() && !std::isdigit(static_cast<unsigned char>(text[begin]))) ++begin;
  if (begin >= text.size()) return;
  if (begin > 0 && text[begin - 1] == '-') --begin;
  std::size_t end = begin + 1;
  while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) ||
                               text[end] == '.' || text[end] == 'e' || text[end] == '-'))
    ++end;
  text.replace(begin, end - begin, prng.pick(odd));
}

}  // namespace

UrdfFiles makeUrdfFiles(const std::string& resources_directory) {
  UrdfFiles f;
  f.original = resources_directory + "/virtual_human.urdf";
  std::ifstream in(f.original, std::ios::binary);
  if (!in) fail("cannot read " + f.original);
  std::stringstream text;
  text << in.rdbuf();
  f.original_text = text.str();

  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/vh-fuzz-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) fail("mkdtemp " + pattern);
  f.directory = pattern;
  const std::string d = f.directory + "/";

  const std::string copy = d + "copy of 100% body.urdf";  // a space and a '%' in the name
  writeFile(copy, f.original_text);
  if (symlink(f.original.c_str(), (d + "link.urdf").c_str()) != 0) fail("symlink");
  f.same_body = {f.original, copy, d + "link.urdf"};

  const std::string fifo = d + "fifo.urdf";
  if (mkfifo(fifo.c_str(), 0600) != 0) fail("mkfifo " + fifo);
  const std::string directory = d + "directory.urdf";
  if (mkdir(directory.c_str(), 0700) != 0) fail("mkdir " + directory);
  const std::string big = d + "big.urdf";  // 100 MB, sparse: no disk space used
  writeFile(big, f.original_text);
  if (truncate(big.c_str(), 100LL << 20) != 0) fail("truncate " + big);
  if (symlink("/dev/zero", (d + "zero.urdf").c_str()) != 0) fail("symlink");
  if (symlink((d + "loop.urdf").c_str(), (d + "loop.urdf").c_str()) != 0) fail("symlink");
  if (symlink(fifo.c_str(), (d + "fifo-link.urdf").c_str()) != 0) fail("symlink");
  f.refused = {d + "missing.urdf",
               "/nonexistent/%s%n%d/body.urdf",
               fifo,
               d + "fifo-link.urdf",
               directory,
               "/dev/zero",
               d + "zero.urdf",
               big,
               d + "loop.urdf",
               "/",
               "relative/missing.urdf"};
  writeFile(d + "empty.urdf", "");
  f.not_urdf = {d + "empty.urdf", "/proc/self/mem", "/proc/self/status"};
  return f;
}

void removeUrdfFiles(const UrdfFiles& files) {
  if (files.directory.empty()) return;
  std::error_code ignored;
  std::filesystem::remove_all(files.directory, ignored);
}

std::string writeDamagedUrdf(const UrdfFiles& files, Prng& prng, const std::string& name) {
  std::string text = files.original_text;
  const int damages = static_cast<int>(prng.between(1, 4));
  for (int k = 0; k < damages && !text.empty(); ++k) {
    const std::size_t at = prng.below(text.size());
    const std::size_t length = 1 + prng.below(std::min<std::size_t>(200, text.size() - at));
    switch (prng.below(7)) {
      case 0:  // bits flipped
        for (int b = 0; b < 1 + static_cast<int>(prng.below(8)); ++b)
          text[prng.below(text.size())] ^= static_cast<char>(1 << prng.below(8));
        break;
      case 1:
        text.erase(at, length);
        break;
      case 2:
        if (text.size() + length < files.original_text.size() * 3 / 2)
          text.insert(at, text.substr(at, length));
        break;
      case 3:
        for (std::size_t i = at; i < at + length && i < text.size(); ++i)
          text[i] = static_cast<char>(prng.below(256));
        break;
      case 4:
        text.resize(at);
        break;
      default:  // most damage where it keeps the file a URDF: odd masses, inertias, limits
        replaceNumber(text, at, prng);
        break;
    }
  }
  const std::string path = files.directory + "/" + name;
  writeFile(path, text);
  return path;
}

}  // namespace vh::fuzz
