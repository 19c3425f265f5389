#pragma once

#include <filesystem>
#include <string>

namespace gridsweep::testing_support {

/// The bytes of a file, or "" when it cannot be read (the comparison that
/// follows then fails and names the file).
std::string read_text(const std::filesystem::path& path);

/// True when GRIDSWEEP_UPDATE_GOLDEN=1: golden tests rewrite their files
/// instead of comparing against them.
bool updating_golden();

}  // namespace gridsweep::testing_support
