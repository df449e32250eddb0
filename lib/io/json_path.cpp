#include "io/json_path.hpp"

#include <algorithm>
#include <cctype>

#include "core/errors.hpp"

namespace pum {

namespace {

bool is_index(const std::string& segment) {
  return !segment.empty() && segment.size() <= 9 &&
         std::all_of(segment.begin(), segment.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

std::string joined(const std::vector<std::string>& segments, size_t count) {
  std::string out;
  for (size_t i = 0; i < count; ++i) out += (i ? "." : "") + segments[i];
  return out;
}

}  // namespace

std::vector<std::string> split_json_path(std::string_view path) {
  if (path.empty()) throw InputError("", "empty JSON path");
  std::vector<std::string> segments;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string_view segment =
        path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
    if (segment.empty())
      throw InputError(std::string(path), "empty segment in JSON path (expected e.g. \"pu.order\")");
    segments.emplace_back(segment);
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return segments;
}

const nlohmann::json* find_json_path(const nlohmann::json& root, std::string_view path) {
  const nlohmann::json* node = &root;
  for (const std::string& segment : split_json_path(path)) {
    if (node->is_object()) {
      const auto it = node->find(segment);
      if (it == node->end()) return nullptr;
      node = &*it;
    } else if (node->is_array() && is_index(segment)) {
      const size_t i = std::stoul(segment);
      if (i >= node->size()) return nullptr;
      node = &(*node)[i];
    } else {
      return nullptr;
    }
  }
  return node;
}

void set_json_path(nlohmann::json& root, std::string_view path, nlohmann::json value) {
  const std::vector<std::string> segments = split_json_path(path);
  nlohmann::json* node = &root;
  for (size_t s = 0; s < segments.size(); ++s) {
    const std::string& segment = segments[s];
    const bool last = s + 1 == segments.size();
    if (node->is_null()) {
      if (value.is_null()) return;  // removing something that is not there
      *node = nlohmann::json::object();
    }
    if (node->is_object()) {
      if (last) {
        if (value.is_null())
          node->erase(segment);
        else
          (*node)[segment] = std::move(value);
        return;
      }
      if (value.is_null() && !node->contains(segment)) return;  // nothing there to remove
      node = &(*node)[segment];
    } else if (node->is_array()) {
      if (!is_index(segment))
        throw InputError(std::string(path), joined(segments, s) + " is a list: expected an index "
                                                "0.." + std::to_string(node->size()) +
                                                " instead of \"" + segment + "\"");
      const size_t i = std::stoul(segment);
      if (i > node->size() || (i == node->size() && !last))
        throw InputError(std::string(path), joined(segments, s) + " has " +
                                                std::to_string(node->size()) +
                                                " elements: no element " + segment +
                                                " (set the whole list instead)");
      if (last) {
        if (value.is_null()) {
          if (i < node->size()) node->erase(i);
        } else if (i == node->size()) {
          node->push_back(std::move(value));
        } else {
          (*node)[i] = std::move(value);
        }
        return;
      }
      node = &(*node)[i];
    } else {
      throw InputError(std::string(path), joined(segments, s) + " is " + describe_json(*node) +
                                              ", not an object: cannot set \"" + segment + "\"");
    }
  }
}

std::string describe_json(const nlohmann::json& value) {
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (value.is_object() && text.size() > 60) return "an object {...}";
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

std::string printable_key(std::string_view key) {
  bool plain = !key.empty();
  for (const char c : key)
    if (static_cast<unsigned char>(c) < 0x20 || c == '"' || c == '.' || c == '\\') plain = false;
  if (plain) return std::string(key);
  return nlohmann::json(std::string(key)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace pum
