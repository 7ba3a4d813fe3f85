#include "src/core/json.h"

#include "src/core/output_files.h"

namespace shipmotion {

std::string dumpJson(const Json& value) {
  return value.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string dumpJsonLine(const Json& value) {
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void writeJsonFile(const std::string& path, const Json& value) {
  writeFileAtomic(path, dumpJson(value));
}

Json markComplete(const Json& summary, bool complete) {
  Json out = Json::object();
  out["complete"] = complete;
  if (!summary.is_object()) {
    out["value"] = summary;
    return out;
  }
  for (const auto& item : summary.items())
    if (item.key() != "complete") out[item.key()] = item.value();
  return out;
}

void writeSummary(const std::string& path, const Json& summary, bool complete) {
  writeJsonFile(path, markComplete(summary, complete));
}

}  // namespace shipmotion
