// The PGM and base64 decoders: what they accept, and one test per message
// a client reads when a map.image is malformed (422, its JSON Pointer and
// its sentence).
#include <gtest/gtest.h>

#include <random>

#include <nlohmann/json.hpp>

#include "api/maps/pgm.hpp"
#include "map_files.hpp"

namespace gridsweep {
namespace {

using api::decode_base64;
using api::decode_pgm;
using api::DecodeError;
using api::PgmImage;
using maps_testing::Image;
using nlohmann::json;
using namespace std::string_literals;

constexpr long long kLimit = 1 << 20;

PgmImage decoded(std::string_view bytes) {
  auto result = decode_pgm(bytes, kLimit);
  if (auto* error = std::get_if<DecodeError>(&result)) {
    ADD_FAILURE() << "refused: " << error->message;
    return {};
  }
  return std::get<PgmImage>(result);
}

std::string refusal(std::string_view bytes, long long limit = kLimit) {
  auto result = decode_pgm(bytes, limit);
  if (auto* error = std::get_if<DecodeError>(&result)) return error->message;
  return "(accepted)";
}

// ---- what decodes --------------------------------------------------------

TEST(PgmDecoder, ReadsBinaryEightBit) {
  const PgmImage image = decoded("P5\n3 2\n255\n\x00\x7f\xff\x01\x02\x03"s);
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.maxval, 255);
  EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{0, 127, 255, 1, 2, 3}));
}

TEST(PgmDecoder, ReadsBinarySixteenBitBigEndian) {
  const PgmImage image = decoded(std::string("P5 2 1 65535\n") + "\x01\x02\xff\xfe");
  EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{0x0102, 0xfffe}));
}

TEST(PgmDecoder, ReadsAscii) {
  const PgmImage image = decoded("P2\n# a comment\n2 2\n# another\n1000\n0 1000\n  7\n\n999\n");
  EXPECT_EQ(image.maxval, 1000);
  EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{0, 1000, 7, 999}));
}

TEST(PgmDecoder, SkipsCommentsAnywhereInTheHeader) {
  const PgmImage image = decoded(std::string("P5#right after the magic\n2#w\n#h\n1 # m\n255\n") + "ab");
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 1);
  EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{'a', 'b'}));
}

TEST(PgmDecoder, TakesTheByteAfterMaxvalAsTheLastOfTheHeader) {
  // A raster may begin with whitespace bytes: only one byte ends the header.
  const PgmImage image = decoded(std::string("P5 2 1 255\n") + "\n ");
  EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{'\n', ' '}));
}

TEST(PgmDecoder, IgnoresBytesAfterTheFirstImage) {
  const PgmImage image = decoded(std::string("P5 1 1 255\n") + "\x10" + "P5 1 1 255\n\x20");
  EXPECT_EQ(image.pixels, (std::vector<std::uint16_t>{0x10}));
}

TEST(PgmDecoder, ReadsWhatTheTestWriterWrites) {
  std::mt19937 random(7);
  for (int maxval : {1, 99, 255, 256, 4095, 65535}) {
    Image image{5, 4, maxval, {}};
    for (int i = 0; i < 20; ++i) image.pixels.push_back(static_cast<int>(random() % (maxval + 1)));
    const std::vector<std::uint16_t> expected(image.pixels.begin(), image.pixels.end());
    EXPECT_EQ(decoded(maps_testing::write_p5(image)).pixels, expected) << "P5, maxval " << maxval;
    EXPECT_EQ(decoded(maps_testing::write_p2(image)).pixels, expected) << "P2, maxval " << maxval;
  }
}

TEST(PgmDecoder, RefusesEveryTruncationOfAValidFile) {
  const Image image{3, 2, 65535, {0, 1, 2, 300, 40000, 65535}};
  for (const std::string& whole : {maps_testing::write_p5(image), maps_testing::write_p2(image)}) {
    ASSERT_EQ(decoded(whole).pixels.size(), 6u);
    // A P2 cut inside its last number still holds six numbers.
    const std::size_t last_number =
        whole[1] == '2' ? whole.find_last_of(" \n", whole.size() - 2) + 1 : whole.size();
    for (std::size_t n = 0; n < whole.size(); ++n) {
      if (n > last_number) continue;
      const std::string cut = whole.substr(0, n);
      EXPECT_NE(refusal(cut), "(accepted)")
          << "accepted the first " << n << " bytes of a " << whole.size() << "-byte file";
    }
  }
}

// ---- base64 ----------------------------------------------------------------

TEST(Base64, DecodesWhatAnIndependentEncoderWrites) {
  std::mt19937 random(11);
  for (std::size_t length = 0; length < 40; ++length) {
    std::string bytes;
    for (std::size_t i = 0; i < length; ++i) bytes.push_back(static_cast<char>(random() & 0xFF));
    auto result = decode_base64(maps_testing::base64(bytes));
    ASSERT_TRUE(std::holds_alternative<std::string>(result)) << "length " << length;
    EXPECT_EQ(std::get<std::string>(result), bytes) << "length " << length;
  }
}

TEST(Base64, SkipsLineBreaksAndTakesMissingPadding) {
  auto wrapped = decode_base64("UDUK\r\nMSAx\n  CjI1\tNQp/");
  ASSERT_TRUE(std::holds_alternative<std::string>(wrapped));
  EXPECT_EQ(std::get<std::string>(wrapped), "P5\n1 1\n255\n\x7f");
  auto unpadded = decode_base64("YWI");
  ASSERT_TRUE(std::holds_alternative<std::string>(unpadded));
  EXPECT_EQ(std::get<std::string>(unpadded), "ab");
}

// ---- malformed images give 422, a path and a sentence --------------------

json image_request(const std::string& base64_text) {
  maps_testing::MapYaml yaml;
  json image = yaml.image_json("");
  image["pgm_base64"] = base64_text;
  return maps_testing::world_request({{"image", image}}, {maps_testing::position_robot("r1", 0.25, 0.25)});
}

::testing::AssertionResult refused_as(std::string_view pgm, std::string_view message,
                                      const api::RequestLimits& limits = {}) {
  return maps_testing::only_field_error(image_request(maps_testing::base64(pgm)), "/map/image/pgm_base64",
                                        message, limits);
}

TEST(MalformedPgm, AnEmptyImage) {
  EXPECT_TRUE(refused_as("",
                         "decodes to an image that is empty; a PGM starts with \"P5\" (binary) or \"P2\" "
                         "(ASCII)"));
}

TEST(MalformedPgm, ABadMagicNumber) {
  EXPECT_TRUE(refused_as("P6\n1 1\n255\n\x00\x00\x00",
                         "decodes to an image that is not a PGM: it starts with 'P' then '6'; a PGM starts "
                         "with \"P5\" (binary) or \"P2\" (ASCII)"));
  EXPECT_TRUE(
      refused_as("\x89PNG",
                 "decodes to an image that is not a PGM: it starts with the byte 0x89 then 'P'; a PGM "
                 "starts with \"P5\" (binary) or \"P2\" (ASCII)"));
  EXPECT_TRUE(
      refused_as("P51 1 255\n\x00",
                 "decodes to an image that has '1' right after \"P5\", where whitespace should follow"));
}

TEST(MalformedPgm, ATruncatedHeader) {
  EXPECT_TRUE(refused_as("P5", "decodes to an image that ends inside the header, before the width"));
  EXPECT_TRUE(refused_as("P5\n4 ", "decodes to an image that ends inside the header, before the height"));
  EXPECT_TRUE(refused_as("P5\n4 3\n# maxval next",
                         "decodes to an image that ends inside the header, before "
                         "the maxval"));
  EXPECT_TRUE(refused_as("P5\n4 3\n255",
                         "decodes to an image that ends right after its header, before any "
                         "pixel"));
}

TEST(MalformedPgm, ACommentRightAfterTheMaxval) {
  // Taken as the header's end, the comment's bytes would become pixels.
  EXPECT_TRUE(refused_as("P5\n2 1\n255#x\n\xfe\xfe",
                         "decodes to an image that has '#' at byte 10 right after the maxval, where one "
                         "whitespace byte must end the header"));
}

TEST(MalformedPgm, AHeaderThatIsNotNumbers) {
  EXPECT_TRUE(refused_as("P5\nfour 3\n255\n",
                         "decodes to an image that has 'f' at byte 3 where the width "
                         "should be; a PGM header holds decimal numbers"));
  EXPECT_TRUE(refused_as("P5\n4x3\n255\n",
                         "decodes to an image that has 'x' at byte 4 right after the width, "
                         "where whitespace should follow"));
  EXPECT_TRUE(refused_as("P5\n0 3\n255\n",
                         "decodes to an image that has a width of 0; a PGM is at least 1 "
                         "pixel wide"));
  EXPECT_TRUE(refused_as("P5\n4 0\n255\n",
                         "decodes to an image that has a height of 0; a PGM is at least 1 "
                         "pixel high"));
}

TEST(MalformedPgm, AMaxvalOutOfRange) {
  EXPECT_TRUE(refused_as("P5\n1 1\n0\n\x00",
                         "decodes to an image that has maxval 0; it must be from 1 to "
                         "65535"));
  EXPECT_TRUE(refused_as("P5\n1 1\n65536\n\x00\x00",
                         "decodes to an image that has maxval 65536; it must be "
                         "from 1 to 65535"));
  EXPECT_TRUE(
      refused_as("P2\n1 1\n99999999999999999999\n0",
                 "decodes to an image that has maxval more than 999999999999; it must be from 1 to 65535"));
}

TEST(MalformedPgm, MorePixelsThanTheLimitBeforeAnyIsRead) {
  // The header alone is refused: no pixel follows it, yet the message is
  // about the size, so nothing was allocated or read first.
  api::RequestLimits limits;
  limits.max_map_pixels = 1000;
  EXPECT_TRUE(refused_as("P5\n40 26\n255\n",
                         "decodes to an image that is 40x26 pixels, more than the limit of 1000", limits));
  EXPECT_TRUE(refused_as("P5\n4000000000 4000000000\n255\n",
                         "decodes to an image that is 4000000000x4000000000 pixels, more than the limit of "
                         "67108864"));
}

TEST(MalformedPgm, TruncatedData) {
  EXPECT_TRUE(
      refused_as(std::string("P5\n4 3\n255\n") + "1234567",
                 "decodes to an image that is truncated: its 4x3 pixels need 12 bytes after the header, "
                 "but only 7 follow"));
  EXPECT_TRUE(
      refused_as(std::string("P5\n2 2\n65535\n") + "123456",
                 "decodes to an image that is truncated: its 2x2 pixels need 8 bytes after the header, "
                 "but only 6 follow"));
  EXPECT_TRUE(
      refused_as("P2\n4 3\n255\n1 2 3",
                 "decodes to an image that is truncated: its 4x3 pixels need at least 23 bytes of ASCII "
                 "values, but only 5 follow the header"));
  EXPECT_TRUE(
      refused_as("P2\n2 2\n255\n100 200 250     ",
                 "decodes to an image that is truncated: it ends after 3 of its 4 pixel values (2x2)"));
}

TEST(MalformedPgm, APixelAboveMaxval) {
  EXPECT_TRUE(refused_as(std::string("P5\n2 2\n100\n") + "\x01\x02\x03\x65",
                         "decodes to an image that has the value 101 at row 1, column 1, above its maxval of "
                         "100"));
  EXPECT_TRUE(refused_as("P2\n2 1\n255\n0 256\n",
                         "decodes to an image that has the value 256 at row 0, column 1, above its maxval of "
                         "255"));
}

TEST(MalformedPgm, AnAsciiRasterThatIsNotNumbers) {
  EXPECT_TRUE(refused_as("P2\n2 1\n255\n0 x1\n",
                         "decodes to an image that has 'x' at byte 13 in the value of the pixel at row 0, "
                         "column 1; a P2 raster holds decimal numbers separated by whitespace"));
  EXPECT_TRUE(refused_as("P2\n2 1\n255\n0 -1\n",
                         "decodes to an image that has '-' at byte 13 in the value of the pixel at row 0, "
                         "column 1; a P2 raster holds decimal numbers separated by whitespace"));
}

TEST(MalformedPgm, BadBase64) {
  const std::string path = "/map/image/pgm_base64";
  EXPECT_TRUE(
      maps_testing::only_field_error(image_request("UDUK!!!!"), path,
                                     "has '!' at character 4, which is not base64 (A-Z, a-z, 0-9, + and /)"));
  EXPECT_TRUE(maps_testing::only_field_error(
      image_request("UDUK\xc3\xa9"), path,
      "has the byte 0xC3 at character 4, which is not base64 (A-Z, a-z, 0-9, + "
      "and /)"));
  EXPECT_TRUE(maps_testing::only_field_error(
      image_request("UD==UDUK"), path, "has 'U' at character 4 after '=' padding, which only ends the text"));
  EXPECT_TRUE(
      maps_testing::only_field_error(image_request("UDUKM"), path,
                                     "is not whole base64: its 5 characters leave one over, which holds no "
                                     "whole byte"));
  EXPECT_TRUE(maps_testing::only_field_error(
      image_request("UDU==="), path, "has 3 '=' after 3 characters; padding only fills the last group of 4"));
  EXPECT_TRUE(
      maps_testing::only_field_error(image_request("UDUKMQ="), path,
                                     "has 1 '=' after 6 characters; padding only fills the last group of 4"));
}

TEST(MalformedPgm, APgmThatIsNotAString) {
  json request = image_request("");
  request["map"]["image"]["pgm_base64"] = json::array({1, 2});
  EXPECT_TRUE(maps_testing::only_field_error(request, "/map/image/pgm_base64",
                                             "must be a string of base64, got an array of 2 items"));
  request["map"]["image"].erase("pgm_base64");
  EXPECT_TRUE(maps_testing::only_field_error(request, "/map/image/pgm_base64",
                                             "is required: the map's PGM file (P5 or P2), base64-encoded"));
}

}  // namespace
}  // namespace gridsweep
