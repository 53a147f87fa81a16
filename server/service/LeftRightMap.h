#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <thread>

#include "octree_trav/Status.h"
#include "octree_trav/TraversabilityMap.h"

namespace octotrav::server {

/// Two copies of the map, one that readers see (the front) and one that the writer changes
/// (the back): the "left-right" scheme. A change is applied to the back, the back becomes the
/// front, and once the readers of the old front have left, the same change is applied to it.
/// So a query always reads the last completed revision and never waits for a scan to be
/// folded in; the price is twice the memory and every change applied twice (the core is
/// deterministic, so both copies stay equal; MapService lets the second application take the
/// first's traversability estimates).
class LeftRightMap {
 public:
  /// A change of the map: gets the map to change (it may replace it); ok or the reason it
  /// refused, in which case it must have left the map unchanged.
  using Change = std::function<Status(std::unique_ptr<TraversabilityMap>& map, bool first)>;

  LeftRightMap(std::unique_ptr<TraversabilityMap> a, std::unique_ptr<TraversabilityMap> b) {
    maps_[0] = std::move(a);
    maps_[1] = std::move(b);
  }

  /// Calls f(const TraversabilityMap&, uint64_t revision) on the front and returns its result.
  template <typename F>
  auto read(F&& f) const {
    for (;;) {
      const int i = front_.load(std::memory_order_acquire);
      if (locks_[i].try_lock_shared()) {
        std::shared_lock<std::shared_mutex> lock(locks_[i], std::adopt_lock);
        // A reader that picked the index just before a swap retries on the new front.
        if (front_.load(std::memory_order_acquire) == i) return f(*maps_[i], revisions_[i]);
      }
      std::this_thread::yield();
    }
  }

  /// Applies a change to both copies, one after the other; `after_first` runs on the new front
  /// while the writer still holds it (to collect what changed). Changes are serialised.
  Status write(const Change& change,
               const std::function<void(const TraversabilityMap&, uint64_t)>& after_first) {
    std::lock_guard<std::recursive_mutex> writer(writer_);
    const int back = 1 - front_.load(std::memory_order_acquire);
    {
      std::unique_lock<std::shared_mutex> lock(locks_[back]);
      Status s = change(maps_[back], true);
      if (!s.isOk()) return s;
      revisions_[back] = revisions_[1 - back] + 1;
      if (after_first) after_first(*maps_[back], revisions_[back]);
    }
    front_.store(back, std::memory_order_release);
    const int old = 1 - back;
    std::unique_lock<std::shared_mutex> lock(locks_[old]);
    Status s = change(maps_[old], false);
    revisions_[old] = revisions_[back];
    if (!s.isOk()) {
      // The core is deterministic, so a change the first copy took cannot fail on the second:
      // if it does, the copies now differ and nothing here repairs them. Said as an internal
      // error, for the caller to report.
      return Status(StatusCode::kInternal,
                    "LeftRightMap: second copy refused a change: " + s.message());
    }
    return Status::ok();
  }

  uint64_t revision() const {
    return read([](const TraversabilityMap&, uint64_t r) { return r; });
  }

  /// Holds every other thread's changes off while the lock lives; the holder may still
  /// write() and read() itself. For a change and a read that must see no change between
  /// them (a save folds the pending scans in, then writes the file). Readers are not held.
  [[nodiscard]] std::unique_lock<std::recursive_mutex> holdChanges() {
    return std::unique_lock<std::recursive_mutex>(writer_);
  }

 private:
  std::unique_ptr<TraversabilityMap> maps_[2];
  uint64_t revisions_[2] = {0, 0};
  mutable std::shared_mutex locks_[2];
  std::atomic<int> front_{0};
  std::recursive_mutex writer_;  // recursive: a holdChanges() holder writes under its hold
};

}  // namespace octotrav::server
