// Parsing untrusted JSON text without crashing, hanging or recursing deeply:
// size cap, UTF-8 check and a nesting pre-scan before nlohmann::json sees
// the bytes, syntax errors reported as FILE:LINE:COL, duplicate keys and
// non-finite numbers (1e400 parses to inf) found afterwards.
#pragma once
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace ranav {

/// Largest scenario or --set text accepted (bytes).
inline constexpr size_t kMaxJsonBytes = size_t{16} << 20;
/// Deepest nesting of arrays and objects accepted (the format needs 7).
inline constexpr int kMaxJsonDepth = 64;

/// Byte offset of the first byte that is not well-formed UTF-8, or npos.
size_t find_invalid_utf8(std::string_view text);

/// Byte offset of the bracket that nests deeper than `max_depth`, or npos.
size_t find_excess_nesting(std::string_view text, int max_depth = kMaxJsonDepth);

/// "LINE:COL" (1-based, columns in characters) of byte `offset` of `text`.
std::string line_col(std::string_view text, size_t offset);

/// Parses `text` into `out`. On failure returns false and sets `error` to
/// "FILE:LINE:COL: reason" (or "FILE: /pointer: reason" for a duplicate key).
bool parse_json_text(const std::string& text, const std::string& filename, nlohmann::json& out,
                     std::string& error);

/// JSON pointers of the numbers in `doc` that are not finite, in document order.
std::vector<std::string> non_finite_numbers(const nlohmann::json& doc);

}  // namespace ranav
