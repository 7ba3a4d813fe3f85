#include "src/core/output_files.h"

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

namespace shipmotion {

void writeFileAtomic(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec)
      throw std::runtime_error("cannot create directory '" + target.parent_path().string() +
                               "': " + ec.message());
  }
  const std::string tmp = path + ".tmp";
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) throw std::runtime_error("cannot write '" + tmp + "': " + std::strerror(errno));
  const size_t written = std::fwrite(content.data(), 1, content.size(), file);
  const bool flushed = std::fflush(file) == 0;
  const bool closed = std::fclose(file) == 0;
  if (written != content.size() || !flushed || !closed) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + tmp + "': " + std::strerror(errno));
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  }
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

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void CsvTable::addRow(const std::vector<double>& values) {
  assert(values.size() == columns_.size());
  std::vector<std::string> cells;
  cells.reserve(values.size());
  for (double v : values) cells.push_back(formatNumber(v));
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

JsonValue::JsonValue(bool value) : kind_(Kind::kBool), bool_(value) {}
JsonValue::JsonValue(int value) : kind_(Kind::kNumber), number_(value) {}
JsonValue::JsonValue(long value) : kind_(Kind::kNumber), number_(static_cast<double>(value)) {}
JsonValue::JsonValue(long long value) : kind_(Kind::kNumber), number_(static_cast<double>(value)) {}
JsonValue::JsonValue(unsigned value) : kind_(Kind::kNumber), number_(value) {}
JsonValue::JsonValue(unsigned long value)
    : kind_(Kind::kNumber), number_(static_cast<double>(value)) {}
JsonValue::JsonValue(unsigned long long value)
    : kind_(Kind::kNumber), number_(static_cast<double>(value)) {}
JsonValue::JsonValue(double value) : kind_(Kind::kNumber), number_(value) {}
JsonValue::JsonValue(const char* value) : kind_(Kind::kString), string_(value) {}
JsonValue::JsonValue(std::string value) : kind_(Kind::kString), string_(std::move(value)) {}

JsonValue JsonValue::array() {
  JsonValue v;
  v.kind_ = Kind::kArray;
  return v;
}

JsonValue JsonValue::object() {
  JsonValue v;
  v.kind_ = Kind::kObject;
  return v;
}

JsonValue JsonValue::numbers(const std::vector<double>& values) {
  JsonValue v = array();
  for (double x : values) v.push(x);
  return v;
}

JsonValue JsonValue::raw(std::string json_text) {
  JsonValue v;
  v.kind_ = Kind::kRaw;
  v.string_ = std::move(json_text);
  return v;
}

JsonValue& JsonValue::set(const std::string& key, JsonValue value) {
  assert(kind_ == Kind::kObject);
  for (auto& member : members_) {
    if (member.first == key) {
      member.second = std::move(value);
      return *this;
    }
  }
  members_.emplace_back(key, std::move(value));
  return *this;
}

JsonValue& JsonValue::setFirst(const std::string& key, JsonValue value) {
  assert(kind_ == Kind::kObject);
  for (auto it = members_.begin(); it != members_.end(); ++it) {
    if (it->first == key) {
      members_.erase(it);
      break;
    }
  }
  members_.emplace(members_.begin(), key, std::move(value));
  return *this;
}

JsonValue& JsonValue::push(JsonValue value) {
  assert(kind_ == Kind::kArray);
  items_.push_back(std::move(value));
  return *this;
}

const JsonValue* JsonValue::find(const std::string& key) const {
  for (const auto& member : members_)
    if (member.first == key) return &member.second;
  return nullptr;
}

std::string formatJsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  if (value == 0.0) return "0";
  char buffer[40];
  if (std::fabs(value) < 1e15 && value == std::floor(value)) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
    return buffer;
  }
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string quoteJson(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

void JsonValue::dumpTo(std::string& out, int indent) const {
  const std::string pad(static_cast<size_t>(indent + 2), ' ');
  const std::string close_pad(static_cast<size_t>(indent), ' ');
  switch (kind_) {
    case Kind::kNull: out += "null"; break;
    case Kind::kBool: out += bool_ ? "true" : "false"; break;
    case Kind::kNumber: out += formatJsonNumber(number_); break;
    case Kind::kString: out += quoteJson(string_); break;
    case Kind::kRaw: out += string_; break;
    case Kind::kArray: {
      // arrays of scalars on one line, arrays of containers one item per line
      bool flat = true;
      for (const auto& item : items_)
        if (item.kind_ == Kind::kArray || item.kind_ == Kind::kObject) flat = false;
      if (items_.empty()) {
        out += "[]";
      } else if (flat) {
        out += '[';
        for (size_t i = 0; i < items_.size(); ++i) {
          if (i) out += ", ";
          items_[i].dumpTo(out, indent);
        }
        out += ']';
      } else {
        out += "[\n";
        for (size_t i = 0; i < items_.size(); ++i) {
          out += pad;
          items_[i].dumpTo(out, indent + 2);
          out += i + 1 < items_.size() ? ",\n" : "\n";
        }
        out += close_pad + "]";
      }
      break;
    }
    case Kind::kObject: {
      if (members_.empty()) {
        out += "{}";
        break;
      }
      out += "{\n";
      for (size_t i = 0; i < members_.size(); ++i) {
        out += pad + quoteJson(members_[i].first) + ": ";
        members_[i].second.dumpTo(out, indent + 2);
        out += i + 1 < members_.size() ? ",\n" : "\n";
      }
      out += close_pad + "}";
      break;
    }
  }
}

void JsonValue::dumpCompactTo(std::string& out) const {
  switch (kind_) {
    case Kind::kArray:
      out += '[';
      for (size_t i = 0; i < items_.size(); ++i) {
        if (i) out += ", ";
        items_[i].dumpCompactTo(out);
      }
      out += ']';
      break;
    case Kind::kObject:
      out += '{';
      for (size_t i = 0; i < members_.size(); ++i) {
        if (i) out += ", ";
        out += quoteJson(members_[i].first) + ": ";
        members_[i].second.dumpCompactTo(out);
      }
      out += '}';
      break;
    default: dumpTo(out, 0);
  }
}

std::string JsonValue::dumpCompact() const {
  std::string out;
  dumpCompactTo(out);
  return out;
}

std::string JsonValue::dump() const {
  std::string out;
  dumpTo(out, 0);
  return out + "\n";
}

void writeJsonFile(const std::string& path, const JsonValue& value) {
  writeFileAtomic(path, value.dump());
}

void writeSummary(const std::string& path, JsonValue summary, bool complete) {
  if (summary.getKind() != JsonValue::Kind::kObject) {
    JsonValue wrapped = JsonValue::object();
    wrapped.set("value", std::move(summary));
    summary = std::move(wrapped);
  }
  summary.setFirst("complete", complete);
  writeJsonFile(path, summary);
}

}  // namespace shipmotion
