#include "src/app/sweep_table.h"

#include <filesystem>
#include <map>
#include <regex>

#include "src/app/sweep_cases.h"
#include "src/core/output_files.h"
#include "src/output/run_summary.h"

namespace shipmotion {

namespace {

constexpr const char* kDigestColumn = "sweep_digest";

// a number in a shard table's file name; -1 if beyond int
int shardNumber(const std::string& digits) {
  long long n = 0;
  for (const char c : digits) {
    n = n * 10 + (c - '0');
    if (n > 1000000000) return -1;
  }
  return static_cast<int>(n);
}

}  // namespace

std::string getSweepTablePath(const std::string& out_dir, int shard, int shards) {
  const std::string name = shards == 1 ? std::string("sweep.csv")
                                       : "sweep.shard-" + std::to_string(shard) + "-of-" +
                                             std::to_string(shards) + ".csv";
  return (std::filesystem::path(out_dir) / name).string();
}

std::vector<std::string> getSweepColumns(const SweepSpec& spec) {
  std::vector<std::string> columns = {"case"};
  for (const auto& p : spec.parameters) columns.push_back(p.key);
  columns.push_back("exit_code");
  for (const auto& c : summaryColumns()) columns.push_back(c);
  return columns;
}

std::vector<std::string> makeSweepRow(const SweepSpec& spec, size_t index,
                                      std::vector<std::string> cells, int exit_code,
                                      const std::vector<double>& summary, bool sharded) {
  std::vector<std::string> row = {std::to_string(index)};
  cells.resize(spec.parameters.size());
  row.insert(row.end(), cells.begin(), cells.end());
  row.push_back(std::to_string(exit_code));
  const size_t n = summaryColumns().size();
  for (size_t i = 0; i < n; ++i)
    row.push_back(i < summary.size() ? formatCsvNumber(summary[i]) : "nan");
  if (sharded) row.push_back(spec.digest);
  return row;
}

void writeSweepTable(const SweepSpec& spec, const std::string& out_dir, int shard, int shards,
                     std::vector<std::vector<std::string>> rows) {
  std::vector<std::string> columns = getSweepColumns(spec);
  if (shards > 1) columns.push_back(kDigestColumn);
  CsvTable table(columns);
  for (auto& row : rows) table.addTextRow(std::move(row));
  table.write(getSweepTablePath(out_dir, shard, shards));
}

CsvTable mergeSweepShards(const SweepSpec& spec, const std::string& out_dir) {
  namespace fs = std::filesystem;
  static const std::regex name(R"(sweep\.shard-([0-9]+)-of-([0-9]+)\.csv)");
  std::map<int, std::string> shards;
  int shard_count = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out_dir, ec)) {
    const std::string file = entry.path().filename().string();
    std::smatch m;
    if (!std::regex_match(file, m, name)) continue;
    const int k = shardNumber(m[1].str()), n = shardNumber(m[2].str());
    if (k < 0 || n < 0)
      throw ScenarioError(entry.path().string() + ": not a shard table of this program " +
                          "(shard numbers up to 1000000000); remove it");
    if (shard_count != 0 && n != shard_count)
      throw ScenarioError(out_dir + ": shard tables of different counts (" +
                          std::to_string(shard_count) + " and " + std::to_string(n) +
                          "); remove the stale ones");
    shard_count = n;
    shards[k] = entry.path().string();
  }
  if (ec) throw ScenarioError(out_dir + ": cannot read the directory: " + ec.message());
  if (shard_count == 0)
    throw ScenarioError(out_dir + ": no shard tables sweep.shard-K-of-N.csv to merge");
  for (int k = 0; k < shard_count; ++k)
    if (!shards.count(k))
      throw ScenarioError(out_dir + ": shard " + std::to_string(k) + " of " +
                          std::to_string(shard_count) + " is missing (sweep.shard-" +
                          std::to_string(k) + "-of-" + std::to_string(shard_count) + ".csv)");
  const std::vector<std::string> columns = getSweepColumns(spec);
  std::vector<std::string> shard_columns = columns;
  shard_columns.push_back(kDigestColumn);
  const size_t count = getCaseCount(spec);
  std::vector<std::vector<std::string>> rows(count);
  std::vector<bool> seen(count, false);
  for (const auto& shard : shards) {
    const std::string& file = shard.second;  // C++17 lambdas cannot capture a binding
    CsvTable part = [&] {
      try {
        return CsvTable::parse(readFile(file), file);
      } catch (const std::runtime_error& e) {
        throw ScenarioError(e.what());
      }
    }();
    if (part.getColumns() != shard_columns)
      throw ScenarioError(file + ": its columns differ from this sweep file's" +
                          (part.getColumns() == columns ? " (no sweep_digest column)" : "") +
                          ": rerun this shard");
    for (size_t r = 0; r < part.getRowCount(); ++r) {
      std::vector<std::string> row = part.getRow(r);
      size_t index = 0;
      try {
        index = std::stoul(row[0]);
      } catch (const std::exception&) {
        index = count;
      }
      if (index >= count || seen[index])
        throw ScenarioError(file + ": case '" + row[0] + "' is out of range or repeated");
      if (row.back() != spec.digest)
        throw ScenarioError(file + ": made from another sweep file or base scenario than " +
                            spec.file + " and " + spec.base_file + " are now (" + kDigestColumn +
                            " " + row.back() + ", now " + spec.digest +
                            "); rerun this shard, nothing was merged");
      const std::vector<size_t> choice = caseChoice(spec, index);
      for (size_t k = 0; k < spec.parameters.size(); ++k)
        if (row[1 + k] != spec.parameters[k].cells[choice[k]])
          throw ScenarioError(file + ": case " + row[0] + " has " + spec.parameters[k].key + " = " +
                              row[1 + k] + ", the sweep file " +
                              spec.parameters[k].cells[choice[k]] +
                              "; rerun this shard, nothing was merged");
      row.pop_back();
      seen[index] = true;
      rows[index] = std::move(row);
    }
  }
  for (size_t i = 0; i < count; ++i)
    if (!seen[i])
      throw ScenarioError(out_dir + ": case " + std::to_string(i) + " is in no shard table");
  CsvTable merged(columns);
  for (auto& row : rows) merged.addTextRow(std::move(row));
  merged.write(getSweepTablePath(out_dir, 0, 1));
  return merged;
}

}  // namespace shipmotion
