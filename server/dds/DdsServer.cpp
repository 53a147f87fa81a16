#include "server/dds/DdsServer.h"

#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "OctoTravMsgs.h"
#include "OctoTravSrvs.h"
#include "octotrav_wire/DdsError.h"
#include "octotrav_wire/Names.h"
#include "octotrav_wire/QosProfiles.h"
#include "octotrav_wire/Services.h"
#include "server/dds/Conversions.h"
#include "server/dds/Ros2Bridge.h"
#include "server/dds/ServiceEndpoint.h"

namespace octotrav::dds {
namespace {

using server::MapChange;

/// A reader of one input topic with its read condition.
struct InputReader {
  DdsEntity topic, reader, ready;
  void open(dds_entity_t participant, const dds_topic_descriptor_t* desc, const char* name,
            int32_t depth) {
    DdsQos qos;
    QosProfiles::stream(qos, depth);
    topic = DdsEntity(ddsCheck(dds_create_topic(participant, desc, name, nullptr, nullptr),
                               "dds_create_topic", name));
    reader = DdsEntity(ddsCheck(dds_create_reader(participant, topic.get(), qos.get(), nullptr),
                                "dds_create_reader", name));
    ready = DdsEntity(ddsCheck(dds_create_readcondition(reader.get(), DDS_ANY_STATE),
                               "dds_create_readcondition", name));
  }
  /// Takes every pending sample and calls f(const T&) for each.
  template <typename T, typename F>
  void drain(F&& f) {
    for (;;) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info[1];
      const dds_return_t n = dds_take(reader.get(), samples, info, 1, 1);
      if (n <= 0) return;
      if (info[0].valid_data) f(*static_cast<const T*>(samples[0]));
      dds_return_loan(reader.get(), samples, n);
    }
  }
};

/// A mutating request's answer, kept so that a retried (guid, sequence) is not applied twice.
struct CachedReply {
  int32_t status = 0;
  std::string message;
  uint64_t revision = 0;
  std::string path;
  uint64_t surface_voxels = 0;
};

class ReplyCache {
 public:
  const CachedReply* find(uint64_t guid, int64_t seq) const {
    auto it = replies_.find({guid, seq});
    return it == replies_.end() ? nullptr : &it->second;
  }
  void put(uint64_t guid, int64_t seq, CachedReply r) {
    if (replies_.emplace(std::make_pair(guid, seq), std::move(r)).second) {
      order_.emplace_back(guid, seq);
    }
    while (order_.size() > kCapacity) {
      replies_.erase(order_.front());
      order_.pop_front();
    }
  }

 private:
  static constexpr std::size_t kCapacity = 1024;
  std::map<std::pair<uint64_t, int64_t>, CachedReply> replies_;
  std::deque<std::pair<uint64_t, int64_t>> order_;
};

int32_t code(const Status& s) { return static_cast<int32_t>(s.code()); }

}  // namespace

struct DdsServer::Impl {
  server::MapService& service;
  Options options;
  // Declared first, deleted last: deleting the participant deletes its children.
  DdsEntity participant;
  DdsEntity stop_guard;
  InputReader scan, pose, flippers, tactile;
  std::unique_ptr<Ros2Bridge> ros2;
  DdsEntity updates_topic, updates_writer, status_topic, status_writer;
  std::unique_ptr<ServiceEndpoint<octotrav_msgs_srv_dds__QueryPoints_Request_,
                                  octotrav_msgs_srv_dds__QueryPoints_Response_>>
      query_points;
  std::unique_ptr<ServiceEndpoint<octotrav_msgs_srv_dds__QueryBox_Request_,
                                  octotrav_msgs_srv_dds__QueryBox_Response_>>
      query_box;
  std::unique_ptr<ServiceEndpoint<octotrav_msgs_srv_dds__QueryColumn_Request_,
                                  octotrav_msgs_srv_dds__QueryColumn_Response_>>
      query_column;
  std::unique_ptr<ServiceEndpoint<octotrav_msgs_srv_dds__PathCost_Request_,
                                  octotrav_msgs_srv_dds__PathCost_Response_>>
      path_cost;
  std::unique_ptr<ServiceEndpoint<octotrav_msgs_srv_dds__Grid2D_Request_,
                                  octotrav_msgs_srv_dds__Grid2D_Response_>>
      grid2d;
  std::unique_ptr<
      ServiceEndpoint<octotrav_msgs_srv_dds__Save_Request_, octotrav_msgs_srv_dds__Save_Response_>>
      save;
  std::unique_ptr<
      ServiceEndpoint<octotrav_msgs_srv_dds__Load_Request_, octotrav_msgs_srv_dds__Load_Response_>>
      load;
  std::unique_ptr<ServiceEndpoint<octotrav_msgs_srv_dds__Stats_Request_,
                                  octotrav_msgs_srv_dds__Stats_Response_>>
      stats;
  std::unique_ptr<ServiceEndpoint<octotrav_msgs_srv_dds__Clear_Request_,
                                  octotrav_msgs_srv_dds__Clear_Response_>>
      clear;
  DdsEntity input_waitset, request_waitset;
  ReplyCache save_cache, load_cache, clear_cache;
  std::atomic<bool> stopping{false};
  std::thread input_thread, request_thread, output_thread;

  Impl(server::MapService& s, Options o) : service(s), options(std::move(o)) {
    participant = DdsEntity(
        ddsCheck(dds_create_participant(options.domain ? *options.domain : DDS_DOMAIN_DEFAULT,
                                        nullptr, nullptr),
                 "dds_create_participant"));
    const dds_entity_t p = participant.get();
    stop_guard = DdsEntity(ddsCheck(dds_create_guardcondition(p), "dds_create_guardcondition"));
    scan.open(p, &octotrav_msgs_msg_dds__Scan__desc, Names::kScan, 16);
    pose.open(p, &geometry_msgs_msg_dds__PoseStamped__desc, Names::kPose, 64);
    flippers.open(p, &octotrav_msgs_msg_dds__FlipperState__desc, Names::kFlippers, 64);
    tactile.open(p, &octotrav_msgs_msg_dds__TactileFrame__desc, Names::kTactile, 64);

    DdsQos stream_qos;
    QosProfiles::stream(stream_qos, 64);
    updates_topic = DdsEntity(ddsCheck(dds_create_topic(p, &octotrav_msgs_msg_dds__MapUpdate__desc,
                                                        Names::kUpdates, nullptr, nullptr),
                                       "dds_create_topic", Names::kUpdates));
    updates_writer =
        DdsEntity(ddsCheck(dds_create_writer(p, updates_topic.get(), stream_qos.get(), nullptr),
                           "dds_create_writer", Names::kUpdates));
    DdsQos latched;
    QosProfiles::latched(latched);
    status_topic = DdsEntity(ddsCheck(
        dds_create_topic(p, &octotrav_msgs_msg_dds__Status__desc, Names::kStatus, nullptr, nullptr),
        "dds_create_topic", Names::kStatus));
    status_writer =
        DdsEntity(ddsCheck(dds_create_writer(p, status_topic.get(), latched.get(), nullptr),
                           "dds_create_writer", Names::kStatus));

    query_points = makeService<decltype(query_points)::element_type>(p, Services::kQueryPoints);
    query_box = makeService<decltype(query_box)::element_type>(p, Services::kQueryBox);
    query_column = makeService<decltype(query_column)::element_type>(p, Services::kQueryColumn);
    path_cost = makeService<decltype(path_cost)::element_type>(p, Services::kPathCost);
    grid2d = makeService<decltype(grid2d)::element_type>(p, Services::kGrid2D);
    save = makeService<decltype(save)::element_type>(p, Services::kSave);
    load = makeService<decltype(load)::element_type>(p, Services::kLoad);
    stats = makeService<decltype(stats)::element_type>(p, Services::kStats);
    clear = makeService<decltype(clear)::element_type>(p, Services::kClear);

    ros2 = std::make_unique<Ros2Bridge>(p, service, options.map_frame, options.ros2);

    input_waitset = DdsEntity(ddsCheck(dds_create_waitset(p), "dds_create_waitset"));
    request_waitset = DdsEntity(ddsCheck(dds_create_waitset(p), "dds_create_waitset"));
    for (dds_entity_t c : {scan.ready.get(), pose.ready.get(), flippers.ready.get(),
                           tactile.ready.get(), stop_guard.get()}) {
      ddsCheck(dds_waitset_attach(input_waitset.get(), c, c), "dds_waitset_attach");
    }
    for (dds_entity_t c : ros2->conditions()) {
      ddsCheck(dds_waitset_attach(input_waitset.get(), c, c), "dds_waitset_attach");
    }
    for (dds_entity_t c :
         {query_points->condition(), query_box->condition(), query_column->condition(),
          path_cost->condition(), grid2d->condition(), save->condition(), load->condition(),
          stats->condition(), clear->condition(), stop_guard.get()}) {
      ddsCheck(dds_waitset_attach(request_waitset.get(), c, c), "dds_waitset_attach");
    }
    // Every change is published from the listener, which the service calls in revision order
    // whichever thread made the change (a scan on the input thread against a clear on the
    // request thread): a subscriber that applies updates as they come keeps the map's order.
    // The threads that call the service publish the status after their calls; the service's
    // own refreshes (idle input, before a save, autosave) have nobody else to do it.
    service.setChangeListener([this](const MapChange& c) {
      publishUpdate(c);
      if (c.by_service) publishStatus();
    });
  }

  ~Impl() {
    service.setChangeListener({});
    // Endpoints go before the participant that owns them.
    ros2.reset();
    query_points.reset();
    query_box.reset();
    query_column.reset();
    path_cost.reset();
    grid2d.reset();
    save.reset();
    load.reset();
    stats.reset();
    clear.reset();
  }

  // --- outputs -------------------------------------------------------------------------------
  void publishUpdate(const MapChange& change) {
    std::vector<octotrav_msgs_msg_dds__Voxel_> voxels = toVoxels(change.changed);
    octotrav_msgs_msg_dds__MapUpdate_ msg{};
    msg.header_.stamp_ = nowStamp();
    msg.header_.frame_id_ = borrow(options.map_frame);
    msg.revision_ = change.revision;
    msg.resolution_ = change.resolution;
    borrow(msg.voxels_, voxels);
    ddsCheck(dds_write(updates_writer.get(), &msg), "dds_write", Names::kUpdates);
  }

  void publishStatus() {
    StatusSample sample;
    fillStatus(service.stats(), options.map_frame, sample);
    ddsCheck(dds_write(status_writer.get(), &sample.msg), "dds_write", Names::kStatus);
  }

  // --- inputs --------------------------------------------------------------------------------
  void inputLoop() {
    while (!stopping.load()) {
      dds_attach_t triggered[16];
      // Clouds waiting for their transform are looked at again soon, not after a second.
      dds_duration_t timeout = ros2->waiting() ? DDS_MSECS(10) : DDS_SECS(1);
      // Pending scans are folded in once the input has been idle long enough: wake by then.
      if (const auto due = service.untilIdleRefresh()) {
        timeout = std::min<dds_duration_t>(timeout, DDS_MSECS(due->count()));
      }
      const dds_return_t n = dds_waitset_wait(input_waitset.get(), triggered, 16, timeout);
      if (n < 0 || stopping.load()) continue;
      bool changed = false;
      try {
        pose.drain<geometry_msgs_msg_dds__PoseStamped_>(
            [&](const auto& m) { changed |= !service.setPose(toPoseStamped(m)).isOk(); });
        flippers.drain<octotrav_msgs_msg_dds__FlipperState_>(
            [&](const auto& m) { changed |= !service.setFlippers(toFlippers(m)).isOk(); });
        // Their changes are published by the service's listener.
        tactile.drain<octotrav_msgs_msg_dds__TactileFrame_>([&](const auto& m) {
          (void)service.insertTactile(toTactile(m));
          changed = true;
        });
        scan.drain<octotrav_msgs_msg_dds__Scan_>([&](const auto& m) {
          (void)service.insertScan(toScan(m));
          changed = true;
        });
        changed |= ros2->pollInputs();
        if (changed || n > 0) publishStatus();
        // Published through the listener, status included.
        if (Status s = service.refreshIfIdle(); !s.isOk()) {
          service.countRefusal("internal_error", "idle refresh: " + s.message());
        }
      } catch (const std::exception& e) {
        service.countRefusal("internal_error", std::string("input: ") + e.what());
      }
    }
  }

  /// Grids and markers, each at its rate and only for a new map revision.
  void outputLoop() {
    const double step = std::min(0.02, ros2->period_s());
    while (!stopping.load()) {
      try {
        ros2->publishDue();
      } catch (const std::exception& e) {
        service.countRefusal("internal_error", std::string("output: ") + e.what());
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(step));
    }
  }

  // --- requests ------------------------------------------------------------------------------
  template <typename Endpoint, typename F>
  void serveGuarded(Endpoint& ep, F&& handle) {
    ep.serve([&](const auto& req, const dds_sample_info_t& info) {
      try {
        handle(req, info);
      } catch (const std::exception& e) {
        // A failure inside one request is answered, counted and forgotten.
        const std::string msg = ep.name() + ": " + e.what();
        service.countRefusal("internal_error", msg);
        try {
          ep.replyError(info, req, static_cast<int32_t>(StatusCode::kInternal), msg);
        } catch (const std::exception&) {
        }
      }
    });
  }

  void requestLoop() {
    while (!stopping.load()) {
      dds_attach_t triggered[16];
      const dds_return_t n = dds_waitset_wait(request_waitset.get(), triggered, 16, DDS_SECS(1));
      if (n < 0 || stopping.load()) continue;
      serveQueries();
      serveMutations();
    }
  }

  void serveQueries() {
    serveGuarded(*query_points, [&](const auto& req, const dds_sample_info_t& info) {
      auto r = service.queryPoints(toPoints(req.points_));
      if (!r) return query_points->replyError(info, req, code(r.status()), r.status().message());
      auto voxels = toVoxels(r->voxels);
      octotrav_msgs_srv_dds__QueryPoints_Response_ rsp{};
      rsp.revision_ = r->revision;
      borrow(rsp.voxels_, voxels);
      query_points->reply(info, rsp, req);
    });
    serveGuarded(*query_column, [&](const auto& req, const dds_sample_info_t& info) {
      auto r = service.queryColumn(req.x_, req.y_);
      if (!r) return query_column->replyError(info, req, code(r.status()), r.status().message());
      auto voxels = toVoxels(r->voxels);
      octotrav_msgs_srv_dds__QueryColumn_Response_ rsp{};
      rsp.revision_ = r->revision;
      borrow(rsp.voxels_, voxels);
      query_column->reply(info, rsp, req);
    });
    serveGuarded(*query_box, [&](const auto& req, const dds_sample_info_t& info) {
      auto r = service.queryBox({req.lo_.x_, req.lo_.y_, req.lo_.z_},
                                {req.hi_.x_, req.hi_.y_, req.hi_.z_}, req.offset_, req.limit_);
      if (!r) return query_box->replyError(info, req, code(r.status()), r.status().message());
      auto voxels = toVoxels(r->voxels);
      octotrav_msgs_srv_dds__QueryBox_Response_ rsp{};
      rsp.revision_ = r->revision;
      borrow(rsp.voxels_, voxels);
      rsp.total_ = r->total;
      rsp.next_offset_ = r->next_offset;
      rsp.more_ = r->more;
      query_box->reply(info, rsp, req);
    });
    serveGuarded(*path_cost, [&](const auto& req, const dds_sample_info_t& info) {
      auto r = service.pathCost(toPoints(req.polyline_));
      if (!r) return path_cost->replyError(info, req, code(r.status()), r.status().message());
      octotrav_msgs_srv_dds__PathCost_Response_ rsp{};
      rsp.revision_ = r->revision;
      rsp.cost_ = r->path.cost;
      rsp.max_t_ = r->path.max_t;
      rsp.blocked_ = r->path.blocked;
      const auto& fb = r->path.first_blocked;
      rsp.first_blocked_ = {fb[0], fb[1], fb[2]};
      rsp.touched_share_ = r->path.touched_share;
      rsp.length_ = r->path.length;
      rsp.samples_ = r->path.samples;
      path_cost->reply(info, rsp, req);
    });
    serveGuarded(*grid2d, [&](const auto& req, const dds_sample_info_t& info) {
      std::optional<std::array<double, 4>> bounds;
      if (req.use_bounds_)
        bounds = std::array<double, 4>{req.min_x_, req.min_y_, req.max_x_, req.max_y_};
      auto r = service.grid2d(req.height_, bounds);
      if (!r) return grid2d->replyError(info, req, code(r.status()), r.status().message());
      octotrav_msgs_srv_dds__Grid2D_Response_ rsp{};
      rsp.revision_ = r->revision;
      rsp.resolution_ = r->grid.resolution;
      rsp.origin_ = {r->grid.origin_x, r->grid.origin_y, r->grid.height};
      rsp.width_ = r->grid.width;
      rsp.rows_ = r->grid.rows;
      borrow(rsp.data_, r->grid.data);
      grid2d->reply(info, rsp, req);
    });
    serveGuarded(*stats, [&](const auto& req, const dds_sample_info_t& info) {
      StatusSample sample;
      fillStatus(service.stats(), options.map_frame, sample);
      octotrav_msgs_srv_dds__Stats_Response_ rsp{};
      rsp.revision_ = sample.msg.revision_;
      rsp.stats_ = sample.msg;
      stats->reply(info, rsp, req);
    });
  }

  void serveMutations() {
    serveGuarded(*save, [&](const auto& req, const dds_sample_info_t& info) {
      const CachedReply* c = save_cache.find(req.client_guid_, req.sequence_number_);
      CachedReply fresh;
      if (c == nullptr) {
        auto r = service.save(req.path_ ? req.path_ : "");
        fresh.status = code(r.status());
        fresh.message = r.status().message();
        fresh.revision = service.revision();
        if (r) fresh.path = r.value();
        save_cache.put(req.client_guid_, req.sequence_number_, fresh);
        c = &fresh;
      }
      octotrav_msgs_srv_dds__Save_Response_ rsp{};
      rsp.status_ = c->status;
      rsp.message_ = borrow(c->message);
      rsp.revision_ = c->revision;
      rsp.path_ = borrow(c->path);
      save->reply(info, rsp, req);
    });
    serveGuarded(*load, [&](const auto& req, const dds_sample_info_t& info) {
      const CachedReply* c = load_cache.find(req.client_guid_, req.sequence_number_);
      CachedReply fresh;
      if (c == nullptr) {
        auto r = service.load(req.path_ ? req.path_ : "");
        fresh.status = code(r.status());
        fresh.message = r.status().message();
        fresh.revision = service.revision();
        if (r) {
          uint64_t surface = 0;
          for (const auto& v : r->changed) surface += v.found ? 1 : 0;
          fresh.surface_voxels = surface;  // the change is published by the listener
        }
        load_cache.put(req.client_guid_, req.sequence_number_, fresh);
        publishStatus();
        c = &fresh;
      }
      octotrav_msgs_srv_dds__Load_Response_ rsp{};
      rsp.status_ = c->status;
      rsp.message_ = borrow(c->message);
      rsp.revision_ = c->revision;
      rsp.surface_voxels_ = c->surface_voxels;
      load->reply(info, rsp, req);
    });
    serveGuarded(*clear, [&](const auto& req, const dds_sample_info_t& info) {
      const CachedReply* c = clear_cache.find(req.client_guid_, req.sequence_number_);
      CachedReply fresh;
      if (c == nullptr) {
        auto r = service.clear();
        fresh.status = code(r.status());
        fresh.message = r.status().message();
        fresh.revision = service.revision();
        clear_cache.put(req.client_guid_, req.sequence_number_, fresh);
        publishStatus();
        c = &fresh;
      }
      octotrav_msgs_srv_dds__Clear_Response_ rsp{};
      rsp.status_ = c->status;
      rsp.message_ = borrow(c->message);
      rsp.revision_ = c->revision;
      clear->reply(info, rsp, req);
    });
  }
};

DdsServer::DdsServer(server::MapService& service, Options options)
    : impl_(std::make_unique<Impl>(service, std::move(options))) {}

DdsServer::~DdsServer() { stop(); }

void DdsServer::start() {
  publishStatus();
  impl_->input_thread = std::thread([this] { impl_->inputLoop(); });
  impl_->request_thread = std::thread([this] { impl_->requestLoop(); });
  const auto& r = impl_->options.ros2;
  if ((!r.floors.empty() && r.grid_rate_hz > 0) || r.marker_rate_hz > 0) {
    impl_->output_thread = std::thread([this] { impl_->outputLoop(); });
  }
}

void DdsServer::stop() {
  if (!impl_) return;
  impl_->stopping.store(true);
  dds_set_guardcondition(impl_->stop_guard.get(), true);
  if (impl_->input_thread.joinable()) impl_->input_thread.join();
  if (impl_->request_thread.joinable()) impl_->request_thread.join();
  if (impl_->output_thread.joinable()) impl_->output_thread.join();
}

void DdsServer::publishStatus() { impl_->publishStatus(); }

}  // namespace octotrav::dds
