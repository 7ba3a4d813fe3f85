#include "src/core/output_files.h"

#include "src/core/csv_number_line.h"

#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace shipmotion {

namespace {

// the process's umask, read without changing it (umask(2) would race with other threads
// creating files): from /proc/self/status on Linux, 022 when that is not there
mode_t currentUmask() {
  static const mode_t mask = [] {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
      if (line.rfind("Umask:", 0) == 0)
        return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
    }
    return static_cast<mode_t>(022);
  }();
  return mask;
}

void createParentDirectories(const std::filesystem::path& target) {
  if (!target.has_parent_path()) return;
  std::error_code ec;
  std::filesystem::create_directories(target.parent_path(), ec);
  if (ec)
    throw std::runtime_error("cannot create directory '" + target.parent_path().string() +
                             "': " + ec.message());
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  createParentDirectories(target);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string pattern = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0)
    throw std::runtime_error("cannot write '" + path + "': cannot create a temporary file in '" +
                             dir.string() + "': " + std::strerror(errno));
  tmp_ = pattern;
  // mkstemp creates mode 0600; a result file gets the usual 0666 less the umask
  ::fchmod(fd, 0666 & ~currentUmask());
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const int error = errno;
    ::close(fd);
    ::unlink(tmp_.c_str());
    throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(error));
  }
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFile::write(const std::string& text) {
  if (!file_) throw std::runtime_error("cannot write '" + path_ + "': already committed");
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size())
    throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(errno));
}

void AtomicFile::commit() {
  if (!file_) throw std::runtime_error("cannot write '" + path_ + "': already committed");
  const bool flushed = std::fflush(file_) == 0;
  const int error = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed)
    throw std::runtime_error("cannot write '" + tmp_ +
                             "': " + std::strerror(flushed ? errno : error));
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + tmp_ + "' to '" + path_ +
                             "': " + std::strerror(errno));
  tmp_.clear();
}

void writeFileAtomic(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  file.write(content);
  file.commit();
}

OutputFolderLock::OutputFolderLock(const std::string& dir) {
  namespace fs = std::filesystem;
  path_ = (fs::path(dir) / fileName()).string();
  createParentDirectories(path_);
  for (int attempt = 0;; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0)
      throw std::runtime_error("cannot lock the output folder '" + dir + "': cannot open '" +
                               path_ + "': " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      char holder[128] = {};
      const ssize_t n = ::pread(fd, holder, sizeof holder - 1, 0);
      ::close(fd);
      std::string who(holder, n > 0 ? static_cast<size_t>(n) : 0);
      while (!who.empty() && (who.back() == '\n' || who.back() == '\r')) who.pop_back();
      if (error == EWOULDBLOCK)
        throw OutputFolderBusy("output folder '" + dir + "' is in use by another shipmotion run" +
                               (who.empty() ? "" : " (" + who + ")") +
                               "; wait until it ends or choose another --out");
      throw std::runtime_error("cannot lock the output folder '" + dir +
                               "': " + std::strerror(error));
    }
    // the holder before us may have removed the file between our open and our flock: then
    // this lock is on a file nobody else sees; start again on the file now at the path
    struct stat opened {
    }, current{};
    if (::fstat(fd, &opened) == 0 && ::stat(path_.c_str(), &current) == 0 &&
        opened.st_dev == current.st_dev && opened.st_ino == current.st_ino) {
      fd_ = fd;
      break;
    }
    ::close(fd);
    if (attempt >= 100)
      throw std::runtime_error("cannot lock the output folder '" + dir +
                               "': its lock file keeps changing");
  }
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const std::string owner =
      "pid " + std::to_string(::getpid()) + (host[0] ? std::string(" on ") + host : "") + "\n";
  // without the note the lock holds all the same; a refused run's message names no pid
  const bool noted = ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, owner.data(), owner.size(), 0) ==
                                                     static_cast<ssize_t>(owner.size());
  static_cast<void>(noted);
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ < 0) return;
  // removed while still locked, so that a waiting opener sees a changed file and retries
  ::unlink(path_.c_str());
  ::close(fd_);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "': " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0.0) return "0";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

void appendCsvNumber(std::string& out, double value) {
  char buffer[kCsvNumberMaxSize];
  out.append(buffer, writeCsvNumber(buffer, value));
}

std::string formatCsvNumber(double value) {
  std::string out;
  appendCsvNumber(out, value);
  return out;
}

std::string csvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    line += cells[i];
  }
  return line + '\n';
}

std::string csvLine(const std::vector<double>& values) {
  std::string line;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    appendCsvNumber(line, values[i]);
  }
  return line + '\n';
}

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void CsvTable::addRow(const std::vector<double>& values) {
  assert(values.size() == columns_.size());
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (double v : values) cells.push_back(formatCsvNumber(v));
  rows_.push_back(std::move(cells));
}

void CsvTable::addTextRow(std::vector<std::string> cells) {
  assert(cells.size() == columns_.size());
  rows_.push_back(std::move(cells));
}

namespace {
void appendLine(std::string& out, const std::vector<std::string>& cells) {
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += cells[i];
  }
  out += '\n';
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  size_t begin = 0;
  while (true) {
    const size_t comma = line.find(',', begin);
    cells.push_back(line.substr(begin, comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return cells;
}
}  // namespace

std::string CsvTable::toString() const {
  std::string out;
  appendLine(out, columns_);
  for (const auto& row : rows_) appendLine(out, row);
  return out;
}

void CsvTable::write(const std::string& path) const { writeFileAtomic(path, toString()); }

CsvTable CsvTable::parse(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(what + ": empty CSV file");
  CsvTable table(splitCsvLine(line));
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    auto cells = splitCsvLine(line);
    if (cells.size() != table.columns_.size())
      throw std::runtime_error(what + ":" + std::to_string(line_number) + ": " +
                               std::to_string(cells.size()) + " cells, the header has " +
                               std::to_string(table.columns_.size()));
    table.rows_.push_back(std::move(cells));
  }
  return table;
}

}  // namespace shipmotion
