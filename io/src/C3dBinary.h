#pragma once
// Internal to the C3D reader: the file's bytes, decoded in its processor's number formats, with
// every read bounds-checked and every failure a ParseError naming the byte offset.
//
// The three processor types of the C3D format description (c3d.org): 84 Intel (little-endian
// integers, IEEE floats), 85 DEC (little-endian integers, VAX F floats), 86 SGI/MIPS
// (big-endian integers and IEEE floats). A VAX F float is an IEEE single with its two 16-bit
// words swapped and an exponent bias two higher, i.e. the IEEE reading of the swapped words
// divided by 4; exponent 0 is zero (or, with the sign set, a reserved operand).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

#include "stepgraph/io/ParseError.h"

namespace stepgraph::io::c3d {

enum class Processor : unsigned char { Intel = 84, Dec = 85, Mips = 86 };

inline const char* processorName(Processor p) {
  switch (p) {
    case Processor::Intel:
      return "Intel";
    case Processor::Dec:
      return "DEC";
    case Processor::Mips:
      return "SGI/MIPS";
  }
  return "Intel";
}

/// VAX F bits (words already swapped into IEEE order) to a float.
inline float vaxToFloat(std::uint32_t bits) {
  const std::uint32_t exponent = (bits >> 23) & 0xFFu;
  if (exponent == 0) {
    // Zero; with the sign bit set a VAX "reserved operand", which no number is.
    return (bits & 0x80000000u) ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
  }
  if (exponent < 255) {
    float ieee;
    std::memcpy(&ieee, &bits, sizeof ieee);
    return ieee * 0.25f;  // exact: the result's exponent stays >= -128 (a float subnormal at worst)
  }
  // Exponent 255 is an ordinary VAX number (IEEE would read infinity or NaN): 2^126 * 1.f.
  const double mantissa = 1.0 + static_cast<double>(bits & 0x7FFFFFu) / 8388608.0;
  const double value = std::ldexp(mantissa, 126);
  return static_cast<float>((bits & 0x80000000u) ? -value : value);
}

/// Decoders over raw pointers, no bounds checks: for loops whose whole range was checked once.
struct Decoder {
  Processor processor = Processor::Intel;

  std::uint16_t u16(const unsigned char* p) const {
    return processor == Processor::Mips ? static_cast<std::uint16_t>((p[0] << 8) | p[1])
                                        : static_cast<std::uint16_t>(p[0] | (p[1] << 8));
  }
  std::int16_t i16(const unsigned char* p) const { return static_cast<std::int16_t>(u16(p)); }
  float f32(const unsigned char* p) const {
    std::uint32_t bits;
    switch (processor) {
      case Processor::Intel:
        bits = static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
               (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
        break;
      case Processor::Mips:
        bits = (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
               (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
        break;
      case Processor::Dec:
      default:
        // Two little-endian words, most significant first.
        bits = (static_cast<std::uint32_t>(p[0]) << 16) | (static_cast<std::uint32_t>(p[1]) << 24) |
               static_cast<std::uint32_t>(p[2]) | (static_cast<std::uint32_t>(p[3]) << 8);
        return vaxToFloat(bits);
    }
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
};

/// The whole file, with checked reads.
class Bytes {
 public:
  Bytes(std::string_view data, std::string file) : data_(data), file_(std::move(file)) {}

  size_t size() const { return data_.size(); }
  const std::string& file() const { return file_; }
  const Decoder& decoder() const { return decoder_; }
  void setProcessor(Processor p) { decoder_.processor = p; }
  Processor processor() const { return decoder_.processor; }

  /// Whether [offset, offset + count) lies in the file (no overflow).
  bool has(size_t offset, size_t count) const {
    return offset <= data_.size() && count <= data_.size() - offset;
  }
  const unsigned char* at(size_t offset) const {
    return reinterpret_cast<const unsigned char*>(data_.data()) + offset;
  }

  [[noreturn]] void fail(size_t offset, const std::string& message) const {
    throw ParseError(file_, 0, "at byte " + std::to_string(offset) + ": " + message);
  }
  void need(size_t offset, size_t count, const std::string& what) const {
    if (!has(offset, count)) {
      fail(offset, "the file ends (" + std::to_string(data_.size()) + " bytes) inside " + what +
                       " (expected " + std::to_string(count) + " bytes there)");
    }
  }

  std::uint8_t u8(size_t offset, const char* what) const {
    need(offset, 1, what);
    return *at(offset);
  }
  std::int8_t i8(size_t offset, const char* what) const {
    return static_cast<std::int8_t>(u8(offset, what));
  }
  std::uint16_t u16(size_t offset, const char* what) const {
    need(offset, 2, what);
    return decoder_.u16(at(offset));
  }
  std::int16_t i16(size_t offset, const char* what) const {
    need(offset, 2, what);
    return decoder_.i16(at(offset));
  }
  float f32(size_t offset, const char* what) const {
    need(offset, 4, what);
    return decoder_.f32(at(offset));
  }
  std::string_view text(size_t offset, size_t count, const char* what) const {
    need(offset, count, what);
    return data_.substr(offset, count);
  }

 private:
  std::string_view data_;
  std::string file_;
  Decoder decoder_;
};

/// 512-byte blocks, numbered from 1.
constexpr size_t kBlockBytes = 512;
inline size_t blockOffset(size_t block) {
  return block == 0 ? 0 : (block - 1) * kBlockBytes;
}

}  // namespace stepgraph::io::c3d
