#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "octotrav_client/ClientTypes.h"

namespace octotrav::client {

struct ClientOptions {
  std::optional<uint32_t> domain;  ///< DDS domain id; none: the Cyclone configuration's (or 0)
  double timeout_s = 5.0;          ///< per call, including waiting for the server to match
};

/// A client of octotrav-server over DDS. Every call is synchronous with the timeout of the
/// options: it waits for its endpoints to match the server's, sends one request with the
/// client's guid and a fresh sequence number, and returns the reply with that guid and number
/// (replies to other clients are discarded). A reply with a non-zero status throws
/// ServiceError with the server's message; no reply in time throws TimeoutError.
/// One thread at a time per Client.
class Client {
 public:
  /// @throws std::runtime_error when Cyclone DDS refuses to create an entity
  explicit Client(ClientOptions options = {});
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  /// Waits until every service endpoint and the update and status readers have matched the
  /// server's. @return false on timeout
  bool waitForServer(double timeout_s);

  // --- services ------------------------------------------------------------------------------
  std::vector<Voxel> queryPoints(const std::vector<Point>& points);
  std::vector<Voxel> queryColumn(double x, double y);
  /// One page of the box's surface voxels; limit 0: the server's page limit.
  BoxPage queryBox(const Point& lo, const Point& hi, uint32_t offset = 0, uint32_t limit = 0);
  PathCost pathCost(const std::vector<Point>& polyline);
  /// The 2D projection at `height` over the surface voxels' bounds, or over `bounds`
  /// (min_x, min_y, max_x, max_y) [m].
  Grid grid2d(double height, const std::optional<std::array<double, 4>>& bounds = std::nullopt);
  /// Saves on the server's machine; empty path: the server's --save-to. @return the file
  std::string save(const std::string& path = {});
  /// Replaces the server's map. @return the loaded map's surface voxel count
  uint64_t load(const std::string& path);
  void clear();
  Stats stats();
  uint64_t lastRevision() const { return last_revision_; }

  // --- inputs (each waits for the server's reader before the first sample) -----------------
  /// @param xyz x0 y0 z0 x1 ... [m, sensor frame] @param sensor T_W_S @param stamp_s [s]
  void publishScan(const std::vector<float>& xyz, const Pose& sensor, double stamp_s);
  void publishPose(const Pose& base, double stamp_s);
  /// @param angles_rad fl, fr, bl, br [rad]
  void publishFlippers(const std::array<double, 4>& angles_rad, double stamp_s);
  void publishTactile(const std::string& module_id, uint16_t rows, uint16_t cols,
                      const std::vector<float>& raw, double stamp_s);

  // --- outputs -------------------------------------------------------------------------------
  /// The next map update, waiting up to timeout_s. The updates reader exists from construction.
  std::optional<MapUpdate> nextUpdate(double timeout_s);
  /// The latest status sample (transient-local), waiting up to timeout_s for one.
  std::optional<Stats> latestStatus(double timeout_s);

  /// This client's id in the request header.
  uint64_t guid() const { return guid_; }
  /// The sequence number the next request gets. Setting it to an earlier one re-sends a
  /// request under the number it had, as a client that retries does.
  int64_t nextSequenceNumber() const { return next_seq_; }
  void setNextSequenceNumber(int64_t seq) { next_seq_ = seq; }

  struct Impl;

 private:
  int64_t takeSequenceNumber() { return next_seq_++; }
  /// One call of a service under this client's id and the next sequence number: every public
  /// service call is one line of it (Client.cpp; ServiceCaller::request).
  template <typename Service, typename Req, typename Read>
  void request(Service& service, Req& req, Read&& read);

  std::unique_ptr<Impl> impl_;
  uint64_t guid_ = 0;
  int64_t next_seq_ = 1;
  uint64_t last_revision_ = 0;
  double timeout_s_;
};

}  // namespace octotrav::client
