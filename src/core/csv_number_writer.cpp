#include "src/core/csv_number_writer.h"

#include <stdexcept>
#include <utility>

namespace shipmotion {

CsvNumberWriter::CsvNumberWriter(const std::string& path, const std::string& header, size_t columns)
    : columns_(columns), line_(columns), file_(path) {
  file_.write(header);
  chunk_.reserve(kChunkRows * columns_);
}

CsvNumberWriter::~CsvNumberWriter() { stop(); }

void CsvNumberWriter::add(const std::vector<double>& values) {
  if (values.size() != columns_) {
    throw std::logic_error("CsvNumberWriter: a row of " + std::to_string(values.size()) +
                           " values in a file of " + std::to_string(columns_) + " columns");
  }
  chunk_.insert(chunk_.end(), values.begin(), values.end());
  if (chunk_.size() == kChunkRows * columns_) handOver();
}

void CsvNumberWriter::handOver() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  taken_.wait(lock, [this] { return queue_.size() < kQueuedChunks || error_; });
  if (error_) std::rethrow_exception(error_);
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
      queue_.clear();
      return;
    }
  }
}

void CsvNumberWriter::stop() {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  queued_.notify_one();
  thread_.join();
}

void CsvNumberWriter::commit() {
  stop();  // the blocks handed over are written
  if (error_) std::rethrow_exception(error_);
  if (!chunk_.empty()) write(chunk_);
  chunk_.clear();
  file_.commit();
}

}  // namespace shipmotion
