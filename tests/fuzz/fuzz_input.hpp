// Shared helpers of the fuzz targets: splitting one fuzz input into the
// several files or arguments a parser reads, and the contract every target
// checks — a parser either succeeds or throws InputError; any other exception
// escapes LLVMFuzzerTestOneInput and libFuzzer reports it as a crash.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ranav::fuzz {

/// The line that separates the parts of one input (e.g. a scenario and its
/// --set overrides, a provenance.json and its trials.jsonl).
inline const std::string kPartSeparator = "\n%%\n";

/// Splits `data` at every kPartSeparator, into at most `max_parts` parts (the
/// last part keeps any further separators).
inline std::vector<std::string> split_parts(const uint8_t* data, size_t size, size_t max_parts) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  size_t start = 0;
  while (parts.size() + 1 < max_parts) {
    const size_t at = all.find(kPartSeparator, start);
    if (at == std::string::npos) break;
    parts.push_back(all.substr(start, at - start));
    start = at + kPartSeparator.size();
  }
  parts.push_back(all.substr(start));
  return parts;
}

/// The lines of `text` (without "\n").
inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t nl = text.find('\n', start);
    lines.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  return lines;
}

}  // namespace ranav::fuzz
