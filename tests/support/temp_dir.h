#pragma once
/// \file A temporary folder removed with its contents when the test ends.

#include <string>
#include <vector>

namespace mien::test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::string& path() const { return m_path; }
  [[nodiscard]] std::string file(const std::string& name) const { return m_path + "/" + name; }
  /// Names of the entries in the folder (hidden ones included), sorted.
  [[nodiscard]] std::vector<std::string> entries() const;

 private:
  std::string m_path;
};

/// Writes a file (not atomically; for building test inputs).
void writeText(const std::string& path, const std::string& text);

}  // namespace mien::test
