#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "octotrav_wire/DdsError.h"
#include "octotrav_wire/Names.h"
#include "octotrav_wire/QosProfiles.h"

namespace octotrav::dds {

/// The server side of one service: the reader of rq/<name>Request and the writer of
/// rr/<name>Reply. Req and Rsp are the generated C structs, both starting with the request
/// header (client_guid_, sequence_number_).
template <typename Req, typename Rsp>
class ServiceEndpoint {
 public:
  ServiceEndpoint(dds_entity_t participant, const std::string& service,
                  const dds_topic_descriptor_t* req_desc, const dds_topic_descriptor_t* rsp_desc)
      : name_(service) {
    const std::string rq = Names::request(service), rr = Names::reply(service);
    DdsQos qos;
    QosProfiles::service(qos);
    req_topic_ =
        DdsEntity(ddsCheck(dds_create_topic(participant, req_desc, rq.c_str(), nullptr, nullptr),
                           "dds_create_topic", rq));
    rsp_topic_ =
        DdsEntity(ddsCheck(dds_create_topic(participant, rsp_desc, rr.c_str(), nullptr, nullptr),
                           "dds_create_topic", rr));
    reader_ =
        DdsEntity(ddsCheck(dds_create_reader(participant, req_topic_.get(), qos.get(), nullptr),
                           "dds_create_reader", rq));
    writer_ =
        DdsEntity(ddsCheck(dds_create_writer(participant, rsp_topic_.get(), qos.get(), nullptr),
                           "dds_create_writer", rr));
    ready_ = DdsEntity(ddsCheck(dds_create_readcondition(reader_.get(), DDS_ANY_STATE),
                                "dds_create_readcondition", rq));
  }

  const std::string& name() const { return name_; }
  dds_entity_t reader() const { return reader_.get(); }
  dds_entity_t condition() const { return ready_.get(); }

  /// Takes every pending request and calls handle(const Req&, const dds_sample_info_t&) for
  /// each; the handler answers through reply().
  template <typename F>
  void serve(F&& handle) {
    for (;;) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info[1];
      const dds_return_t n = dds_take(reader_.get(), samples, info, 1, 1);
      if (n <= 0) return;
      if (info[0].valid_data) handle(*static_cast<const Req*>(samples[0]), info[0]);
      dds_return_loan(reader_.get(), samples, n);
    }
  }

  /// Writes a reply once the client's reply reader is known to the writer, so that a fresh
  /// client's first request is not answered into the void (discovery is asymmetric).
  void reply(const dds_sample_info_t& request_info, Rsp& rsp, const Req& req) {
    rsp.client_guid_ = req.client_guid_;
    rsp.sequence_number_ = req.sequence_number_;
    waitForReplyReader(request_info);
    ddsCheck(dds_write(writer_.get(), &rsp), "dds_write", Names::reply(name_));
  }

  /// Answers with an error code and message only.
  void replyError(const dds_sample_info_t& request_info, const Req& req, int32_t status,
                  const std::string& message) {
    Rsp rsp{};
    rsp.status_ = status;
    rsp.message_ = const_cast<char*>(message.c_str());
    reply(request_info, rsp, req);
  }

 private:
  void waitForReplyReader(const dds_sample_info_t& info) {
    dds_builtintopic_endpoint_t* requester =
        dds_get_matched_publication_data(reader_.get(), info.publication_handle);
    if (requester == nullptr) return;  // the client is already gone: nobody to wait for
    const dds_guid_t participant = requester->participant_key;
    dds_builtintopic_free_endpoint(requester);
    // Bounded: a client that vanished mid-request costs at most the deadline, and less when
    // its request writer is seen to go.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!hasReaderOf(participant) && std::chrono::steady_clock::now() < deadline) {
      dds_builtintopic_endpoint_t* still =
          dds_get_matched_publication_data(reader_.get(), info.publication_handle);
      if (still == nullptr) return;
      dds_builtintopic_free_endpoint(still);
      dds_sleepfor(DDS_MSECS(2));
    }
  }

  bool hasReaderOf(const dds_guid_t& participant) const {
    std::vector<dds_instance_handle_t> handles(64);
    dds_return_t n = dds_get_matched_subscriptions(writer_.get(), handles.data(), handles.size());
    if (n > static_cast<dds_return_t>(handles.size())) {
      handles.resize(static_cast<std::size_t>(n));  // more clients than expected: ask again
      n = dds_get_matched_subscriptions(writer_.get(), handles.data(), handles.size());
    }
    for (dds_return_t i = 0; i < n && i < static_cast<dds_return_t>(handles.size()); ++i) {
      dds_builtintopic_endpoint_t* ep =
          dds_get_matched_subscription_data(writer_.get(), handles[i]);
      if (ep == nullptr) continue;
      const bool same = std::memcmp(&ep->participant_key, &participant, sizeof(dds_guid_t)) == 0;
      dds_builtintopic_free_endpoint(ep);
      if (same) return true;
    }
    return false;
  }

  std::string name_;
  DdsEntity req_topic_, rsp_topic_, reader_, writer_, ready_;
};

}  // namespace octotrav::dds
