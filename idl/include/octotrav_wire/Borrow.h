#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace octotrav::dds {

/// Outgoing samples borrow the memory of the vectors and strings they are filled from, for the
/// time of one write (no copy; DDS never frees it): keep those alive until the sample has been
/// written. Both ends of the wire fill samples this way.

/// Points a generated sequence at a vector's elements.
template <typename Seq, typename T>
void borrow(Seq& seq, std::vector<T>& v) {
  seq._maximum = static_cast<uint32_t>(v.size());
  seq._length = static_cast<uint32_t>(v.size());
  seq._buffer = v.empty() ? nullptr : v.data();
  seq._release = false;
}

/// Points a string member at a std::string (IDL strings are char*, written, never changed).
inline char* borrow(const std::string& s) { return const_cast<char*>(s.c_str()); }

}  // namespace octotrav::dds
