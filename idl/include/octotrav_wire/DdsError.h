#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace octotrav::dds {

/// A failed Cyclone DDS call: which call, its return code and the topic it was about.
class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& call, dds_return_t rc, const std::string& topic)
      : std::runtime_error(call + " failed: " + dds_strretcode(rc < 0 ? -rc : rc) +
                           (topic.empty() ? std::string() : " (topic '" + topic + "')")) {}
};

/// Returns rc when it is not an error, throws DdsError otherwise.
inline dds_return_t ddsCheck(dds_return_t rc, const char* call, const std::string& topic = {}) {
  if (rc < 0) throw DdsError(call, rc, topic);
  return rc;
}

/// Owns one DDS entity and deletes it (and its children) when it goes.
class DdsEntity {
 public:
  DdsEntity() = default;
  explicit DdsEntity(dds_entity_t e) : e_(e) {}
  DdsEntity(const DdsEntity&) = delete;
  DdsEntity& operator=(const DdsEntity&) = delete;
  DdsEntity(DdsEntity&& o) noexcept : e_(o.e_) { o.e_ = 0; }
  DdsEntity& operator=(DdsEntity&& o) noexcept {
    if (this != &o) {
      reset();
      e_ = o.e_;
      o.e_ = 0;
    }
    return *this;
  }
  ~DdsEntity() { reset(); }
  void reset() {
    if (e_ > 0) dds_delete(e_);
    e_ = 0;
  }
  dds_entity_t get() const { return e_; }

 private:
  dds_entity_t e_ = 0;
};

/// Owns a QoS object.
class DdsQos {
 public:
  DdsQos() : q_(dds_create_qos()) {}
  DdsQos(const DdsQos&) = delete;
  DdsQos& operator=(const DdsQos&) = delete;
  ~DdsQos() { dds_delete_qos(q_); }
  dds_qos_t* get() const { return q_; }

 private:
  dds_qos_t* q_;
};

}  // namespace octotrav::dds
