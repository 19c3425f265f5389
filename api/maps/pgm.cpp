#include "api/maps/pgm.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>

namespace gridsweep::api {

namespace {

constexpr int kMaxMaxval = 65535;
// Numbers in a header are read up to this value; anything larger is
// reported, never accumulated, so no header can overflow the reader.
constexpr long long kNumberCap = 1'000'000'000'000LL;

bool is_pgm_space(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\v' || ch == '\f' || ch == '\r';
}

bool is_digit(char ch) { return ch >= '0' && ch <= '9'; }

// A byte as a message shows it: printable ASCII quoted, anything else in
// hex, so that a message never carries invalid UTF-8.
std::string show_byte(char ch) {
  const auto byte = static_cast<unsigned char>(ch);
  if (byte > 0x20 && byte < 0x7f) return std::string("'") + ch + "'";
  std::array<char, 8> hex{};
  std::snprintf(hex.data(), hex.size(), "0x%02X", byte);
  return std::string("the byte ") + hex.data();
}

// A number from a header, which the reader caps rather than overflows.
std::string number_text(long long value) {
  return value >= kNumberCap ? "more than " + std::to_string(kNumberCap - 1) : std::to_string(value);
}

std::string size_text(long long width, long long height) {
  return number_text(width) + "x" + number_text(height);
}

// Reads the whitespace-separated decimal numbers of a header (and of a P2
// raster), skipping comments.
class TokenReader {
 public:
  explicit TokenReader(std::string_view bytes, std::size_t pos) : bytes_(bytes), pos_(pos) {}

  std::size_t pos() const { return pos_; }
  bool at_end() const { return pos_ >= bytes_.size(); }
  char peek() const { return bytes_[pos_]; }
  void advance() { ++pos_; }

  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      const char ch = bytes_[pos_];
      if (is_pgm_space(ch)) {
        ++pos_;
      } else if (ch == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else {
        return;
      }
    }
  }

  // The digits at the current position, saturated at kNumberCap; nothing
  // when the current byte is not a digit. Stops at the first non-digit.
  std::optional<long long> digits() {
    if (at_end() || !is_digit(bytes_[pos_])) return std::nullopt;
    long long value = 0;
    while (pos_ < bytes_.size() && is_digit(bytes_[pos_])) {
      if (value < kNumberCap) value = std::min(kNumberCap, value * 10 + (bytes_[pos_] - '0'));
      ++pos_;
    }
    return value;
  }

 private:
  std::string_view bytes_;
  std::size_t pos_;
};

struct Header {
  bool binary = true;
  long long width = 0;
  long long height = 0;
  long long maxval = 0;
  std::size_t data_start = 0;
};

std::optional<DecodeError> read_magic(std::string_view bytes, Header& header) {
  if (bytes.empty()) return DecodeError{"is empty; a PGM starts with \"P5\" (binary) or \"P2\" (ASCII)"};
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    std::string shown = show_byte(bytes[0]);
    if (bytes.size() >= 2) shown += " then " + show_byte(bytes[1]);
    return DecodeError{"is not a PGM: it starts with " + shown +
                       "; a PGM starts with \"P5\" (binary) or \"P2\" (ASCII)"};
  }
  header.binary = bytes[1] == '5';
  if (bytes.size() > 2 && !is_pgm_space(bytes[2]) && bytes[2] != '#') {
    return DecodeError{"has " + show_byte(bytes[2]) + " right after \"" + std::string(bytes.substr(0, 2)) +
                       "\", where whitespace should follow"};
  }
  return std::nullopt;
}

std::variant<long long, DecodeError> header_number(TokenReader& reader, std::string_view what) {
  reader.skip_space_and_comments();
  if (reader.at_end()) return DecodeError{"ends inside the header, before the " + std::string(what)};
  const std::size_t at = reader.pos();
  const char first = reader.peek();
  const auto value = reader.digits();
  if (!value) {
    return DecodeError{"has " + show_byte(first) + " at byte " + std::to_string(at) + " where the " +
                       std::string(what) + " should be; a PGM header holds decimal numbers"};
  }
  if (!reader.at_end() && !is_pgm_space(reader.peek()) && reader.peek() != '#') {
    return DecodeError{"has " + show_byte(reader.peek()) + " at byte " + std::to_string(reader.pos()) +
                       " right after the " + std::string(what) + ", where whitespace should follow"};
  }
  return *value;
}

std::optional<DecodeError> check_header(const Header& header, long long max_pixels) {
  if (header.width < 1) return DecodeError{"has a width of 0; a PGM is at least 1 pixel wide"};
  if (header.height < 1) return DecodeError{"has a height of 0; a PGM is at least 1 pixel high"};
  if (header.maxval < 1 || header.maxval > kMaxMaxval) {
    return DecodeError{"has maxval " + number_text(header.maxval) + "; it must be from 1 to " +
                       std::to_string(kMaxMaxval)};
  }
  // Divided, not multiplied: the product of two capped numbers can overflow.
  if (header.width > max_pixels / header.height) {
    return DecodeError{"is " + size_text(header.width, header.height) + " pixels, more than the limit of " +
                       std::to_string(max_pixels)};
  }
  return std::nullopt;
}

std::variant<Header, DecodeError> read_header(std::string_view bytes, long long max_pixels) {
  Header header;
  if (auto error = read_magic(bytes, header)) return *error;
  TokenReader reader(bytes, 2);
  long long* fields[] = {&header.width, &header.height, &header.maxval};
  const std::string_view names[] = {"width", "height", "maxval"};
  for (std::size_t i = 0; i < 3; ++i) {
    auto number = header_number(reader, names[i]);
    if (auto* error = std::get_if<DecodeError>(&number)) return *error;
    *fields[i] = std::get<long long>(number);
  }
  if (auto error = check_header(header, max_pixels)) return *error;
  // Exactly one whitespace byte ends the header; the raster may begin with
  // any byte, whitespace included.
  if (reader.at_end()) return DecodeError{"ends right after its header, before any pixel"};
  // Netpbm allows no comment there: a '#' would be read as pixels.
  if (!is_pgm_space(reader.peek())) {
    return DecodeError{"has " + show_byte(reader.peek()) + " at byte " + std::to_string(reader.pos()) +
                       " right after the maxval, where one whitespace byte must end the header"};
  }
  header.data_start = reader.pos() + 1;
  return header;
}

std::string pixel_place(long long index, long long width) {
  return "row " + std::to_string(index / width) + ", column " + std::to_string(index % width);
}

DecodeError above_maxval(long long value, long long index, const Header& header) {
  return DecodeError{"has the value " + std::to_string(value) + " at " + pixel_place(index, header.width) +
                     ", above its maxval of " + std::to_string(header.maxval)};
}

std::variant<PgmImage, DecodeError> read_binary(std::string_view bytes, const Header& header) {
  const long long count = header.width * header.height;
  const long long sample_bytes = header.maxval > 255 ? 2 : 1;
  const auto available = static_cast<long long>(bytes.size() - header.data_start);
  if (available < count * sample_bytes) {
    return DecodeError{"is truncated: its " + size_text(header.width, header.height) + " pixels need " +
                       std::to_string(count * sample_bytes) + " bytes after the header, but only " +
                       std::to_string(available) + " follow"};
  }
  PgmImage image{
      static_cast<int>(header.width), static_cast<int>(header.height), static_cast<int>(header.maxval), {}};
  image.pixels.resize(static_cast<std::size_t>(count));
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + header.data_start);
  for (long long i = 0; i < count; ++i) {
    const long long value = sample_bytes == 2 ? (data[2 * i] << 8) | data[2 * i + 1] : data[i];
    if (value > header.maxval) return above_maxval(value, i, header);
    image.pixels[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(value);
  }
  return image;
}

std::variant<PgmImage, DecodeError> read_ascii(std::string_view bytes, const Header& header) {
  const long long count = header.width * header.height;
  // Each value takes a digit and a separator (the last needs none), so a
  // raster too short for its header is refused before it is allocated.
  const auto available = static_cast<long long>(bytes.size() - header.data_start);
  if (available < 2 * count - 1) {
    return DecodeError{"is truncated: its " + size_text(header.width, header.height) +
                       " pixels need at least " + std::to_string(2 * count - 1) +
                       " bytes of ASCII values, but only " + std::to_string(available) +
                       " follow the header"};
  }
  PgmImage image{
      static_cast<int>(header.width), static_cast<int>(header.height), static_cast<int>(header.maxval), {}};
  image.pixels.resize(static_cast<std::size_t>(count));
  TokenReader reader(bytes, header.data_start);
  for (long long i = 0; i < count; ++i) {
    reader.skip_space_and_comments();
    if (reader.at_end()) {
      return DecodeError{"is truncated: it ends after " + std::to_string(i) + " of its " +
                         std::to_string(count) + " pixel values (" + size_text(header.width, header.height) +
                         ")"};
    }
    const std::size_t at = reader.pos();
    const char first = reader.peek();
    const auto value = reader.digits();
    if (!value || (!reader.at_end() && !is_pgm_space(reader.peek()) && reader.peek() != '#')) {
      const char bad = value ? reader.peek() : first;
      return DecodeError{"has " + show_byte(bad) + " at byte " + std::to_string(value ? reader.pos() : at) +
                         " in the value of the pixel at " + pixel_place(i, header.width) +
                         "; a P2 raster holds decimal numbers separated by whitespace"};
    }
    if (*value > header.maxval) return above_maxval(*value, i, header);
    image.pixels[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(*value);
  }
  return image;
}

// The value of a base64 character, or -1.
int base64_value(char ch) {
  if (ch >= 'A' && ch <= 'Z') return ch - 'A';
  if (ch >= 'a' && ch <= 'z') return ch - 'a' + 26;
  if (ch >= '0' && ch <= '9') return ch - '0' + 52;
  if (ch == '+') return 62;
  if (ch == '/') return 63;
  return -1;
}

}  // namespace

std::variant<PgmImage, DecodeError> decode_pgm(std::string_view bytes, long long max_pixels) {
  auto header = read_header(bytes, max_pixels);
  if (auto* error = std::get_if<DecodeError>(&header)) return *error;
  const Header& h = std::get<Header>(header);
  return h.binary ? read_binary(bytes, h) : read_ascii(bytes, h);
}

std::variant<std::string, DecodeError> decode_base64(std::string_view text) {
  std::string out;
  out.reserve(text.size() / 4 * 3 + 3);
  unsigned int bits = 0;
  int bit_count = 0;
  std::size_t symbols = 0;
  std::size_t padding = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (is_pgm_space(ch)) continue;
    if (ch == '=') {
      ++padding;
      continue;
    }
    const int value = base64_value(ch);
    if (value < 0 || padding > 0) {
      return DecodeError{"has " + show_byte(ch) + " at character " + std::to_string(i) +
                         (value < 0 ? ", which is not base64 (A-Z, a-z, 0-9, + and /)"
                                    : " after '=' padding, which only ends the text")};
    }
    ++symbols;
    bits = ((bits << 6) | static_cast<unsigned int>(value)) & 0xFFFFFFu;
    bit_count += 6;
    if (bit_count >= 8) {
      bit_count -= 8;
      out.push_back(static_cast<char>((bits >> bit_count) & 0xFF));
    }
  }
  if (symbols % 4 == 1) {
    return DecodeError{"is not whole base64: its " + std::to_string(symbols) +
                       " characters leave one over, which holds no whole byte"};
  }
  if (padding > 0 && ((symbols + padding) % 4 != 0 || padding > 2)) {
    return DecodeError{"has " + std::to_string(padding) + " '=' after " + std::to_string(symbols) +
                       " characters; padding only fills the last group of 4"};
  }
  return out;
}

}  // namespace gridsweep::api
