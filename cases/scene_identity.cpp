#include "cases/scene_identity.h"

namespace foisph::cases {

std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

bool may_change_on_restart(const std::string& key) { return key == "run.end_time" || key.rfind("output.", 0) == 0; }

std::uint64_t SceneIdentity::hash() const {
  std::uint64_t h = fnv1a(nullptr, 0);
  for (const auto& [key, value] : entries) {
    if (may_change_on_restart(key)) continue;
    const std::string line = key + " = " + value + "\n";
    h = fnv1a(line.data(), line.size(), h);
  }
  return h;
}

std::string SceneIdentity::text() const {
  std::string s;
  for (const auto& [key, value] : entries) s += key + " = " + value + "\n";
  return s;
}

SceneIdentity SceneIdentity::from_text(const std::string& text) {
  SceneIdentity id;
  for (std::size_t start = 0, end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string line = text.substr(start, end - start);
    const std::size_t eq = line.find(" = ");
    if (eq != std::string::npos) id.entries[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return id;
}

std::string first_changed_key(const SceneIdentity& saved, const SceneIdentity& now) {
  auto a = saved.entries.begin(), b = now.entries.begin();
  while (a != saved.entries.end() || b != now.entries.end()) {
    std::string key;
    if (b == now.entries.end() || (a != saved.entries.end() && a->first < b->first))
      key = (a++)->first;  // dropped
    else if (a == saved.entries.end() || b->first < a->first)
      key = (b++)->first;  // added
    else {
      const bool same = a->second == b->second;
      key = a->first;
      ++a, ++b;
      if (same) continue;
    }
    if (!may_change_on_restart(key)) return key;
  }
  return {};
}

}  // namespace foisph::cases
