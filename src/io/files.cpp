#include "soc/io/files.hpp"

#include <stdlib.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>
#include <openssl/evp.h>

#include "soc/core/error.hpp"

namespace soc {

std::string read_input_file(const std::filesystem::path& file, const char* what, std::size_t limit) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer; it is
  // rejected below as not a regular file.
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    throw ConfigError(fmt::format("{}: cannot open {}: {}", file.string(), what, std::strerror(errno)));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    throw ConfigError(fmt::format("{}: {} is not a regular file", file.string(), what));
  }
  if (static_cast<std::size_t>(st.st_size) > limit) {
    throw ConfigError(fmt::format("{}: {} has {} bytes; soc reads at most {} MiB", file.string(), what, st.st_size,
                                  limit >> 20));
  }
  // Read to the end rather than trusting st_size (a file can grow while it is read),
  // but never past the limit.
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw ConfigError(fmt::format("{}: cannot read {}: {}", file.string(), what, std::strerror(errno)));
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > limit) {
      throw ConfigError(fmt::format("{}: {} is larger than {} MiB", file.string(), what, limit >> 20));
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

std::string sha256_hex(std::string_view data) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(data.data(), data.size(), digest, &size, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("SHA-256 failed (OpenSSL EVP_Digest)");
  }
  std::string hex;
  hex.reserve(2 * size);
  for (unsigned int i = 0; i < size; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

TempDir::TempDir(std::string_view prefix) {
  std::string pattern = (std::filesystem::temp_directory_path() / (std::string(prefix) + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error(fmt::format("cannot create a temporary folder {}", pattern));
  }
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace soc
