// The sweep table (src/app/sweep.h): one row per case, written as sweep.csv or as one
// shard's table (with the sweep_digest column), and shard tables merged into sweep.csv.
// Not an interface outside src/app/sweep*.
#pragma once

#include <string>
#include <vector>

#include "src/app/sweep.h"

namespace shipmotion {

// the row of case index: case, its parameter cells, exit_code, the summary values (nan
// where the case has none), and in a shard table the sweep's digest
std::vector<std::string> makeSweepRow(const SweepSpec& spec, size_t index,
                                      std::vector<std::string> cells, int exit_code,
                                      const std::vector<double>& summary, bool sharded);

// writes the table of shard (of shards) to out_dir, rows in case order
void writeSweepTable(const SweepSpec& spec, const std::string& out_dir, int shard, int shards,
                     std::vector<std::vector<std::string>> rows);

}  // namespace shipmotion
