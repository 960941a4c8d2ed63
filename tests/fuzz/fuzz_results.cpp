// Fuzz target: the results folders that `ranav merge` and `--resume` read.
// Input: provenance.json "\n%%\n" trials.jsonl, optionally followed by a
// second folder's two files in the same way. The files are written into a
// temporary folder per shard; then merge's reading and checking, the tables
// merge writes from the records, and --resume's reading of trials.jsonl run
// on them.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/shard_merge.hpp"
#include "common/error.hpp"
#include "fuzz_input.hpp"
#include "metrics/failure_analysis.hpp"
#include "metrics/results_io.hpp"
#include "metrics/summary.hpp"

namespace fs = std::filesystem;

namespace {

/// A scratch folder for this process, removed at exit.
const fs::path& scratch() {
  static const fs::path dir = [] {
    // In memory when the system has /dev/shm: every input is written there twice.
    const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    std::string tmpl = (base / "ranav-fuzz-results-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) std::abort();
    std::atexit([] { std::error_code ec; fs::remove_all(scratch(), ec); });
    return fs::path(tmpl);
  }();
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) std::abort();
}

void tables(std::vector<ranav::TrialRecord> records) {
  const auto rows = ranav::summarize(records);
  ranav::summary_csv(rows);
  ranav::summary_text_table(rows);
  ranav::summary_markdown_table(rows);
  ranav::failure_analysis_markdown(ranav::analyse_failures(records));
  ranav::records_to_jsonl(std::move(records));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = ranav::fuzz::split_parts(data, size, 4);
  std::vector<std::string> dirs;
  for (size_t i = 0; i < parts.size(); i += 2) {
    const fs::path dir = scratch() / ("shard" + std::to_string(i / 2));
    fs::create_directories(dir);
    write(dir / "provenance.json", parts[i]);
    write(dir / "trials.jsonl", i + 1 < parts.size() ? parts[i + 1] : "");
    dirs.push_back(dir.string());
  }
  try {
    tables(ranav::read_shards(dirs).records);
  } catch (const ranav::InputError&) {
  }
  try {
    // --resume: a truncated last line is tolerated, the rest must be records.
    std::vector<ranav::TrialRecord> records =
        ranav::read_trials_jsonl((fs::path(dirs[0]) / "trials.jsonl").string(), true);
    for (const auto& r : records) ranav::record_key(r);
    ranav::records_to_jsonl(std::move(records));
  } catch (const ranav::InputError&) {
  }
  return 0;
}
