#include "server/service/ScanThreadPolicy.h"

#include <algorithm>

namespace octotrav::server {

namespace {
constexpr double kWeight = 0.25;  // of a new sample in the running means: about 4 scans

void blend(double& mean, double sample) {
  mean = mean > 0.0 ? mean + kWeight * (sample - mean) : sample;
}
}  // namespace

ScanThreadPolicy::ScanThreadPolicy(unsigned max_threads)
    : max_threads_(std::max(1u, max_threads)) {}

unsigned ScanThreadPolicy::threadsFor(int64_t arrival_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (have_arrival_ && arrival_ns > last_arrival_ns_) {
    double gap = static_cast<double>(arrival_ns - last_arrival_ns_);
    // A pause of the sensor (the robot stopped, a replay paused) counts as a few periods at most,
    // so that the scans after it do not run on one thread while the mean comes back.
    if (period_ns_ > 0.0) gap = std::min(gap, 4.0 * period_ns_);
    blend(period_ns_, gap);
  }
  last_arrival_ns_ = arrival_ns;
  have_arrival_ = true;
  if (max_threads_ > 1 && period_ns_ > 0.0 && one_ns_ > 0.0) {
    const double share = one_ns_ / period_ns_;
    if (current_ == 1 && share > kUpShare) current_ = max_threads_;
    if (current_ > 1 && share < kDownShare) current_ = 1;
  }
  return current_;
}

void ScanThreadPolicy::finished(unsigned threads, int64_t busy_ns) {
  if (busy_ns <= 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  // The first scan is no measure of the others: its insertion meets cold caches, and after a
  // load the voxels whose support grew have no
  // known reach, so its update recomputes those within the largest radius of a change.
  if (!first_skipped_) {
    first_skipped_ = true;
    return;
  }
  blend(one_ns_, static_cast<double>(busy_ns) * (threads > 1 ? kSpeedup : 1.0));
}

double ScanThreadPolicy::periodNs() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return period_ns_;
}

double ScanThreadPolicy::oneThreadNs() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return one_ns_;
}

}  // namespace octotrav::server
