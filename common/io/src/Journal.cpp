#include "mapcomm/io/Journal.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "mapcomm/io/Files.hpp"

namespace mapcomm::io {
namespace {

constexpr char kMagic[8] = {'M', 'C', 'J', 'R', 'N', 'L', '0', '1'};
constexpr std::size_t kFrameHeaderBytes = 8;  // u32 length + u32 CRC

std::uint32_t readU32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[2]) << 16 |
         static_cast<std::uint32_t>(p[3]) << 24;
}

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// One framed record: length, CRC, type, data.
std::vector<std::uint8_t> frame(std::uint8_t type, const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> body;
  body.reserve(data.size() + 1);
  body.push_back(type);
  body.insert(body.end(), data.begin(), data.end());
  std::vector<std::uint8_t> out;
  out.reserve(body.size() + kFrameHeaderBytes);
  putU32(out, static_cast<std::uint32_t>(body.size()));
  putU32(out, crc32Of(body.data(), body.size()));
  out.insert(out.end(), body.begin(), body.end());
  return out;
}

std::vector<std::uint8_t> headerData(const JournalHeader& h) {
  JournalRecordWriter w;
  w.text(h.role).u64(h.scenarioHash).u32(h.seed).text(h.framework).text(h.session).u32(h.nonce);
  return w.data();
}

std::string errnoText() { return std::strerror(errno); }

std::string hex(std::uint64_t v) {
  std::ostringstream out;
  out << "0x" << std::hex << v;
  return out.str();
}

}  // namespace

std::uint32_t crc32Of(const std::uint8_t* bytes, std::size_t n) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes at most uInt bytes at once; records are far smaller (kJournalMaxRecordBytes).
  crc = crc32(crc, bytes, static_cast<uInt>(n));
  return static_cast<std::uint32_t>(crc);
}

std::optional<JournalContents> readJournal(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the journal");
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(path + ": cannot read the journal");
  if (file.empty()) return std::nullopt;  // died while creating it
  const std::size_t magicBytes = std::min(file.size(), sizeof kMagic);
  if (std::memcmp(file.data(), kMagic, magicBytes) != 0)
    throw std::runtime_error(path + ": not a mapcomm journal (wrong magic)");
  if (file.size() < sizeof kMagic) return std::nullopt;  // died while creating it

  JournalContents contents;
  std::size_t at = sizeof kMagic;
  bool first = true;
  for (;;) {
    const std::size_t left = file.size() - at;
    if (left < kFrameHeaderBytes) break;
    const std::uint32_t length = readU32(&file[at]);
    const std::uint32_t crc = readU32(&file[at + 4]);
    const bool whole = length >= 1 && length <= kJournalMaxRecordBytes && left - kFrameHeaderBytes >= length;
    if (!whole) break;  // torn: the rest of the record was never written
    const std::uint8_t* body = &file[at + kFrameHeaderBytes];
    if (crc32Of(body, length) != crc) {
      if (first) throw std::runtime_error(path + ": the journal's header record is corrupt (CRC mismatch)");
      break;
    }
    JournalRecord record{body[0], std::vector<std::uint8_t>(body + 1, body + length)};
    at += kFrameHeaderBytes + length;
    if (first) {
      if (record.type != kJournalHeaderType) throw std::runtime_error(path + ": the journal does not start with a header record");
      try {
        JournalRecordReader r(record.data, path + ": journal header");
        JournalHeader& h = contents.header;
        h.role = r.text();
        h.scenarioHash = r.u64();
        h.seed = r.u32();
        h.framework = r.text();
        h.session = r.text();
        h.nonce = r.u32();
        r.finish();
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string(e.what()) + " (not a header of this version)");
      }
      first = false;
    } else {
      contents.records.push_back(std::move(record));
    }
    contents.wholeBytes = at;
  }
  if (first) return std::nullopt;  // the header itself is torn: nothing was journaled
  contents.tornBytes = file.size() - contents.wholeBytes;
  return contents;
}

std::optional<std::string> journalMismatch(const JournalHeader& expected, const JournalHeader& found) {
  auto differs = [](const std::string& field, const std::string& journal, const std::string& run) {
    return "the journal is of another run: " + field + " differs (journal " + journal + ", this run " + run + ")";
  };
  if (found.role != expected.role) return differs("role", "'" + found.role + "'", "'" + expected.role + "'");
  if (found.scenarioHash != expected.scenarioHash)
    return differs("scenario (hash of scenario, --set overrides, map and templates)", hex(found.scenarioHash),
                   hex(expected.scenarioHash));
  if (found.seed != expected.seed) return differs("seed", std::to_string(found.seed), std::to_string(expected.seed));
  if (found.framework != expected.framework)
    return differs("framework", "'" + found.framework + "'", "'" + expected.framework + "'");
  if (found.session != expected.session) return differs("--session", "'" + found.session + "'", "'" + expected.session + "'");
  return std::nullopt;
}

// ---- JournalWriter ------------------------------------------------------------------------------

JournalWriter JournalWriter::create(const std::string& path, const JournalHeader& header, JournalDurability durability) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw MachineFailure(path + ": cannot create the journal: " + errnoText());
  JournalWriter writer(path, fd, durability);
  std::vector<std::uint8_t> bytes(kMagic, kMagic + sizeof kMagic);
  const std::vector<std::uint8_t> record = frame(kJournalHeaderType, headerData(header));
  bytes.insert(bytes.end(), record.begin(), record.end());
  writer.writeAll(bytes);
  if (durability == JournalDurability::PowerLoss) {
    // The new file's directory entry too, so that the journal survives more than a process crash.
    const std::string folder = std::filesystem::path(path).parent_path().string();
    const int dir = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
      ::fsync(dir);
      ::close(dir);
    }
  }
  return writer;
}

JournalWriter JournalWriter::resume(const std::string& path, const JournalContents& contents, JournalDurability durability) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw MachineFailure(path + ": cannot open the journal to append: " + errnoText());
  JournalWriter writer(path, fd, durability);
  if (::ftruncate(fd, static_cast<off_t>(contents.wholeBytes)) != 0 ||
      ::lseek(fd, static_cast<off_t>(contents.wholeBytes), SEEK_SET) < 0 ||
      (durability == JournalDurability::PowerLoss && ::fdatasync(fd) != 0))
    throw MachineFailure(path + ": cannot cut the journal's torn tail: " + errnoText());
  return writer;
}

JournalWriter::JournalWriter(JournalWriter&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(other.fd_),
      durability_(other.durability_),
      appended_(other.appended_),
      appendMs_(std::move(other.appendMs_)) {
  other.fd_ = -1;
}

JournalWriter& JournalWriter::operator=(JournalWriter&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = other.fd_;
    durability_ = other.durability_;
    appended_ = other.appended_;
    appendMs_ = std::move(other.appendMs_);
    other.fd_ = -1;
  }
  return *this;
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::writeAll(const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw MachineFailure(path_ + ": cannot write the journal: " + errnoText());
    done += static_cast<std::size_t>(n);
  }
  if (durability_ == JournalDurability::PowerLoss && ::fdatasync(fd_) != 0)
    throw MachineFailure(path_ + ": cannot sync the journal: " + errnoText());
}

void JournalWriter::append(std::uint8_t type, const std::vector<std::uint8_t>& data) {
  if (type == kJournalHeaderType) throw std::invalid_argument(path_ + ": journal record type 0 is the header's");
  if (data.size() + 1 > kJournalMaxRecordBytes)
    throw std::invalid_argument(path_ + ": journal record of " + std::to_string(data.size()) + " bytes is too large");
  const auto start = std::chrono::steady_clock::now();
  writeAll(frame(type, data));  // one write(2): a SIGKILL leaves all of it or a torn tail
  ++appended_;
  appendMs_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

// ---- record coding ------------------------------------------------------------------------------

JournalRecordWriter& JournalRecordWriter::u8(std::uint8_t v) {
  data_.push_back(v);
  return *this;
}

JournalRecordWriter& JournalRecordWriter::u32(std::uint32_t v) {
  putU32(data_, v);
  return *this;
}

JournalRecordWriter& JournalRecordWriter::u64(std::uint64_t v) {
  u32(static_cast<std::uint32_t>(v));
  return u32(static_cast<std::uint32_t>(v >> 32));
}

JournalRecordWriter& JournalRecordWriter::f64(double v) {
  std::uint64_t bits = 0;
  static_assert(sizeof bits == sizeof v, "IEEE double");
  std::memcpy(&bits, &v, sizeof bits);
  return u64(bits);
}

JournalRecordWriter& JournalRecordWriter::bytes(const std::vector<std::uint8_t>& v) {
  u32(static_cast<std::uint32_t>(v.size()));
  data_.insert(data_.end(), v.begin(), v.end());
  return *this;
}

JournalRecordWriter& JournalRecordWriter::text(const std::string& v) {
  return bytes(std::vector<std::uint8_t>(v.begin(), v.end()));
}

const std::uint8_t* JournalRecordReader::take(std::size_t n) {
  if (data_.size() - at_ < n) throw std::runtime_error(what_ + ": record too short");
  const std::uint8_t* p = data_.data() + at_;
  at_ += n;
  return p;
}

std::uint8_t JournalRecordReader::u8() { return *take(1); }
std::uint32_t JournalRecordReader::u32() { return readU32(take(4)); }

std::uint64_t JournalRecordReader::u64() {
  const std::uint64_t low = u32();
  return low | static_cast<std::uint64_t>(u32()) << 32;
}

double JournalRecordReader::f64() {
  const std::uint64_t bits = u64();
  double v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

std::vector<std::uint8_t> JournalRecordReader::bytes() {
  const std::uint32_t n = u32();
  const std::uint8_t* p = take(n);
  return std::vector<std::uint8_t>(p, p + n);
}

std::string JournalRecordReader::text() {
  const std::vector<std::uint8_t> b = bytes();
  return std::string(b.begin(), b.end());
}

void JournalRecordReader::finish() const {
  if (at_ != data_.size())
    throw std::runtime_error(what_ + ": " + std::to_string(data_.size() - at_) + " unexpected bytes at the end of the record");
}

}  // namespace mapcomm::io
