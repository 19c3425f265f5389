// libFuzzer target for the map decoders: any byte string, read as a PGM and
// as base64 text holding one, must decode within the limit or come back as
// an error with a sentence, never as a crash, a hang, a leak or an
// exception; a decoded image must hold width * height pixels within maxval,
// and must resample to coverage cells under map_server's rules.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <variant>

#include "api/maps/map_server.hpp"
#include "api/maps/pgm.hpp"
#include "core/world/occupancy.hpp"

namespace {

// A small limit keeps every input cheap, so the fuzzer spends its time on
// decoder paths rather than on large images.
constexpr long long kMaxPixels = 1 << 16;

[[noreturn]] void fail(const char* rule) {
  std::fprintf(stderr, "pgm_fuzz: broken rule: %s\n", rule);
  std::abort();
}

void check(bool holds, const char* rule) {
  if (!holds) fail(rule);
}

// The modes, negate and a cell size picked from the input's first byte, so
// that every image also runs through the rules and the resampling.
void check_image(const gridsweep::api::PgmImage& image, std::uint8_t choice) {
  check(image.width >= 1 && image.height >= 1, "a decoded image has pixels");
  check(static_cast<long long>(image.width) * image.height <= kMaxPixels,
        "a decoded image is within the limit");
  check(image.pixels.size() == static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height),
        "a decoded image holds width * height pixels");
  check(image.maxval >= 1 && image.maxval <= 65535, "a decoded maxval is from 1 to 65535");
  for (auto value : image.pixels) check(value <= image.maxval, "every pixel is within maxval");

  using gridsweep::api::ImageMode;
  const ImageMode modes[] = {ImageMode::kTrinary, ImageMode::kScale, ImageMode::kRaw};
  const gridsweep::api::ImageThresholds thresholds{(choice & 1) != 0, 0.65, 0.25, modes[(choice >> 1) % 3]};
  const auto raster = gridsweep::api::raster_from_image(image, 0.05, {}, thresholds);
  // Never below the 0.05 m pixel, so the grid is never larger than the image.
  const double cells[] = {0.05, 0.1, 0.13, 0.5};
  const double cell_m = cells[(choice >> 3) % 4];
  const auto map = gridsweep::resample(raster, cell_m, (choice & 0x20) != 0);
  check(map.grid.rows() == map.frame.rows && map.grid.cols() == map.frame.cols,
        "the coverage grid and its frame agree");
  check(map.frame.cols * cell_m >= image.width * 0.05 - 1e-9, "the coverage grid covers the map's width");
  check(map.frame.rows * cell_m >= image.height * 0.05 - 1e-9, "the coverage grid covers the map's height");
}

void check_error(const gridsweep::api::DecodeError& error) {
  check(!error.message.empty(), "an error has a sentence");
  for (char ch : error.message) {
    check(static_cast<unsigned char>(ch) >= 0x20 && static_cast<unsigned char>(ch) < 0x7f,
          "an error sentence is printable ASCII, whatever the input held");
  }
}

void decode(std::string_view bytes, std::uint8_t choice) {
  try {
    auto result = gridsweep::api::decode_pgm(bytes, kMaxPixels);
    if (const auto* image = std::get_if<gridsweep::api::PgmImage>(&result)) {
      check_image(*image, choice);
    } else {
      check_error(std::get<gridsweep::api::DecodeError>(result));
    }
  } catch (...) {
    fail("the decoders return errors as values, they never throw");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::uint8_t choice = size > 0 ? data[size - 1] : 0;
  decode(bytes, choice);
  try {
    auto text = gridsweep::api::decode_base64(bytes);
    if (const auto* decoded = std::get_if<std::string>(&text)) {
      check(decoded->size() <= size, "base64 never decodes to more bytes than it had");
      decode(*decoded, choice);
    } else {
      check_error(std::get<gridsweep::api::DecodeError>(text));
    }
  } catch (...) {
    fail("decode_base64 returns errors as values, it never throws");
  }
  return 0;
}
