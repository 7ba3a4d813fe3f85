// Rows of numbers written as CSV lines to an AtomicFile, each number in its shortest exact
// text (CsvNumberLine). The values of kChunkRows rows are gathered, then formatted and
// written as one block; from the first full block on, that is done by a thread of the
// writer's own while the caller goes on (the run of a long simulation: formatting is about
// a tenth of an hour of the bench barge at 1 s rows), with at most kQueuedChunks blocks
// waiting. A short file never starts the thread. The bytes are the same either way.
//
// A write that fails on the thread is thrown by the first add() after it (or by commit()):
// the caller's run stops within the few blocks the thread was behind, and the rows after
// the failure are dropped. When no thread can be started, the blocks are written in the
// caller's thread. Without commit() (an error elsewhere) the destructor drops the blocks
// waiting, stops the thread and the AtomicFile removes its temporary.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "src/core/csv_number_line.h"
#include "src/core/output_files.h"

namespace shipmotion {

class CsvNumberWriter {
 public:
  // small blocks: the few buffers in flight are reused, where blocks of 256 rows (70 KiB at
  // the 35 columns of a cargo run) took fresh pages, each a page fault of several
  // microseconds on the 2-core VM (bench/compare_with_scipy.sh: 1 ms of a 52 ms run). A file
  // of a block or more starts the thread (of 256 rows or more before: a sweep's cases of
  // 32-255 rows now pay its start, about 0.1 ms each)
  static constexpr size_t kChunkRows = 32;
  static constexpr size_t kQueuedChunks = 4;

  // the header line (with its "\n") is written at once
  CsvNumberWriter(const std::string& path, const std::string& header, size_t columns);
  ~CsvNumberWriter();
  CsvNumberWriter(const CsvNumberWriter&) = delete;
  CsvNumberWriter& operator=(const CsvNumberWriter&) = delete;

  // the next row, `columns` values
  void add(const std::vector<double>& values);
  // every row written, then the rename (AtomicFile::commit)
  void commit();
  // the thread has started (the file has had a full block of rows)
  bool isInBackground() const { return thread_.joinable(); }

 private:
  const size_t columns_;
  CsvNumberLine line_;                      // the thread's while it runs
  AtomicFile file_;                         // the thread's while it runs
  std::string text_;                        // a block's lines
  std::vector<double> chunk_;               // the rows not yet handed over
  std::vector<std::vector<double>> spare_;  // handed back by the thread, for reuse

  std::mutex mutex_;
  std::condition_variable queued_, taken_;
  std::deque<std::vector<double>> queue_;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};  // error_ is set: read by add() without the lock
  bool in_place_ = false;            // no thread could be started
  std::thread thread_;

  void handOver();
  [[noreturn]] void throwError();
  void write(const std::vector<double>& chunk);
  void run();
  // lets the thread finish the blocks waiting (or drops them) and joins it
  void stop(bool discard);
};

}  // namespace shipmotion
