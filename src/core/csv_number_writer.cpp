#include "src/core/csv_number_writer.h"

#include <stdexcept>
#include <system_error>
#include <utility>

namespace shipmotion {

CsvNumberWriter::CsvNumberWriter(const std::string& path, const std::string& header, size_t columns)
    : columns_(columns), line_(columns), file_(path) {
  file_.write(header);
  chunk_.reserve(kChunkRows * columns_);
}

CsvNumberWriter::~CsvNumberWriter() {
  // without commit() (an error elsewhere) the rows are not wanted: the blocks waiting are
  // dropped, and nothing may throw from here
  try {
    stop(true);
  } catch (...) {
  }
}

void CsvNumberWriter::add(const std::vector<double>& values) {
  if (values.size() != columns_) {
    throw std::logic_error("CsvNumberWriter: a row of " + std::to_string(values.size()) +
                           " values in a file of " + std::to_string(columns_) + " columns");
  }
  if (failed_.load(std::memory_order_acquire)) throwError();
  chunk_.insert(chunk_.end(), values.begin(), values.end());
  if (chunk_.size() >= kChunkRows * columns_) handOver();
}

void CsvNumberWriter::throwError() {
  chunk_.clear();  // the rows after the failure are dropped
  const std::lock_guard<std::mutex> lock(mutex_);
  std::rethrow_exception(error_);
}

void CsvNumberWriter::handOver() {
  if (in_place_) {  // no thread could be started: written here
    write(chunk_);
    chunk_.clear();
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (!thread_.joinable()) {
    try {
      thread_ = std::thread([this] { run(); });
    } catch (const std::system_error&) {
      // out of threads (a sweep's many runs, a limit): the blocks are written in place
      lock.unlock();
      in_place_ = true;
      handOver();
      return;
    }
  }
  taken_.wait(lock, [this] { return queue_.size() < kQueuedChunks || error_; });
  if (error_) {
    lock.unlock();
    throwError();
  }
  queue_.push_back(std::move(chunk_));
  if (spare_.empty()) {
    chunk_ = std::vector<double>();
  } else {
    chunk_ = std::move(spare_.back());
    spare_.pop_back();
  }
  chunk_.clear();
  chunk_.reserve(kChunkRows * columns_);
  lock.unlock();
  queued_.notify_one();
}

void CsvNumberWriter::write(const std::vector<double>& chunk) {
  text_.clear();
  for (size_t begin = 0; begin < chunk.size(); begin += columns_) {
    line_.clear();
    for (size_t i = begin; i < begin + columns_; ++i) line_.add(chunk[i]);
    text_ += line_.finish();
  }
  file_.write(text_);
}

void CsvNumberWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    queued_.wait(lock, [this] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping, nothing left
    std::vector<double> chunk = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    std::exception_ptr error;
    try {
      write(chunk);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    spare_.push_back(std::move(chunk));
    taken_.notify_one();
    if (error) {
      error_ = error;
      failed_.store(true, std::memory_order_release);
      queue_.clear();
      return;
    }
  }
}

void CsvNumberWriter::stop(bool discard) {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    if (discard) queue_.clear();
  }
  queued_.notify_one();
  thread_.join();
}

void CsvNumberWriter::commit() {
  stop(false);  // the blocks handed over are written
  if (error_) std::rethrow_exception(error_);
  if (!chunk_.empty()) write(chunk_);
  chunk_.clear();
  file_.commit();
}

}  // namespace shipmotion
