// The record file under a sweep's checkpoint (core/record_file.hpp): records read back as
// written, with their offsets; a record torn at any byte is ignored and the writer goes on after
// the good ones; a zero-filled tail is torn too; a byte flipped in a record before the last is an
// InputError naming the file and the record's byte offset, one flipped in the last record makes
// it torn; a second writer of the file is refused; another magic is refused.
#include "core/record_file.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace hydrobem {
namespace {

constexpr std::string_view kMagic = "test records\n";

std::filesystem::path scratch(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / "hydrobem_record_file_test";
  std::filesystem::create_directories(folder);
  return folder / name;
}

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Three records: text, nothing, and binary bytes with zeros in them.
std::vector<std::string> payloads() {
  return {"the first record", "", std::string("\0\1\2\0\xff binary", 11)};
}

std::filesystem::path three_records(const std::string& name) {
  const auto path = scratch(name);
  RecordWriter writer = RecordWriter::create(path, kMagic);
  for (const std::string& p : payloads()) writer.append(p);
  return path;
}

TEST(RecordFile, RecordsReadBackAsWrittenWithTheirOffsets) {
  const auto path = three_records("three");
  const RecordFile file = read_record_file(path, kMagic);
  EXPECT_EQ(file.records, payloads());
  // Each record is 16 bytes of length and checksums, then its payload.
  const std::vector<std::uint64_t> offsets = {kMagic.size(), kMagic.size() + 16 + 16,
                                              kMagic.size() + 16 + 16 + 16};
  EXPECT_EQ(file.offsets, offsets);
  EXPECT_EQ(file.end, std::filesystem::file_size(path));
  EXPECT_EQ(file.torn_bytes, 0u);
}

// Cut the file at every byte of its last record (a kill while writing it): the first two records
// are read, the torn one ignored, and a writer going on after them leaves a whole file again.
TEST(RecordFile, ATornLastRecordIsIgnoredAndTheWriterGoesOnAfterTheGoodOnes) {
  const auto path = three_records("torn");
  const std::string whole = bytes_of(path);
  const std::uint64_t last = read_record_file(path, kMagic).offsets.back();
  for (std::uint64_t size = last; size < whole.size(); ++size) {
    write_bytes(path, whole.substr(0, size));
    const RecordFile file = read_record_file(path, kMagic);
    ASSERT_EQ(file.records.size(), 2u) << "cut at " << size;
    EXPECT_EQ(file.end, last);
    EXPECT_EQ(file.torn_bytes, size - last);
  }
  RecordWriter::continue_after(path, last).append("instead");
  const RecordFile file = read_record_file(path, kMagic);
  ASSERT_EQ(file.records.size(), 3u);
  EXPECT_EQ(file.records[2], "instead");
  EXPECT_EQ(file.end, std::filesystem::file_size(path));
}

// A power loss may leave the file longer than what reached the disk, the rest zero.
TEST(RecordFile, AZeroFilledTailIsATornRecord) {
  const auto path = three_records("zeros");
  const std::uint64_t size = std::filesystem::file_size(path);
  write_bytes(path, bytes_of(path) + std::string(100, '\0'));
  const RecordFile file = read_record_file(path, kMagic);
  EXPECT_EQ(file.records, payloads());
  EXPECT_EQ(file.end, size);
  EXPECT_EQ(file.torn_bytes, 100u);
}

TEST(RecordFile, AByteFlippedBeforeTheLastRecordIsAnErrorNamingTheFileAndTheOffset) {
  const auto path = three_records("flipped");
  const std::string whole = bytes_of(path);
  const RecordFile good = read_record_file(path, kMagic);
  // In the first record's payload, then in its length.
  for (std::uint64_t at : {good.offsets[0] + 16 + 3, good.offsets[0] + 2}) {
    std::string bad = whole;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    write_bytes(path, bad);
    try {
      read_record_file(path, kMagic);
      FAIL() << "a flipped byte at " << at << " was not seen";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path.string());
      EXPECT_NE(e.message().find("corrupt record at byte offset " + std::to_string(good.offsets[0])),
                std::string::npos)
          << e.message();
    }
  }
  // In the last record's payload: what a power loss may leave of it, so it is torn.
  std::string bad = whole;
  bad[good.offsets[2] + 16 + 1] ^= 0x01;
  write_bytes(path, bad);
  const RecordFile file = read_record_file(path, kMagic);
  EXPECT_EQ(file.records.size(), 2u);
  EXPECT_EQ(file.end, good.offsets[2]);
}

// Two runs of the same output at once would interleave their records: the second writer is
// refused while the first one lives, the file untouched, and welcome once it is gone.
TEST(RecordFile, ASecondWriterOfTheSameFileIsRefused) {
  const auto path = scratch("locked");
  std::optional<RecordWriter> first = RecordWriter::create(path, kMagic);
  first->append("first");
  const std::string before = bytes_of(path);
  EXPECT_THROW(RecordWriter::continue_after(path, kMagic.size()), InputError);
  EXPECT_THROW(RecordWriter::create(path, kMagic), InputError);
  EXPECT_EQ(bytes_of(path), before);
  EXPECT_TRUE(record_file_in_use(path));
  first.reset();
  EXPECT_FALSE(record_file_in_use(path));
  RecordWriter::continue_after(path, std::filesystem::file_size(path)).append("second");
  EXPECT_EQ(read_record_file(path, kMagic).records, (std::vector<std::string>{"first", "second"}));
}

TEST(RecordFile, AnotherMagicIsRefusedAndAPrefixOfItHoldsNoRecord) {
  const auto path = scratch("magic");
  write_bytes(path, "not records at all, and long enough");
  EXPECT_THROW(read_record_file(path, kMagic), InputError);
  write_bytes(path, std::string(kMagic.substr(0, 5)));
  const RecordFile file = read_record_file(path, kMagic);
  EXPECT_TRUE(file.records.empty());
  EXPECT_THROW(read_record_file(scratch("missing"), kMagic), InputError);
}

}  // namespace
}  // namespace hydrobem
