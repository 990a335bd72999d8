#include "cases/scene_limits.h"

#include <vector>

#include "cases/schema/scene_error.h"

namespace foisph::cases {

void check_scene_limits(std::string_view text, const std::string& path) {
  if (text.size() > kMaxSceneBytes)
    throw SceneError(path + ": the scene is " + std::to_string(text.size()) + " bytes; at most " +
                     std::to_string(kMaxSceneBytes) + " bytes (16 MiB) are read");
  std::size_t line = 1;
  auto too_deep = [&](int depth) {
    if (depth > kMaxSceneDepth)
      throw SceneError(path + ":" + std::to_string(line) + ": tables nest " + std::to_string(depth) +
                       " levels deep here; at most " + std::to_string(kMaxSceneDepth) + " are allowed");
  };
  std::vector<char> open;  // '[' or '{' of the value being read
  int header_depth = 0;    // levels of the last [table] header
  int key_depth = 0;       // levels of the dotted key being read
  bool in_key = true;      // at a key (line start at top level, after '{' or ',' in an inline table)
  bool line_start = true;
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      if (open.empty()) in_key = line_start = true, key_depth = 0;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (c == '#') {  // comment to the end of the line
      while (i + 1 < n && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {  // a string (basic, literal or multi-line): skip it
      const bool multi = i + 2 < n && text[i + 1] == c && text[i + 2] == c;
      const std::string_view close = multi ? text.substr(i, 3) : text.substr(i, 1);
      std::size_t j = i + close.size();
      while (j < n && text.substr(j, close.size()) != close) {
        if (text[j] == '\\' && c == '"') ++j;
        if (j < n && text[j] == '\n') ++line;
        ++j;
      }
      i = std::min(n, j + close.size()) - 1;
      line_start = false;
      continue;
    }
    if (line_start && open.empty() && c == '[') {  // a [table] or [[array]] header: count its levels
      header_depth = 1;
      for (++i; i < n && text[i] != ']' && text[i] != '\n'; ++i) {
        if (text[i] == '.') ++header_depth;
        if (text[i] == '"' || text[i] == '\'') {  // quoted key segment
          const char q = text[i];
          for (++i; i < n && text[i] != q && text[i] != '\n'; ++i) {
          }
        }
      }
      too_deep(header_depth);
      while (i + 1 < n && text[i + 1] == ']') ++i;
      line_start = false;
      in_key = false;  // the rest of the line is a comment at most
      continue;
    }
    line_start = false;
    if (in_key) {
      if (c == '.') too_deep(header_depth + static_cast<int>(open.size()) + ++key_depth + 1);
      if (c == '=') in_key = false;
      continue;
    }
    if (c == '[' || c == '{') {
      open.push_back(c);
      too_deep(header_depth + key_depth + static_cast<int>(open.size()));
      if (c == '{') in_key = true, key_depth = 0;
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
    } else if (c == ',' && !open.empty() && open.back() == '{') {
      in_key = true;
      key_depth = 0;
    }
  }
}

}  // namespace foisph::cases
