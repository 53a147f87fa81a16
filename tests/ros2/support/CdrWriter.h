#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace octotrav::test {

/// An encoder of XCDR1 little-endian written from the CDR rules alone, so that the bytes it
/// gives are an independent check of Cyclone DDS's serializer: a 4-byte encapsulation header
/// (00 01 00 0p, p the padding at the end), each primitive aligned to its size counted from the end
/// of the header, strings as uint32 length (with the NUL) + bytes + NUL, sequences as uint32 count
/// + elements.
class CdrWriter {
 public:
  void align(std::size_t n) {
    while (body_.size() % n != 0) body_.push_back(0);
  }
  void u8(uint8_t v) { body_.push_back(v); }
  void i8(int8_t v) { u8(static_cast<uint8_t>(v)); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void u16(uint16_t v) { raw(&v, 2); }
  void u32(uint32_t v) { raw(&v, 4); }
  void i32(int32_t v) { raw(&v, 4); }
  void f32(float v) { raw(&v, 4); }
  void u64(uint64_t v) { raw(&v, 8); }
  void i64(int64_t v) { raw(&v, 8); }
  void f64(double v) { raw(&v, 8); }
  void str(const char* s) {
    const std::string v = s != nullptr ? s : "";
    u32(static_cast<uint32_t>(v.size() + 1));
    for (char c : v) body_.push_back(static_cast<uint8_t>(c));
    body_.push_back(0);
  }
  void count(uint32_t n) { u32(n); }

  /// The sample as it goes on the wire: header, then the body.
  std::vector<uint8_t> bytes() const {
    // The body is padded to a multiple of 4 and the last two bits of the options say by how
    // many bytes (XTypes 1.3, 7.6.3.1.2), so that a reader knows where the data ends.
    const std::size_t pad = (4 - body_.size() % 4) % 4;
    std::vector<uint8_t> out(4 + body_.size() + pad, 0);
    out[1] = 0x01;  // CDR_LE
    out[3] = static_cast<uint8_t>(pad);
    std::copy(body_.begin(), body_.end(), out.begin() + 4);
    return out;
  }

 private:
  // Little-endian by construction, whatever the host: byte i of the value is bits 8i..8i+7.
  template <typename T>
  void raw(const T* v, std::size_t n) {
    align(n);
    uint64_t bits = 0;
    std::memcpy(&bits, v, n);
    for (std::size_t i = 0; i < n; ++i) body_.push_back(static_cast<uint8_t>(bits >> (8 * i)));
  }
  std::vector<uint8_t> body_;
};

}  // namespace octotrav::test
