#pragma once
// A file of records that outlives the process writing it (run/sweep_checkpoint.hpp keeps a long
// sweep's finished units in one): a fixed magic, then records, each
//
//   u64 payload length | u32 CRC-32 of those 8 bytes | u32 CRC-32 of the payload | payload
//
// in the machine's own byte order (the file is read back by the same program on the same
// machine), CRC-32 as zlib computes it (ISO 3309, ITU-T V.42). Each append is one write(2) then
// fdatasync(2), so every record but the last is on the disk whole when the next is written, and
// a kill (SIGKILL) or a power loss can only tear the last one. The reader therefore ignores a
// torn tail, and says where the good records end so that a writer goes on from there:
//   - a last record the file ends inside of (killed while writing it);
//   - a last record whose payload fails its checksum and ends where the file ends (its length
//     written, its bytes not all: what a power loss may leave), or a tail of zero bytes only.
// Anything else that fails is a corrupt file, an InputError naming the file and the byte offset
// of the bad record: a record whose length fails its checksum (while what follows is not all
// zero), or whose payload fails its checksum while more of the file follows it.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hydrobem {

struct RecordFile {
  std::vector<std::string> records;     // the good ones, in file order
  std::vector<std::uint64_t> offsets;   // the byte offset of each one's length field
  std::uint64_t end = 0;                // where the last good record ends (the magic's end if none)
  std::uint64_t torn_bytes = 0;         // what follows `end`: a torn record, ignored
};

// Reads a record file that starts with `magic`. A file shorter than the magic and a prefix of it
// (killed while creating it) has no record. Throws InputError (the file; the byte offset in the
// message) for a file that cannot be read, another magic, or a corrupt record (above).
RecordFile read_record_file(const std::filesystem::path& path, std::string_view magic);

// Whether a RecordWriter (of this process or another) holds the file at `path` now.
bool record_file_in_use(const std::filesystem::path& path);

// A record as a record file holds it: its length, their checksums, `payload` (what
// RecordWriter::append writes).
std::string record_bytes(std::string_view payload);

// Appends records to a record file, each on the disk before append() returns. A writer holds an
// exclusive lock on the file (flock) while it lives: a second writer of the same file, in this
// process or another, is an InputError naming it, and the file is left as it was.
class RecordWriter {
 public:
  // Creates `path` (replacing a file there) holding `magic` only.
  static RecordWriter create(const std::filesystem::path& path, std::string_view magic);
  // Opens the record file `path` to append after its first `end` bytes, cutting what follows (a
  // torn record: RecordFile::end).
  static RecordWriter continue_after(const std::filesystem::path& path, std::uint64_t end);

  RecordWriter(RecordWriter&& other) noexcept;
  RecordWriter& operator=(RecordWriter&& other) noexcept;
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;
  ~RecordWriter();

  // One record, written and flushed to the disk; InputError naming the file when that fails
  // (disk full), the record then possibly torn (the reader ignores it).
  void append(std::string_view payload);
  const std::filesystem::path& path() const { return path_; }

 private:
  RecordWriter(std::filesystem::path path, int fd) : path_(std::move(path)), fd_(fd) {}
  void write_all(std::string_view bytes);
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace hydrobem
