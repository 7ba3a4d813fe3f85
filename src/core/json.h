// JSON documents of the result files (summary.json, hydrostatics.json, the scenario echo):
// nlohmann-json's ordered_json, whose objects keep their keys in insertion order, so that
// identical inputs give identical bytes. Numbers are written as the shortest text that reads
// back as the same double (a double with an integral value keeps a fraction, "2.0"; an
// integer type is written without one), non-finite numbers as null.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace shipmotion {

using Json = nlohmann::ordered_json;

// pretty-printed with two-space indent and a final newline; strings keep their UTF-8 bytes
// (bytes that are not UTF-8 become U+FFFD, so writing never throws).
std::string dumpJson(const Json& value);

// on one line, no spaces, no final newline; the same byte rule as dumpJson.
std::string dumpJsonLine(const Json& value);

// dumpJson(value) through an AtomicFile (src/core/output_files.h).
void writeJsonFile(const std::string& path, const Json& value);

// summary.json protocol for interrupted runs: "complete" as the first key, before the
// summary's own (a summary that is not an object goes under "value"). The summary is
// written with "complete": false before the run starts and rewritten with "complete": true
// at the end, so a file left by a killed run says so.
Json markComplete(const Json& summary, bool complete);
// writeJsonFile(path, markComplete(summary, complete)).
void writeSummary(const std::string& path, const Json& summary, bool complete);

}  // namespace shipmotion
