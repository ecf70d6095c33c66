// Little-endian byte packing and the checksum (FNV-1a 64, core/hash.hpp) for the baked-data files
// (vdm_file.cpp, distance_file.cpp): explicit shifts, so a file is the same on every host whatever
// its byte order.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/hash.hpp"

namespace parallax::file_bytes {

class Writer {
  public:
    void u8(std::uint8_t value) { bytes.push_back(value); }
    void u16(std::uint16_t value) { unsigned_le(value, 2); }
    void u32(std::uint32_t value) { unsigned_le(value, 4); }
    void u64(std::uint64_t value) { unsigned_le(value, 8); }
    void i32(std::int32_t value) { u32(std::uint32_t(value)); }
    void f32(float value) { u32(std::bit_cast<std::uint32_t>(value)); }

    std::vector<std::uint8_t> bytes;

  private:
    void unsigned_le(std::uint64_t value, int size) {
        for (int i = 0; i < size; ++i) {
            bytes.push_back(std::uint8_t(value >> (8 * i)));
        }
    }
};

// Reads from a buffer the caller has checked is long enough (a read past its end is a bug in the
// caller's size checks, so it returns zeros rather than reading out of bounds).
class Reader {
  public:
    Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t u8() { return std::uint8_t(unsigned_le(1)); }
    std::uint16_t u16() { return std::uint16_t(unsigned_le(2)); }
    std::uint32_t u32() { return std::uint32_t(unsigned_le(4)); }
    std::uint64_t u64() { return unsigned_le(8); }
    std::int32_t i32() { return std::int32_t(u32()); }
    float f32() { return std::bit_cast<float>(u32()); }
    std::size_t offset() const { return offset_; }

  private:
    std::uint64_t unsigned_le(int size) {
        std::uint64_t value = 0;
        for (int i = 0; i < size && offset_ < size_; ++i, ++offset_) {
            value |= std::uint64_t(data_[offset_]) << (8 * i);
        }
        return value;
    }
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t offset_ = 0;
};

}  // namespace parallax::file_bytes
