#pragma once
/// Internal to meshes/io: welding of bit-identical vertex coordinates while a file is read
/// (STL stores every triangle's corners separately). Not part of the public API.
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace blue::meshes::detail {

// Open-addressing hash set of vertex keys (bit patterns of the coordinates) -> new index.
// Keys live in the slots, so that a lookup touches one cache line.
template <class Word>
class VertexWelder {
 public:
  explicit VertexWelder(std::size_t expected) {
    std::size_t cap = 16;
    while (cap < 2 * expected + 16) cap <<= 1;
    slots_.assign(cap, Slot{});
    mask_ = cap - 1;
    keys_.reserve(expected);
  }
  // Returns the index of `k` (inserting it if new).
  int insert(const std::array<Word, 3>& k) {
    std::uint64_t h = static_cast<std::uint64_t>(k[0]) * 0x9E3779B97F4A7C15ull;
    h ^= (static_cast<std::uint64_t>(k[1]) + (h >> 31)) * 0xC2B2AE3D27D4EB4Full;
    h ^= (static_cast<std::uint64_t>(k[2]) + (h >> 29)) * 0x165667B19E3779F9ull;
    h ^= h >> 32;
    std::size_t i = static_cast<std::size_t>(h) & mask_;
    while (true) {
      Slot& s = slots_[i];
      if (s.id < 0) {
        s.key = k;
        s.id = static_cast<int>(keys_.size());
        keys_.push_back(k);
        return s.id;
      }
      if (s.key == k) return s.id;
      i = (i + 1) & mask_;
    }
  }
  const std::vector<std::array<Word, 3>>& keys() const { return keys_; }

 private:
  struct Slot {
    std::array<Word, 3> key{};
    int id = -1;
  };
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::vector<std::array<Word, 3>> keys_;
};

inline std::uint32_t float_key(float f) {
  if (f == 0.0f) f = 0.0f;  // -0 and +0 are the same point
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
inline std::uint64_t double_key(double d) {
  if (d == 0.0) d = 0.0;
  std::uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}

}  // namespace blue::meshes::detail
