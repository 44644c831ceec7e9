// The journal: records read back as written, a torn tail at every byte offset leaves exactly the
// whole records before it, a resume cuts the tail and appends after it, other runs are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "mapcomm/io/Journal.hpp"

namespace mapcomm {
namespace {

namespace fs = std::filesystem;

io::JournalHeader header() {
  io::JournalHeader h;
  h.role = "actor";
  h.scenarioHash = 0x0123456789abcdefULL;
  h.seed = 7;
  h.framework = "asw";
  h.session = "run-1";
  h.nonce = 0xdeadbeef;
  return h;
}

std::vector<std::uint8_t> recordData(int i) {
  io::JournalRecordWriter w;
  w.u32(static_cast<std::uint32_t>(i)).f64(i * 0.25).bytes(std::vector<std::uint8_t>(static_cast<std::size_t>(i % 7), 0xA5));
  return w.data();
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeAll(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

class JournalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("mapcomm-journal-" + std::to_string(::getpid()));
    fs::create_directories(folder_);
    path_ = (folder_ / "actor.journal").string();
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
  std::string path_;
};

// Both durabilities write the same bytes (PowerLoss only adds the syncs: BothDurabilitiesWriteTheSameBytes);
// the test runs each.
class JournalDurabilityTest : public JournalTest, public ::testing::WithParamInterface<io::JournalDurability> {};
INSTANTIATE_TEST_SUITE_P(BothDurabilities, JournalDurabilityTest,
                         ::testing::Values(io::JournalDurability::ProcessCrash, io::JournalDurability::PowerLoss));

TEST_P(JournalDurabilityTest, ReadsBackWhatWasAppended) {
  {
    io::JournalWriter writer = io::JournalWriter::create(path_, header(), GetParam());
    for (int i = 1; i <= 5; ++i) writer.append(static_cast<std::uint8_t>(i), recordData(i));
    EXPECT_EQ(writer.appended(), 5);
    EXPECT_EQ(writer.appendMs().size(), 5u);
  }
  const auto contents = io::readJournal(path_);
  ASSERT_TRUE(contents);
  EXPECT_EQ(contents->header.role, "actor");
  EXPECT_EQ(contents->header.scenarioHash, 0x0123456789abcdefULL);
  EXPECT_EQ(contents->header.seed, 7u);
  EXPECT_EQ(contents->header.framework, "asw");
  EXPECT_EQ(contents->header.session, "run-1");
  EXPECT_EQ(contents->header.nonce, 0xdeadbeefu);
  ASSERT_EQ(contents->records.size(), 5u);
  for (int i = 1; i <= 5; ++i) {
    const io::JournalRecord& r = contents->records[static_cast<std::size_t>(i - 1)];
    EXPECT_EQ(r.type, i);
    io::JournalRecordReader reader(r.data, "record");
    EXPECT_EQ(reader.u32(), static_cast<std::uint32_t>(i));
    EXPECT_EQ(reader.f64(), i * 0.25);
    EXPECT_EQ(reader.bytes().size(), static_cast<std::size_t>(i % 7));
    EXPECT_NO_THROW(reader.finish());
  }
  EXPECT_EQ(contents->tornBytes, 0u);
  EXPECT_EQ(contents->wholeBytes, fs::file_size(path_));
}

TEST_F(JournalTest, BothDurabilitiesWriteTheSameBytes) {
  std::string written[2];
  const io::JournalDurability durabilities[2] = {io::JournalDurability::ProcessCrash, io::JournalDurability::PowerLoss};
  for (int d = 0; d < 2; ++d) {
    const std::string path = (folder_ / ("durability-" + std::to_string(d) + ".journal")).string();
    {
      io::JournalWriter writer = io::JournalWriter::create(path, header(), durabilities[d]);
      for (int i = 1; i <= 3; ++i) writer.append(static_cast<std::uint8_t>(i), recordData(i));
    }
    {  // and appended after a resume
      const auto contents = io::readJournal(path);
      ASSERT_TRUE(contents);
      io::JournalWriter writer = io::JournalWriter::resume(path, *contents, durabilities[d]);
      for (int i = 4; i <= 5; ++i) writer.append(static_cast<std::uint8_t>(i), recordData(i));
    }
    written[d] = readAll(path);
  }
  EXPECT_GT(written[0].size(), 8u);
  EXPECT_EQ(written[0], written[1]) << "PowerLoss must only add the syncs";
}

TEST_F(JournalTest, TornTailAtEveryByteOffsetKeepsTheWholeRecordsBeforeIt) {
  std::vector<std::uint64_t> ends;  // file size after the header and after each record
  {
    io::JournalWriter writer = io::JournalWriter::create(path_, header());
    ends.push_back(fs::file_size(path_));
    for (int i = 1; i <= 6; ++i) {
      writer.append(static_cast<std::uint8_t>(i), recordData(i));
      ends.push_back(fs::file_size(path_));
    }
  }
  const std::string full = readAll(path_);
  const std::string torn = (folder_ / "torn.journal").string();
  for (std::size_t cut = 0; cut <= full.size(); ++cut) {
    writeAll(torn, full.substr(0, cut));
    const auto contents = io::readJournal(torn);
    if (cut < ends[0]) {
      EXPECT_FALSE(contents) << "cut at " << cut << ": a torn header is no journal yet";
      continue;
    }
    ASSERT_TRUE(contents) << "cut at " << cut;
    std::size_t whole = 0;
    while (whole + 1 < ends.size() && ends[whole + 1] <= cut) ++whole;
    EXPECT_EQ(contents->records.size(), whole) << "cut at " << cut;
    EXPECT_EQ(contents->wholeBytes, ends[whole]) << "cut at " << cut;
    EXPECT_EQ(contents->tornBytes, cut - ends[whole]) << "cut at " << cut;
    for (std::size_t i = 0; i < contents->records.size(); ++i)
      EXPECT_EQ(contents->records[i].data, recordData(static_cast<int>(i) + 1)) << "cut at " << cut;
  }
}

TEST_F(JournalTest, ACorruptLastRecordIsDroppedAndResumeAppendsAfterTheWholeOnes) {
  {
    io::JournalWriter writer = io::JournalWriter::create(path_, header());
    for (int i = 1; i <= 3; ++i) writer.append(1, recordData(i));
  }
  std::string bytes = readAll(path_);
  bytes.back() = static_cast<char>(bytes.back() ^ 0x40);  // a flipped bit in the last record's data
  writeAll(path_, bytes);
  auto contents = io::readJournal(path_);
  ASSERT_TRUE(contents);
  ASSERT_EQ(contents->records.size(), 2u);
  EXPECT_GT(contents->tornBytes, 0u);
  {
    io::JournalWriter writer = io::JournalWriter::resume(path_, *contents);
    writer.append(2, recordData(9));
  }
  contents = io::readJournal(path_);
  ASSERT_TRUE(contents);
  ASSERT_EQ(contents->records.size(), 3u);
  EXPECT_EQ(contents->records[2].type, 2);
  EXPECT_EQ(contents->records[2].data, recordData(9));
  EXPECT_EQ(contents->tornBytes, 0u);
}

TEST_F(JournalTest, RefusesFilesThatAreNotJournals) {
  writeAll(path_, "step,actor_row\n0,1\n");
  try {
    io::readJournal(path_);
    FAIL() << "a CSV file was read as a journal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a mapcomm journal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
  }
  { io::JournalWriter::create(path_, header()); }
  std::string bytes = readAll(path_);
  bytes[bytes.size() - 3] = static_cast<char>(bytes[bytes.size() - 3] ^ 1);  // inside the header record
  writeAll(path_, bytes);
  EXPECT_THROW(io::readJournal(path_), std::runtime_error);
  EXPECT_FALSE(io::readJournal((folder_ / "missing.journal").string()));
}

TEST_F(JournalTest, HeaderOfAnotherRunIsRefusedNamingTheField) {
  const io::JournalHeader mine = header();
  EXPECT_FALSE(io::journalMismatch(mine, mine));
  io::JournalHeader other = mine;
  other.nonce = 1;
  EXPECT_FALSE(io::journalMismatch(mine, other)) << "the nonce is the journal's, not compared";
  other = mine;
  other.seed = 8;
  auto why = io::journalMismatch(mine, other);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("seed differs (journal 8, this run 7)"), std::string::npos) << *why;
  other = mine;
  other.scenarioHash ^= 1;
  why = io::journalMismatch(mine, other);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("scenario"), std::string::npos) << *why;
  other = mine;
  other.framework = "fi";
  why = io::journalMismatch(mine, other);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("framework"), std::string::npos) << *why;
  other = mine;
  other.role = "sensor";
  why = io::journalMismatch(mine, other);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("role"), std::string::npos) << *why;
  other = mine;
  other.session = "run-2";
  why = io::journalMismatch(mine, other);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("--session"), std::string::npos) << *why;
}

TEST_F(JournalTest, RecordReaderRefusesShortAndLongRecords) {
  io::JournalRecordWriter w;
  w.u32(5).text("ab");
  io::JournalRecordReader shortRead(w.data(), "step record");
  shortRead.u32();
  shortRead.text();
  EXPECT_THROW(shortRead.u8(), std::runtime_error);
  io::JournalRecordReader longRead(w.data(), "step record");
  longRead.u32();
  EXPECT_THROW(longRead.finish(), std::runtime_error);
  io::JournalWriter writer = io::JournalWriter::create(path_, header());
  EXPECT_THROW(writer.append(io::kJournalHeaderType, {}), std::invalid_argument);
}

}  // namespace
}  // namespace mapcomm
