#pragma once

#include <optional>
#include <string>
#include <utility>

namespace octotrav {

/// Error codes shared by the core, the command line and the wire (`status` fields).
enum class StatusCode : int {
  kOk = 0,
  kInvalidArgument = 1,     ///< a value given by the caller is wrong (NaN point, bad quaternion...)
  kNotFound = 2,            ///< a file or an entity does not exist
  kBadFile = 3,             ///< a file exists but is not what it should be (truncated, wrong type)
  kIoError = 4,             ///< the operating system refused a read or a write
  kOutOfRange = 5,          ///< a point outside the octree's addressable range
  kInternal = 6,            ///< a broken invariant reported instead of crashing a server
  kFailedPrecondition = 7,  ///< the call needs another first (save with scores not yet updated)
};

/// The result of an operation on input: ok, or a code with a message that names the function,
/// the value and, where possible, a hint.
class Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  static Status ok() { return Status(); }
  static Status invalid(std::string m) {
    return Status(StatusCode::kInvalidArgument, std::move(m));
  }
  static Status badFile(std::string m) { return Status(StatusCode::kBadFile, std::move(m)); }
  static Status io(std::string m) { return Status(StatusCode::kIoError, std::move(m)); }
  static Status notFound(std::string m) { return Status(StatusCode::kNotFound, std::move(m)); }
  static Status outOfRange(std::string m) { return Status(StatusCode::kOutOfRange, std::move(m)); }

  bool isOk() const { return code_ == StatusCode::kOk; }
  explicit operator bool() const { return isOk(); }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

/// A value or the Status that explains why there is none.
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}          // NOLINT: implicit on purpose
  Result(Status status) : status_(std::move(status)) {}  // NOLINT
  bool isOk() const { return value_.has_value(); }
  explicit operator bool() const { return isOk(); }
  const Status& status() const { return status_; }
  T& value() { return *value_; }
  const T& value() const { return *value_; }
  T& operator*() { return *value_; }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace octotrav
