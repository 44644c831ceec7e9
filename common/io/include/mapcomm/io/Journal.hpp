#pragma once
// A crash-consistent, append-only journal file (docs/protocol.md, "Restart"): a header record that
// names the run, then one record per event, each written in one write(2) before append() returns
// (and synced to the disk with fdatasync for JournalDurability::PowerLoss). A process killed at
// any instant leaves a file whose records are all whole except, possibly, a torn last one, which
// reading detects (length and CRC-32) and drops.
//
// File layout, all integers little-endian:
//   magic      8 bytes  "MCJRNL01"
//   record*    u32 length n (of type + data), u32 CRC-32 (zlib) of type + data, u8 type, n-1 data bytes
// The first record has type kJournalHeaderType and holds a JournalHeader; the others are the
// caller's (types 1..255, data coded with JournalRecordWriter / read with JournalRecordReader).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mapcomm::io {

/// Which run a journal belongs to. A resume must match every field but the nonce, which it reuses.
struct JournalHeader {
  std::string role;                // "actor" or "sensor"
  std::uint64_t scenarioHash = 0;  // io::LoadedScenario::hash (scenario after --set, map, templates)
  std::uint32_t seed = 0;
  std::string framework;           // "u", "as", "fi", "asw"
  std::string session;             // --session NAME ("" = none)
  std::uint32_t nonce = 0;         // this side's hello nonce, kept across --resume
};

inline constexpr std::uint8_t kJournalHeaderType = 0;
/// Largest record (type + data) accepted, bytes: far above any plan or abstraction; a length
/// field beyond it is read as a torn or corrupt record.
inline constexpr std::uint32_t kJournalMaxRecordBytes = 16u << 20;

struct JournalRecord {
  std::uint8_t type = 0;
  std::vector<std::uint8_t> data;
};

struct JournalContents {
  JournalHeader header;
  std::vector<JournalRecord> records;  // the whole records after the header, in file order
  std::uint64_t wholeBytes = 0;        // file offset just past the last whole record
  std::uint64_t tornBytes = 0;         // bytes after it (a torn or corrupt tail), to be dropped
};

/// CRC-32 (zlib's, as in the record frames) of `n` bytes; n < 4 GiB.
std::uint32_t crc32Of(const std::uint8_t* bytes, std::size_t n);

/// Reads the journal at `path`. Returns nothing if the file does not exist or ends before its
/// header record is whole (the process died while creating it: nothing was journaled). Throws
/// std::runtime_error naming the file if it cannot be read, is not a journal (wrong magic) or its
/// header record is corrupt. Everything after the last whole record is reported in tornBytes.
std::optional<JournalContents> readJournal(const std::string& path);

/// Why a journal with header `found` cannot be resumed by a run with header `expected`: a message
/// naming the first field that differs (role, scenario hash, seed, framework, session) with both
/// values; nothing if they agree. The nonce is not compared.
std::optional<std::string> journalMismatch(const JournalHeader& expected, const JournalHeader& found);

/// What a journal record survives once append() has returned.
enum class JournalDurability {
  ProcessCrash,  // write(2): in the kernel's page cache; survives SIGKILL and any crash of the process
  PowerLoss,     // write(2) then fdatasync(2): on the disk; also survives a kernel crash or power loss
};

/// Appends records to a journal file. Not copyable; closes the file when destroyed.
class JournalWriter {
 public:
  /// Creates `path` (replacing any file there) holding the magic and `header`, durable on return
  /// as `durability` says (PowerLoss also syncs the folder's entry). Throws MachineFailure
  /// (Files.hpp) naming the file on any I/O error.
  static JournalWriter create(const std::string& path, const JournalHeader& header,
                              JournalDurability durability = JournalDurability::ProcessCrash);
  /// Opens the existing journal `path` (read by readJournal) for appending: the file is cut to
  /// `contents.wholeBytes`, dropping a torn tail. Throws MachineFailure naming the file.
  static JournalWriter resume(const std::string& path, const JournalContents& contents,
                              JournalDurability durability = JournalDurability::ProcessCrash);

  JournalWriter(JournalWriter&& other) noexcept;
  JournalWriter& operator=(JournalWriter&& other) noexcept;
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  ~JournalWriter();

  /// Appends one record (type 1..255) in one write(2), then fdatasync(2) for PowerLoss.
  /// Throws MachineFailure naming the file if the write or the sync fails (a write that stopped
  /// part-way leaves a torn last record, which a resume drops), and
  /// std::invalid_argument for type 0 or a record above kJournalMaxRecordBytes.
  void append(std::uint8_t type, const std::vector<std::uint8_t>& data);

  const std::string& path() const { return path_; }
  int appended() const { return appended_; }                 // records appended by this writer
  const std::vector<double>& appendMs() const { return appendMs_; }  // wall time of each append, ms

 private:
  JournalWriter(std::string path, int fd, JournalDurability durability)
      : path_(std::move(path)), fd_(fd), durability_(durability) {}
  void writeAll(const std::vector<std::uint8_t>& bytes);

  std::string path_;
  int fd_ = -1;
  JournalDurability durability_ = JournalDurability::ProcessCrash;
  int appended_ = 0;
  std::vector<double> appendMs_;
};

/// Codes a record's data: little-endian integers, IEEE doubles, length-prefixed byte strings.
class JournalRecordWriter {
 public:
  JournalRecordWriter& u8(std::uint8_t v);
  JournalRecordWriter& u32(std::uint32_t v);
  JournalRecordWriter& i32(std::int32_t v) { return u32(static_cast<std::uint32_t>(v)); }
  JournalRecordWriter& u64(std::uint64_t v);
  JournalRecordWriter& f64(double v);
  JournalRecordWriter& bytes(const std::vector<std::uint8_t>& v);  // u32 length, then the bytes
  JournalRecordWriter& text(const std::string& v);                 // as bytes
  const std::vector<std::uint8_t>& data() const { return data_; }

 private:
  std::vector<std::uint8_t> data_;
};

/// Reads what JournalRecordWriter wrote. Every read throws std::runtime_error("<what>: record
/// too short") past the end; finish() throws if bytes are left over.
class JournalRecordReader {
 public:
  JournalRecordReader(const std::vector<std::uint8_t>& data, std::string what) : data_(data), what_(std::move(what)) {}
  std::uint8_t u8();
  std::uint32_t u32();
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::uint64_t u64();
  double f64();
  std::vector<std::uint8_t> bytes();
  std::string text();
  void finish() const;

 private:
  const std::uint8_t* take(std::size_t n);
  const std::vector<std::uint8_t>& data_;
  std::size_t at_ = 0;
  std::string what_;
};

}  // namespace mapcomm::io
