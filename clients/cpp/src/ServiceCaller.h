#pragma once

#include <dds/dds.h>

#include <chrono>
#include <string>
#include <thread>

#include "octotrav_client/ClientTypes.h"
#include "octotrav_wire/DdsError.h"
#include "octotrav_wire/Names.h"
#include "octotrav_wire/QosProfiles.h"

namespace octotrav::client {

using Clock = std::chrono::steady_clock;

inline Clock::time_point deadlineAfter(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

inline dds_duration_t remaining(Clock::time_point deadline) {
  const auto left = deadline - Clock::now();
  if (left <= Clock::duration::zero()) return 0;
  return std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
}

/// The client side of one service: writer of rq/<name>Request, reader of rr/<name>Reply.
template <typename Req, typename Rsp>
class ServiceCaller {
 public:
  ServiceCaller(dds_entity_t participant, const std::string& service,
                const dds_topic_descriptor_t* req_desc, const dds_topic_descriptor_t* rsp_desc)
      : name_(service) {
    using dds::ddsCheck;
    using dds::DdsEntity;
    const std::string rq = dds::Names::request(service), rr = dds::Names::reply(service);
    dds::DdsQos qos;
    dds::QosProfiles::service(qos);
    req_topic_ =
        DdsEntity(ddsCheck(dds_create_topic(participant, req_desc, rq.c_str(), nullptr, nullptr),
                           "dds_create_topic", rq));
    rsp_topic_ =
        DdsEntity(ddsCheck(dds_create_topic(participant, rsp_desc, rr.c_str(), nullptr, nullptr),
                           "dds_create_topic", rr));
    writer_ =
        DdsEntity(ddsCheck(dds_create_writer(participant, req_topic_.get(), qos.get(), nullptr),
                           "dds_create_writer", rq));
    reader_ =
        DdsEntity(ddsCheck(dds_create_reader(participant, rsp_topic_.get(), qos.get(), nullptr),
                           "dds_create_reader", rr));
    ready_ = DdsEntity(ddsCheck(dds_create_readcondition(reader_.get(), DDS_ANY_STATE),
                                "dds_create_readcondition", rr));
    waitset_ = DdsEntity(ddsCheck(dds_create_waitset(participant), "dds_create_waitset"));
    ddsCheck(dds_waitset_attach(waitset_.get(), ready_.get(), 0), "dds_waitset_attach");
  }

  /// Both endpoints see the server's.
  bool matched() const {
    dds_publication_matched_status_t pm;
    dds_subscription_matched_status_t sm;
    if (dds_get_publication_matched_status(writer_.get(), &pm) < 0) return false;
    if (dds_get_subscription_matched_status(reader_.get(), &sm) < 0) return false;
    return pm.current_count > 0 && sm.current_count > 0;
  }

  bool waitMatched(Clock::time_point deadline) const {
    // Bounded poll: matching is a discovery event without a cheap condition to wait on.
    while (!matched()) {
      if (Clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
  }

  /// Sends req under (guid, seq) and calls on_reply(const Rsp&) with the matching reply.
  /// @throws TimeoutError when the server does not match or answer before the deadline
  template <typename F>
  void call(Req& req, uint64_t guid, int64_t seq, double timeout_s, F&& on_reply) {
    const auto deadline = deadlineAfter(timeout_s);
    if (!waitMatched(deadline)) {
      throw TimeoutError("octotrav: no server offers '" + name_ + "' within " +
                         std::to_string(timeout_s) + " s");
    }
    req.client_guid_ = guid;
    req.sequence_number_ = seq;
    dds::ddsCheck(dds_write(writer_.get(), &req), "dds_write", dds::Names::request(name_));
    // Every client's reader sees every reply, in a history of limited depth: while this thread
    // is not scheduled, replies to busy other clients can push ours out. The request is then
    // sent again under the same number (every service of ours is idempotent), after 2 s,
    // then at doubling intervals, until the deadline.
    auto resend_at = Clock::now() + std::chrono::milliseconds(2000);
    auto resend_every = std::chrono::milliseconds(2000);
    for (;;) {
      bool answered = false;
      for (;;) {
        void* samples[1] = {nullptr};
        dds_sample_info_t info[1];
        const dds_return_t n = dds_take(reader_.get(), samples, info, 1, 1);
        if (n <= 0) break;
        const Rsp& rsp = *static_cast<const Rsp*>(samples[0]);
        // Replies to other clients, and late replies to our earlier calls, are not ours.
        if (info[0].valid_data && rsp.client_guid_ == guid && rsp.sequence_number_ == seq &&
            !answered) {
          on_reply(rsp);
          answered = true;
        }
        dds_return_loan(reader_.get(), samples, n);
      }
      if (answered) return;
      const dds_duration_t left = remaining(deadline);
      if (left <= 0) {
        throw TimeoutError("octotrav: no reply to '" + name_ + "' within " +
                           std::to_string(timeout_s) + " s");
      }
      if (Clock::now() >= resend_at) {
        dds::ddsCheck(dds_write(writer_.get(), &req), "dds_write", dds::Names::request(name_));
        resend_every *= 2;
        resend_at = Clock::now() + resend_every;
      }
      dds_attach_t triggered[1];
      dds_waitset_wait(waitset_.get(), triggered, 1, std::min(left, remaining(resend_at)));
    }
  }

  /// call() for our services' replies, which all carry status_, message_ and revision_: the
  /// revision goes to `revision` and read(const Rsp&) takes the rest; a status other than 0
  /// throws ServiceError with the server's message, once the reply's loan is returned.
  template <typename Read>
  void request(Req& req, uint64_t guid, int64_t seq, double timeout_s, uint64_t& revision,
               Read&& read) {
    int32_t status = 0;
    std::string message;
    call(req, guid, seq, timeout_s, [&](const Rsp& rsp) {
      status = rsp.status_;
      message = rsp.message_ ? rsp.message_ : "";
      revision = rsp.revision_;
      read(rsp);
    });
    if (status != 0) throw ServiceError(status, message);
  }

 private:
  std::string name_;
  dds::DdsEntity req_topic_, rsp_topic_, writer_, reader_, ready_, waitset_;
};

}  // namespace octotrav::client
