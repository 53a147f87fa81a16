#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <set>

#include "octree_trav/insertion/ClampedFreeMask.h"

namespace octotrav {
namespace {

bool marked(const ClampedFreeMask& m, uint64_t code) {
  const ClampedFreeMask::Block* b = m.find(code >> ClampedFreeMask::kBlockBits);
  return b && ((*b)[(code & 511u) >> 6] >> (code & 63) & 1u);
}

// Random codes over many blocks (the table grows several times): exactly the codes set are
// marked, and unsetting takes out exactly the one code, or the eight of its parent.
TEST(ClampedFreeMask, MarksExactlyTheCodesSet) {
  ClampedFreeMask m;
  EXPECT_EQ(m.find(0), nullptr);
  EXPECT_FALSE(marked(m, 12345));
  m.unset(12345);  // nothing there: nothing happens
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<uint64_t> block(0, 20000), bit(0, 511);
  std::set<uint64_t> set;
  for (int i = 0; i < 30000; ++i) {
    const uint64_t code = (block(rng) << 9) | bit(rng);
    m.set(code);
    set.insert(code);
  }
  EXPECT_GT(m.blocks(), 5000u);
  for (const uint64_t code : set) ASSERT_TRUE(marked(m, code));
  for (int i = 0; i < 30000; ++i) {
    const uint64_t code = (block(rng) << 9) | bit(rng);
    ASSERT_EQ(marked(m, code), set.count(code) == 1) << code;
  }
  // One code out; then the eight that share a parent, no other.
  const uint64_t one = *set.begin();
  m.unset(one);
  EXPECT_FALSE(marked(m, one));
  const uint64_t base = (uint64_t{77} << 9) | 0x28;  // a group of eight: codes 0x28..0x2F
  for (uint64_t c = base - 8; c < base + 16; ++c) m.set(c);
  m.unsetSiblings(base + 5);
  for (uint64_t c = base - 8; c < base + 16; ++c) {
    EXPECT_EQ(marked(m, c), c < base || c >= base + 8) << c - base;
  }
  m.clear();
  EXPECT_EQ(m.blocks(), 0u);
  EXPECT_FALSE(marked(m, base - 1));
}

}  // namespace
}  // namespace octotrav
