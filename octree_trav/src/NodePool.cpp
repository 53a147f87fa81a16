#include "octree_trav/NodePool.h"

#include <mutex>
#include <new>

#include "octree_trav/HugePages.h"

namespace octotrav {

namespace {

struct FreeBlock {
  FreeBlock* next;
};

static_assert(NodePool::kBlockBytes % alignof(void*) == 0, "blocks keep pointer alignment");
static_assert(NodePool::kBlockBytes >= sizeof(FreeBlock), "a free block holds its link");

// What the threads share: chunks taken from the system and blocks of threads that ended.
struct Shared {
  std::mutex mutex;
  FreeBlock* free = nullptr;
  std::size_t reserved = 0;
};

// Never destroyed: nodes of static trees are freed during static destruction.
Shared& shared() {
  static Shared* s = new Shared;
  return *s;
}

// A thread's blocks. Trivially destructible, so that it stays usable after the thread's other
// thread_local objects are gone (a tree destroyed late still frees into it, or, once flushed,
// into the shared list).
struct Cache {
  FreeBlock* free;
  char* bump;
  char* bump_end;
  bool flushed;
};
thread_local Cache t_cache{nullptr, nullptr, nullptr, false};

bool bumpLeft(const Cache& c) {
  return static_cast<std::size_t>(c.bump_end - c.bump) >= NodePool::kBlockBytes;
}

void pushAll(FreeBlock*& list, Cache& c) {
  for (; bumpLeft(c); c.bump += NodePool::kBlockBytes) {
    auto* b = reinterpret_cast<FreeBlock*>(c.bump);
    b->next = list;
    list = b;
  }
  if (!c.free) return;
  if (!list) {
    list = c.free;  // the usual case at a thread's end: no walk through a long list
  } else {
    FreeBlock* tail = c.free;
    while (tail->next) tail = tail->next;
    tail->next = list;
    list = c.free;
  }
  c.free = nullptr;
}

// Hands the thread's blocks to the shared list when the thread ends.
struct CacheFlusher {
  ~CacheFlusher() {
    Shared& s = shared();
    std::lock_guard<std::mutex> lock(s.mutex);
    pushAll(s.free, t_cache);
    t_cache.flushed = true;
  }
};
thread_local CacheFlusher t_flusher;

char* newChunk(Shared& s) {
  // Aligned to its size, so that it can be one huge page (adviseHugePages): the tree's walks
  // miss the TLB far less, and a chunk costs one page fault instead of 512.
  char* chunk = static_cast<char*>(
      ::operator new (NodePool::kChunkBytes, std::align_val_t{NodePool::kChunkBytes}));
  adviseHugePages(chunk, NodePool::kChunkBytes);
  s.reserved += NodePool::kChunkBytes;
  return chunk;
}

}  // namespace

void* NodePool::allocate() {
  Cache& c = t_cache;
  if (c.free) {
    FreeBlock* b = c.free;
    c.free = b->next;
    return b;
  }
  if (bumpLeft(c)) {
    void* b = c.bump;
    c.bump += kBlockBytes;
    return b;
  }
  Shared& s = shared();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (c.flushed) {
    // The thread is ending: serve from the shared list.
    if (!s.free) {
      char* chunk = newChunk(s);
      Cache fresh{nullptr, chunk, chunk + kChunkBytes, true};
      pushAll(s.free, fresh);
    }
    FreeBlock* b = s.free;
    s.free = b->next;
    return b;
  }
  (void)&t_flusher;  // registers the hand-over at thread end
  if (s.free) {
    c.free = s.free;  // adopt what ended threads left
    s.free = nullptr;
    FreeBlock* b = c.free;
    c.free = b->next;
    return b;
  }
  c.bump = newChunk(s);
  c.bump_end = c.bump + kChunkBytes;
  void* b = c.bump;
  c.bump += kBlockBytes;
  return b;
}

void NodePool::release(void* block) noexcept {
  if (!block) return;
  auto* b = static_cast<FreeBlock*>(block);
  Cache& c = t_cache;
  if (c.flushed) {
    Shared& s = shared();
    std::lock_guard<std::mutex> lock(s.mutex);
    b->next = s.free;
    s.free = b;
    return;
  }
  if (!c.free) (void)&t_flusher;  // a thread that only frees hands its blocks over too
  b->next = c.free;
  c.free = b;
}

std::size_t NodePool::reservedBytes() {
  Shared& s = shared();
  std::lock_guard<std::mutex> lock(s.mutex);
  return s.reserved;
}

}  // namespace octotrav
