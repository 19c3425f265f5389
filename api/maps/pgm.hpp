#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace gridsweep::api {

/// A greyscale image as a PGM holds it: row 0 is the TOP row, each pixel
/// from 0 (black) to maxval (white).
struct PgmImage {
  int width = 0;
  int height = 0;
  int maxval = 0;
  std::vector<std::uint16_t> pixels;  ///< row-major, width * height of them
};

/// What is wrong with an input, as the end of a sentence that starts with
/// the field's JSON Pointer ("/map/image/pgm_base64 ends inside ...").
struct DecodeError {
  std::string message;
};

/// Decodes a binary (P5) or ASCII (P2) PGM with maxval 1..65535 (16-bit P5
/// samples are big-endian). Comments run from '#' to the end of the line
/// anywhere in the header before the maxval; one whitespace byte follows it. width * height is checked
/// against max_pixels before any pixel storage is allocated; bytes after the first image are ignored, as
/// readers of multi-image files do. Never throws.
std::variant<PgmImage, DecodeError> decode_pgm(std::string_view bytes, long long max_pixels);

/// Decodes standard base64 (RFC 4648, section 4). Whitespace is skipped, so
/// line-wrapped output of base64(1) decodes; the final '=' padding may be
/// left out. Never throws.
std::variant<std::string, DecodeError> decode_base64(std::string_view text);

}  // namespace gridsweep::api
