// octotrav_bench_dds: query latencies and throughput of a running octotrav-server over DDS, as
// a planner sees them through the C++ client. Prints one JSON object.
//   --domain N      the server's domain
//   --scans FILE    scans to stream at 10 Hz during the last measurements (a scan file): the
//                   one-point p99, then the first 10,000 points every 50 ms (20 times)
//   --x0 X --y0 Y --size M   the square the query points are drawn from (the mapped area)
//   --count N       one-point queries per measurement, at least (default 2000)
//   --seconds S     one-point queries per measurement for S seconds, at least (default 5): the
//                   p99 while scans stream must span many scan periods (2000 queries take about
//                   0.2 s, two scans at 10 Hz: their p99 said mostly whether a scan fell in it)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "ScanFile.h"
#include "octotrav_client/Client.h"

namespace {

using Clock = std::chrono::steady_clock;
namespace oc = octotrav::client;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

double pct(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size())) - 1)];
}

struct Area {
  double x0 = -5, y0 = -5, size = 10;
};

oc::Point randomPoint(std::mt19937& rng, const Area& a) {
  std::uniform_real_distribution<double> u(0.0, a.size);
  return oc::Point{a.x0 + u(rng), a.y0 + u(rng), 0.0};
}

/// Round trips of one-point queries back to back: at least `count` of them, for at least
/// `seconds`.
std::vector<double> onePointLatencies(oc::Client& c, const Area& a, int count, double seconds,
                                      unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(count));
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(seconds));
  for (int i = 0; i < count || Clock::now() < until; ++i) {
    const oc::Point p = randomPoint(rng, a);
    const auto t0 = Clock::now();
    c.queryPoints({p});
    out.push_back(ms(Clock::now() - t0));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  uint32_t domain = 0;
  std::string scans_file;
  Area area;
  int count = 2000;
  double seconds = 5.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    try {
      if (a == "--domain")
        domain = static_cast<uint32_t>(std::stoul(v));
      else if (a == "--scans")
        scans_file = v;
      else if (a == "--x0")
        area.x0 = std::stod(v);
      else if (a == "--y0")
        area.y0 = std::stod(v);
      else if (a == "--size")
        area.size = std::stod(v);
      else if (a == "--count")
        count = std::stoi(v);
      else if (a == "--seconds")
        seconds = std::stod(v);
      else
        throw std::invalid_argument(a);
    } catch (const std::exception&) {
      std::cerr << "usage: octotrav_bench_dds --domain N [--scans FILE] [--x0 X --y0 Y --size M] "
                   "[--count N] [--seconds S]\n";
      return 2;
    }
  }
  if (argc % 2 == 0) {
    std::cerr << "octotrav_bench_dds: options come in pairs\n";
    return 2;
  }
  try {
    oc::ClientOptions opt;
    opt.domain = domain;
    opt.timeout_s = 20.0;
    oc::Client client(opt);
    if (!client.waitForServer(30.0)) {
      std::cerr << "octotrav_bench_dds: no server on domain " << domain << "\n";
      return 2;
    }
    onePointLatencies(client, area, 200, 0.0, 1);  // warm up discovery and caches

    // 10,000 points in one request, before the one-point queries: the first call makes its
    // predictions, the next ones find them kept (the map does not change in between).
    std::mt19937 rng(3);
    std::vector<oc::Point> many(10000);
    for (auto& p : many) p = randomPoint(rng, area);
    std::vector<double> big;
    for (int i = 0; i < 30; ++i) {
      const auto t0 = Clock::now();
      const auto r = client.queryPoints(many);
      big.push_back(ms(Clock::now() - t0));
      if (r.size() != many.size()) throw std::runtime_error("short reply");
    }

    // 10,000 other points at each call: most of their predictions are made anew, on a server
    // whose transport is warm.
    const std::vector<oc::Point> lattice = many;  // asked again while scans stream, below
    std::vector<double> fresh;
    for (int i = 0; i < 5; ++i) {
      for (auto& p : many) p = randomPoint(rng, area);
      const auto t0 = Clock::now();
      const auto r = client.queryPoints(many);
      fresh.push_back(ms(Clock::now() - t0));
      if (r.size() != many.size()) throw std::runtime_error("short reply");
    }

    const std::vector<double> idle = onePointLatencies(client, area, count, seconds, 2);

    // Four clients at once, one-point queries for 3 s.
    std::atomic<long> answered{0};
    {
      std::vector<std::thread> threads;
      const auto until = Clock::now() + std::chrono::seconds(3);
      std::atomic<bool> failed{false};
      auto t_start = Clock::now();
      for (int k = 0; k < 4; ++k) {
        threads.emplace_back([&, k] {
          try {
            oc::Client c(opt);
            c.waitForServer(30.0);
            std::mt19937 r(static_cast<unsigned>(10 + k));
            while (Clock::now() < until) {
              c.queryPoints({randomPoint(r, area)});
              ++answered;
            }
          } catch (const std::exception& e) {
            std::cerr << "octotrav_bench_dds: client " << k << ": " << e.what() << "\n";
            failed = true;
          }
        });
      }
      for (auto& t : threads) t.join();
      (void)t_start;
      if (failed) return 1;
    }
    const double qps = static_cast<double>(answered.load()) / 3.0;

    // One-point queries while scans stream in at 10 Hz.
    std::vector<double> busy, busy_big;
    std::atomic<std::size_t> streamed{0};
    std::size_t streamed_during = 0;  // scans published while the queries were timed
    if (!scans_file.empty()) {
      auto scans = octotrav::bench::readScanFile(scans_file);
      if (!scans) {
        std::cerr << "octotrav_bench_dds: " << scans.status().message() << "\n";
        return 2;
      }
      std::atomic<bool> stop{false};
      std::thread pub([&] {
        oc::Client p(opt);
        p.waitForServer(30.0);
        auto next = Clock::now();
        for (std::size_t i = 0; !stop; ++i) {
          const auto& s = (*scans)[i % scans->size()];
          std::vector<float> xyz;
          xyz.reserve(3 * s.points_sensor.size());
          for (std::size_t j = 0; j < s.points_sensor.size(); ++j) {
            xyz.push_back(s.points_sensor[j].x());
            xyz.push_back(s.points_sensor[j].y());
            xyz.push_back(s.points_sensor[j].z());
          }
          const auto& t = s.T_W_S.trans();
          const auto& q = s.T_W_S.rot();
          p.publishScan(xyz, oc::Pose{t.x(), t.y(), t.z(), q.u(), q.x(), q.y(), q.z()},
                        0.1 * static_cast<double>(i));
          ++streamed;
          next += std::chrono::milliseconds(100);
          std::this_thread::sleep_until(next);
        }
      });
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      const std::size_t before = streamed;
      busy = onePointLatencies(client, area, count, seconds, 4);
      streamed_during = streamed - before;
      // The first 10,000 points again, every 50 ms, as a planner asks its lattice each cycle:
      // each scan changes the map and which of the server's two copies answers.
      for (int i = 0; i < 20; ++i) {
        const auto t0 = Clock::now();
        const auto r = client.queryPoints(lattice);
        busy_big.push_back(ms(Clock::now() - t0));
        if (r.size() != lattice.size()) throw std::runtime_error("short reply");
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      stop = true;
      pub.join();
    }
    // JSON has no NaN: a figure not measured (no --scans) is null.
    const auto num = [](double v, int digits) {
      if (!std::isfinite(v)) return std::string("null");
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*f", digits, v);
      return std::string(buf);
    };
    std::printf(
        "{\"one_point_p50_ms\":%s,\"one_point_p99_ms\":%s,\"query_10k_p50_ms\":%s,"
        "\"query_10k_first_ms\":%s,\"query_10k_fresh_p50_ms\":%s,"
        "\"clients4_qps\":%s,\"streaming_p99_ms\":%s,\"streaming_p50_ms\":%s,"
        "\"query_10k_streaming_p50_ms\":%s,"
        "\"scans_streamed\":%zu,\"scans_during_streaming_queries\":%zu,"
        "\"idle_queries\":%zu,\"streaming_queries\":%zu}\n",
        num(pct(idle, 0.5), 4).c_str(), num(pct(idle, 0.99), 4).c_str(),
        num(pct(big, 0.5), 3).c_str(), num(big.front(), 3).c_str(), num(pct(fresh, 0.5), 3).c_str(),
        num(qps, 0).c_str(), num(pct(busy, 0.99), 4).c_str(), num(pct(busy, 0.5), 4).c_str(),
        num(pct(busy_big, 0.5), 3).c_str(), streamed.load(), streamed_during, idle.size(),
        busy.size());
  } catch (const std::exception& e) {
    std::cerr << "octotrav_bench_dds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
