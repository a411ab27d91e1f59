#include "core/base/errors.h"

namespace mien {

IoError::IoError(const std::string& path, const std::string& problem)
    : Error(path + ": " + problem), m_path(path), m_problem(problem) {}

}  // namespace mien
