#pragma once
// Dotted paths into JSON documents, the addresses study files use for overrides:
// "pu.order", "nodes.n", "boundary.0.kind" (a segment of digits indexes an array).
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace pum {

/// "a.b.0" -> {"a", "b", "0"}. Throws InputError(path) on an empty path or an empty segment.
std::vector<std::string> split_json_path(std::string_view path);

/// The value at `path`, or nullptr where a key or an index is missing (or a segment crosses a
/// scalar). Digit segments index arrays; on objects every segment is a key.
const nlohmann::json* find_json_path(const nlohmann::json& root, std::string_view path);

/// Sets the value at `path`, creating missing objects on the way (root included, if null).
/// A null `value` removes the key instead (so an override can drop a key that the new kind of a
/// section does not accept). Digit segments must index an existing array element, or append
/// when equal to the array's size. Throws InputError(path, what was in the way).
void set_json_path(nlohmann::json& root, std::string_view path, nlohmann::json value);

/// A short rendering of a value for error messages ("two" with quotes, [1,2], {...}), at most
/// about 60 characters.
std::string describe_json(const nlohmann::json& value);

/// A key as it appears in a message path: `""` for the empty key, control characters (a NUL
/// would end the message) and '"' escaped as in JSON, a key holding '.' quoted.
std::string printable_key(std::string_view key);

}  // namespace pum
