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

/// The clock of the golden exports (the VDA 5050 `timestamp`):
/// 2026-01-01T00:00:00Z, in seconds since 1970 as SOURCE_DATE_EPOCH takes it.
inline constexpr long long kGoldenExportEpoch = 1767225600;

}  // namespace gridsweep::testing_support
