#include "core/record_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/error.hpp"

namespace hydrobem {
namespace {

// Length (8 bytes), its CRC-32 (4), the payload's CRC-32 (4).
constexpr std::size_t kHeader = 16;

std::uint32_t crc32_of(const char* data, std::size_t size) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes uInt lengths: feed a payload larger than 4 GiB in pieces.
  while (size > 0) {
    const auto piece = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data), piece);
    data += piece;
    size -= piece;
  }
  return static_cast<std::uint32_t>(crc);
}

template <class T>
T load(const char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof value);
  return value;
}

[[noreturn]] void corrupt(const std::filesystem::path& path, std::uint64_t offset,
                          const std::string& what) {
  throw InputError(path.string(), 0, "",
                   "corrupt record at byte offset " + std::to_string(offset) + ": " + what);
}

[[noreturn]] void io_error(const std::filesystem::path& path, const std::string& what) {
  throw InputError(path.string(), 0, "", what + ": " + std::strerror(errno));
}

// Holds an exclusive lock on the open file (flock(2): released when it is closed), so that two
// processes never write one record file at once.
void lock(int fd, const std::filesystem::path& path) {
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return;
  const int error = errno;
  ::close(fd);
  if (error == EWOULDBLOCK) {
    throw InputError(path.string(), 0, "", "another process is writing it (a run of the same output?)");
  }
  errno = error;
  io_error(path, "cannot be locked");
}

}  // namespace

RecordFile read_record_file(const std::filesystem::path& path, std::string_view magic) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot be opened for reading");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path.string(), 0, "", "cannot be read");
  RecordFile file;
  if (bytes.size() < magic.size()) {
    if (magic.substr(0, bytes.size()) != bytes) corrupt(path, 0, "not a file of this kind");
    file.torn_bytes = bytes.size();
    return file;
  }
  if (std::string_view(bytes).substr(0, magic.size()) != magic) {
    corrupt(path, 0, "not a file of this kind");
  }
  std::uint64_t at = magic.size();
  const std::uint64_t size = bytes.size();
  const auto zero_from = [&](std::uint64_t from) {
    return std::all_of(bytes.begin() + static_cast<std::ptrdiff_t>(from), bytes.end(),
                       [](char c) { return c == 0; });
  };
  while (at < size) {
    if (size - at < kHeader) break;  // killed while writing the length: torn
    const char* header = bytes.data() + at;
    const auto length = load<std::uint64_t>(header);
    if (load<std::uint32_t>(header + 8) != crc32_of(header, 8)) {
      if (zero_from(at)) break;  // a power loss's zero-filled tail
      corrupt(path, at, "its length fails its checksum");
    }
    if (length > size - at - kHeader) break;  // the file ends inside the payload: torn
    const char* payload = header + kHeader;
    const std::uint64_t next = at + kHeader + length;
    if (load<std::uint32_t>(header + 12) != crc32_of(payload, length)) {
      if (next == size) break;  // the last record, not all of it on the disk: torn
      corrupt(path, at, "its content fails its checksum (" + std::to_string(length) + " bytes)");
    }
    file.records.emplace_back(payload, length);
    file.offsets.push_back(at);
    at = next;
  }
  file.end = at;
  file.torn_bytes = size - at;
  return file;
}

bool record_file_in_use(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // and with it the lock, if it was taken
  return held;
}

RecordWriter RecordWriter::create(const std::filesystem::path& path, std::string_view magic) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) io_error(path, "cannot be created");
  lock(fd, path);  // before cutting it: not under another writer
  RecordWriter writer(path, fd);
  if (::ftruncate(fd, 0) != 0) io_error(path, "cannot be emptied");
  writer.write_all(magic);
  if (::fdatasync(fd) != 0) io_error(path, "cannot be flushed to the disk");
  return writer;
}

RecordWriter RecordWriter::continue_after(const std::filesystem::path& path, std::uint64_t end) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) io_error(path, "cannot be opened for writing");
  lock(fd, path);
  RecordWriter writer(path, fd);
  if (::ftruncate(fd, static_cast<off_t>(end)) != 0 ||
      ::lseek(fd, static_cast<off_t>(end), SEEK_SET) < 0) {
    io_error(path, "cannot be cut after byte " + std::to_string(end));
  }
  return writer;
}

RecordWriter::RecordWriter(RecordWriter&& other) noexcept
    : path_(std::move(other.path_)), fd_(other.fd_) {
  other.fd_ = -1;
}

RecordWriter& RecordWriter::operator=(RecordWriter&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RecordWriter::~RecordWriter() {
  if (fd_ >= 0) ::close(fd_);
}

std::string record_bytes(std::string_view payload) {
  std::string record(kHeader, '\0');
  const std::uint64_t length = payload.size();
  std::memcpy(record.data(), &length, 8);
  const std::uint32_t length_crc = crc32_of(record.data(), 8);
  const std::uint32_t payload_crc = crc32_of(payload.data(), payload.size());
  std::memcpy(record.data() + 8, &length_crc, 4);
  std::memcpy(record.data() + 12, &payload_crc, 4);
  record.append(payload);
  return record;
}

void RecordWriter::append(std::string_view payload) {
  write_all(record_bytes(payload));
  if (::fdatasync(fd_) != 0) io_error(path_, "cannot be flushed to the disk");
}

void RecordWriter::write_all(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd_, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      io_error(path_, "cannot be written");
    }
    bytes.remove_prefix(static_cast<std::size_t>(written));
  }
}

}  // namespace hydrobem
