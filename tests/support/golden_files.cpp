#include "tests/support/golden_files.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>

namespace gridsweep::testing_support {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool updating_golden() {
  const char* flag = std::getenv("GRIDSWEEP_UPDATE_GOLDEN");
  return flag != nullptr && std::string_view(flag) == "1";
}

}  // namespace gridsweep::testing_support
