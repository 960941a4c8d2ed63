// Result files: atomic whole-file writes, and the per-trial JSONL log that is
// appended as trials end so that an interrupted run keeps what it finished.
#pragma once
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "metrics/trial_record.hpp"

namespace ranav {

/// Writes `content` to `path` through a temporary file in the same folder and
/// a rename, so that readers never see a half-written file. Throws
/// std::runtime_error naming the path on failure.
void write_file_atomic(const std::string& path, const std::string& content);

/// Creates `dir` and its parents; throws InputError when it exists as a
/// file, cannot be created or is not writable.
void ensure_directory(const std::string& dir);

/// Appends one JSON line per record and flushes after each (thread-safe).
class JsonlAppender {
 public:
  explicit JsonlAppender(const std::string& path);
  void append(const TrialRecord& r);

 private:
  std::mutex mutex_;
  std::ofstream out_;
  std::string path_;
};

/// Reads every record of a trials.jsonl. Throws InputError "FILE:LINE: reason"
/// for a malformed line, except that a truncated last line (a run killed while
/// writing) is skipped when `tolerate_truncated_tail` is set.
std::vector<TrialRecord> read_trials_jsonl(const std::string& path, bool tolerate_truncated_tail);

/// All records as canonical JSONL (sorted by record_less).
std::string records_to_jsonl(std::vector<TrialRecord> records);

}  // namespace ranav
